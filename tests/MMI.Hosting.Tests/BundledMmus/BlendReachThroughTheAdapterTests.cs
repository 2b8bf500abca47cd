using System.Globalization;
using MMI.Hosting.Tests.Support;
using MMI.Tests;
using MMICSharp.Common;
using MMIStandard;

namespace MMI.Hosting.Tests.BundledMmus;

/// <summary>The paper's BlendReach MMU, from its built package, reaching for a scene object pushed over Thrift.</summary>
public sealed class BlendReachThroughTheAdapterTests
{
    private const string Id = "mmi.net:BlendReach/1.0";
    private const string Session = "reach-scene:worker";

    [Fact]
    public async Task The_hand_reaches_a_pushed_scene_object_and_an_unreachable_one_is_refused()
    {
        var package = Path.Combine(RepositoryPaths.Artifacts, "mmus", "BlendReach");
        var root = new TempRoot();
        TempRoot.CopyFolder(package, Path.Combine(root.Path, "BlendReach"));
        await using var adapter = RunningAdapter.Start(root);
        var client = await adapter.ConnectAsync();
        Assert.Equal(Id, Assert.Single(await client.GetLoadableMMUs()).ID);
        await Sessions.OpenAsync(client, Session, Id);

        // A point of the shipped table (relative to the pelvis: right, up, forward) is reachable by construction.
        var entry = File.ReadLines(Path.Combine(package, "Data", "reach-table.csv")).Skip(1 + 101 * 60 + 50).First().Split(',')
            .Select(v => double.Parse(v, CultureInfo.InvariantCulture)).ToArray();
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(Postures.Avatar("worker"));
        var start = skeleton.GetCurrentPostureValues("worker");
        var pelvis = skeleton.GetGlobalJointPosition("worker", MJointType.PelvisCentre);
        var target = new MVector3(pelvis.X + entry[2], pelvis.Y + entry[3], pelvis.Z + entry[4]);
        var box = new MSceneObject("box-1", "Box", new MTransform("box-1", target, MQuaternion.Identity));
        var far = new MSceneObject("far-1", "FarBox", new MTransform("far-1", new MVector3(5, 1, 5), MQuaternion.Identity));
        Assert.True((await client.PushScene(new MSceneUpdate { AddedSceneObjects = [box, far] }, Session)).Successful);

        var refused = await client.AssignInstruction(new MInstruction("reach-far", "reach", "Pose/Reach") { Properties = new(StringComparer.Ordinal) { ["GoalObjectName"] = "FarBox" } },
            new MSimulationState(start, start), Id, Session);
        Assert.False(refused.Successful);
        Assert.Contains("not within reach", string.Join(" ", refused.LogData));

        var instruction = new MInstruction("reach-1", "reach", "Pose/Reach") { Properties = new(StringComparer.Ordinal) { ["GoalObjectName"] = "Box" } };
        Assert.True((await client.AssignInstruction(instruction, new MSimulationState(start, start), Id, Session)).Successful);
        var posture = start;
        var events = new List<string>();
        for (var frame = 0; frame < 30 * 10 && !events.Contains("end"); frame++)
        {
            var result = await client.DoStep(1 / 30.0, new MSimulationState(start, posture), Id, Session);
            posture = result.Posture;
            events.AddRange(result.Events.Select(e => e.Type));
        }

        Assert.Equal(["start", "stroke_end", "end"], events);
        skeleton.SetChannelData(posture);
        var wrist = skeleton.GetGlobalJointPosition("worker", MJointType.RightWrist);
        var error = Math.Sqrt(Math.Pow(wrist.X - target.X, 2) + Math.Pow(wrist.Y - target.Y, 2) + Math.Pow(wrist.Z - target.Z, 2));
        Assert.True(error < 0.03, $"the wrist ended {error * 1000:0.0} mm from the target");
    }
}
