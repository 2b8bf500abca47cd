using MMICSharp.Common;
using MMICSharp.Tests.Math;
using MMIStandard;

namespace MMICSharp.Tests.Skeleton;

public class DefaultLayoutTests
{
    private const string Avatar = "a1";

    // MOSIM's default joint list (docs/wire.md §7.2), row by row: ID, type, parent, channel count, first PostureData index (-1: none), unit offset.
    private static readonly (string Id, MJointType Type, string? Parent, int Channels, int Start, MVector3 Offset)[] B2 =
    [
        ("Root", MJointType.Root, null, 7, 0, new MVector3(0, 0, 0)),
        ("PelvisCenter", MJointType.PelvisCentre, "Root", 7, 7, new MVector3(0, 0, 0)),
        ("S1L5Joint", MJointType.S1L5Joint, "PelvisCenter", 7, 14, new MVector3(0, 0.18, 0)),
        ("T12L1Joint", MJointType.T12L1Joint, "S1L5Joint", 7, 21, new MVector3(0, 0.15, 0)),
        ("T1T2Joint", MJointType.T1T2Joint, "T12L1Joint", 7, 28, new MVector3(0, 0.43, 0)),
        ("C4C5Joint", MJointType.C4C5Joint, "T1T2Joint", 7, 35, new MVector3(0, 0.11, 0)),
        ("HeadJoint", MJointType.HeadJoint, "C4C5Joint", 4, 42, new MVector3(0, 0.13, 0)),
        ("HeadTip", MJointType.HeadTip, "HeadJoint", 0, -1, new MVector3(0, 0.16, 0)),
        ("LeftShoulder", MJointType.LeftShoulder, "T1T2Joint", 7, 46, new MVector3(0, 0, -1)),
        ("LeftElbow", MJointType.LeftElbow, "LeftShoulder", 4, 53, new MVector3(0, 1, 0)),
        ("LeftWrist", MJointType.LeftWrist, "LeftElbow", 4, 57, new MVector3(0, 1, 0)),
        ("LeftMiddleProximal", MJointType.LeftMiddleProximal, "LeftWrist", 7, 61, new MVector3(0, 1, 0)),
        ("LeftMiddleMeta", MJointType.LeftMiddleMeta, "LeftMiddleProximal", 4, 68, new MVector3(0, 1, 0)),
        ("LeftMiddleDistal", MJointType.LeftMiddleDistal, "LeftMiddleMeta", 4, 72, new MVector3(0, 1, 0)),
        ("LeftMiddleTip", MJointType.LeftMiddleTip, "LeftMiddleDistal", 0, -1, new MVector3(0, 0.03, 0)),
        ("LeftIndexProximal", MJointType.LeftIndexProximal, "LeftWrist", 7, 76, new MVector3(0, 1, 0)),
        ("LeftIndexMeta", MJointType.LeftIndexMeta, "LeftIndexProximal", 4, 83, new MVector3(0, 1, 0)),
        ("LeftIndexDistal", MJointType.LeftIndexDistal, "LeftIndexMeta", 4, 87, new MVector3(0, 1, 0)),
        ("LeftIndexTip", MJointType.LeftIndexTip, "LeftIndexDistal", 0, -1, new MVector3(0, 0.03, 0)),
        ("LeftRingProximal", MJointType.LeftRingProximal, "LeftWrist", 7, 91, new MVector3(0, 1, 0)),
        ("LeftRingMeta", MJointType.LeftRingMeta, "LeftRingProximal", 4, 98, new MVector3(0, 1, 0)),
        ("LeftRingDistal", MJointType.LeftRingDistal, "LeftRingMeta", 4, 102, new MVector3(0, 1, 0)),
        ("LeftRingTip", MJointType.LeftRingTip, "LeftRingDistal", 0, -1, new MVector3(0, 0.03, 0)),
        ("LeftLittleProximal", MJointType.LeftLittleProximal, "LeftWrist", 7, 106, new MVector3(0, 1, 0)),
        ("LeftLittleMeta", MJointType.LeftLittleMeta, "LeftLittleProximal", 4, 113, new MVector3(0, 1, 0)),
        ("LeftLittleDistal", MJointType.LeftLittleDistal, "LeftLittleMeta", 4, 117, new MVector3(0, 1, 0)),
        ("LeftLittleTip", MJointType.LeftLittleTip, "LeftLittleDistal", 0, -1, new MVector3(0, 0.03, 0)),
        ("LeftThumbMid", MJointType.LeftThumbMid, "LeftWrist", 7, 121, new MVector3(0, 1, 0)),
        ("LeftThumbMeta", MJointType.LeftThumbMeta, "LeftThumbMid", 4, 128, new MVector3(0, 1, 0)),
        ("LeftThumbCarpal", MJointType.LeftThumbCarpal, "LeftThumbMeta", 4, 132, new MVector3(0, 1, 0)),
        ("LeftThumbTip", MJointType.LeftThumbTip, "LeftThumbCarpal", 0, -1, new MVector3(0, 0.03, 0)),
        ("RightShoulder", MJointType.RightShoulder, "T1T2Joint", 7, 136, new MVector3(0, 0, 1)),
        ("RightElbow", MJointType.RightElbow, "RightShoulder", 4, 143, new MVector3(0, 1, 0)),
        ("RightWrist", MJointType.RightWrist, "RightElbow", 4, 147, new MVector3(0, 1, 0)),
        ("RightMiddleProximal", MJointType.RightMiddleProximal, "RightWrist", 7, 151, new MVector3(0, 1, 0)),
        ("RightMiddleMeta", MJointType.RightMiddleMeta, "RightMiddleProximal", 4, 158, new MVector3(0, 1, 0)),
        ("RightMiddleDistal", MJointType.RightMiddleDistal, "RightMiddleMeta", 4, 162, new MVector3(0, 1, 0)),
        ("RightMiddleTip", MJointType.RightMiddleTip, "RightMiddleDistal", 0, -1, new MVector3(0, 0.03, 0)),
        ("RightIndexProximal", MJointType.RightIndexProximal, "RightWrist", 7, 166, new MVector3(0, 1, 0)),
        ("RightIndexMeta", MJointType.RightIndexMeta, "RightIndexProximal", 4, 173, new MVector3(0, 1, 0)),
        ("RightIndexDistal", MJointType.RightIndexDistal, "RightIndexMeta", 4, 177, new MVector3(0, 1, 0)),
        ("RightIndexTip", MJointType.RightIndexTip, "RightIndexDistal", 0, -1, new MVector3(0, 0.03, 0)),
        ("RightRingProximal", MJointType.RightRingProximal, "RightWrist", 7, 181, new MVector3(0, 1, 0)),
        ("RightRingMeta", MJointType.RightRingMeta, "RightRingProximal", 4, 188, new MVector3(0, 1, 0)),
        ("RightRingDistal", MJointType.RightRingDistal, "RightRingMeta", 4, 192, new MVector3(0, 1, 0)),
        ("RightRingTip", MJointType.RightRingTip, "RightRingDistal", 0, -1, new MVector3(0, 0.03, 0)),
        ("RightLittleProximal", MJointType.RightLittleProximal, "RightWrist", 7, 196, new MVector3(0, 1, 0)),
        ("RightLittleMeta", MJointType.RightLittleMeta, "RightLittleProximal", 4, 203, new MVector3(0, 1, 0)),
        ("RightLittleDistal", MJointType.RightLittleDistal, "RightLittleMeta", 4, 207, new MVector3(0, 1, 0)),
        ("RightLittleTip", MJointType.RightLittleTip, "RightLittleDistal", 0, -1, new MVector3(0, 0.03, 0)),
        ("RightThumbMid", MJointType.RightThumbMid, "RightWrist", 7, 211, new MVector3(0, 1, 0)),
        ("RightThumbMeta", MJointType.RightThumbMeta, "RightThumbMid", 4, 218, new MVector3(0, 1, 0)),
        ("RightThumbCarpal", MJointType.RightThumbCarpal, "RightThumbMeta", 4, 222, new MVector3(0, 1, 0)),
        ("RightThumbTip", MJointType.RightThumbTip, "RightThumbCarpal", 0, -1, new MVector3(0, 0.03, 0)),
        ("LeftHip", MJointType.LeftHip, "PelvisCenter", 4, 226, new MVector3(0, 0, -1)),
        ("LeftKnee", MJointType.LeftKnee, "LeftHip", 4, 230, new MVector3(0, 1, 0)),
        ("LeftAnkle", MJointType.LeftAnkle, "LeftKnee", 4, 234, new MVector3(0, 1, 0)),
        ("LeftBall", MJointType.LeftBall, "LeftAnkle", 4, 238, new MVector3(0, 1, 0)),
        ("LeftBallTip", MJointType.LeftBallTip, "LeftBall", 0, -1, new MVector3(0, 0.08, 0)),
        ("RightHip", MJointType.RightHip, "PelvisCenter", 4, 242, new MVector3(0, 0, 1)),
        ("RightKnee", MJointType.RightKnee, "RightHip", 4, 246, new MVector3(0, 1, 0)),
        ("RightAnkle", MJointType.RightAnkle, "RightKnee", 4, 250, new MVector3(0, 1, 0)),
        ("RightBall", MJointType.RightBall, "RightAnkle", 4, 254, new MVector3(0, 1, 0)),
        ("RightBallTip", MJointType.RightBallTip, "RightBall", 0, -1, new MVector3(0, 0.08, 0)),
    ];

    private static IntermediateSkeleton Initialised()
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(IntermediateSkeleton.GenerateFromDescriptionFile(Avatar));
        return skeleton;
    }

    [Fact]
    public void Default_joint_list_is_table_B2()
    {
        var joints = ISDescription.GetDefaultJointList();
        Assert.Equal(64, joints.Count);
        for (var i = 0; i < B2.Length; i++)
        {
            var (id, type, parent, channels, _, offset) = B2[i];
            Assert.Equal(id, joints[i].ID);
            Assert.Equal(type, joints[i].Type);
            Assert.Equal(parent, joints[i].Parent);
            Assert.Equal(channels, joints[i].Channels!.Count);
            MathAssert.Near(offset, joints[i].Position!, 0, id);
        }

        Assert.DoesNotContain(joints, j => j.Type is MJointType.MidEye or MJointType.Undefined);
        Assert.Equal("PelvisCenter", joints[1].ID);
        Assert.Equal(MJointType.PelvisCentre, joints[1].Type);
    }

    [Fact]
    public void Default_offset_rotations_use_mosim_constants()
    {
        var joints = ISDescription.GetDefaultJointList().ToDictionary(j => j.ID, StringComparer.Ordinal);
        MathAssert.Near(new MQuaternion(0, 0.707106769, 0, 0.707106769), joints["PelvisCenter"].Rotation!, 0);
        MathAssert.Near(new MQuaternion(0, -1, 0, 0), joints["HeadJoint"].Rotation!, 0);
        MathAssert.Near(new MQuaternion(-0.4999999828, -0.4999999828, 0.4999999828, 0.4999999828), joints["LeftShoulder"].Rotation!, 1e-10);
        MathAssert.Near(new MQuaternion(0.4999999828, 0.4999999828, 0.4999999828, 0.4999999828), joints["RightShoulder"].Rotation!, 1e-10);
        MathAssert.Near(new MQuaternion(0, -0.707106769, 0, 0.707106769), joints["RightElbow"].Rotation!, 0);
        MathAssert.Near(new MQuaternion(-0.3826834559, 0, 0, 0.9238795042), joints["LeftThumbMid"].Rotation!, 0);
        MathAssert.Near(new MQuaternion(0.3826834559, 0, 0, 0.9238795042), joints["RightThumbMid"].Rotation!, 0);
        MathAssert.Near(new MQuaternion(0, 0, 1, 0), joints["RightHip"].Rotation!, 0);
        MathAssert.Near(new MQuaternion(0, 0, -0.5373, 0.84339), joints["LeftAnkle"].Rotation!, 0);
        MathAssert.Near(new MQuaternion(0, 0, -0.2164396197, 0.9762960076), joints["RightBall"].Rotation!, 0);
        Assert.Equal(
            [MChannel.XOffset, MChannel.YOffset, MChannel.ZOffset, MChannel.WRotation, MChannel.XRotation, MChannel.YRotation, MChannel.ZRotation],
            joints["Root"].Channels!);
        Assert.Equal([MChannel.WRotation, MChannel.XRotation, MChannel.YRotation, MChannel.ZRotation], joints["LeftKnee"].Channels!);
    }

    [Fact]
    public void Zero_posture_values_have_258_entries_with_one_at_each_w_slot()
    {
        var values = Initialised().GetCurrentPostureValues(Avatar);
        Assert.Equal(Avatar, values.AvatarID);
        var expected = new double[258];
        foreach (var (_, _, _, channels, start, _) in B2)
        {
            if (channels > 0)
            {
                expected[start + (channels == 7 ? 3 : 0)] = 1.0;
            }
        }

        Assert.Equal(expected, values.PostureData!);
        Assert.Equal(1.0, values.PostureData![3]);
        Assert.Equal(1.0, values.PostureData[10]);
        Assert.Equal(1.0, values.PostureData[42]);
        Assert.Equal(values.PostureData, Initialised().GetLastPostureValues(Avatar).PostureData!);
    }

    [Fact]
    public void Each_joint_owns_the_indices_of_table_B2_with_w_first()
    {
        var skeleton = Initialised();
        foreach (var (_, type, _, channels, start, _) in B2.Where(r => r.Channels > 0))
        {
            skeleton.SetChannelData(new MAvatarPostureValues(Avatar, new double[258].ToList()));
            skeleton.SetLocalJointRotation(Avatar, type, new MQuaternion(0.2, 0.3, 0.4, 0.5));
            if (channels == 7)
            {
                skeleton.SetLocalJointPosition(Avatar, type, new MVector3(7, 8, 9));
            }

            var data = skeleton.RecomputeCurrentPostureValues(Avatar).PostureData!;
            var expected = channels == 7 ? new[] { 7, 8, 9, 0.5, 0.2, 0.3, 0.4 } : new[] { 0.5, 0.2, 0.3, 0.4 };
            Assert.Equal(expected, data.Skip(start).Take(channels));
            Assert.Equal(expected.Sum(), data.Sum(), 9);
        }
    }

    [Fact]
    public void PostureData_is_written_in_depth_first_order_even_if_the_list_is_not()
    {
        // Same tree as a list whose order is not pre-order: Root, A, B(child of Root), A1(child of A).
        MJoint J(string id, MJointType type, string? parent)
        {
            var j = new MJoint(id, type, new MVector3(0, 1, 0), new MQuaternion(0, 0, 0, 1)) { Channels = ISDescription.RotationChannels() };
            if (parent != null)
            {
                j.Parent = parent;
            }

            return j;
        }

        var description = new MAvatarDescription("t", new MAvatarPosture("t", [J("Root", MJointType.Root, null), J("A", MJointType.LeftHip, "Root"), J("B", MJointType.RightHip, "Root"), J("A1", MJointType.LeftKnee, "A")]));
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(description);
        skeleton.SetLocalJointRotation("t", MJointType.LeftKnee, new MQuaternion(0, 0, 0, 2));
        skeleton.SetLocalJointRotation("t", MJointType.RightHip, new MQuaternion(0, 0, 0, 3));
        var data = skeleton.GetCurrentPostureValues("t").PostureData!;
        Assert.Equal([1.0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0], data);
        // Local rotations are listed in description order.
        Assert.Equal([1.0, 1, 3, 2], skeleton.GetLocalJointRotations("t").Select(q => q.W));
    }

    [Fact]
    public void Partial_values_follow_tree_order_not_argument_order()
    {
        var skeleton = Initialised();
        var data = Enumerable.Range(0, 258).Select(i => (double)i).ToList();
        skeleton.SetChannelData(new MAvatarPostureValues(Avatar, data));
        var partial = skeleton.GetCurrentPostureValuesPartial(Avatar, [MJointType.RightBall, MJointType.LeftElbow, MJointType.Root, MJointType.HeadTip]);
        var expected = Enumerable.Range(0, 7).Concat(Enumerable.Range(53, 4)).Concat(Enumerable.Range(254, 4)).Select(i => (double)i);
        Assert.Equal(expected, partial.PostureData!);
        Assert.Equal(Avatar, partial.AvatarID);
        Assert.Null(partial.PartialJointList);
    }

    [Fact]
    public void Non_animated_joints_consume_no_values_and_keep_their_state()
    {
        var skeleton = Initialised();
        var before = Enumerable.Range(0, 258).Select(i => i / 1000.0).ToList();
        skeleton.SetChannelData(new MAvatarPostureValues(Avatar, before));
        skeleton.SetAnimatedJoints(Avatar, [MJointType.Root, MJointType.LeftElbow]);
        skeleton.SetChannelData(new MAvatarPostureValues(Avatar, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]));
        var after = skeleton.GetCurrentPostureValues(Avatar).PostureData!;
        Assert.Equal(258, after.Count);
        Assert.Equal([1.0, 2, 3, 4, 5, 6, 7], after.Take(7));
        Assert.Equal([8.0, 9, 10, 11], after.Skip(53).Take(4));
        Assert.Equal(before.Skip(7).Take(46), after.Skip(7).Take(46));
        Assert.Equal(before.Skip(57), after.Skip(57));
        Assert.Throws<ArgumentException>(() => skeleton.SetChannelData(new MAvatarPostureValues(Avatar, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10])));
    }

    [Fact]
    public void Longer_posture_data_is_accepted_and_shorter_is_rejected()
    {
        var skeleton = Initialised();
        var values = skeleton.GetCurrentPostureValues(Avatar).PostureData!;
        values.AddRange([5, 6]);
        skeleton.SetChannelData(new MAvatarPostureValues(Avatar, values));
        Assert.Equal(258, skeleton.GetCurrentPostureValues(Avatar).PostureData!.Count);
        var error = Assert.Throws<ArgumentException>(() => skeleton.SetChannelData(new MAvatarPostureValues(Avatar, values.Take(257).ToList())));
        Assert.Contains("258", error.Message);
    }
}
