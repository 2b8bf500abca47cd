using MMI.Hosting.Tests.Support;
using MMICSharp.Common;
using MMIStandard;
using Thrift;

namespace MMI.Hosting.Tests.Service;

/// <summary>The whole MMIAdapter protocol, driven by a real Thrift client over loopback.</summary>
public sealed class ProtocolTests : IAsyncLifetime
{
    private const string Session = "scene-1:avatar-1";
    private RunningAdapter _adapter = null!;
    private MMIAdapter.Client _client = null!;
    private static string Mmu => FixturePackages.ScriptedId;

    public async Task InitializeAsync()
    {
        _adapter = RunningAdapter.StartWith(FixturePackages.Scripted, FixturePackages.UsesLibV1);
        _client = await _adapter.ConnectAsync();
    }

    public async Task DisposeAsync() => await _adapter.DisposeAsync();

    [Fact]
    public async Task Loadable_mmus_and_descriptions_come_from_the_manifests()
    {
        var loadable = await _client.GetLoadableMMUs();
        Assert.Equal([FixturePackages.ScriptedId, FixturePackages.IdOf(FixturePackages.UsesLibV1)], loadable.Select(d => d.ID).Order(StringComparer.Ordinal), StringComparer.Ordinal);
        Assert.Equal("Test/Scripted", loadable.Single(d => string.Equals(d.ID, Mmu, StringComparison.Ordinal)).MotionType);

        Assert.Equal(Mmu, (await _client.GetDescription("Scripted", Session)).ID);
        Assert.Equal("Scripted", (await _client.GetDescription(Mmu, Session)).Name);
        var missing = await Assert.ThrowsAsync<TApplicationException>(() => _client.GetDescription("NoSuchMMU", Session));
        Assert.Contains("NoSuchMMU", missing.Message);
    }

    [Fact]
    public async Task Adapter_description_and_status_describe_this_instance()
    {
        var description = await _client.GetAdapterDescription();
        Assert.Equal("C#", description.Language);
        Assert.Equal(_adapter.Host.Address.Port, description.Addresses[0].Port);
        Assert.True(Guid.TryParse(description.ID, out _));

        await _client.CreateSession(Session);
        var status = await _client.GetStatus();
        Assert.Equal("1", status["Total Sessions"]);
        Assert.Equal("2", status["Loadable MMUs"]);
        Assert.Equal("0", status["Broken packages"]);
        foreach (var key in new[] { "Running since", "Version", "Last Access" })
        {
            Assert.False(string.IsNullOrWhiteSpace(status[key]), key);
        }
    }

    [Fact]
    public async Task Session_lifecycle_follows_mosim_ids()
    {
        Assert.True((await _client.CreateSession(Session)).Successful);
        Assert.False((await _client.CreateSession(Session)).Successful);
        Assert.True((await _client.CreateSession("scene-1:avatar-2")).Successful);
        Assert.False((await _client.CreateSession("")).Successful);

        var loaded = await _client.LoadMMUs([Mmu, "unknown-id"], Session);
        Assert.Equal([Mmu], loaded.Keys, StringComparer.Ordinal);
        Assert.True(Guid.TryParse(loaded[Mmu], out _));
        Assert.Equal(loaded, await _client.LoadMMUs([Mmu], Session));
        Assert.Equal([Mmu], (await _client.GetMMus(Session)).Select(d => d.ID), StringComparer.Ordinal);
        Assert.Empty(await _client.GetMMus("scene-1:avatar-2"));

        Assert.True((await _client.CloseSession(Session)).Successful);
        Assert.Equal(1, _adapter.Host.Sessions.SceneCount);
        Assert.True((await _client.CloseSession("scene-1:avatar-2")).Successful);
        Assert.Equal(0, _adapter.Host.Sessions.SceneCount);
        Assert.False((await _client.CloseSession(Session)).Successful);
    }

    [Fact]
    public async Task Each_avatar_gets_its_own_instance_with_the_sessions_scene_and_a_fresh_skeleton()
    {
        var first = await Sessions.OpenAsync(_client, "scene-1:a", Mmu);
        var second = await Sessions.OpenAsync(_client, "scene-1:b", Mmu);
        Assert.NotEqual(first[Mmu], second[Mmu], StringComparer.Ordinal);

        var describeA = await _client.ExecuteFunction("describe", [], Mmu, "scene-1:a");
        var describeB = await _client.ExecuteFunction("describe", [], Mmu, "scene-1:b");
        Assert.NotEqual(describeA["instance"], describeB["instance"], StringComparer.Ordinal);
        Assert.Equal(nameof(IntermediateSkeleton), describeA["skeleton"]);
        Assert.Equal("a", describeA["avatar"]);
        Assert.Equal(Mmu, describeA["id"]);
        Assert.Equal("Scripted", describeA["name"]);
        Assert.Equal(nameof(ServiceAccessUnavailable), describeA["serviceAccess"]);
        Assert.Equal(_adapter.Host.Description.ID, describeA["adapter"]);

        var box = new MSceneObject("box-1", "Box", MTransform.Identity("box-1"));
        Assert.True((await _client.PushScene(new MSceneUpdate { AddedSceneObjects = [box] }, "scene-1:a")).Successful);
        Assert.Equal("Box", (await _client.ExecuteFunction("describe", [], Mmu, "scene-1:b"))["sceneObjectNames"]);

        await Sessions.OpenAsync(_client, "scene-2:a", Mmu);
        Assert.Equal("0", (await _client.ExecuteFunction("describe", [], Mmu, "scene-2:a"))["sceneObjects"]);
    }

    [Fact]
    public async Task An_instruction_runs_from_assign_to_end()
    {
        await Sessions.OpenAsync(_client, Session, Mmu);
        var state = Postures.State();
        Assert.True((await _client.CheckPrerequisites(Postures.Instruction("i-1"), Mmu, Session)).Successful);
        Assert.False((await _client.CheckPrerequisites(Postures.Instruction("i-1", ("Unmet", "1")), Mmu, Session)).Successful);
        Assert.True((await _client.AssignInstruction(Postures.Instruction("i-1", ("Steps", "4")), state, Mmu, Session)).Successful);

        var events = new List<(int Frame, string Type)>();
        for (var frame = 1; frame <= 4; frame++)
        {
            var result = await _client.DoStep(1 / 30.0, state, Mmu, Session);
            Assert.Equal(frame, result.Posture.PostureData[0]);
            Assert.Equal(state.Current.PostureData.Skip(1), result.Posture.PostureData.Skip(1));
            events.AddRange(result.Events.Select(e => (frame, e.Type)));
            Assert.All(result.Events, e => Assert.Equal("i-1", e.Reference));
        }

        Assert.Equal([(1, "start"), (4, "end")], events);
        var constraints = await _client.GetBoundaryConstraints(Postures.Instruction("i-9"), Mmu, Session);
        Assert.Equal("boundary-i-9", Assert.Single(constraints).ID);
        var abort = await _client.Abort("i-1", Mmu, Session);
        Assert.True(abort.Successful);
        Assert.Equal("aborted i-1 at step 4", abort.LogData[0]);
        Assert.True((await _client.Dispose(Mmu, Session)).Successful);
    }

    [Fact]
    public async Task A_restored_checkpoint_replays_the_following_steps()
    {
        await Sessions.OpenAsync(_client, Session, Mmu);
        var state = Postures.State();
        await _client.AssignInstruction(Postures.Instruction("i-1", ("Steps", "5")), state, Mmu, Session);
        await _client.DoStep(0.1, state, Mmu, Session);
        await _client.DoStep(0.1, state, Mmu, Session);
        var checkpoint = await _client.CreateCheckpoint(Mmu, Session);
        Assert.NotEmpty(checkpoint);

        var after = new List<double>();
        for (var i = 0; i < 3; i++)
        {
            after.Add((await _client.DoStep(0.1, state, Mmu, Session)).Posture.PostureData[0]);
        }

        Assert.True((await _client.RestoreCheckpoint(Mmu, Session, checkpoint)).Successful);
        var replay = new List<double>();
        for (var i = 0; i < 3; i++)
        {
            replay.Add((await _client.DoStep(0.1, state, Mmu, Session)).Posture.PostureData[0]);
        }

        Assert.Equal([3.0, 4.0, 5.0], after);
        Assert.Equal(after, replay);
        var refused = await _client.RestoreCheckpoint(Mmu, Session, [1, 2, 3]);
        Assert.False(refused.Successful);
    }

    [Fact]
    public async Task ExecuteFunction_reaches_the_mmu()
    {
        await Sessions.OpenAsync(_client, Session, Mmu);
        var echoed = await _client.ExecuteFunction("echo", new(StringComparer.Ordinal) { ["a"] = "1", ["b"] = "two" }, Mmu, Session);
        Assert.Equal(new Dictionary<string, string>(StringComparer.Ordinal) { ["a"] = "1", ["b"] = "two" }, echoed);
    }

    [Fact]
    public async Task The_scene_copy_follows_every_part_of_the_pushed_updates()
    {
        await _client.CreateSession(Session);
        var box = new MSceneObject("box-1", "Box", MTransform.Identity("box-1")) { Properties = new(StringComparer.Ordinal) { ["mass"] = "2" } };
        var table = new MSceneObject("table-1", "Table", MTransform.Identity("table-1"));
        var avatar = new MAvatar("avatar-1", "Worker", Postures.Avatar(), Postures.Zero());
        Assert.True((await _client.PushScene(new MSceneUpdate { AddedSceneObjects = [box, table], AddedAvatars = [avatar] }, Session)).Successful);
        Assert.Equal(["Box", "Table"], (await _client.GetScene(Session)).Select(o => o.Name).Order(StringComparer.Ordinal), StringComparer.Ordinal);

        var moved = new MSceneUpdate
        {
            ChangedSceneObjects =
            [
                new MSceneObjectUpdate("box-1") { Transform = new MTransformUpdate { Position = [1, 2, 3] } },
            ],
            RemovedSceneObjects = ["table-1"],
        };
        Assert.True((await _client.PushScene(moved, Session)).Successful);

        var scene = await _client.GetScene(Session);
        var movedBox = Assert.Single(scene);
        Assert.Equal(new MVector3(1, 2, 3), movedBox.Transform.Position);
        Assert.Equal("2", movedBox.Properties["mass"]);
        var changes = await _client.GetSceneChanges(Session);
        Assert.Equal(["table-1"], changes.RemovedSceneObjects);

        var unknown = await _client.PushScene(new MSceneUpdate { RemovedSceneObjects = ["nothing"] }, Session);
        Assert.False(unknown.Successful);
        Assert.Contains("nothing", string.Join(" ", unknown.LogData));
    }
}
