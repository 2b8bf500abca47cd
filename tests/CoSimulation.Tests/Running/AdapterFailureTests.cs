using System.Diagnostics;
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

        var watch = Stopwatch.StartNew();
        var result = await ScenarioRunner.RunAsync(Samples.Load("shake"), environment.Register, new RunOptions { CallTimeout = TimeSpan.FromSeconds(5) }, progress);
        output.WriteLine(result.Error);
        Assert.Equal(10, killedAt);
        Assert.False(result.Succeeded);
        Assert.NotNull(result.Error);
        Assert.StartsWith("instruction shake-1 (MMU mmi.net:NodAndShake/1.0 at 127.0.0.1:24300) failed at frame 11: DoStep:", result.Error);
        // Everything up to the failure is kept: the initial posture, ten good frames and the failing frame.
        var recording = Assert.Single(result.Recordings);
        Assert.Equal(12, recording.Frames.Count);
        Assert.Equal(11, result.Frames);
        Assert.Equal(["start", "ready"], recording.Events.Select(e => e.Type));
        Assert.True(watch.Elapsed < TimeSpan.FromSeconds(20), $"the run took {watch.Elapsed.TotalSeconds:0.0} s to fail");

        // The launcher restarts the adapter; a new run works again.
        await environment.WaitForMmusAsync(TimeSpan.FromSeconds(30));
        var again = await RetryUntilSucceededAsync();
        Assert.True(again.Succeeded, again.Error);
    }

    private async Task<RunResult> RetryUntilSucceededAsync()
    {
        var deadline = DateTime.UtcNow + TimeSpan.FromSeconds(30);
        while (true)
        {
            var result = await ScenarioRunner.RunAsync(Samples.Load("nod"), environment.Register);
            if (result.Succeeded || DateTime.UtcNow > deadline)
            {
                return result;
            }

            // The register may still list the dead adapter's registration for a moment.
            await Task.Delay(200);
        }
    }
}
