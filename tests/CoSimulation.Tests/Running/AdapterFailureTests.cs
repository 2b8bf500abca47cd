using System.Diagnostics;
using MMI.Tests;
using MMICoSimulation.Running;

namespace CoSimulation.Tests.Running;

/// <summary>An adapter process that dies in the middle of a run.</summary>
public sealed class AdapterFailureTests(AdapterFailureFixture environment, Xunit.Abstractions.ITestOutputHelper output) : IClassFixture<AdapterFailureFixture>
{
    [Fact]
    public async Task Killing_the_adapter_mid_run_stops_cleanly_with_partial_recordings_and_a_clear_error()
    {
        var child = environment.Host.Children[0];
        var pid = child.ProcessId ?? throw new InvalidOperationException("the adapter is not running");
        var killedAt = 0;
        var progress = new SyncProgress<RunProgress>(p =>
        {
            if (p.Frame == 10 && killedAt == 0)
            {
                killedAt = p.Frame;
                using var process = Process.GetProcessById(pid);
                process.Kill();
                process.WaitForExit(5000);
            }
        });

        // Bounded only so that a run that hangs fails the test instead of stopping the test run.
        var result = await ScenarioRunner.RunAsync(Samples.Load("shake"), environment.Register, new RunOptions { CallTimeout = TimeSpan.FromSeconds(5) }, progress)
            .WaitAsync(TimeSpan.FromMinutes(2));
        output.WriteLine(result.Error);
        Assert.Equal(10, killedAt);
        Assert.False(result.Succeeded);
        Assert.NotNull(result.Error);
        // The run noticed the dead adapter from its connection (refused or broken), not by waiting out the 5 s call timeout.
        Assert.StartsWith("instruction shake-1 (MMU mmi.net:NodAndShake/1.0 at 127.0.0.1:24300) failed at frame 11: DoStep: connection failed:", result.Error);
        Assert.DoesNotContain("CallTimeout", result.Error, StringComparison.Ordinal);
        // Everything up to the failure is kept: the initial posture, ten good frames and the failing frame.
        var recording = Assert.Single(result.Recordings);
        Assert.Equal(12, recording.Frames.Count);
        Assert.Equal(11, result.Frames);
        Assert.Equal(["start", "ready"], recording.Events.Select(e => e.Type), StringComparer.Ordinal);

        // The launcher restarts the adapter; a new run works again (once the register no longer lists the dead
        // adapter's registration, which its liveness check removes).
        await environment.WaitForMmusAsync(TimeSpan.FromSeconds(30));
        await Eventually.HoldsAsync(() => SucceedsAsync("nod"), TimeSpan.FromSeconds(30), "a new run succeeds");
    }

    /// <summary>Runs a sample; a failed run throws with its error, which <see cref="Eventually"/> reports if it never succeeds.</summary>
    private async Task<bool> SucceedsAsync(string sample)
    {
        var result = await ScenarioRunner.RunAsync(Samples.Load(sample), environment.Register);
        return result.Succeeded ? true : throw new InvalidOperationException(result.Error);
    }
}
