using MMICoSimulation.Running;
using MMICSharp.Common;
using MMIStandard;

namespace CoSimulation.Tests.Running;

/// <summary>Every sample scenario through the real launcher, adapter and MMUs, over Thrift.</summary>
public sealed class SampleScenarioRunTests(SampleRunsFixture environment, Xunit.Abstractions.ITestOutputHelper output) : IClassFixture<SampleRunsFixture>
{
    private static string[] Events(RunResult result) =>
        result.Recordings.SelectMany(r => r.Events).Select(e => $"{e.InstructionId}:{e.Type}").ToArray();

    private async Task<RunResult> RunAsync(string sample, RunOptions? options = null)
    {
        var result = await ScenarioRunner.RunAsync(Samples.Load(sample), environment.Register, options);
        output.WriteLine($"{sample}: {result.Frames} frames, {(result.Succeeded ? "succeeded" : result.Error)}");
        output.WriteLine(string.Join(", ", result.Recordings.SelectMany(r => r.Events).Select(e => $"{e.InstructionId}:{e.Type}@{e.Frame}")));
        var recording = Assert.Single(result.Recordings);
        Assert.Equal(result.Frames + 1, recording.Frames.Count);
        Assert.All(recording.Frames, f => Assert.Equal(258, f.PostureData.Count));
        return result;
    }

    [Fact]
    public async Task Nod_nods_once_and_ends()
    {
        var result = await RunAsync("nod");
        Assert.True(result.Succeeded, result.Error);
        Assert.Equal(["nod-1:start", "nod-1:ready", "nod-1:end"], Events(result));
        // 80° at 120°/s = 0.667 s: the end comes in frame 20 at 30 Hz, and the run stops there.
        Assert.Equal(20, result.Frames);
        var end = result.Recordings[0].Events.Single(e => string.Equals(e.Type, "end", StringComparison.Ordinal));
        Assert.Equal(20, end.Frame);
        Assert.Equal(20 / 30.0, end.Time, 9);
        Assert.Equal("mmi.net:NodAndShake/1.0", end.MmuId);
        Assert.Equal("avatar", end.AvatarId);
        Assert.Equal("nod", result.ScenarioName);
    }

    [Fact]
    public async Task Shake_routed_by_mmu_id_shakes_for_three_seconds()
    {
        var result = await RunAsync("shake");
        Assert.True(result.Succeeded, result.Error);
        Assert.Equal(["shake-1:start", "shake-1:ready", "shake-1:end"], Events(result));
        Assert.Equal(90, result.Frames);
        // Only the neck moves: every other joint keeps the initial posture bit for bit.
        var layout = new PostureLayout(result.Recordings[0].Avatar);
        var neck = layout.Joints.Single(j => j.Type == MJointType.C4C5Joint);
        var first = result.Recordings[0].Frames[0].PostureData;
        var middle = result.Recordings[0].Frames[11].PostureData; // 11 × 4° = 44°: the head is at its first turn (−45°)
        for (var i = 0; i < first.Count; i++)
        {
            if (i < neck.Start || i >= neck.Start + neck.Count)
            {
                Assert.Equal(first[i], middle[i]);
            }
        }

        Assert.InRange(layout.MaxJointTurnDegrees(first, middle), 35, 46);
    }

    [Fact]
    public async Task Reach_brings_the_right_wrist_to_the_box()
    {
        var result = await RunAsync("reach");
        Assert.True(result.Succeeded, result.Error);
        Assert.Equal(["reach-1:start", "reach-1:stroke_end", "reach-1:end"], Events(result));
        var recording = result.Recordings[0];
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(recording.Avatar);
        skeleton.SetChannelData(recording.Frames[^1]);
        var wrist = skeleton.GetGlobalJointPosition(recording.AvatarId, MJointType.RightWrist);
        var error = Math.Sqrt(Math.Pow(wrist.X - 0.28, 2) + Math.Pow(wrist.Y - 1.15, 2) + Math.Pow(wrist.Z - 0.35, 2));
        Assert.True(error < 0.05, $"the wrist ended {error * 1000:0} mm from the box");
    }

    [Fact]
    public async Task Reach_then_nod_starts_the_nod_in_the_frame_after_the_reach_ended()
    {
        var result = await RunAsync("reach-then-nod");
        Assert.True(result.Succeeded, result.Error);
        Assert.Equal(["reach-1:start", "reach-1:stroke_end", "reach-1:end", "nod-1:start", "nod-1:ready", "nod-1:end"], Events(result));
        var events = result.Recordings[0].Events;
        Assert.Equal(events.Single(e => string.Equals(e.InstructionId, "reach-1", StringComparison.Ordinal) && string.Equals(e.Type, "end", StringComparison.Ordinal)).Frame + 1, events.Single(e => string.Equals(e.InstructionId, "nod-1", StringComparison.Ordinal) && string.Equals(e.Type, "start", StringComparison.Ordinal)).Frame);
    }

    [Fact]
    public async Task Demo_reaches_for_the_box_then_nods()
    {
        var result = await RunAsync("demo");
        Assert.True(result.Succeeded, result.Error);
        Assert.Equal("demo", result.ScenarioName);
        Assert.Equal("worker", result.Recordings[0].AvatarId);
        Assert.Equal(["reach-1:start", "reach-1:stroke_end", "reach-1:end", "nod-1:start", "nod-1:ready", "nod-1:end"], Events(result));
    }

    [Fact]
    public async Task Nod_while_reaching_runs_both_and_keeps_the_reaching_arm()
    {
        var result = await RunAsync("nod-while-reaching");
        Assert.True(result.Succeeded, result.Error);
        Assert.Equal(["reach-1:start", "nod-1:start", "nod-1:ready", "nod-1:end", "reach-1:stroke_end", "reach-1:end"], Events(result));
        var events = result.Recordings[0].Events;
        var nodStart = events.Single(e => string.Equals(e.InstructionId, "nod-1", StringComparison.Ordinal) && string.Equals(e.Type, "start", StringComparison.Ordinal));
        var reachEnd = events.Single(e => string.Equals(e.InstructionId, "reach-1", StringComparison.Ordinal) && string.Equals(e.Type, "end", StringComparison.Ordinal));
        Assert.True(nodStart.Frame < reachEnd.Frame, "the nod starts while the reach runs");
        Assert.Equal(8, nodStart.Frame); // reach-1:start at the end of frame 1 (1/30 s) + 0.2 s = 7/30 s, the begin of frame 8.

        // In a frame where both run, the arm is the reach's and the neck the nod's.
        var recording = result.Recordings[0];
        var layout = new PostureLayout(recording.Avatar);
        var frame = nodStart.Frame + 8;
        var elbow = layout.Joints.Single(j => j.Type == MJointType.RightElbow);
        var neck = layout.Joints.Single(j => j.Type == MJointType.C4C5Joint);
        var initial = recording.Frames[0].PostureData;
        var both = recording.Frames[frame].PostureData;
        Assert.NotEqual(initial.Skip(elbow.Start).Take(elbow.Count), both.Skip(elbow.Start).Take(elbow.Count));
        Assert.NotEqual(initial.Skip(neck.Start).Take(neck.Count), both.Skip(neck.Start).Take(neck.Count));
    }

    [Fact]
    public async Task Unreachable_fails_clearly_naming_the_instruction_and_mmu()
    {
        var result = await ScenarioRunner.RunAsync(Samples.Load("unreachable"), environment.Register);
        output.WriteLine(result.Error);
        Assert.False(result.Succeeded);
        Assert.NotNull(result.Error);
        Assert.StartsWith("instruction reach-1 (MMU mmi.net:BlendReach/1.0 at 127.0.0.1:", result.Error);
        Assert.Contains("failed at frame 1: AssignInstruction refused", result.Error);
        Assert.Contains("not within reach", result.Error);
        Assert.Single(result.Recordings[0].Frames);
    }

    [Fact]
    public async Task Running_out_of_time_lists_the_unfinished_instructions()
    {
        var result = await ScenarioRunner.RunAsync(Samples.Load("shake"), environment.Register, new RunOptions { MaxDuration = 1 });
        Assert.False(result.Succeeded);
        Assert.Equal(30, result.Frames);
        Assert.Contains("maximum duration of 1 s (30 frames) reached with instructions unfinished: shake-1 (running since frame 1)", result.Error);
        Assert.Equal(31, result.Recordings[0].Frames.Count);
    }

    [Fact]
    public async Task An_end_condition_aborts_and_a_start_condition_that_cannot_hold_is_reported()
    {
        var scenario = MMICoSimulation.Scenarios.Scenario.Parse("""
            { "instructions": [
                { "id": "shake-1", "motionType": "Pose/NodAndShake", "endCondition": "shake-1:start + 0.5" },
                { "id": "nod-1", "motionType": "Pose/NodAndShake", "properties": { "Response": "1" }, "startCondition": "shake-1:abort" },
                { "id": "never", "motionType": "Pose/NodAndShake", "startCondition": "shake-1:end" } ] }
            """, "abort.json");
        var progress = new List<RunProgress>();
        var result = await ScenarioRunner.RunAsync(scenario, environment.Register, progress: new SyncProgress<RunProgress>(progress.Add));
        Assert.False(result.Succeeded);
        Assert.Contains("never (start condition shake-1:end)", result.Error);
        var events = result.Recordings[0].Events.Select(e => $"{e.InstructionId}:{e.Type}").ToList();
        Assert.Equal(["shake-1:start", "shake-1:ready", "shake-1:abort", "nod-1:start", "nod-1:ready", "nod-1:end"], events);
        Assert.Equal(result.Frames, progress.Count);
        Assert.Equal(Enumerable.Range(1, result.Frames), progress.Select(p => p.Frame));
    }

    [Fact]
    public async Task A_cancelled_run_returns_what_it_has()
    {
        using var cancel = new CancellationTokenSource();
        var progress = new SyncProgress<RunProgress>(p =>
        {
            if (p.Frame == 5)
            {
                cancel.Cancel();
            }
        });
        var result = await ScenarioRunner.RunAsync(Samples.Load("shake"), environment.Register, null, progress, cancel.Token);
        Assert.False(result.Succeeded);
        Assert.Equal("the run was cancelled after frame 5", result.Error);
        Assert.Equal(5, result.Frames);
        Assert.Equal(6, result.Recordings[0].Frames.Count);
    }

    [Fact]
    public async Task Two_avatars_each_get_their_own_session_and_recording()
    {
        var scenario = MMICoSimulation.Scenarios.Scenario.Parse("""
            { "avatars": [ { "id": "a" }, { "id": "b", "position": [2, 0, 0] } ],
              "instructions": [
                { "id": "nod-a", "avatar": "a", "motionType": "Pose/NodAndShake", "properties": { "Response": "1" } },
                { "id": "shake-b", "avatar": "b", "motionType": "Pose/NodAndShake" } ] }
            """, "two.json");
        var result = await ScenarioRunner.RunAsync(scenario, environment.Register);
        Assert.True(result.Succeeded, result.Error);
        Assert.Equal(["a", "b"], result.Recordings.Select(r => r.AvatarId), StringComparer.Ordinal);
        Assert.Equal(["nod-a"], result.Recordings[0].Events.Select(e => e.InstructionId).Distinct(StringComparer.Ordinal), StringComparer.Ordinal);
        Assert.Equal(["shake-b"], result.Recordings[1].Events.Select(e => e.InstructionId).Distinct(StringComparer.Ordinal), StringComparer.Ordinal);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(result.Recordings[1].Avatar);
        skeleton.SetChannelData(result.Recordings[1].Frames[0]);
        Assert.Equal(2, skeleton.GetGlobalJointPosition("b", MJointType.PelvisCentre).X, 3);
    }

    [Fact]
    public async Task An_unknown_motion_type_fails_before_the_first_frame()
    {
        var scenario = MMICoSimulation.Scenarios.Scenario.Parse("""{ "instructions": [ { "id": "walk-1", "motionType": "Locomotion/Walk" } ] }""", "walk.json");
        var result = await ScenarioRunner.RunAsync(scenario, environment.Register);
        Assert.False(result.Succeeded);
        Assert.StartsWith("instruction walk-1: no MMU offers motion type Locomotion/Walk (available: mmi.net:BlendReach/1.0 [Pose/Reach], mmi.net:NodAndShake/1.0 [Pose/NodAndShake])", result.Error);
        Assert.Equal(0, result.Frames);
    }
}

/// <summary>Reports synchronously on the caller's thread (Progress&lt;T&gt; posts to the thread pool).</summary>
internal sealed class SyncProgress<T>(Action<T> report) : IProgress<T>
{
    public void Report(T value) => report(value);
}
