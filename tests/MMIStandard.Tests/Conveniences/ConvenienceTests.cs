namespace MMIStandard.Tests.Conveniences;

public class ConvenienceTests
{
    [Theory]
    [InlineData("127.0.0.1:9009", "127.0.0.1", 9009)]
    [InlineData(" localhost:8900 ", "localhost", 8900)]
    [InlineData("[::1]:1", "::1", 1)]
    public void Addresses_parse_from_host_and_port(string text, string host, int port)
    {
        var address = MIPAddress.Parse(text);
        Assert.Equal(host, address.Address);
        Assert.Equal(port, address.Port);
    }

    [Theory]
    [InlineData("")]
    [InlineData("9009")]
    [InlineData("host:")]
    [InlineData("host:0")]
    [InlineData("host:70000")]
    [InlineData("host:12a")]
    public void Malformed_addresses_say_why(string text)
    {
        Assert.False(MIPAddress.TryParse(text, out _, out var error));
        Assert.Contains(text.Trim().Length == 0 ? "host:port" : text, error, StringComparison.Ordinal);
        Assert.Throws<FormatException>(() => MIPAddress.Parse(text));
    }

    [Fact]
    public void Responses_carry_log_lines()
    {
        var failure = new MBoolResponse(false, "target not found", "second");
        Assert.False(failure.Successful);
        Assert.Equal(new[] { "target not found", "second" }, failure.LogData, StringComparer.Ordinal);
        Assert.True(failure.__isset.LogData);

        var plain = new MBoolResponse(true);
        Assert.False(plain.__isset.LogData);
    }

    [Fact]
    public void Identity_values_are_fresh_instances()
    {
        var a = MQuaternion.Identity;
        a.W = 0;
        Assert.Equal(1, MQuaternion.Identity.W);
        Assert.Equal(new MVector3(0, 0, 0), MVector3.Zero);
        var transform = MTransform.Identity("t");
        Assert.Equal("t", transform.ID);
        Assert.Equal(new MQuaternion(0, 0, 0, 1), transform.Rotation);
    }

    [Fact]
    public void Event_constants_are_the_standard_strings()
    {
        Assert.Equal("end", mmiConstants.MSimulationEvent_End);
        Assert.Equal("cycleEnd", mmiConstants.MSimulationEvent_CycleEnd);
        Assert.Equal("initError", mmiConstants.MSimulationEvent_InitError);
    }
}
