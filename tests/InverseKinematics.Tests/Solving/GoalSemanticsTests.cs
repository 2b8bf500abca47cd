using InverseKinematics.Tests.Support;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Solving;
using MMIStandard;

namespace InverseKinematics.Tests.Solving;

/// <summary>Unreachable targets, preserved joints, intervals, weighting and the spine's part.</summary>
public sealed class GoalSemanticsTests
{
    private static readonly HumanReach Body = new(DefaultAvatar.Create("avatar", 1.75));

    private static IKSolver Solver { get; } = new(Body.Description);

    private static Vector3D RightShoulder => Body.Position(MJointType.RightShoulder);

    private static double ArmLength => Body.ArmLength(left: false);

    [Fact]
    public void An_unreachable_target_gives_the_closest_pose_success_false_and_the_distance_in_metres()
    {
        // 1.5 m out to the side: beyond arm, girdle and spine together.
        var target = RightShoulder + new Vector3D(1.5, 0, 0.1);
        var result = Solver.Solve(Body.Zero, [IKGoal.Pose(MJointType.RightWrist, target, Body.Rotation(MJointType.RightWrist))]);

        Assert.False(result.Success);
        Assert.False(result.Goals[0].Met);
        var wrist = Kit.Position(Body.Skeleton, result.Posture, MJointType.RightWrist);
        var shoulder = Kit.Position(Body.Skeleton, result.Posture, MJointType.RightShoulder);
        var elbow = Kit.Position(Body.Skeleton, result.Posture, MJointType.RightElbow);
        Assert.Equal(Vector3D.Distance(wrist, target), result.Goals[0].ReportedError, 5);
        Assert.InRange(result.Goals[0].ReportedError, 0.8, 1.2);

        // Closest: the arm straight and pointing at the target.
        Assert.Equal(ArmLength, Vector3D.Distance(shoulder, elbow) + Vector3D.Distance(elbow, wrist), 6);
        Assert.Equal(Vector3D.Distance(shoulder, wrist), ArmLength, 4);
        Assert.True(Vector3D.Dot((wrist - shoulder).Normalized(), (target - shoulder).Normalized()) > 0.9999);
        Assert.All(result.Posture.PostureData, v => Assert.True(double.IsFinite(v)));
        Assert.Single(result.ToServiceResult().Error);
    }

    [Fact]
    public void Unconstrained_joints_keep_their_values_bit_for_bit()
    {
        // Curled fingers, a moved and turned root and a turned head: only the right arm may change.
        var input = Kit.WithCurledFingers(Body.Description, Body.Zero, 17);
        var root = QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, 0.3);
        input = Kit.With(input, (0, 0.25), (2, -1.5), (3, root.W), (5, root.Y), (42, 0.9950041652780258), (44, 0.09983341664682815));
        Body.Skeleton.SetChannelData(input);
        var shoulder = Kit.Position(Body.Skeleton, input, MJointType.RightShoulder);
        var body = Kit.Rotation(Body.Skeleton, input, MJointType.T1T2Joint) * Body.Rotation(MJointType.T1T2Joint).Conjugate;
        var target = shoulder + (body * new Vector3D(0.2, -0.1, 0.5 * ArmLength));

        var result = Solver.Solve(input, [IKGoal.Position(MJointType.RightWrist, target)]);
        Assert.True(result.Success);
        var moved = Kit.ChangedJoints(Body.Description, input, result.Posture);
        Assert.Equal(new HashSet<MJointType> { MJointType.RightShoulder, MJointType.RightElbow }, moved);
        Assert.Equal(input.PostureData.Count, result.Posture.PostureData.Count);
        Assert.Equal(input.AvatarID, result.Posture.AvatarID);
    }

    [Fact]
    public void A_target_inside_its_translation_box_or_ellipsoid_counts_as_met_with_error_0()
    {
        var wrist = Body.Position(MJointType.RightWrist);
        foreach (var shape in new[] { IKRegionShape.Box, IKRegionShape.Ellipsoid })
        {
            // The T-pose wrist lies inside a 10 cm region around a point 3 cm away: nothing needs to move.
            var inside = IKGoal.Position(MJointType.RightWrist, wrist + new Vector3D(0, 0.03, 0)) with
            {
                TranslationRegion = new IKTranslationRegion(shape, -0.05, 0.05, -0.05, 0.05, -0.05, 0.05),
            };
            var result = Solver.Solve(Body.Zero, [inside]);
            Assert.True(result.Success);
            Assert.Equal(0, result.Goals[0].ReportedError);
            Assert.Equal(0, Vector3D.Distance(Kit.Position(Body.Skeleton, result.Posture, MJointType.RightWrist), wrist), 6);

            // A region 30 cm in front: the wrist goes to its nearest point, on its surface.
            var ahead = IKGoal.Position(MJointType.RightWrist, RightShoulder + new Vector3D(0.25, -0.1, 0.3)) with
            {
                TranslationRegion = new IKTranslationRegion(shape, -0.04, 0.04, -0.02, 0.06, -0.05, 0.05),
            };
            result = Solver.Solve(Body.Zero, [ahead]);
            Assert.True(result.Success, $"{shape}: {result.Goals[0]}");
            var local = Kit.Position(Body.Skeleton, result.Posture, MJointType.RightWrist) - ahead.FramePosition;
            if (shape == IKRegionShape.Box)
            {
                Assert.InRange(local.X, -0.04 - 1e-6, 0.04 + 1e-6);
                Assert.InRange(local.Y, -0.02 - 1e-6, 0.06 + 1e-6);
                Assert.Equal(-0.05, local.Z, 5);
            }
            else
            {
                var centred = local - new Vector3D(0, 0.02, 0);
                var e = Math.Pow(centred.X / 0.04, 2) + Math.Pow(centred.Y / 0.04, 2) + Math.Pow(centred.Z / 0.05, 2);
                Assert.Equal(1, e, 4);
            }
        }
    }

    [Fact]
    public void A_rotation_inside_its_euler_interval_counts_as_met_and_one_outside_is_brought_to_its_edge()
    {
        var wrist = Body.Rotation(MJointType.RightWrist);
        var position = RightShoulder + new Vector3D(0.4, -0.05, 0.15);
        var loose = IKGoal.Pose(MJointType.RightWrist, position, wrist) with { RotationRegion = new IKRotationRegion(-10, 10, -10, 10, -10, 10) };

        var tilted = QuaternionD.FromAxisAngleRadians(Vector3D.UnitZ, 8 * Math.PI / 180) * wrist;
        var tiltedResult = Solver.Solve(Body.Zero, [IKGoal.Pose(MJointType.RightWrist, position, tilted)]);
        Assert.True(tiltedResult.Success);
        var inside = tiltedResult.Posture;
        var result = Solver.Solve(inside, [loose]);
        Assert.True(result.Success);
        Assert.Equal(0, result.Goals[0].RotationError);
        Assert.Equal(0, Kit.Degrees(Kit.Rotation(Body.Skeleton, result.Posture, MJointType.RightWrist), tilted), 3);

        var far = QuaternionD.FromAxisAngleRadians(Vector3D.UnitZ, 25 * Math.PI / 180) * wrist;
        var farResult = Solver.Solve(Body.Zero, [IKGoal.Pose(MJointType.RightWrist, position, far)]);
        Assert.True(farResult.Success);
        result = Solver.Solve(farResult.Posture, [loose]);
        Assert.True(result.Success);
        var angle = Kit.Degrees(Kit.Rotation(Body.Skeleton, result.Posture, MJointType.RightWrist), wrist);
        Assert.Equal(10, angle, 1);
    }

    [Fact]
    public void A_must_beats_a_soft_goal_on_the_same_joint_and_softs_are_weighted()
    {
        var a = RightShoulder + new Vector3D(0.2, -0.1, 0.35);
        var b = a + new Vector3D(0, 0.08, 0);

        var result = Solver.Solve(Body.Zero, [IKGoal.Position(MJointType.RightWrist, a), IKGoal.Position(MJointType.RightWrist, b, 0.6)]);
        Assert.True(result.Goals[0].Met);
        Assert.False(result.Goals[1].Met);
        Assert.Equal(0.08, result.Goals[1].PositionError, 6);
        Assert.False(result.Success);

        result = Solver.Solve(Body.Zero, [IKGoal.Position(MJointType.RightWrist, a, 0.75), IKGoal.Position(MJointType.RightWrist, b, 0.25)]);
        Assert.Equal(0.02, result.Goals[0].PositionError, 6);
        Assert.Equal(0.06, result.Goals[1].PositionError, 6);
    }

    [Fact]
    public void A_soft_pelvis_gives_way_to_must_feet_and_a_must_pelvis_does_not()
    {
        var pelvis = Body.Position(MJointType.PelvisCentre) + new Vector3D(0, 0.08, 0);
        IKGoal[] Goals(double pelvisWeight) =>
        [
            IKGoal.Pose(MJointType.PelvisCentre, pelvis, Body.Rotation(MJointType.PelvisCentre), pelvisWeight),
            IKGoal.Pose(MJointType.LeftBall, Body.Position(MJointType.LeftAnkle), Body.Rotation(MJointType.LeftAnkle)),
            IKGoal.Pose(MJointType.RightBall, Body.Position(MJointType.RightAnkle), Body.Rotation(MJointType.RightAnkle)),
        ];

        var soft = Solver.Solve(Body.Zero, Goals(0.5));
        Assert.True(soft.Goals[1].Met && soft.Goals[2].Met, string.Join("; ", soft.Goals));
        Assert.InRange(soft.Goals[0].PositionError, 0.07, 0.08);

        var must = Solver.Solve(Body.Zero, Goals(1));
        Assert.True(must.Goals[0].Met);
        Assert.InRange(must.Goals[1].PositionError, 0.07, 0.08);
    }

    [Fact]
    public void Between_two_hands_pulling_the_spine_apart_the_must_hand_wins()
    {
        // Both hands 15% beyond arm's length, out to opposite sides: the spine cannot lean both ways.
        var left = Body.Position(MJointType.LeftShoulder) + new Vector3D(-1.15 * ArmLength, 0, 0.1);
        var right = RightShoulder + new Vector3D(1.15 * ArmLength, 0, 0.1);
        var result = Solver.Solve(Body.Zero, [IKGoal.Position(MJointType.LeftWrist, left), IKGoal.Position(MJointType.RightWrist, right, 0.3)]);
        Assert.True(result.Goals[0].Met, $"{result.Goals[0]}");
        Assert.False(result.Goals[1].Met);
        Assert.True(result.Goals[1].PositionError > 0.05);
    }

    [Fact]
    public void The_spine_takes_part_only_for_targets_beyond_a_comfortable_reach()
    {
        var near = RightShoulder + new Vector3D(0.3, -0.1, 0.5) * ArmLength;
        var nearResult = Solver.Solve(Body.Zero, [IKGoal.Position(MJointType.RightWrist, near)]);
        var spine = new[] { MJointType.S1L5Joint, MJointType.T12L1Joint, MJointType.T1T2Joint };
        Assert.Empty(Kit.ChangedJoints(Body.Description, Body.Zero, nearResult.Posture).Intersect(spine));

        foreach (var far in new[] { RightShoulder + new Vector3D(0.3, -0.2, 1.0) * ArmLength, RightShoulder + new Vector3D(0.35, -1.1, 0.5) * ArmLength })
        {
            var result = Solver.Solve(Body.Zero, [IKGoal.Position(MJointType.RightWrist, far)]);
            Assert.True(result.Success, $"{result.Goals[0]}");
            Assert.NotEmpty(Kit.ChangedJoints(Body.Description, Body.Zero, result.Posture).Intersect(spine));

            var stiff = Solver.Solve(Body.Zero, [IKGoal.Position(MJointType.RightWrist, far)], new IKOptions { UseSpine = false });
            Assert.False(stiff.Success);
            Assert.Empty(Kit.ChangedJoints(Body.Description, Body.Zero, stiff.Posture).Intersect(spine));
        }
    }

    [Fact]
    public void Far_reaches_keep_spine_and_shoulder_within_a_persons_range()
    {
        var random = new Random(21);
        for (var i = 0; i < 60; i++)
        {
            var body = new HumanReach(DefaultAvatar.Create("avatar", 1.5 + (random.NextDouble() * 0.5)));
            var left = random.Next(2) == 0;
            var target = body.DrawPosition(random, left, 1.0, 1.3);
            var solver = new IKSolver(body.Description);
            var result = solver.Solve(body.Zero, [IKGoal.Position(HumanReach.Wrist(left), target)]);

            // Fed back frame after frame (as an MMU does), the ranges are a person's, not added up per call.
            for (var frame = 0; frame < 4; frame++)
            {
                result = solver.Solve(result.Posture, [IKGoal.Position(HumanReach.Wrist(left), target)]);
            }

            // The chest's turn relative to the pelvis: forward bend, side bend and twist together stay below 90°.
            var pelvis = Kit.Rotation(body.Skeleton, result.Posture, MJointType.PelvisCentre) * body.Rotation(MJointType.PelvisCentre).Conjugate;
            var chest = Kit.Rotation(body.Skeleton, result.Posture, MJointType.T1T2Joint) * body.Rotation(MJointType.T1T2Joint).Conjugate;
            Assert.InRange(Kit.Degrees(pelvis, chest), 0, 90);

            // The shoulder moves with the clavicle, relative to the chest: up to 8 cm up and forward, 2 cm down, 3 cm back.
            var shoulderType = left ? MJointType.LeftShoulder : MJointType.RightShoulder;
            var placed = Kit.Position(body.Skeleton, result.Posture, shoulderType) - Kit.Position(body.Skeleton, result.Posture, MJointType.T1T2Joint);
            var shift = chest.Conjugate * placed - (body.Position(shoulderType) - body.Position(MJointType.T1T2Joint));
            Assert.InRange(shift.Y, -0.0201, 0.0801);
            Assert.InRange(shift.Z, -0.0301, 0.0801);
            Assert.InRange(shift.X, -1e-6, 1e-6);
            var arm = Anatomy.Arm(body, result.Posture, left);
            Assert.InRange(arm.ElbowFlexion, 0, 150.01);
            Assert.All(result.Posture.PostureData, v => Assert.True(double.IsFinite(v)));
        }
    }

    [Fact]
    public void Tolerances_decide_what_counts_as_met()
    {
        var target = RightShoulder + new Vector3D(1.0, 0, 0);
        var reach = Solver.Solve(Body.Zero, [IKGoal.Position(MJointType.RightWrist, target)], new IKOptions { UseSpine = false });
        var error = reach.Goals[0].PositionError;
        Assert.False(reach.Success);
        var lenient = Solver.Solve(Body.Zero, [IKGoal.Position(MJointType.RightWrist, target)], new IKOptions { UseSpine = false, PositionTolerance = error + 0.001 });
        Assert.True(lenient.Success);
    }
}
