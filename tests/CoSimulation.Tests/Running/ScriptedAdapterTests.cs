using System.Net;
using CoSimulation.Tests.Running.Fakes;
using MMICoSimulation.Running;
using MMICoSimulation.Scenarios;
using MMICSharp.Clients;
using MMILauncher.Register;
using MMIStandard;

namespace CoSimulation.Tests.Running;

/// <summary>
/// The runner against scripted adapters behind a real register: the failures and features the bundled MMUs cannot
/// provoke (an exception event, a refused Initialize, scene manipulations, several adapters, a jump to fade in).
/// </summary>
public sealed class ScriptedAdapterTests : IAsyncLifetime
{
    private RegisterServer _register = null!;
    private readonly List<ScriptedAdapter> _adapters = [];

    public Task InitializeAsync()
    {
        _register = RegisterServer.Start(new RegisterOptions { Endpoint = new IPEndPoint(IPAddress.Loopback, 0) });
        return Task.CompletedTask;
    }

    public async Task DisposeAsync()
    {
        foreach (var adapter in _adapters)
        {
            await adapter.DisposeAsync();
        }

        await _register.DisposeAsync();
    }

    private async Task<ScriptedAdapter> AddAdapterAsync()
    {
        var adapter = new ScriptedAdapter();
        _adapters.Add(adapter);
        await using var client = new MMIRegisterServiceClient(_register.Address);
        Assert.True((await client.RegisterAdapter(await adapter.GetAdapterDescription())).Successful);
        return adapter;
    }

    private static Scenario Scenario(string instructions, string extra = "") =>
        MMICoSimulation.Scenarios.Scenario.Parse($$"""{ {{extra}} "instructions": [ {{instructions}} ] }""", "scripted.json");

    [Fact]
    public async Task A_45_degree_jump_at_a_start_is_faded_in_and_without_the_fade_it_jumps()
    {
        await AddAdapterAsync();
        var scenario = Scenario("""{ "id": "j-1", "motionType": "Test/Scripted" }""");
        foreach (var (crossFade, low, high) in new[] { (0.2, 7.4, 7.6), (0.0, 44.9, 45.1) })
        {
            var result = await ScenarioRunner.RunAsync(scenario, _register.Address, new RunOptions { CrossFade = crossFade });
            Assert.True(result.Succeeded, result.Error);
            var recording = result.Recordings[0];
            var layout = new PostureLayout(recording.Avatar);
            var worst = recording.Frames.Zip(recording.Frames.Skip(1)).Max(p => layout.MaxJointTurnDegrees(p.First.PostureData, p.Second.PostureData));
            Assert.InRange(worst, low, high);
        }
    }

    [Fact]
    public async Task An_exception_event_stops_the_run_naming_instruction_mmu_adapter_and_frame()
    {
        var adapter = await AddAdapterAsync();
        var result = await ScenarioRunner.RunAsync(Scenario("""{ "id": "j-1", "motionType": "Test/Scripted", "properties": { "ExceptionAtFrame": "3" } }"""), _register.Address);
        Assert.False(result.Succeeded);
        Assert.Equal($"instruction j-1 (MMU test:Scripted/1.0 at 127.0.0.1:{adapter.Address.Port}) failed at frame 3: the MMU raised an exception event: scripted failure", result.Error);
        Assert.Equal(3, result.Frames);
        Assert.Equal(4, result.Recordings[0].Frames.Count);
        Assert.Equal(["start", "exception"], result.Recordings[0].Events.Select(e => e.Type), StringComparer.Ordinal);
        Assert.Single(adapter.ClosedSessions);
    }

    [Fact]
    public async Task A_refused_initialize_fails_before_the_first_frame()
    {
        var adapter = await AddAdapterAsync();
        adapter.RefuseInitialize = true;
        var result = await ScenarioRunner.RunAsync(Scenario("""{ "id": "j-1", "motionType": "Test/Scripted" }"""), _register.Address);
        Assert.False(result.Succeeded);
        Assert.EndsWith("failed at frame 0: Initialize refused: scripted refusal", result.Error);
        Assert.StartsWith("instruction j-1 (MMU test:Scripted/1.0 at ", result.Error);
        Assert.Equal(0, result.Frames);
        Assert.Single(result.Recordings[0].Frames);
    }

    [Fact]
    public async Task The_full_scene_is_pushed_first_and_manipulations_come_back_as_deltas()
    {
        var adapter = await AddAdapterAsync();
        var result = await ScenarioRunner.RunAsync(Scenario("""{ "id": "j-1", "motionType": "Test/Scripted", "properties": { "MoveObject": "box-1", "Frames": "3" } }""",
            """ "sceneObjects": [ { "id": "box-1", "name": "Box", "position": [0.5, 1, 0.5] } ], """), _register.Address);
        Assert.True(result.Succeeded, result.Error);
        var pushed = adapter.PushedScenes.ToList();
        Assert.Equal(2, pushed.Count);
        Assert.Equal("Box", Assert.Single(pushed[0].AddedSceneObjects).Name);
        var changed = Assert.Single(pushed[1].ChangedSceneObjects);
        Assert.Equal("box-1", changed.ID);
        Assert.Equal([1.0, 2.0, 3.0], changed.Transform.Position);
    }

    [Fact]
    public async Task Avatars_are_spread_over_the_adapters_that_offer_the_mmu_and_every_session_is_closed()
    {
        var first = await AddAdapterAsync();
        var second = await AddAdapterAsync();
        var result = await ScenarioRunner.RunAsync(Scenario("""
            { "id": "a-1", "avatar": "a", "motionType": "Test/Scripted" },
            { "id": "b-1", "avatar": "b", "motionType": "Test/Scripted" },
            { "id": "c-1", "avatar": "c", "motionType": "Test/Scripted" }
            """, """ "avatars": [ { "id": "a" }, { "id": "b" }, { "id": "c" } ], """), _register.Address);
        Assert.True(result.Succeeded, result.Error);
        var ordered = new[] { first, second }.OrderBy(a => $"127.0.0.1:{a.Address.Port}", StringComparer.Ordinal).ToArray();
        Assert.Equal(["a", "c"], ordered[0].Calls.Where(c => c.StartsWith("CreateSession", StringComparison.Ordinal)).Select(c => c.Split(':')[^1]), StringComparer.Ordinal);
        Assert.Equal(["b"], ordered[1].Calls.Where(c => c.StartsWith("CreateSession", StringComparison.Ordinal)).Select(c => c.Split(':')[^1]), StringComparer.Ordinal);
        Assert.Equal(2, ordered[0].ClosedSessions.Count);
        Assert.Single(ordered[1].ClosedSessions);
        // One scene ID for the run: every session is "<scene>:<avatar>" with the same scene.
        var scenes = ordered.SelectMany(a => a.ClosedSessions).Select(s => s[..s.LastIndexOf(':')]).Distinct(StringComparer.Ordinal);
        Assert.Single(scenes);
    }

    [Fact]
    public async Task Two_overlapping_instructions_on_one_mmu_of_one_avatar_fail_clearly()
    {
        await AddAdapterAsync();
        var result = await ScenarioRunner.RunAsync(Scenario("""
            { "id": "j-1", "motionType": "Test/Scripted" },
            { "id": "j-2", "motionType": "Test/Scripted", "startCondition": "j-1:start" }
            """), _register.Address);
        Assert.False(result.Succeeded);
        Assert.Contains("instruction j-2 (MMU test:Scripted/1.0 at ", result.Error);
        Assert.Contains("failed at frame 2: its MMU is still running instruction j-1 for avatar avatar", result.Error);
    }

    [Fact]
    public async Task A_register_without_an_mmu_list_is_asked_for_its_adapters_instead()
    {
        var adapter = await AddAdapterAsync();
        await using var register = new AdaptersOnlyRegister(adapter.Address);
        var result = await ScenarioRunner.RunAsync(Scenario("""{ "id": "j-1", "motionType": "Test/Scripted", "properties": { "Frames": "2" } }"""), register.Address);
        Assert.True(result.Succeeded, result.Error);
        Assert.Equal(2, result.Frames);
    }

    [Fact]
    public async Task While_a_higher_instruction_fades_in_the_joints_it_does_not_change_follow_the_lower_one_exactly()
    {
        await AddAdapterAsync();
        var result = await ScenarioRunner.RunAsync(Scenario("""
            { "id": "arm", "motionType": "Test/Scripted", "properties": { "Joint": "RightElbow", "DegreesPerFrame": "3", "Frames": "30" } },
            { "id": "neck", "motionType": "Test/Whole", "properties": { "Frames": "10" }, "startCondition": "arm:start + 0.2" }
            """, """ "priorities": { "Test/Scripted": 0, "Test/Whole": 1 }, """), _register.Address);
        Assert.True(result.Succeeded, result.Error);
        var recording = result.Recordings[0];
        Assert.Equal(8, recording.Events.Single(e => string.Equals(e.InstructionId, "neck", StringComparison.Ordinal) && string.Equals(e.Type, "start", StringComparison.Ordinal)).Frame);
        var layout = new PostureLayout(recording.Avatar);
        var zero = recording.Frames[0].PostureData;
        double Turn(MJointType type, int frame)
        {
            var joint = layout.Joints.Single(j => j.Type == type);
            bool Own(int i) => i >= joint.Start && i < joint.Start + joint.Count;
            return layout.MaxJointTurnDegrees(zero.Select((v, i) => Own(i) ? v : 0).ToList(), recording.Frames[frame].PostureData.Select((v, i) => Own(i) ? v : 0).ToList());
        }

        // Frame 10: the arm (full weight since frame 6) is at 30°; the neck is half faded in (frame 3 of 6).
        Assert.Equal(30, Turn(MJointType.RightElbow, 10), 4);
        Assert.Equal(22.5, Turn(MJointType.C4C5Joint, 10), 4);
        // Blending the whole posture from the neck's start would have dragged the elbow back to 25.5°.
    }
}
