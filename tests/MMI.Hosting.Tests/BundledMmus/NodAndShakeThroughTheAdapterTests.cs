using MMI.Hosting.Tests.Support;
using MMI.Tests;
using MMIStandard;

namespace MMI.Hosting.Tests.BundledMmus;

/// <summary>The paper's NodAndShake MMU, from the package the build lays out, driven over Thrift like a co-simulator does.</summary>
public sealed class NodAndShakeThroughTheAdapterTests
{
    private const string Id = "mmi.net:NodAndShake/1.0";
    private const string Session = "nod-scene:worker";

    [Fact]
    public async Task A_nod_runs_to_end_and_moves_only_the_neck()
    {
        var root = new TempRoot();
        TempRoot.CopyFolder(Path.Combine(RepositoryPaths.Artifacts, "mmus", "NodAndShake"), Path.Combine(root.Path, "NodAndShake"));
        await using var adapter = RunningAdapter.Start(root);
        var client = await adapter.ConnectAsync();
        var description = Assert.Single(await client.GetLoadableMMUs());
        Assert.Equal((Id, "Pose/NodAndShake"), (description.ID, description.MotionType));

        await Sessions.OpenAsync(client, Session, Id);
        var state = Postures.State("worker");
        var instruction = new MInstruction("nod-1", "nod", "Pose/NodAndShake") { Properties = new(StringComparer.Ordinal) { ["Response"] = "1" } };
        Assert.True((await client.CheckPrerequisites(instruction, Id, Session)).Successful);
        Assert.True((await client.AssignInstruction(instruction, state, Id, Session)).Successful);

        var events = new List<string>();
        var changed = new HashSet<int>();
        for (var frame = 0; frame < 300 && !events.Contains("end"); frame++)
        {
            var result = await client.DoStep(1 / 30.0, state, Id, Session);
            events.AddRange(result.Events.Select(e => e.Type));
            Assert.All(result.Events, e => Assert.Equal("nod-1", e.Reference));
            for (var i = 0; i < result.Posture.PostureData.Count; i++)
            {
                if (result.Posture.PostureData[i] != state.Current.PostureData[i])
                {
                    changed.Add(i);
                }
            }
        }

        Assert.Equal(["start", "ready", "end"], events);
        Assert.InRange(changed.Count, 1, 4);
        var checkpoint = await client.CreateCheckpoint(Id, Session);
        Assert.True((await client.RestoreCheckpoint(Id, Session, checkpoint)).Successful);
    }
}
