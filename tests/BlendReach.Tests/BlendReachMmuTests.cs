using System.Globalization;
using MMI.Tests;
using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMICSharp.Common.Numerics;
using MMICSharp.Manifests;
using MMIPackaging;
using MMIStandard;
using MMUs.BlendReach;
using MMUs.BlendReach.Kinematics;

namespace BlendReach.Tests;

public class BlendReachMmuTests
{
    private const double Dt = 1.0 / 30;

    private static (BlendReachMMU Mmu, List<double> RestPosture) Create(double height = DefaultAvatar.DefaultBodyHeight, Dictionary<string, string>? properties = null)
    {
        var mmu = new BlendReachMMU();
        var response = mmu.Initialize(DefaultAvatar.Create("avatar", height), properties ?? []);
        Assert.True(response.Successful, string.Join("; ", response.LogData ?? []));
        return (mmu, TestAvatars.RestPosture(mmu.Model!.Library, new Vector3D(0.8, 0, -1.5), 40));
    }

    private static MInstruction Instruction(Dictionary<string, string> properties) => new(Guid.NewGuid().ToString(), "reach", "Pose/Reach") { Properties = properties };

    private static string Position(Vector3D p) => string.Create(CultureInfo.InvariantCulture, $"{p.X:R},{p.Y:R},{p.Z:R}");

    private static (List<double> Posture, List<MSimulationEvent> Events, int Steps) Run(BlendReachMMU mmu, MInstruction instruction, List<double> start)
    {
        var state = new MSimulationState(new MAvatarPostureValues("avatar", start), new MAvatarPostureValues("avatar", start));
        var response = mmu.AssignInstruction(instruction, state);
        Assert.True(response.Successful, string.Join("; ", response.LogData ?? []));
        var events = new List<MSimulationEvent>();
        var posture = start;
        for (var step = 1; step < 1000; step++)
        {
            var result = mmu.DoStep(Dt, new MSimulationState(state.Initial, new MAvatarPostureValues("avatar", posture)));
            posture = result.Posture.PostureData;
            events.AddRange(result.Events);
            if (result.Events.Any(e => e.Type == mmiConstants.MSimulationEvent_End))
            {
                return (posture, events, step);
            }
        }

        throw new Xunit.Sdk.XunitException("The reach never raised end.");
    }

    [Fact]
    public void Reaches_a_scene_object_by_TargetID_and_raises_start_stroke_end_end_once()
    {
        var (mmu, rest) = Create();
        var library = mmu.Model!.Library;
        var target = TestAvatars.ReachableTarget(library, rest, ReachSide.Right, 0.55, 0.62);
        var scene = new MMIScene();
        scene.Apply(new MSceneUpdate { AddedSceneObjects = [new MSceneObject("cup-1", "Cup", new MTransform("cup-1", target.ToMVector3(), new MQuaternion(0, 0, 0, 1)))] });
        mmu.SceneAccess = scene;

        var instruction = Instruction(new() { ["TargetID"] = "cup-1" });
        var (posture, events, _) = Run(mmu, instruction, rest);

        Assert.Equal(["start", "stroke_end", "end"], events.Select(e => e.Type).ToArray());
        Assert.All(events, e => Assert.Equal(instruction.ID, e.Reference));
        var error = Vector3D.Distance(TestAvatars.Wrist(library.Skeleton, posture, ReachSide.Right), target);
        Assert.True(error < 0.010, $"wrist {error * 1000:F1} mm from the target");

        // Joints the reach does not drive pass through unchanged: the left arm and the legs.
        var s = library.Skeleton;
        foreach (var joint in new[] { MJointType.LeftElbow, MJointType.RightKnee, MJointType.HeadJoint })
        {
            var r = s.RotationIndex[s[joint]];
            Assert.Equal(rest.Skip(r).Take(4), posture.Skip(r).Take(4));
        }
    }

    [Fact]
    public void Reaches_a_scene_object_by_GoalObjectName_and_a_geometry_constraint()
    {
        var (mmu, rest) = Create();
        var library = mmu.Model!.Library;
        var target = TestAvatars.ReachableTarget(library, rest, ReachSide.Right, 0.3, 0.8);
        var scene = new MMIScene();
        scene.Apply(new MSceneUpdate { AddedSceneObjects = [new MSceneObject("t", "Target", new MTransform("t", target.ToMVector3(), new MQuaternion(0, 0, 0, 1)))] });
        mmu.SceneAccess = scene;
        var (byName, _, _) = Run(mmu, Instruction(new() { ["GoalObjectName"] = "Target" }), rest);
        Assert.True(Vector3D.Distance(TestAvatars.Wrist(library.Skeleton, byName, ReachSide.Right), target) < 0.010);

        var constraint = new MConstraint("c") { GeometryConstraint = new MGeometryConstraint("") { ParentToConstraint = new MTransform("c", target.ToMVector3(), new MQuaternion(0, 0, 0, 1)) } };
        var instruction = Instruction([]);
        instruction.Constraints = [constraint];
        var (byConstraint, _, _) = Run(mmu, instruction, rest);
        Assert.True(Vector3D.Distance(TestAvatars.Wrist(library.Skeleton, byConstraint, ReachSide.Right), target) < 0.010);
    }

    [Fact]
    public void Refinement_puts_the_wrist_on_the_target()
    {
        var (mmu, rest) = Create();
        var library = mmu.Model!.Library;
        var target = TestAvatars.ReachableTarget(library, rest, ReachSide.Right, 0.71, 0.33) + new Vector3D(0.02, -0.015, 0.01);
        var (posture, _, _) = Run(mmu, Instruction(new() { ["TargetPosition"] = Position(target), ["Refine"] = "true" }), rest);
        Assert.True(Vector3D.Distance(TestAvatars.Wrist(library.Skeleton, posture, ReachSide.Right), target) < 0.001);
    }

    [Fact]
    public void A_target_far_from_every_entry_is_refused_with_the_distance()
    {
        var (mmu, rest) = Create();
        var library = mmu.Model!.Library;
        var reachable = TestAvatars.ReachableTarget(library, rest, ReachSide.Right, 0.5, 0.5);
        var far = reachable + new Vector3D(0, 1.2, 0);
        var instruction = Instruction(new() { ["TargetPosition"] = Position(far) });
        var response = mmu.AssignInstruction(instruction, new MSimulationState(new MAvatarPostureValues("avatar", rest), new MAvatarPostureValues("avatar", rest)));
        Assert.False(response.Successful);
        var log = string.Join(" ", response.LogData);
        Assert.Contains("not within reach", log, StringComparison.Ordinal);
        Assert.Matches(@"\d\.\d{3} m", log);

        var check = mmu.CheckPrerequisites(instruction);
        Assert.False(check.Successful);
        Assert.Contains("not within reach", string.Join(" ", check.LogData), StringComparison.Ordinal);
        Assert.True(mmu.CheckPrerequisites(Instruction(new() { ["TargetPosition"] = Position(reachable) })).Successful);
    }

    [Fact]
    public void The_left_hand_mirrors_the_right()
    {
        // The avatar at the origin facing +Z: the midplane is x = 0, so a mirrored target is (−x, y, z).
        var mmu = new BlendReachMMU();
        Assert.True(mmu.Initialize(DefaultAvatar.Create("avatar"), []).Successful);
        var library = mmu.Model!.Library;
        var rest = TestAvatars.RestPosture(library, Vector3D.Zero, 0);
        var right = TestAvatars.ReachableTarget(library, rest, ReachSide.Right, 0.42, 0.77);
        var left = new Vector3D(-right.X, right.Y, right.Z);
        var (rp, _, _) = Run(mmu, Instruction(new() { ["TargetPosition"] = Position(right) }), rest);
        var (lp, _, _) = Run(mmu, Instruction(new() { ["TargetPosition"] = Position(left), ["Hand"] = "Left" }), rest);
        var rw = TestAvatars.Wrist(library.Skeleton, rp, ReachSide.Right);
        var lw = TestAvatars.Wrist(library.Skeleton, lp, ReachSide.Left);
        Assert.True(Vector3D.Distance(new Vector3D(-rw.X, rw.Y, rw.Z), lw) < 1e-6, $"right {rw}, left {lw}");
        Assert.True(Vector3D.Distance(lw, left) < 0.010);
    }

    [Theory]
    [InlineData(1.95)]
    [InlineData(1.55)]
    public void Tall_and_short_avatars_reach_as_accurately(double height)
    {
        var (mmu, rest) = Create(height);
        Assert.StartsWith("rebuilt", mmu.TableReport, StringComparison.Ordinal);
        var library = mmu.Model!.Library;
        var random = new Random(17);
        var errors = new List<double>();
        for (var k = 0; k < 10; k++)
        {
            var target = TestAvatars.ReachableTarget(library, rest, ReachSide.Right, random.NextDouble(), random.NextDouble());
            var (posture, _, _) = Run(mmu, Instruction(new() { ["TargetPosition"] = Position(target) }), rest);
            errors.Add(Vector3D.Distance(TestAvatars.Wrist(library.Skeleton, posture, ReachSide.Right), target));
        }

        Assert.True(errors.Average() < 0.010 && errors.Max() < 0.025, $"mean {errors.Average() * 1000:F1} mm, max {errors.Max() * 1000:F1} mm");
    }

    [Fact]
    public void The_default_avatar_uses_the_shipped_table()
    {
        var (mmu, _) = Create();
        Assert.StartsWith("shipped", mmu.TableReport, StringComparison.Ordinal);
    }

    [Fact]
    public void Freeform_cartesian_is_an_option()
    {
        var (mmu, rest) = Create(properties: new() { ["BlendMode"] = "FreeformCartesian" });
        var library = mmu.Model!.Library;
        Assert.Equal(MMUs.BlendReach.Blending.BlendSpaceMode.FreeformCartesian, library.Space.Mode);
        var target = TestAvatars.ReachableTarget(library, rest, ReachSide.Right, 0.5, 0.5);
        var (posture, _, _) = Run(mmu, Instruction(new() { ["TargetPosition"] = Position(target) }), rest);
        Assert.True(Vector3D.Distance(TestAvatars.Wrist(library.Skeleton, posture, ReachSide.Right), target) < 0.010);
    }

    [Fact]
    public void The_built_description_json_is_what_the_attributes_generate()
    {
        var path = Path.Combine(RepositoryPaths.Artifacts, "mmus", "BlendReach", "description.json");
        var expected = Manifest.Write(MMUDescriptionGenerator.FromType(typeof(BlendReachMMU), "BlendReach.dll"));
        Assert.Equal(expected, File.ReadAllText(path));
        Assert.Equal("mmi.net:BlendReach/1.0", Manifest.ReadMmuDescription(path).ID);
    }

    [Fact]
    public void The_package_opens_without_errors()
    {
        var package = MmuPackage.Open(Path.Combine(RepositoryPaths.Artifacts, "mmus", "BlendReach"));
        Assert.Empty(package.Validation.Errors);
        Assert.Equal("BlendReach.dll", package.AssemblyFile.RelativePath.ToString());
        var files = package.Files.Select(f => f.RelativePath.ToString().Replace('\\', '/')).ToList();
        Assert.Contains("Data/reach-table.csv", files);
        Assert.Contains("Clips/blend-space.json", files);
        Assert.Contains("Clips/front-middle.bvh", files);
        Assert.DoesNotContain(files, f => f.StartsWith("MMICSharp", StringComparison.Ordinal));
    }
}

public class CustomClipsTests
{
    [Fact]
    public void Clips_with_other_joint_names_load_through_the_joint_map()
    {
        // The shipped clips with the arm joints renamed the way a motion-capture rig might call them, and a
        // blend-space.json whose jointMap names every joint: the MMU must reach exactly as with its own clips.
        var folder = Path.Combine(Path.GetTempPath(), "blendreach-clips-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(folder);
        try
        {
            var renames = new Dictionary<string, string> { ["RightShoulder"] = "R_UpperArm", ["RightElbow"] = "R_Forearm", ["RightWrist"] = "R_Hand", ["T1T2Joint"] = "Chest" };
            foreach (var file in Directory.GetFiles(TestAvatars.ClipsFolder, "*.bvh"))
            {
                var text = File.ReadAllText(file);
                foreach (var (from, to) in renames)
                {
                    text = text.Replace($"JOINT {from}\n", $"JOINT {to}\n", StringComparison.Ordinal);
                }

                File.WriteAllText(Path.Combine(folder, Path.GetFileName(file)), text);
            }

            var avatar = DefaultAvatar.Create("avatar");
            var map = avatar.ZeroPosture.Joints.ToDictionary(j => renames.TryGetValue(j.ID, out var renamed) ? renamed : j.ID, j => j.Type.ToString());
            var json = File.ReadAllText(Path.Combine(TestAvatars.ClipsFolder, "blend-space.json"))
                .Replace("\"jointMap\": null", "\"jointMap\": " + System.Text.Json.JsonSerializer.Serialize(map), StringComparison.Ordinal);
            Assert.Contains("R_UpperArm", json, StringComparison.Ordinal);
            File.WriteAllText(Path.Combine(folder, "blend-space.json"), json);

            var custom = new BlendReachMMU();
            Assert.True(custom.Initialize(avatar, new() { ["ClipsFolder"] = folder }).Successful);
            Assert.StartsWith("rebuilt", custom.TableReport, StringComparison.Ordinal);
            var shipped = new BlendReachMMU();
            Assert.True(shipped.Initialize(avatar, []).Successful);
            var a = custom.Model!.RightTable.Positions;
            var b = shipped.Model!.RightTable.Positions;
            Assert.All(Enumerable.Range(0, a.Length).Where(k => k % 13 == 0), k => Assert.True(Vector3D.Distance(a[k], b[k]) < 1e-5, $"entry {k}"));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }
}

public class CheckpointTests
{
    [Fact]
    public void Restoring_a_checkpoint_reproduces_the_following_steps_exactly()
    {
        var mmu = new BlendReachMMU();
        Assert.True(mmu.Initialize(DefaultAvatar.Create("avatar"), []).Successful);
        var library = mmu.Model!.Library;
        var rest = TestAvatars.RestPosture(library, new Vector3D(0.3, 0, 0.2), -20);
        var target = TestAvatars.ReachableTarget(library, rest, ReachSide.Left, 0.6, 0.4);
        var instruction = new MInstruction("i1", "reach", "Pose/Reach")
        {
            Properties = new() { ["TargetPosition"] = FormattableString.Invariant($"{target.X:R},{target.Y:R},{target.Z:R}"), ["Hand"] = "Left", ["Refine"] = "true" },
        };
        var initial = new MAvatarPostureValues("avatar", rest);
        Assert.True(mmu.AssignInstruction(instruction, new MSimulationState(initial, initial)).Successful);
        var posture = rest;
        for (var k = 0; k < 10; k++)
        {
            posture = mmu.DoStep(1 / 30.0, new MSimulationState(initial, new MAvatarPostureValues("avatar", posture))).Posture.PostureData;
        }

        var checkpoint = mmu.CreateCheckpoint();
        var at = posture;
        List<List<double>> Continue(BlendReachMMU m)
        {
            var p = at;
            var frames = new List<List<double>>();
            for (var k = 0; k < 60; k++)
            {
                var r = m.DoStep(1 / 30.0, new MSimulationState(initial, new MAvatarPostureValues("avatar", p)));
                p = r.Posture.PostureData;
                frames.Add(p);
            }

            return frames;
        }

        var first = Continue(mmu);
        var other = new BlendReachMMU();
        Assert.True(other.Initialize(DefaultAvatar.Create("avatar"), []).Successful);
        Assert.True(other.RestoreCheckpoint(checkpoint).Successful);
        var second = Continue(other);
        Assert.Equal(first, second);
    }
}

public class MotionQualityTests
{
    [Fact]
    public void No_joint_turns_more_than_10_degrees_per_frame_even_from_a_t_pose()
    {
        // Starting from the zero posture (arms out) the blend-in has far to go; it is stretched to stay within limits.
        var mmu = new BlendReachMMU();
        Assert.True(mmu.Initialize(DefaultAvatar.Create("avatar"), []).Successful);
        var library = mmu.Model!.Library;
        var s = library.Skeleton;
        var rest = TestAvatars.RestPosture(library, Vector3D.Zero, 0);
        var tpose = s.ToValues(s.NewPose());
        var random = new Random(23);
        for (var k = 0; k < 6; k++)
        {
            var side = k % 2 == 0 ? ReachSide.Right : ReachSide.Left;
            var target = TestAvatars.ReachableTarget(library, rest, side, random.NextDouble(), random.NextDouble());
            var instruction = new MInstruction($"i{k}", "reach", "Pose/Reach")
            {
                Properties = new() { ["TargetPosition"] = FormattableString.Invariant($"{target.X:R},{target.Y:R},{target.Z:R}"), ["Hand"] = side.ToString(), ["BlendInDuration"] = "0.1" },
            };
            var start = k < 3 ? tpose : rest;
            var initial = new MAvatarPostureValues("avatar", start);
            Assert.True(mmu.AssignInstruction(instruction, new MSimulationState(initial, initial)).Successful);
            var gp = new Vector3D[s.Count];
            var previous = new QuaternionD[s.Count];
            var current = new QuaternionD[s.Count];
            s.Forward(s.FromValues(start), gp, previous);
            var posture = start;
            var ended = false;
            for (var step = 0; step < 300 && !ended; step++)
            {
                var result = mmu.DoStep(1 / 30.0, new MSimulationState(initial, new MAvatarPostureValues("avatar", posture)));
                posture = result.Posture.PostureData;
                s.Forward(s.FromValues(posture), gp, current);
                for (var j = 0; j < s.Count; j++)
                {
                    var turn = QuaternionD.AngleRadians(previous[j], current[j]) * 180 / Math.PI;
                    Assert.True(turn <= 10, $"reach {k}: {s.Ids[j]} turned {turn:F1} degrees at step {step}");
                }

                (previous, current) = (current, previous);
                ended = result.Events.Any(e => e.Type == "end");
            }

            Assert.True(ended);
            Assert.True(Vector3D.Distance(TestAvatars.Wrist(s, posture, side), target) < 0.010);
        }
    }

    [Fact]
    public void Abort_stops_the_reach_and_bad_parameters_are_refused()
    {
        var mmu = new BlendReachMMU();
        Assert.True(mmu.Initialize(DefaultAvatar.Create("avatar"), []).Successful);
        var library = mmu.Model!.Library;
        var rest = TestAvatars.RestPosture(library, Vector3D.Zero, 0);
        var target = TestAvatars.ReachableTarget(library, rest, ReachSide.Right, 0.5, 0.5);
        var position = FormattableString.Invariant($"{target.X:R},{target.Y:R},{target.Z:R}");
        var initial = new MAvatarPostureValues("avatar", rest);
        var state = new MSimulationState(initial, initial);

        Assert.False(mmu.AssignInstruction(new MInstruction("a", "reach", "Pose/Reach") { Properties = new() { ["TargetPosition"] = position, ["Hand"] = "Middle" } }, state).Successful);
        Assert.False(mmu.AssignInstruction(new MInstruction("b", "reach", "Pose/Reach") { Properties = new() { ["TargetPosition"] = "1,2" } }, state).Successful);
        Assert.False(mmu.AssignInstruction(new MInstruction("c", "reach", "Pose/Reach") { Properties = new() { ["TargetID"] = "nowhere" } }, state).Successful);
        Assert.False(mmu.AssignInstruction(new MInstruction("d", "reach", "Pose/Reach") { Properties = [] }, state).Successful);

        Assert.True(mmu.AssignInstruction(new MInstruction("e", "reach", "Pose/Reach") { Properties = new() { ["TargetPosition"] = position } }, state).Successful);
        var moved = mmu.DoStep(0.2, state).Posture.PostureData;
        Assert.NotEqual(rest, moved);
        Assert.True(mmu.Abort("e").Successful);
        var after = mmu.DoStep(0.2, new MSimulationState(initial, new MAvatarPostureValues("avatar", moved)));
        Assert.Equal(moved, after.Posture.PostureData);
        Assert.Empty(after.Events);
    }
}
