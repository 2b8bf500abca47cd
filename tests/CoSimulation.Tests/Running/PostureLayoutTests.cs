using MMICoSimulation.Running;
using MMICSharp.Common;
using MMIStandard;

namespace CoSimulation.Tests.Running;

/// <summary>The joint-wise merge and cross-fade the runner layers parallel instructions with.</summary>
public sealed class PostureLayoutTests
{
    private static readonly MAvatarDescription Avatar = DefaultAvatar.Create("a");
    private static readonly PostureLayout Layout = new(Avatar);

    private static List<double> Zero()
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(Avatar);
        return skeleton.GetCurrentPostureValues("a").PostureData;
    }

    private static List<double> Turned(List<double> posture, MJointType joint, double degrees)
    {
        var slot = Layout.Joints.Single(j => j.Type == joint);
        var r = slot.Rotation!;
        var q = MQuaternionExtensions.AngleAxis(degrees, new MVector3(1, 0, 0)).Multiply(new MQuaternion(posture[r[1]], posture[r[2]], posture[r[3]], posture[r[0]]));
        var result = new List<double>(posture);
        (result[r[0]], result[r[1]], result[r[2]], result[r[3]]) = (q.W, q.X, q.Y, q.Z);
        return result;
    }

    [Fact]
    public void The_layout_is_the_intermediate_skeleton_with_w_first_quaternions()
    {
        Assert.Equal(258, Layout.ValueCount);
        var root = Layout.Joints[0];
        Assert.Equal((0, 7, 0, 1, 2), (root.Start, root.Count, root.X!.Value, root.Y!.Value, root.Z!.Value));
        Assert.Equal([3, 4, 5, 6], root.Rotation!);
        var head = Layout.Joints.Single(j => j.Type == MJointType.HeadJoint);
        Assert.Equal((42, 4), (head.Start, head.Count));
        Assert.Equal([42, 43, 44, 45], head.Rotation!);
    }

    [Fact]
    public void Only_joints_the_higher_mmu_changed_replace_the_lower_result()
    {
        var zero = Zero();
        var lower = Turned(zero, MJointType.RightElbow, 30);
        // The higher MMU got 'zero' as input (a MOSIM MMU that reset the arm would overwrite it) and moved the neck.
        var higherOutput = Turned(zero, MJointType.C4C5Joint, 20);
        var merged = Layout.TakeChangedJoints(lower, Turned(lower, MJointType.C4C5Joint, 20));
        Assert.Equal(20, Layout.MaxJointTurnDegrees(lower, merged), 6);
        Assert.Equal(30, Layout.MaxJointTurnDegrees(zero, merged), 6);
        // Values of a joint the MMU passed through are kept bit for bit.
        var elbow = Layout.Joints.Single(j => j.Type == MJointType.RightElbow);
        Assert.Equal(lower.Skip(elbow.Start).Take(elbow.Count), merged.Skip(elbow.Start).Take(elbow.Count));
        _ = higherOutput;
    }

    [Fact]
    public void Blend_slerps_rotations_and_lerps_translations()
    {
        var zero = Zero();
        var turned = Turned(zero, MJointType.LeftKnee, 60);
        turned[0] += 1.0;
        var half = Layout.Blend(zero, turned, 0.5);
        Assert.Equal(30, Layout.MaxJointTurnDegrees(zero, half), 4);
        Assert.Equal(zero[0] + 0.5, half[0], 9);
        Assert.Equal(zero, Layout.Blend(zero, turned, 0));
        Assert.Equal(turned, Layout.Blend(zero, turned, 1));
    }

    [Theory]
    [InlineData(0.2, 10.0)]   // the default: a 45° jump is spread over 6 frames of 7.5°
    [InlineData(0.0, 46.0)]   // no cross-fade: the jump happens in one frame (the check can fail)
    public void A_45_degree_jump_at_a_start_is_spread_over_the_cross_fade(double crossFade, double limit)
    {
        const double dt = 1 / 30.0;
        var before = Zero();
        var jumped = Turned(before, MJointType.C4C5Joint, 45);
        var frames = new List<List<double>> { before };
        for (var k = 1; k <= 10; k++)
        {
            // The MMU holds the jumped pose from its first frame on, whatever it is given.
            frames.Add(Layout.FadeIn(frames[^1], jumped, before, ScenarioRun.CrossFadeWeight(k, dt, crossFade)));
        }

        var worst = frames.Zip(frames.Skip(1)).Max(p => Layout.MaxJointTurnDegrees(p.First, p.Second));
        Assert.True(worst <= limit, $"{worst:0.0}° in one frame");
        Assert.Equal(0, Layout.MaxJointTurnDegrees(frames[^1], jumped), 6);
        if (crossFade > 0)
        {
            Assert.InRange(worst, 7.4, 7.6);
        }
        else
        {
            Assert.True(worst > 44);
        }
    }
}
