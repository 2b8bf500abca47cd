using InverseKinematics.Tests.Support;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Skeleton;
using MMIServices.InverseKinematics.Solving;
using MMIStandard;

namespace InverseKinematics.Tests.Solving;

/// <summary>Hand targets where a person can reach (drawn by <see cref="HumanReach"/>), judged by IntermediateSkeleton's
/// forward kinematics and by human ranges of motion.</summary>
public sealed class ReachTests
{
    [Fact]
    public void Hand_targets_a_person_can_reach_are_met_within_1_mm_and_1_degree()
    {
        var random = new Random(20261217);
        const int Count = 300;
        var met = 0;
        for (var i = 0; i < Count; i++)
        {
            var body = new HumanReach(DefaultAvatar.Create("avatar-" + i, 1.5 + (random.NextDouble() * 0.5)));
            var left = random.Next(2) == 0;
            var position = body.DrawPosition(random, left);
            var rotation = body.DrawRotation(random, left, position);
            var result = new IKSolver(body.Description).Solve(body.Zero, [IKGoal.Pose(HumanReach.Wrist(left), position, rotation)]);

            var reached = Kit.Position(body.Skeleton, result.Posture, HumanReach.Wrist(left));
            var turned = Kit.Rotation(body.Skeleton, result.Posture, HumanReach.Wrist(left));
            var ok = Vector3D.Distance(reached, position) <= 0.001 && Kit.Degrees(turned, rotation) <= 1;
            Assert.Equal(ok, result.Success);
            met += ok ? 1 : 0;
        }

        Assert.True(met >= 0.99 * Count, $"{met} of {Count} targets met");
    }

    [Fact]
    public void Mosim_default_skeleton_has_the_proportions_of_the_mosim_avatar_and_is_solved_as_accurately()
    {
        var body = new HumanReach(MosimDefaultSkeleton.CreateDescription("mosim"));
        var shoulder = body.Position(MJointType.RightShoulder);
        Assert.Equal(0.18, shoulder.X, 3);
        Assert.Equal(1.437, shoulder.Y, 3);
        Assert.Equal(0, shoulder.Z, 6);
        Assert.Equal(0.56, body.ArmLength(left: false), 3);

        var random = new Random(7);
        var solver = IKSolver.MosimDefault;
        var met = 0;
        for (var i = 0; i < 100; i++)
        {
            var left = random.Next(2) == 0;
            var position = body.DrawPosition(random, left);
            var rotation = body.DrawRotation(random, left, position);
            var result = solver.Solve(body.Zero, [IKGoal.Pose(HumanReach.Wrist(left), position, rotation)]);
            var reached = Kit.Position(body.Skeleton, result.Posture, HumanReach.Wrist(left));
            met += Vector3D.Distance(reached, position) <= 0.001 && Kit.Degrees(Kit.Rotation(body.Skeleton, result.Posture, HumanReach.Wrist(left)), rotation) <= 1 ? 1 : 0;
        }

        Assert.True(met >= 99, $"{met} of 100 targets met");
    }

    [Fact]
    public void Solved_arms_stay_within_human_ranges_and_the_elbow_bends_one_way()
    {
        var random = new Random(99);
        for (var i = 0; i < 150; i++)
        {
            var body = new HumanReach(DefaultAvatar.Create("avatar", 1.5 + (random.NextDouble() * 0.5)));
            var left = random.Next(2) == 0;
            var position = body.DrawPosition(random, left);
            var rotation = body.DrawRotation(random, left, position);
            var result = new IKSolver(body.Description).Solve(body.Zero, [IKGoal.Pose(HumanReach.Wrist(left), position, rotation)]);
            var arm = Anatomy.Arm(body, result.Posture, left);
            var where = $"target {i}: {arm}";
            Assert.InRange(arm.ElbowFlexion, 0, 150.01);
            Assert.True(arm.ElbowFlexion < 1 || arm.ElbowBendsForward > -1e-9, "the elbow bends backwards; " + where);
            Assert.True(arm.HingeOffPlane < 0.01, "the elbow is not a hinge; " + where);
            Assert.InRange(arm.ForearmTwist, -85.01, 85.01);
            var flex = arm.WristFlexion / (arm.WristFlexion >= 0 ? 80 : 70);
            var dev = arm.WristDeviation / (arm.WristDeviation >= 0 ? 20 : 35);
            Assert.True((flex * flex) + (dev * dev) <= 1.001, "the wrist is outside its range; " + where);
            Assert.True(arm.UpperArmBehind <= 45, "the upper arm points behind the body; " + where);
        }
    }

    [Fact]
    public void The_elbow_points_down_and_out_for_a_hand_in_front_of_the_chest()
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.75));
        var shoulder = body.Position(MJointType.RightShoulder);
        var length = body.ArmLength(left: false);
        var target = shoulder + new Vector3D(0.05, -0.15, 0.6 * length);
        var result = new IKSolver(body.Description).Solve(body.Zero, [IKGoal.Position(MJointType.RightWrist, target)]);
        var elbow = Kit.Position(body.Skeleton, result.Posture, MJointType.RightElbow);
        var line = (target - shoulder).Normalized();
        var offset = (elbow - shoulder) - (line * Vector3D.Dot(elbow - shoulder, line));
        Assert.True(offset.Y < -0.5 * offset.Length, $"elbow offset {offset} is not downwards");
        Assert.True(offset.X > 0, $"elbow offset {offset} is not outwards");
    }

    [Theory]
    [InlineData(1.55, false)]
    [InlineData(1.95, true)]
    [InlineData(1.72, true)]
    public void A_target_moving_1_cm_per_frame_never_turns_a_joint_more_than_a_few_degrees(double height, bool left)
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar", height));
        var solver = new IKSolver(body.Description);
        var random = new Random(5);
        var waypoints = body.PathWaypoints(left);
        var hands = waypoints.Select(_ => HumanReach.DrawHand(random)).ToArray();
        var posture = body.Zero;
        QuaternionD[]? previous = null;
        var frames = 0;
        for (var leg = 0; leg + 1 < waypoints.Length; leg++)
        {
            var steps = (int)Math.Ceiling(Vector3D.Distance(waypoints[leg], waypoints[leg + 1]) / 0.01);
            for (var k = leg == 0 ? 0 : 1; k <= steps; k++)
            {
                var t = (double)k / steps;
                var target = Vector3D.Lerp(waypoints[leg], waypoints[leg + 1], t);
                var rotation = body.Rotation(left, target, HumanReach.Hand.Lerp(hands[leg], hands[leg + 1], t));
                var result = solver.Solve(posture, [IKGoal.Pose(HumanReach.Wrist(left), target, rotation)]);
                Assert.True(result.Success, $"frame {frames}: {result.Goals[0]}");
                posture = result.Posture;
                var local = LocalRotations(body, posture);
                if (previous != null)
                {
                    for (var j = 0; j < local.Length; j++)
                    {
                        var turn = Kit.Degrees(local[j], previous[j]);
                        Assert.True(turn <= 5, $"frame {frames}: joint {j} turned {turn:F1}° for a 1 cm step");
                    }
                }

                previous = local;
                frames++;
            }
        }

        Assert.True(frames > 100, $"{frames} frames");
    }

    [Fact]
    public void A_new_rotation_at_the_same_place_is_met_at_once_rather_than_tracked()
    {
        // The co-simulation's IK solver sends the merged posture with a target that may turn the hand far at once.
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.75));
        var solver = new IKSolver(body.Description);
        var random = new Random(2);
        var target = body.DrawPosition(random, left: false);
        var first = body.Rotation(false, target, new HumanReach.Hand(0, -40, 20, 0));
        var second = body.Rotation(false, target, new HumanReach.Hand(10, 45, -30, 8));
        Assert.True(Kit.Degrees(first, second) > 60);
        var bent = solver.Solve(body.Zero, [IKGoal.Pose(MJointType.RightWrist, target, first)]);
        Assert.True(bent.Success);
        var turned = solver.Solve(bent.Posture, [IKGoal.Pose(MJointType.RightWrist, target, second)]);
        Assert.True(turned.Success, $"{turned.Goals[0]}");
    }

    private static QuaternionD[] LocalRotations(HumanReach body, MAvatarPostureValues posture)
    {
        body.Skeleton.SetChannelData(posture);
        return body.Skeleton.GetLocalJointRotations(posture.AvatarID).Select(QuaternionD.From).ToArray();
    }
}
