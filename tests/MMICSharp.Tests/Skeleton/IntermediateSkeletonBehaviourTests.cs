using MMICSharp.Common;
using MMICSharp.Tests.Math;
using MMIStandard;

namespace MMICSharp.Tests.Skeleton;

public class IntermediateSkeletonBehaviourTests
{
    private const double Tol = 1e-9;
    private const string Id = SkeletonFkVectors.AvatarId;

    /// <summary>The vector-file avatar in its "root moved and turned, limbs bent" posture.</summary>
    private static IntermediateSkeleton Posed()
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(SkeletonFkVectors.Avatar());
        skeleton.SetChannelData(new MAvatarPostureValues(Id, SkeletonFkVectors.Case(3).PostureData));
        return skeleton;
    }

    private static IEnumerable<MJoint> Joints() => SkeletonFkVectors.Avatar().ZeroPosture!.Joints!;

    private static MQuaternion RandomRotation(Random random) =>
        new MQuaternion(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5).Normalized();

    [Fact]
    public void Set_then_get_global_rotation_round_trips_for_every_joint()
    {
        var skeleton = Posed();
        var random = new Random(7);
        foreach (var joint in Joints())
        {
            var target = RandomRotation(random);
            var positionBefore = skeleton.GetGlobalJointPosition(Id, joint.Type);
            skeleton.SetGlobalJointRotation(Id, joint.Type, target);
            MathAssert.Near(target, skeleton.GetGlobalJointRotation(Id, joint.Type), Tol, joint.ID);
            // Turning a joint does not move it.
            MathAssert.Near(positionBefore, skeleton.GetGlobalJointPosition(Id, joint.Type), Tol, joint.ID);
        }
    }

    [Fact]
    public void Global_rotations_set_on_joints_survive_recompute_and_reapply()
    {
        var skeleton = Posed();
        var random = new Random(11);
        var targets = new Dictionary<MJointType, MQuaternion>();
        foreach (var joint in Joints().Where(j => j.Channels!.Count > 0))
        {
            var target = RandomRotation(random);
            skeleton.SetGlobalJointRotation(Id, joint.Type, target);
            targets[joint.Type] = target;
        }

        // Setting a child after its parent keeps the child's global rotation; setting a parent later would turn it,
        // so compare only after all sets with the final values: the last set of each chain is in PostureData.
        var values = skeleton.RecomputeCurrentPostureValues(Id);
        var fresh = new IntermediateSkeleton();
        fresh.InitializeAnthropometry(SkeletonFkVectors.Avatar());
        fresh.SetChannelData(values);
        foreach (var joint in Joints())
        {
            MathAssert.Near(skeleton.GetGlobalJointRotation(Id, joint.Type), fresh.GetGlobalJointRotation(Id, joint.Type), Tol, joint.ID);
            MathAssert.Near(skeleton.GetGlobalJointPosition(Id, joint.Type), fresh.GetGlobalJointPosition(Id, joint.Type), Tol, joint.ID);
        }

        // Joints are visited parents first, so every joint's own set was the last one that touched its global rotation.
        foreach (var (type, target) in targets)
        {
            MathAssert.Near(target, fresh.GetGlobalJointRotation(Id, type), Tol, type.ToString());
        }
    }

    [Fact]
    public void Set_then_get_global_position_round_trips_for_translating_joints()
    {
        var skeleton = Posed();
        var random = new Random(5);
        foreach (var joint in Joints().Where(j => j.Channels!.Contains(MChannel.XOffset)))
        {
            var target = new MVector3(random.NextDouble() * 4 - 2, random.NextDouble() * 2, random.NextDouble() * 4 - 2);
            skeleton.SetGlobalJointPosition(Id, joint.Type, target);
            MathAssert.Near(target, skeleton.GetGlobalJointPosition(Id, joint.Type), Tol, joint.ID);

            var fresh = new IntermediateSkeleton();
            fresh.InitializeAnthropometry(SkeletonFkVectors.Avatar());
            fresh.SetChannelData(skeleton.RecomputeCurrentPostureValues(Id));
            MathAssert.Near(target, fresh.GetGlobalJointPosition(Id, joint.Type), Tol, joint.ID + " after reapply");
        }
    }

    [Fact]
    public void Global_position_round_trips_on_default_skeleton_with_non_unit_constants()
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(DefaultAvatar.Create("d"));
        var target = new MVector3(0.3, 1.1, -0.4);
        skeleton.SetGlobalJointPosition("d", MJointType.LeftShoulder, target);
        MathAssert.Near(target, skeleton.GetGlobalJointPosition("d", MJointType.LeftShoulder), 1e-12);
    }

    [Fact]
    public void Local_setters_change_children_and_values()
    {
        var skeleton = Posed();
        var q = MQuaternionExtensions.FromEuler(new MVector3(0, 0, 40));
        var elbowBefore = skeleton.GetGlobalJointPosition(Id, MJointType.LeftElbow);
        skeleton.SetLocalJointRotation(Id, MJointType.LeftShoulder, q);
        MathAssert.Near(q, skeleton.GetLocalJointRotation(Id, MJointType.LeftShoulder), 0);
        Assert.True(elbowBefore.Subtract(skeleton.GetGlobalJointPosition(Id, MJointType.LeftElbow)).Magnitude() > 0.01, "the elbow follows the shoulder");
        var values = skeleton.RecomputeCurrentPostureValues(Id).PostureData!;
        Assert.Equal([q.W, q.X, q.Y, q.Z], values.Skip(49).Take(4));

        skeleton.SetLocalJointPosition(Id, MJointType.S1L5Joint, new MVector3(0.01, 0.02, 0.03));
        MathAssert.Near(new MVector3(0.01, 0.02, 0.03), skeleton.GetLocalJointPosition(Id, MJointType.S1L5Joint), 0);
        Assert.Equal([0.01, 0.02, 0.03], skeleton.GetCurrentPostureValues(Id).PostureData!.Skip(14).Take(3));
    }

    [Fact]
    public void Set_root_position_writes_root_translation_and_zeroes_pelvis()
    {
        var skeleton = Posed();
        var data = skeleton.GetCurrentPostureValues(Id).PostureData!;
        data[7] = 0.05;
        data[8] = -0.02;
        skeleton.SetChannelData(new MAvatarPostureValues(Id, data));
        var last = skeleton.GetLastPostureValues(Id).PostureData!;

        skeleton.SetRootPosition(Id, new MVector3(1.5, 0.25, -2));
        MathAssert.Near(new MVector3(1.5, 0.25, -2), skeleton.GetRootPosition(Id), Tol);
        var now = skeleton.GetCurrentPostureValues(Id).PostureData!;
        Assert.Equal([1.5, 0.25, -2.0], now.Take(3));
        Assert.Equal([0.0, 0, 0], now.Skip(7).Take(3));
        Assert.Equal(data.Skip(3).Take(4), now.Skip(3).Take(4));
        Assert.Equal(last, skeleton.GetLastPostureValues(Id).PostureData!);
    }

    [Fact]
    public void Set_root_rotation_writes_w_first_and_resets_pelvis_rotation()
    {
        var skeleton = Posed();
        var q = MQuaternionExtensions.FromEuler(new MVector3(0, 120, 0));
        skeleton.SetRootRotation(Id, q);
        MathAssert.Near(q, skeleton.GetRootRotation(Id), Tol);
        var now = skeleton.GetCurrentPostureValues(Id).PostureData!;
        Assert.Equal([q.W, q.X, q.Y, q.Z], now.Skip(3).Take(4));
        Assert.Equal([1.0, 0, 0, 0], now.Skip(10).Take(4));
    }

    [Fact]
    public void Root_position_is_offset_plus_translation()
    {
        var description = SkeletonFkVectors.Avatar();
        description.ZeroPosture!.Joints![0].Position = new MVector3(1, 0, 2);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(description);
        var data = skeleton.GetCurrentPostureValues(Id).PostureData!;
        data[0] = 0.5;
        skeleton.SetChannelData(new MAvatarPostureValues(Id, data));
        MathAssert.Near(new MVector3(1.5, 0, 2), skeleton.GetRootPosition(Id), Tol);
        skeleton.SetRootPosition(Id, new MVector3(0, 0, 0));
        Assert.Equal([-1.0, 0, -2], skeleton.GetCurrentPostureValues(Id).PostureData!.Take(3));
    }

    [Fact]
    public void Avatars_are_independent_and_descriptions_are_copied()
    {
        var skeleton = new IntermediateSkeleton();
        var a = DefaultAvatar.Create("a");
        skeleton.InitializeAnthropometry(a);
        skeleton.InitializeAnthropometry(DefaultAvatar.Create("b", 1.5));
        a.ZeroPosture!.Joints![1].Position!.Y = 99;
        Assert.True(skeleton.GetGlobalJointPosition("a", MJointType.PelvisCentre).Y < 2, "the skeleton keeps its own copy");
        skeleton.SetRootPosition("a", new MVector3(5, 0, 0));
        MathAssert.Near(new MVector3(0, 0, 0), skeleton.GetRootPosition("b"), 0);
        var description = skeleton.GetAvatarDescription("a");
        Assert.Equal(64, description.ZeroPosture!.Joints!.Count);
        Assert.NotEqual(99, description.ZeroPosture.Joints[1].Position!.Y);
        Assert.True(skeleton.HasAvatar("b"));
        Assert.False(skeleton.HasAvatar("c"));
        Assert.Equal(64, skeleton.GetJoints("a").Count);
        Assert.Equal("Root", skeleton.GetRoot("a").ID);
        Assert.Equal("PelvisCenter", skeleton.GetRoot("a").Children[0].ID);
    }

    [Fact]
    public void Invalid_input_gives_argument_exceptions()
    {
        var skeleton = new IntermediateSkeleton();
        Assert.Throws<ArgumentException>(() => skeleton.InitializeAnthropometry(null!));
        Assert.Throws<ArgumentException>(() => skeleton.InitializeAnthropometry(new MAvatarDescription("x", null)));
        Assert.Throws<ArgumentException>(() => skeleton.InitializeAnthropometry(new MAvatarDescription("x", new MAvatarPosture("x", []))));
        var orphan = ISDescription.GetDefaultJointList();
        orphan[5].Parent = "NoSuchJoint";
        Assert.Throws<ArgumentException>(() => skeleton.InitializeAnthropometry(new MAvatarDescription("x", new MAvatarPosture("x", orphan))));
        var duplicate = ISDescription.GetDefaultJointList();
        duplicate[3].ID = duplicate[2].ID;
        Assert.Throws<ArgumentException>(() => skeleton.InitializeAnthropometry(new MAvatarDescription("x", new MAvatarPosture("x", duplicate))));
        var childFirst = ISDescription.GetDefaultJointList();
        (childFirst[2], childFirst[3]) = (childFirst[3], childFirst[2]);
        Assert.Throws<ArgumentException>(() => skeleton.InitializeAnthropometry(new MAvatarDescription("x", new MAvatarPosture("x", childFirst))));

        Assert.Throws<ArgumentException>(() => skeleton.GetRootPosition("unknown"));
        Assert.Throws<ArgumentException>(() => skeleton.GetRootPosition(null!));
        skeleton.InitializeAnthropometry(DefaultAvatar.Create("d"));
        Assert.Throws<ArgumentException>(() => skeleton.GetGlobalJointPosition("d", MJointType.MidEye));
        Assert.Throws<ArgumentException>(() => skeleton.SetGlobalJointRotation("d", MJointType.Undefined, new MQuaternion(0, 0, 0, 1)));
        Assert.Throws<ArgumentException>(() => skeleton.SetLocalJointRotation("d", MJointType.LeftKnee, null!));
        Assert.Throws<ArgumentException>(() => skeleton.SetChannelData(null!));
        Assert.Throws<ArgumentException>(() => skeleton.SetChannelData(new MAvatarPostureValues("d", null)));
        Assert.Throws<ArgumentException>(() => skeleton.SetChannelData(new MAvatarPostureValues("d", [1, 0, 0])));
        Assert.Throws<ArgumentException>(() => skeleton.SetChannelData(new MAvatarPostureValues("other", new double[258].ToList())));
        Assert.Throws<ArgumentException>(() => skeleton.GetCurrentPostureValuesPartial("d", null!));
        // A rejected call leaves the avatar as it was.
        Assert.Equal(258, skeleton.GetCurrentPostureValues("d").PostureData!.Count);
        Assert.Equal(1.0, skeleton.GetCurrentPostureValues("d").PostureData![3]);
    }

    [Fact]
    public void Service_base_methods_answer_like_mosim()
    {
        var skeleton = new IntermediateSkeleton();
        Assert.Equal(new Dictionary<string, string>(StringComparer.Ordinal) { ["Running"] = "True" }, skeleton.GetStatus());
        Assert.Equal("remoteSkeletonAccess", skeleton.GetDescription().Name);
        Assert.True(skeleton.Setup(new MAvatarDescription(), []).Successful);
        Assert.Empty(skeleton.Consume([]));
        Assert.True(skeleton.Dispose([]).Successful);
        Assert.False(skeleton.Restart([]).Successful);
        MSkeletonAccess.Iface asInterface = skeleton;
        Assert.NotNull(asInterface);
    }

    [Fact]
    public void MapChannels_reads_mos_tokens_and_channel_names()
    {
        Assert.Equal(
            [MChannel.XOffset, MChannel.YOffset, MChannel.ZOffset, MChannel.WRotation, MChannel.XRotation, MChannel.YRotation, MChannel.ZRotation],
            IntermediateSkeleton.MapChannels(["XTranslation", "YTranslation", "ZTranslation", "Wrotation", "Xrotation", "Yrotation", "Zrotation"]));
        Assert.Equal([MChannel.WRotation, MChannel.XOffset], IntermediateSkeleton.MapChannels(["WRotation", "XOffset"]));
        Assert.Throws<ArgumentException>(() => IntermediateSkeleton.MapChannels(["Spin"]));
    }
}
