using System.Globalization;
using BlendReach.Testing;
using MMI.Tests;
using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMICSharp.Common.Numerics;
using MMICSharp.Manifests;
using MMIPackaging;
using MMIStandard;
using MMUs.BlendReach;

namespace BlendReach.Tests;

/// <summary>The MMU driven in process as a co-simulator drives it, judged through an independent IntermediateSkeleton,
/// with targets from the anatomical region of issue 15.</summary>
public class BlendReachMmuTests
{
    public static TheoryData<string> Avatars => new() { "DefaultAvatar 1.50", "DefaultAvatar 1.75", "DefaultAvatar 2.00", "issue's description", "unit description" };

    internal static MAvatarDescription Avatar(string name, string id = "avatar") => name switch
    {
        "DefaultAvatar 1.50" => DefaultAvatar.Create(id, 1.50),
        "DefaultAvatar 1.75" => DefaultAvatar.Create(id),
        "DefaultAvatar 2.00" => DefaultAvatar.Create(id, 2.00),
        "issue's description" => IssueAvatars.IssueDefault(id),
        _ => IssueAvatars.UnitDefault(id),
    };

    internal static BlendReachMMU Initialized(MAvatarDescription avatar, Dictionary<string, string>? properties = null)
    {
        var mmu = new BlendReachMMU();
        var response = mmu.Initialize(avatar, properties ?? []);
        Assert.True(response.Successful, string.Join("; ", response.LogData ?? []));
        return mmu;
    }

    private static MInstruction Instruction(Dictionary<string, string> properties) => new(Guid.NewGuid().ToString(), "reach", "Pose/Reach") { Properties = properties };

    private static string Position(Vector3D p) => string.Create(CultureInfo.InvariantCulture, $"{p.X:R},{p.Y:R},{p.Z:R}");

    [Theory]
    [MemberData(nameof(Avatars))]
    public void Every_target_of_the_anatomical_region_is_reached_by_both_hands(string name)
    {
        var avatar = Avatar(name);
        var mmu = Initialized(avatar);
        var start = ReachDriver.StandingPosture(avatar, new Vector3D(0.8, 0, -1.5), 40);
        var random = new Random(17);
        foreach (var left in new[] { false, true })
        {
            var region = new ReachRegion(avatar, start, left);
            var errors = new List<double>();
            for (var n = 0; n < 12; n++)
            {
                var target = region.Sample(random);
                var outcome = ReachDriver.Run(mmu, avatar, start, target, left);
                Assert.True(outcome.Accepted, $"{(left ? "left" : "right")} target {region.Describe(target)} refused: {outcome.Message}");
                Assert.Equal(["start", "stroke_end", "end"], outcome.Events);
                Assert.True(outcome.MaxTurnDegrees <= 10, $"a joint turned {outcome.MaxTurnDegrees:F1} degrees in one frame");
                errors.Add(outcome.Error);
            }

            Assert.True(errors.Average() <= 0.010 && errors.Max() <= 0.025, $"{(left ? "left" : "right")}: mean {errors.Average() * 1000:F1} mm, max {errors.Max() * 1000:F1} mm");
        }
    }

    [Theory]
    [MemberData(nameof(Avatars))]
    public void Refinement_puts_the_wrist_within_a_millimetre_of_region_targets(string name)
    {
        var avatar = Avatar(name);
        var mmu = Initialized(avatar);
        var start = ReachDriver.StandingPosture(avatar, Vector3D.Zero, -20);
        var region = new ReachRegion(avatar, start, left: false);
        var random = new Random(23);
        for (var n = 0; n < 6; n++)
        {
            var target = region.Sample(random);
            var outcome = ReachDriver.Run(mmu, avatar, start, target, left: false, new Dictionary<string, string>(StringComparer.Ordinal) { ["Refine"] = "true" });
            Assert.True(outcome.Accepted, outcome.Message);
            Assert.True(outcome.Error <= 0.001, $"target {region.Describe(target)}: {outcome.Error * 1000:F2} mm");
            Assert.True(outcome.MaxTurnDegrees <= 10, $"a joint turned {outcome.MaxTurnDegrees:F1} degrees in one frame");
        }
    }

    [Fact]
    public void The_issues_24_targets_are_all_accepted_and_reached_from_the_zero_posture()
    {
        // The issue's experiment as a client runs it: its description, the zero posture, the right hand.
        var avatar = IssueAvatars.IssueDefault("issue");
        var mmu = Initialized(avatar);
        var start = ReachDriver.ZeroPosture(avatar);
        var region = new ReachRegion(avatar, start, left: false);
        Assert.True(Vector3D.Distance(region.Shoulder, IssueAvatars.IssueShoulder) < 1e-6, $"shoulder at {region.Shoulder}");
        Assert.Equal(IssueAvatars.IssueArm, region.ArmLength, 6);
        var targets = region.IssueTargets().ToList();
        Assert.Equal(24, targets.Count);
        Assert.All(targets, t => Assert.True(region.Contains(t), $"{region.Describe(t)} is outside the region"));
        foreach (var target in targets)
        {
            var outcome = ReachDriver.Run(mmu, avatar, start, target, left: false);
            Assert.True(outcome.Accepted, $"{region.Describe(target)} refused: {outcome.Message}");
            Assert.True(outcome.Error <= 0.025, $"{region.Describe(target)}: wrist {outcome.Error * 1000:F1} mm from the target");
            Assert.True(outcome.MaxTurnDegrees <= 10, $"{region.Describe(target)}: a joint turned {outcome.MaxTurnDegrees:F1} degrees in one frame from the T-pose");
        }
    }

    [Fact]
    public void The_hand_does_not_overshoot_and_the_elbow_points_down_or_out()
    {
        var avatar = DefaultAvatar.Create("avatar");
        var mmu = Initialized(avatar);
        var start = ReachDriver.StandingPosture(avatar, Vector3D.Zero, 0);
        var random = new Random(31);
        foreach (var left in new[] { false, true })
        {
            var region = new ReachRegion(avatar, start, left);
            for (var n = 0; n < 10; n++)
            {
                var target = region.Sample(random);
                var outcome = ReachDriver.Run(mmu, avatar, start, target, left);
                Assert.True(outcome.Overshoot <= 0.005, $"{region.Describe(target)}: the wrist went {outcome.Overshoot * 1000:F1} mm past the target");

                // Body frame, +x outwards: the elbow hangs below the shoulder–wrist line or swings out, never up or in.
                Assert.True(outcome.Elbow.Y <= 0.5 && outcome.Elbow.X >= -0.5, $"{region.Describe(target)}: the elbow points {outcome.Elbow}");
            }
        }
    }

    [Fact]
    public void Reaches_a_scene_object_by_TargetID_by_GoalObjectName_and_by_a_geometry_constraint()
    {
        var avatar = DefaultAvatar.Create("avatar");
        var mmu = Initialized(avatar);
        var start = ReachDriver.StandingPosture(avatar, new Vector3D(0.8, 0, -1.5), 40);
        var region = new ReachRegion(avatar, start, left: false);
        var target = region.At(0.8, -10, 20);
        var scene = new MMIScene();
        scene.Apply(new MSceneUpdate { AddedSceneObjects = [new MSceneObject("cup-1", "Cup", new MTransform("cup-1", target.ToMVector3(), new MQuaternion(0, 0, 0, 1)))] });
        mmu.SceneAccess = scene;
        var constraint = new MConstraint("c") { GeometryConstraint = new MGeometryConstraint("") { ParentToConstraint = new MTransform("c", target.ToMVector3(), new MQuaternion(0, 0, 0, 1)) } };
        foreach (var instruction in new[]
        {
            Instruction(new(StringComparer.Ordinal) { ["TargetID"] = "cup-1" }),
            Instruction(new(StringComparer.Ordinal) { ["GoalObjectName"] = "Cup" }),
            new MInstruction("c", "reach", "Pose/Reach") { Properties = [], Constraints = [constraint] },
        })
        {
            var (posture, events) = Run(mmu, instruction, start);
            Assert.Equal(["start", "stroke_end", "end"], events.Select(e => e.Type).ToArray());
            Assert.All(events, e => Assert.Equal(instruction.ID, e.Reference));
            Assert.True(Vector3D.Distance(Wrist(avatar, posture), target) < 0.010);

            // Joints the reach does not drive pass through unchanged: the other arm, the legs, the head.
            var skeleton = mmu.Model!.Library.Skeleton;
            foreach (var joint in new[] { MJointType.LeftElbow, MJointType.RightKnee, MJointType.HeadJoint })
            {
                var r = skeleton.RotationIndex[skeleton[joint]];
                Assert.Equal(start.Skip(r).Take(4), posture.Skip(r).Take(4));
            }
        }
    }

    [Fact]
    public void A_target_out_of_reach_is_refused_with_the_distance()
    {
        var avatar = DefaultAvatar.Create("avatar");
        var mmu = Initialized(avatar);
        var start = ReachDriver.StandingPosture(avatar, Vector3D.Zero, 0);
        var region = new ReachRegion(avatar, start, left: false);
        var reachable = region.At(0.7, 0, 10);
        var far = region.At(1.3, 0, 10);
        var instruction = Instruction(new(StringComparer.Ordinal) { ["TargetPosition"] = Position(far) });
        var response = mmu.AssignInstruction(instruction, new MSimulationState(new MAvatarPostureValues("avatar", start), new MAvatarPostureValues("avatar", start)));
        Assert.False(response.Successful);
        var log = string.Join(" ", response.LogData);
        Assert.Contains("not within reach", log, StringComparison.Ordinal);
        Assert.Matches(@"it is 0\.1\d\d m from the nearest reachable point \(limit 0\.025 m\)", log);

        var check = mmu.CheckPrerequisites(instruction);
        Assert.False(check.Successful);
        Assert.Contains("not within reach", string.Join(" ", check.LogData), StringComparison.Ordinal);
        Assert.True(mmu.CheckPrerequisites(Instruction(new(StringComparer.Ordinal) { ["TargetPosition"] = Position(reachable) })).Successful);
    }

    [Fact]
    public void The_left_hand_mirrors_the_right()
    {
        // The avatar at the origin facing +Z: the midplane is x = 0, so a mirrored target is (−x, y, z).
        var avatar = DefaultAvatar.Create("avatar");
        var mmu = Initialized(avatar);
        var start = ReachDriver.StandingPosture(avatar, Vector3D.Zero, 0);
        var right = new ReachRegion(avatar, start, left: false).At(0.6, 20, 35);
        var left = new Vector3D(-right.X, right.Y, right.Z);
        var (rp, _) = Run(mmu, Instruction(new(StringComparer.Ordinal) { ["TargetPosition"] = Position(right) }), start);
        var (lp, _) = Run(mmu, Instruction(new(StringComparer.Ordinal) { ["TargetPosition"] = Position(left), ["Hand"] = "Left" }), start);
        var rw = Wrist(avatar, rp);
        var lw = Wrist(avatar, lp, MJointType.LeftWrist);
        Assert.True(Vector3D.Distance(new Vector3D(-rw.X, rw.Y, rw.Z), lw) < 1e-6, $"right {rw}, left {lw}");
        Assert.True(Vector3D.Distance(lw, left) < 0.010);
    }

    [Fact]
    public void The_default_avatar_uses_the_packaged_table_and_others_sample_their_own()
    {
        var model = Initialized(DefaultAvatar.Create("a")).Model!;
        Assert.Equal("shipped", model.TableSource);
        Assert.Equal("rebuilt", Initialized(IssueAvatars.IssueDefault("b")).Model!.TableSource);
    }

    [Fact]
    public void BlendMode_of_the_2d_blend_space_is_refused_with_a_reason()
    {
        var response = new BlendReachMMU().Initialize(DefaultAvatar.Create("a"), new(StringComparer.Ordinal) { ["BlendMode"] = "FreeformCartesian" });
        Assert.False(response.Successful);
        Assert.Contains("no longer an option", string.Join(" ", response.LogData), StringComparison.Ordinal);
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
    public void The_package_carries_the_clips_and_the_table_the_build_sampled()
    {
        var folder = Path.Combine(RepositoryPaths.Artifacts, "mmus", "BlendReach");
        var package = MmuPackage.Open(folder);
        Assert.Empty(package.Validation.Errors);
        Assert.Equal("BlendReach.dll", package.AssemblyFile.RelativePath.ToString());
        var files = package.Files.Select(f => f.RelativePath.ToString().Replace('\\', '/')).ToList();
        Assert.Contains("Data/reach-table.csv", files, StringComparer.Ordinal);
        Assert.Contains("Clips/blend-space.json", files, StringComparer.Ordinal);
        Assert.Equal(75, files.Count(f => f.StartsWith("Clips/", StringComparison.Ordinal) && f.EndsWith(".bvh", StringComparison.Ordinal)));
        Assert.DoesNotContain(files, f => f.StartsWith("MMICSharp", StringComparison.Ordinal));
        Assert.Equal(File.ReadAllText(TestAvatars.ShippedTable), File.ReadAllText(Path.Combine(folder, "Data", "reach-table.csv")));
    }

    [Fact]
    public void The_source_tree_holds_no_generated_table()
    {
        // Issue 11: the table is build output (obj/, bin/, the package), never a file in the source tree the build rewrites.
        Assert.False(Directory.Exists(Path.Combine(RepositoryPaths.Root, "src", "MMUs", "BlendReach", "Data")));
    }

    internal static (List<double> Posture, List<MSimulationEvent> Events) Run(BlendReachMMU mmu, MInstruction instruction, List<double> start)
    {
        var initial = new MAvatarPostureValues("avatar", start);
        var response = mmu.AssignInstruction(instruction, new MSimulationState(initial, initial));
        Assert.True(response.Successful, string.Join("; ", response.LogData ?? []));
        var events = new List<MSimulationEvent>();
        var posture = start;
        for (var step = 1; step < 1000; step++)
        {
            var result = mmu.DoStep(ReachDriver.Dt, new MSimulationState(initial, new MAvatarPostureValues("avatar", posture)));
            posture = result.Posture.PostureData;
            events.AddRange(result.Events);
            if (result.Events.Any(e => string.Equals(e.Type, mmiConstants.MSimulationEvent_End, StringComparison.Ordinal)))
            {
                return (posture, events);
            }
        }

        throw new Xunit.Sdk.XunitException("The reach never raised end.");
    }

    internal static Vector3D Wrist(MAvatarDescription avatar, List<double> posture, MJointType wrist = MJointType.RightWrist)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        skeleton.SetChannelData(new MAvatarPostureValues(avatar.AvatarID, posture));
        return Vector3D.From(skeleton.GetGlobalJointPosition(avatar.AvatarID, wrist));
    }
}
