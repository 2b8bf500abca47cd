using System.Globalization;
using BlendReach.Testing;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;
using MMUs.BlendReach;

namespace BlendReach.Tests;

public class CustomClipsTests
{
    [Fact]
    public void Clips_with_other_joint_names_load_through_the_joint_map()
    {
        // The shipped clips with joints renamed the way a motion-capture rig might call them, and a blend-space.json
        // whose jointMap names every joint: the MMU must reach exactly as with its own clips.
        using var folder = new TempFolder();
        var renames = new Dictionary<string, string>(StringComparer.Ordinal) { ["RightShoulder"] = "R_UpperArm", ["RightElbow"] = "R_Forearm", ["RightWrist"] = "R_Hand", ["T1T2Joint"] = "Chest" };
        foreach (var file in Directory.GetFiles(TestAvatars.ClipsFolder, "*.bvh"))
        {
            var text = File.ReadAllText(file);
            foreach (var (from, to) in renames)
            {
                text = text.Replace($"JOINT {from}\n", $"JOINT {to}\n", StringComparison.Ordinal);
            }

            File.WriteAllText(Path.Combine(folder.Path, Path.GetFileName(file)), text);
        }

        var avatar = DefaultAvatar.Create("avatar");
        var map = avatar.ZeroPosture.Joints.ToDictionary(j => renames.TryGetValue(j.ID, out var renamed) ? renamed : j.ID, j => j.Type.ToString(), StringComparer.Ordinal);
        var json = File.ReadAllText(Path.Combine(TestAvatars.ClipsFolder, "blend-space.json"))
            .Replace("\"side\": \"Right\",", "\"side\": \"Right\",\n  \"jointMap\": " + System.Text.Json.JsonSerializer.Serialize(map) + ",", StringComparison.Ordinal);
        Assert.Contains("R_UpperArm", json, StringComparison.Ordinal);
        File.WriteAllText(Path.Combine(folder.Path, "blend-space.json"), json);

        var custom = BlendReachMmuTests.Initialized(avatar, new(StringComparer.Ordinal) { ["ClipsFolder"] = folder.Path });
        Assert.Equal("rebuilt", custom.Model!.TableSource);
        var shipped = BlendReachMmuTests.Initialized(avatar);
        var a = custom.Model!.RightTable.Positions;
        var b = shipped.Model!.RightTable.Positions;
        Assert.All(Enumerable.Range(0, a.Length).Where(k => k % 13 == 0), k => Assert.True(Vector3D.Distance(a[k], b[k]) < 1e-5, $"entry {k}"));
    }

    [Fact]
    public void A_manifest_of_the_old_2d_blend_space_is_refused_with_a_reason()
    {
        using var folder = new TempFolder();
        foreach (var file in Directory.GetFiles(TestAvatars.ClipsFolder, "*.bvh").Take(9))
        {
            File.Copy(file, Path.Combine(folder.Path, Path.GetFileName(file)));
        }

        var clips = string.Join(",", Directory.GetFiles(folder.Path, "*.bvh").Select((f, n) => string.Create(CultureInfo.InvariantCulture, $"{{\"name\": \"c{n}\", \"file\": \"{Path.GetFileName(f)}\", \"x\": {n / 10.0}, \"y\": 0}}")));
        File.WriteAllText(Path.Combine(folder.Path, "blend-space.json"), $"{{\"mode\": \"FreeformDirectional\", \"clips\": [{clips}]}}");
        var response = new BlendReachMMU().Initialize(DefaultAvatar.Create("a"), new(StringComparer.Ordinal) { ["ClipsFolder"] = folder.Path });
        Assert.False(response.Successful);
        var log = string.Join(" ", response.LogData);
        Assert.Contains("needs azimuth and elevation", log, StringComparison.Ordinal);
        Assert.Contains("old direction × height blend space", log, StringComparison.Ordinal);
    }

    private sealed class TempFolder : IDisposable
    {
        public TempFolder()
        {
            Path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "blendreach-clips-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(Path);
        }

        public string Path { get; }

        public void Dispose() => Directory.Delete(Path, recursive: true);
    }
}

public class CheckpointTests
{
    [Fact]
    public void Restoring_a_checkpoint_reproduces_the_following_steps_exactly()
    {
        var avatar = DefaultAvatar.Create("avatar");
        var mmu = BlendReachMmuTests.Initialized(avatar);
        var start = ReachDriver.StandingPosture(avatar, new Vector3D(0.3, 0, 0.2), -20);
        var target = new ReachRegion(avatar, start, left: true).At(0.7, -20, 30);
        var instruction = new MInstruction("i1", "reach", "Pose/Reach")
        {
            Properties = new(StringComparer.Ordinal) { ["TargetPosition"] = FormattableString.Invariant($"{target.X:R},{target.Y:R},{target.Z:R}"), ["Hand"] = "Left", ["Refine"] = "true" },
        };
        var initial = new MAvatarPostureValues("avatar", start);
        Assert.True(mmu.AssignInstruction(instruction, new MSimulationState(initial, initial)).Successful);
        var posture = start;
        for (var k = 0; k < 10; k++)
        {
            posture = mmu.DoStep(ReachDriver.Dt, new MSimulationState(initial, new MAvatarPostureValues("avatar", posture))).Posture.PostureData;
        }

        var checkpoint = mmu.CreateCheckpoint();
        var at = posture;
        List<List<double>> Continue(BlendReachMMU m)
        {
            var p = at;
            var frames = new List<List<double>>();
            for (var k = 0; k < 60; k++)
            {
                p = m.DoStep(ReachDriver.Dt, new MSimulationState(initial, new MAvatarPostureValues("avatar", p))).Posture.PostureData;
                frames.Add(p);
            }

            return frames;
        }

        var first = Continue(mmu);
        var other = BlendReachMmuTests.Initialized(DefaultAvatar.Create("avatar"));
        Assert.True(other.RestoreCheckpoint(checkpoint).Successful);
        Assert.Equal(first, Continue(other));
        Assert.False(other.RestoreCheckpoint("not json"u8.ToArray()).Successful);
    }
}

public class MotionQualityTests
{
    [Fact]
    public void No_joint_turns_more_than_10_degrees_per_frame_even_from_a_t_pose()
    {
        // From the zero posture (arms out) the blend-in has far to go; the reach is stretched to stay within limits.
        var avatar = DefaultAvatar.Create("avatar");
        var mmu = BlendReachMmuTests.Initialized(avatar);
        var tpose = ReachDriver.ZeroPosture(avatar);
        var random = new Random(29);
        for (var k = 0; k < 8; k++)
        {
            var left = k % 2 == 1;
            var region = new ReachRegion(avatar, tpose, left);
            var target = region.Sample(random);
            var outcome = ReachDriver.Run(mmu, avatar, tpose, target, left, new Dictionary<string, string>(StringComparer.Ordinal) { ["BlendInDuration"] = "0.1" });
            Assert.True(outcome.Accepted, outcome.Message);
            Assert.True(outcome.MaxTurnDegrees <= 10, $"reach {k}: a joint turned {outcome.MaxTurnDegrees:F1} degrees in one frame");
            Assert.True(outcome.Error < 0.010, $"reach {k}: {outcome.Error * 1000:F1} mm");
        }
    }

    [Fact]
    public void Abort_stops_the_reach_and_bad_parameters_are_refused()
    {
        var avatar = DefaultAvatar.Create("avatar");
        var mmu = BlendReachMmuTests.Initialized(avatar);
        var start = ReachDriver.StandingPosture(avatar, Vector3D.Zero, 0);
        var target = new ReachRegion(avatar, start, left: false).At(0.6, 0, 0);
        var position = FormattableString.Invariant($"{target.X:R},{target.Y:R},{target.Z:R}");
        var initial = new MAvatarPostureValues("avatar", start);
        var state = new MSimulationState(initial, initial);

        Assert.False(mmu.AssignInstruction(new MInstruction("a", "reach", "Pose/Reach") { Properties = new(StringComparer.Ordinal) { ["TargetPosition"] = position, ["Hand"] = "Middle" } }, state).Successful);
        Assert.False(mmu.AssignInstruction(new MInstruction("b", "reach", "Pose/Reach") { Properties = new(StringComparer.Ordinal) { ["TargetPosition"] = "1,2" } }, state).Successful);
        Assert.False(mmu.AssignInstruction(new MInstruction("c", "reach", "Pose/Reach") { Properties = new(StringComparer.Ordinal) { ["TargetID"] = "nowhere" } }, state).Successful);
        Assert.False(mmu.AssignInstruction(new MInstruction("d", "reach", "Pose/Reach") { Properties = [] }, state).Successful);
        Assert.False(mmu.AssignInstruction(new MInstruction("e", "reach", "Pose/Reach") { Properties = new(StringComparer.Ordinal) { ["TargetPosition"] = position, ["Refine"] = "maybe" } }, state).Successful);

        Assert.True(mmu.AssignInstruction(new MInstruction("f", "reach", "Pose/Reach") { Properties = new(StringComparer.Ordinal) { ["TargetPosition"] = position } }, state).Successful);
        var moved = mmu.DoStep(0.2, state).Posture.PostureData;
        Assert.NotEqual(start, moved);
        Assert.True(mmu.Abort("f").Successful);
        var after = mmu.DoStep(0.2, new MSimulationState(initial, new MAvatarPostureValues("avatar", moved)));
        Assert.Equal(moved, after.Posture.PostureData);
        Assert.Empty(after.Events);
    }
}
