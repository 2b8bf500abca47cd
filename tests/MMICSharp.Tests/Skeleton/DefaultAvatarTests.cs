using MMICSharp.Common;
using MMICSharp.Tests.Math;
using MMIStandard;

namespace MMICSharp.Tests.Skeleton;

public class DefaultAvatarTests
{
    private static IntermediateSkeleton Standing(double height, string id = "default")
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(DefaultAvatar.Create(id, height));
        return skeleton;
    }

    private static MVector3 P(IntermediateSkeleton s, MJointType joint, string id = "default") => s.GetGlobalJointPosition(id, joint);

    [Fact]
    public void Layout_is_the_default_64_joints_and_258_values()
    {
        var description = DefaultAvatar.Create();
        Assert.Equal("default", description.AvatarID);
        Assert.Equal("default", description.ZeroPosture!.AvatarID);
        var defaults = ISDescription.GetDefaultJointList();
        Assert.Equal(defaults.Select(j => (j.ID, j.Type, j.Parent, j.Channels!.Count)), description.ZeroPosture.Joints!.Select(j => (j.ID, j.Type, j.Parent, j.Channels!.Count)));
        Assert.Equal(258, Standing(1.75).GetCurrentPostureValues("default").PostureData!.Count);
        Assert.Equal("1.75", description.Properties![DefaultAvatar.BodyHeightProperty]);
    }

    [Fact]
    public void Head_is_about_1_6_m_and_crown_at_body_height()
    {
        var s = Standing(1.75);
        MathAssert.Near(1.60, P(s, MJointType.HeadJoint).Y, 0.02, "head joint");
        MathAssert.Near(1.75, P(s, MJointType.HeadTip).Y, 1e-9, "top of head");
        MathAssert.Near(0.93, P(s, MJointType.PelvisCentre).Y, 0.03, "pelvis");
        MathAssert.Near(1.42, P(s, MJointType.LeftShoulder).Y, 0.03, "shoulder");
        MathAssert.Near(0, P(s, MJointType.HeadTip).X, 1e-9);
    }

    [Fact]
    public void Feet_rest_on_the_ground_and_point_forward()
    {
        var s = Standing(1.75);
        foreach (var (ankle, ball, tip) in new[] { (MJointType.LeftAnkle, MJointType.LeftBall, MJointType.LeftBallTip), (MJointType.RightAnkle, MJointType.RightBall, MJointType.RightBallTip) })
        {
            MathAssert.Near(0, P(s, ball).Y, 1e-9, "ball on the ground");
            MathAssert.Near(0, P(s, tip).Y, 0.005, "toe tip on the ground");
            MathAssert.Near(0.068, P(s, ankle).Y, 0.01, "ankle height");
            Assert.True(P(s, tip).Z > P(s, ball).Z && P(s, ball).Z > P(s, ankle).Z, "toes point forward (+Z)");
            var footLength = P(s, tip).Z - P(s, ankle).Z;
            Assert.InRange(footLength, 0.18, 0.26);
        }

        var lowest = s.GetCurrentJointPositions("default").Min(p => p.Y);
        Assert.True(lowest > -1e-3, $"no joint below the ground, lowest at {lowest}");
    }

    [Fact]
    public void Arms_are_spread_sideways_with_span_about_body_height()
    {
        var s = Standing(1.75);
        var left = P(s, MJointType.LeftMiddleTip);
        var right = P(s, MJointType.RightMiddleTip);
        MathAssert.Near(1.75, left.Subtract(right).Magnitude(), 0.05, "arm span");
        Assert.True(left.X < -0.8 && right.X > 0.8, "left hand towards −X, right towards +X");
        MathAssert.Near(P(s, MJointType.LeftShoulder).Y, P(s, MJointType.LeftWrist).Y, 1e-6, "T-pose: wrist at shoulder height");
        MathAssert.Near(0.285, P(s, MJointType.LeftElbow).Subtract(P(s, MJointType.LeftShoulder)).Magnitude(), 0.03, "upper arm");
        MathAssert.Near(0.243, P(s, MJointType.RightWrist).Subtract(P(s, MJointType.RightElbow)).Magnitude(), 0.03, "forearm");
        MathAssert.Near(0.43, P(s, MJointType.LeftKnee).Subtract(P(s, MJointType.LeftHip)).Magnitude(), 0.03, "thigh");
        MathAssert.Near(0.18, P(s, MJointType.RightHip).Subtract(P(s, MJointType.LeftHip)).Magnitude(), 0.04, "hip width");
    }

    [Fact]
    public void Left_and_right_are_mirror_images()
    {
        var s = Standing(1.75);
        var pairs = Enum.GetValues<MJointType>().Where(t => t.ToString().StartsWith("Left", StringComparison.Ordinal));
        foreach (var left in pairs)
        {
            var right = Enum.Parse<MJointType>("Right" + left.ToString()["Left".Length..]);
            var l = P(s, left);
            var r = P(s, right);
            MathAssert.Near(new MVector3(-r.X, r.Y, r.Z), l, 1e-6, left.ToString());
        }
    }

    [Fact]
    public void Thumbs_and_index_fingers_are_in_front_on_both_hands()
    {
        var s = Standing(1.75);
        foreach (var side in new[] { "Left", "Right" })
        {
            var middle = P(s, Enum.Parse<MJointType>(side + "MiddleProximal")).Z;
            Assert.True(P(s, Enum.Parse<MJointType>(side + "ThumbTip")).Z > middle, side + " thumb in front");
            Assert.True(P(s, Enum.Parse<MJointType>(side + "IndexProximal")).Z > middle, side + " index in front");
            Assert.True(P(s, Enum.Parse<MJointType>(side + "LittleProximal")).Z < middle, side + " little finger behind");
        }
    }

    [Fact]
    public void Every_offset_scales_with_body_height()
    {
        var tall = DefaultAvatar.Create("t", 2.0).ZeroPosture!.Joints!;
        var small = DefaultAvatar.Create("s", 1.5).ZeroPosture!.Joints!;
        for (var i = 0; i < tall.Count; i++)
        {
            MathAssert.Near(tall[i].Position!.Multiply(0.75), small[i].Position!, 1e-12, tall[i].ID);
            MathAssert.Near(tall[i].Rotation!, small[i].Rotation!, 0, tall[i].ID);
        }

        MathAssert.Near(1.5, Standing(1.5, "s").GetGlobalJointPosition("s", MJointType.HeadTip).Y, 1e-9);
    }

    [Theory]
    [InlineData(0)]
    [InlineData(-1.7)]
    [InlineData(double.NaN)]
    [InlineData(double.PositiveInfinity)]
    public void Invalid_height_is_rejected(double height)
    {
        Assert.ThrowsAny<ArgumentException>(() => DefaultAvatar.Create("x", height));
    }

    [Fact]
    public void Empty_avatar_id_is_rejected()
    {
        Assert.Throws<ArgumentException>(() => DefaultAvatar.Create(string.Empty));
    }

    [Fact]
    public void GenerateFromDescriptionFile_gives_the_unit_default_description()
    {
        var description = IntermediateSkeleton.GenerateFromDescriptionFile("u");
        Assert.Equal("u", description.AvatarID);
        Assert.Equal(64, description.ZeroPosture!.Joints!.Count);
        MathAssert.Near(new MVector3(0, 0.43, 0), description.ZeroPosture.Joints[4].Position!, 0);
    }
}
