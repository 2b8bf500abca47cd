using MMICoSimulation.Running;
using MMICoSimulation.Scenarios;
using MMIStandard;

namespace CoSimulation.Tests.Running;

public sealed class RunOptionsTests
{
    private static readonly Scenario Nod = Scenario.Parse("""{ "instructions": [ { "id": "n", "motionType": "Pose/NodAndShake" } ] }""", "n.json");

    [Fact]
    public void The_defaults_are_the_documented_ones()
    {
        var options = new RunOptions();
        Assert.Equal(0.2, options.CrossFade);
        Assert.Equal(TimeSpan.FromSeconds(30), options.CallTimeout);
        Assert.Equal(TimeSpan.FromSeconds(5), options.ConnectTimeout);
        Assert.Equal(TimeSpan.FromSeconds(5), options.CloseTimeout);
        Assert.Null(options.FrameRate);
        Assert.Null(options.MaxDuration);
    }

    [Theory]
    [InlineData(-0.1, null, null)]
    [InlineData(double.NaN, null, null)]
    [InlineData(0.2, 0.0, null)]
    [InlineData(0.2, null, -1.0)]
    public async Task Options_out_of_range_are_programming_errors(double crossFade, double? frameRate, double? maxDuration)
    {
        await Assert.ThrowsAsync<ArgumentOutOfRangeException>(() =>
            ScenarioRunner.RunAsync(Nod, new MIPAddress("127.0.0.1", 1), new RunOptions { CrossFade = crossFade, FrameRate = frameRate, MaxDuration = maxDuration }));
    }

    [Fact]
    public async Task An_unreachable_register_is_a_failed_run_not_an_exception()
    {
        var result = await ScenarioRunner.RunAsync(Nod, new MIPAddress("127.0.0.1", 1), new RunOptions { ConnectTimeout = TimeSpan.FromSeconds(2) });
        Assert.False(result.Succeeded);
        Assert.StartsWith("cannot use the register at 127.0.0.1:1: ", result.Error);
        Assert.Single(result.Recordings[0].Frames);
    }
}
