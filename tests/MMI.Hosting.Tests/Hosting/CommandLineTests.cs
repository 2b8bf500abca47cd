using Microsoft.Extensions.Logging;
using MMIHosting.Adapter;

namespace MMI.Hosting.Tests.Hosting;

public sealed class CommandLineTests
{
    private static (AdapterOptions Options, LogLevel Level, int Exit, string Errors) Parse(params string[] args)
    {
        AdapterOptions? seen = null;
        var level = LogLevel.None;
        var root = AdapterCommandLine.Build((options, logLevel, _, _) =>
        {
            seen = options;
            level = logLevel;
            return Task.FromResult(0);
        });
        var parsed = root.Parse(args);
        var errors = string.Join("\n", parsed.Errors.Select(e => e.Message));
        var exit = parsed.Errors.Count == 0 ? parsed.Invoke(new System.CommandLine.InvocationConfiguration { Output = TextWriter.Null, Error = TextWriter.Null }) : 1;
        return (seen!, level, exit, errors);
    }

    [Fact]
    public void Mosim_launcher_flags_are_understood()
    {
        var (options, _, exit, _) = Parse("-a", "127.0.0.1:8900", "-r", "127.0.0.1:9009", "-m", "/tmp/Environment/MMUs/");
        Assert.Equal(0, exit);
        Assert.Equal(("127.0.0.1", 8900), (options.Address.Address, options.Address.Port));
        Assert.Equal(("127.0.0.1", 9009), (options.RegisterAddress!.Address, options.RegisterAddress.Port));
        Assert.Equal(["/tmp/Environment/MMUs/"], options.MmuRoots);
        Assert.True(options.Register);
    }

    [Fact]
    public void Long_forms_with_equals_and_the_own_options_work()
    {
        var (options, level, exit, _) = Parse("--address=0.0.0.0:9100", "--raddress=10.0.0.5:9009", "--mmupath=a", "-m", "b", "--no-register",
            "--session-timeout", "60", "--step-budget", "0", "--call-budget", "500", "--log-level", "Debug");
        Assert.Equal(0, exit);
        Assert.Equal(("0.0.0.0", 9100), (options.Address.Address, options.Address.Port));
        Assert.Equal(["a", "b"], options.MmuRoots);
        Assert.False(options.Register);
        Assert.Equal(TimeSpan.FromMinutes(1), options.SessionTimeout);
        Assert.Equal(Timeout.InfiniteTimeSpan, options.StepBudget);
        Assert.Equal(TimeSpan.FromMilliseconds(500), options.CallBudget);
        Assert.Equal(LogLevel.Debug, level);
    }

    [Fact]
    public void Defaults_listen_on_loopback_only()
    {
        var (options, level, _, _) = Parse();
        Assert.Equal(("127.0.0.1", 8900), (options.Address.Address, options.Address.Port));
        Assert.Null(options.RegisterAddress);
        Assert.Equal(LogLevel.Information, level);
        Assert.Equal(TimeSpan.FromMinutes(30), options.SessionTimeout);
    }

    [Theory]
    [InlineData("host:port", "-a", "localhost")]
    [InlineData("port", "-r", "127.0.0.1:99999")]
    [InlineData("zero or positive", "--step-budget", "-5")]
    [InlineData("1024", "--max-message-size", "10")]
    public void Bad_values_are_refused_with_a_message(string expected, params string[] args)
    {
        var (_, _, exit, errors) = Parse(args);
        Assert.NotEqual(0, exit);
        Assert.Contains(expected, errors, StringComparison.OrdinalIgnoreCase);
    }
}
