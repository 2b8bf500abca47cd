using InverseKinematics.Tests.Support;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Solving;
using MMIStandard;

namespace InverseKinematics.Tests.Solving;

/// <summary>Each kind of joint the IK drives, on avatars built with DefaultAvatar.</summary>
public sealed class JointKindTests
{
    private static readonly QuaternionD Yaw30 = QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, 30 * Math.PI / 180);

    [Theory]
    [InlineData(true)]
    [InlineData(false)]
    public void A_wrist_reaches_position_and_rotation_and_only_that_arm_moves(bool left)
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.68));
        var input = Kit.WithCurledFingers(body.Description, body.Zero, 3);
        var random = new Random(left ? 1 : 2);
        var target = body.DrawPosition(random, left);
        var rotation = body.DrawRotation(random, left, target);
        var result = new IKSolver(body.Description).Solve(input, [IKGoal.Pose(HumanReach.Wrist(left), target, rotation)]);

        Assert.True(result.Success);
        Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, result.Posture, HumanReach.Wrist(left)), target), 6);
        Assert.Equal(0, Kit.Degrees(Kit.Rotation(body.Skeleton, result.Posture, HumanReach.Wrist(left)), rotation), 3);
        var side = left ? "Left" : "Right";
        var moved = Kit.ChangedJoints(body.Description, input, result.Posture);
        Assert.Subset(new HashSet<MJointType> { Enum.Parse<MJointType>(side + "Shoulder"), Enum.Parse<MJointType>(side + "Elbow"), Enum.Parse<MJointType>(side + "Wrist") }, moved);
    }

    [Theory]
    [InlineData(MJointType.LeftAnkle, MJointType.LeftAnkle)]
    [InlineData(MJointType.RightAnkle, MJointType.RightAnkle)]
    [InlineData(MJointType.LeftBall, MJointType.LeftAnkle)]
    [InlineData(MJointType.RightBall, MJointType.RightAnkle)]
    public void A_foot_constraint_places_the_ankle_with_the_knee_forward(MJointType constrained, MJointType ankle)
    {
        // MOSIM's co-simulation sends LeftBall/RightBall constraints that mean the ankles.
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.8));
        var left = ankle == MJointType.LeftAnkle;
        var target = body.Position(ankle) + new Vector3D(left ? -0.03 : 0.03, 0.12, 0.25);
        var rotation = Yaw30 * QuaternionD.FromAxisAngleRadians(Vector3D.UnitX, -0.2) * body.Rotation(ankle);
        if (left)
        {
            rotation = Yaw30.Conjugate * QuaternionD.FromAxisAngleRadians(Vector3D.UnitX, -0.2) * body.Rotation(ankle);
        }

        var result = new IKSolver(body.Description).Solve(body.Zero, [IKGoal.Pose(constrained, target, rotation)]);
        Assert.True(result.Success, $"errors {result.Goals[0]}");
        Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, result.Posture, ankle), target), 6);
        Assert.Equal(0, Kit.Degrees(Kit.Rotation(body.Skeleton, result.Posture, ankle), rotation), 3);
        var leg = Anatomy.Leg(body, result.Posture, left);
        Assert.InRange(leg.KneeFlexion, 1, 150);
        Assert.True(leg.KneeForward > 0, $"the knee points backwards: {leg}");
        Assert.InRange(leg.AnklePlantarflexion, -30.01, 45.01);
        Assert.InRange(leg.AnkleInversion, -20.01, 30.01);
    }

    [Fact]
    public void Pelvis_goes_down_with_the_feet_planted_and_the_knees_bend_forward_while_the_root_stays()
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.75));
        var pelvis = body.Position(MJointType.PelvisCentre) + new Vector3D(0, -0.12, -0.04);
        var pelvisRotation = QuaternionD.FromAxisAngleRadians(Vector3D.UnitX, 0.15) * body.Rotation(MJointType.PelvisCentre);
        var goals = new[]
        {
            IKGoal.Pose(MJointType.PelvisCentre, pelvis, pelvisRotation),
            IKGoal.Pose(MJointType.LeftBall, body.Position(MJointType.LeftAnkle), body.Rotation(MJointType.LeftAnkle)),
            IKGoal.Pose(MJointType.RightBall, body.Position(MJointType.RightAnkle), body.Rotation(MJointType.RightAnkle)),
        };
        var result = new IKSolver(body.Description).Solve(body.Zero, goals);

        Assert.True(result.Success, string.Join("; ", result.Goals));
        Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, result.Posture, MJointType.PelvisCentre), pelvis), 6);
        foreach (var left in new[] { true, false })
        {
            var leg = Anatomy.Leg(body, result.Posture, left);
            Assert.True(leg.KneeFlexion > 10 && leg.KneeForward > 0.05, $"{leg}");
        }

        var root = Kit.Values(body.Description, MJointType.Root);
        Assert.DoesNotContain(Kit.ChangedValues(body.Zero, result.Posture), i => i >= root.Start && i < root.End);
    }

    [Fact]
    public void Root_moves_only_when_a_root_constraint_asks()
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.75));
        var solver = new IKSolver(body.Description);
        var target = new Vector3D(1, 0, 2);
        var rotation = Yaw30;
        var result = solver.Solve(body.Zero, [IKGoal.Pose(MJointType.Root, target, rotation)]);
        Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, result.Posture, MJointType.Root), target), 12);
        Assert.Equal(0, Kit.Degrees(Kit.Rotation(body.Skeleton, result.Posture, MJointType.Root), rotation), 6);
        var moved = Kit.ChangedJoints(body.Description, body.Zero, result.Posture);
        Assert.Equal([MJointType.Root], moved);
    }

    [Fact]
    public void Head_turns_within_its_range_shared_by_neck_and_head()
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.75));
        var solver = new IKSolver(body.Description);
        var look = QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, 50 * Math.PI / 180) * QuaternionD.FromAxisAngleRadians(Vector3D.UnitX, 20 * Math.PI / 180);
        var wanted = look * body.Rotation(MJointType.HeadJoint);
        var result = solver.Solve(body.Zero, [IKGoal.Rotation(MJointType.HeadJoint, wanted)]);
        Assert.True(result.Success);
        Assert.Equal(0, Kit.Degrees(Kit.Rotation(body.Skeleton, result.Posture, MJointType.HeadJoint), wanted), 3);
        Assert.Equal(new HashSet<MJointType> { MJointType.C4C5Joint, MJointType.HeadJoint }, Kit.ChangedJoints(body.Description, body.Zero, result.Posture));

        // Looking straight back is beyond a person's neck: the head turns as far as it can and the error says how far.
        var behind = QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, Math.PI) * body.Rotation(MJointType.HeadJoint);
        var refused = solver.Solve(body.Zero, [IKGoal.Rotation(MJointType.HeadJoint, behind)]);
        Assert.False(refused.Success);
        Assert.Equal(100, refused.Goals[0].ReportedError * 180 / Math.PI, 0);
    }

    [Fact]
    public void Head_position_bends_the_spine()
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.75));
        var head = body.Position(MJointType.HeadJoint);

        // Lean forward to bring the head 20 cm forward and 4 cm down, anywhere within 2 cm of that.
        var goal = IKGoal.Position(MJointType.HeadJoint, head + new Vector3D(0, -0.04, 0.2)) with
        {
            TranslationRegion = new IKTranslationRegion(IKRegionShape.Box, -0.02, 0.02, -0.02, 0.02, -0.02, 0.02),
        };
        var result = new IKSolver(body.Description).Solve(body.Zero, [goal]);
        Assert.True(result.Success, $"{result.Goals[0]}");
        var reached = Kit.Position(body.Skeleton, result.Posture, MJointType.HeadJoint) - goal.FramePosition;
        Assert.True(Math.Abs(reached.X) <= 0.0201 && Math.Abs(reached.Y) <= 0.0201 && Math.Abs(reached.Z) <= 0.0201, $"head at {reached} from the box centre");
        Assert.Contains(MJointType.T12L1Joint, Kit.ChangedJoints(body.Description, body.Zero, result.Posture));
        Assert.DoesNotContain(MJointType.PelvisCentre, Kit.ChangedJoints(body.Description, body.Zero, result.Posture));
    }

    [Fact]
    public void Hands_feet_and_pelvis_are_solved_together()
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.62));
        var random = new Random(11);
        var left = body.DrawPosition(random, true);
        var right = body.DrawPosition(random, false);
        var goals = new[]
        {
            IKGoal.Pose(MJointType.LeftWrist, left, body.DrawRotation(random, true, left)),
            IKGoal.Pose(MJointType.RightWrist, right, body.DrawRotation(random, false, right)),
            IKGoal.Pose(MJointType.PelvisCentre, body.Position(MJointType.PelvisCentre) + new Vector3D(0.02, -0.05, 0), body.Rotation(MJointType.PelvisCentre)),
            IKGoal.Pose(MJointType.LeftBall, body.Position(MJointType.LeftAnkle), body.Rotation(MJointType.LeftAnkle)),
            IKGoal.Pose(MJointType.RightBall, body.Position(MJointType.RightAnkle) + new Vector3D(0, 0.05, 0.2), body.Rotation(MJointType.RightAnkle)),
        };
        var result = new IKSolver(body.Description).Solve(body.Zero, goals);
        Assert.True(result.Success, string.Join("; ", result.Goals));
        Assert.Equal(5, result.Goals.Count);
        foreach (var side in new[] { true, false })
        {
            var leg = Anatomy.Leg(body, result.Posture, side);
            Assert.InRange(leg.KneeFlexion, 0, 150);
            Assert.True(leg.KneeFlexion < 1 || leg.KneeForward > 0, $"{leg}");
            Assert.InRange(leg.AnklePlantarflexion, -30.01, 45.01);
            Assert.InRange(leg.AnkleInversion, -20.01, 30.01);
            var arm = Anatomy.Arm(body, result.Posture, side);
            Assert.InRange(arm.ForearmTwist, -85.01, 85.01);
        }
    }
}
