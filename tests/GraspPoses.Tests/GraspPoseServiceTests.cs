using MMICSharp.Common;
using MMIServices.GraspPoses;
using MMIStandard;
using static GraspPoses.Tests.TestScene;

namespace GraspPoses.Tests;

public class GraspPoseServiceTests
{
    private static readonly MAvatarDescription Adult = Avatar();
    private static readonly MAvatarPostureValues AdultRest = Rest(Adult);
    private static readonly MSceneObject SmallBox = Box(new MVector3(0.2, 1.05, 0.3), new MVector3(0.12, 0.2, 0.1));

    [Theory]
    [InlineData(MJointType.RightWrist, "Right")]
    [InlineData(MJointType.LeftWrist, "Left")]
    [InlineData(MJointType.RightIndexTip, "Right")]
    [InlineData(MJointType.LeftThumbMid, "Left")]
    public void The_answer_has_mosims_shape_six_constraints_per_grasp(MJointType handType, string side)
    {
        var service = new GraspPoseService();
        var constraints = service.GetGraspPoses(AdultRest, handType, SmallBox, true);

        Assert.NotEmpty(constraints);
        Assert.Equal(0, constraints.Count % 6);
        string[] names = [$"{side}Wrist", $"{side}ThumbTip", $"{side}IndexTip", $"{side}MiddleTip", $"{side}RingTip", $"{side}LittleTip"];
        for (var i = 0; i < constraints.Count; i++)
        {
            var constraint = constraints[i];
            Assert.Equal(string.Empty, constraint.ParentObjectID);
            Assert.Equal(names[i % 6], constraint.ParentToConstraint.ID);
            Assert.Null(constraint.TranslationConstraint);
            Assert.Null(constraint.RotationConstraint);
            if (i % 6 != 0)
            {
                Assert.Equal(new MQuaternion(0, 0, 0, 1), constraint.ParentToConstraint.Rotation);
            }
        }
    }

    [Fact]
    public void The_answer_is_the_planners_candidates_in_order()
    {
        var service = new GraspPoseService();
        var constraints = service.GetGraspPoses(AdultRest, MJointType.RightWrist, SmallBox, true);
        var planned = new GraspPlanner(Avatar(DefaultAvatar.DefaultBodyHeight)).Plan(AdultRest, HandSide.Right, SmallBox);

        Assert.Equal(planned.Count * 6, constraints.Count);
        for (var i = 0; i < planned.Count; i++)
        {
            Assert.Equal(planned[i].WristPosition, constraints[i * 6].ParentToConstraint.Position);
            Assert.Equal(planned[i].WristRotation, constraints[i * 6].ParentToConstraint.Rotation);
            Assert.Equal(planned[i].Closure.TipPositions[MJointType.RightLittleTip], constraints[(i * 6) + 5].ParentToConstraint.Position);
        }

        // The wrist constraint really puts the fingertips where the tip constraints say.
        var wrist = constraints[0].ParentToConstraint;
        var closed = Place(Adult, AdultRest, HandSide.Right, wrist.Position, wrist.Rotation, planned[0].Closure.LocalRotations);
        for (var f = 0; f < 5; f++)
        {
            Assert.True(closed.Tip(HandSides.Fingers[f]).Subtract(constraints[f + 1].ParentToConstraint.Position).Magnitude() < 1e-6);
        }
    }

    [Fact]
    public void Both_hands_asked_separately_can_take_opposite_faces_of_a_crate()
    {
        var service = new GraspPoseService();
        var crate = Box(new MVector3(0, 0.95, 0.35), new MVector3(0.4, 0.25, 0.3));
        var lefts = Hands(service.GetGraspPoses(AdultRest, MJointType.LeftWrist, crate, true), HandSide.Left);
        var rights = Hands(service.GetGraspPoses(AdultRest, MJointType.RightWrist, crate, true), HandSide.Right);

        // The left palm on the crate's left face and the right palm on its right face, fingers the same way.
        var pairs = lefts.SelectMany(l => rights.Select(r => (Left: l, Right: r)))
            .Where(p => p.Left.PalmNormal.X > 0.999 && p.Right.PalmNormal.X < -0.999 && p.Left.FingerDirection.Dot(p.Right.FingerDirection) > 0.999)
            .ToList();
        Assert.NotEmpty(pairs);
        Assert.All(pairs, p => Assert.True(p.Left.PalmCentre.X < p.Right.PalmCentre.X));
    }

    /// <summary>The open hands of the groups of six constraints, placed by their wrist constraints.</summary>
    private static List<PlacedHand> Hands(List<MGeometryConstraint> constraints, HandSide hand) =>
        constraints.Chunk(6).Select(g => Place(Adult, AdultRest, hand, g[0].ParentToConstraint.Position, g[0].ParentToConstraint.Rotation, null)).ToList();

    [Fact]
    public void Without_repositioning_the_wrist_constraint_is_the_current_wrist()
    {
        var skeleton = Skeleton(Adult);
        skeleton.SetChannelData(AdultRest);
        var wrist = skeleton.GetGlobalJointPosition(AvatarId, MJointType.LeftWrist);
        var hand = Place(Adult, AdultRest, HandSide.Left, wrist, skeleton.GetGlobalJointRotation(AvatarId, MJointType.LeftWrist), null);
        var ball = Sphere(hand.PalmCentre.Add(hand.PalmNormal.Multiply(0.015 + 0.04)), 0.04);

        var constraints = new GraspPoseService().GetGraspPoses(AdultRest, MJointType.LeftWrist, ball, false);

        Assert.Equal(6, constraints.Count);
        Assert.True(constraints[0].ParentToConstraint.Position.Subtract(wrist).Magnitude() < 1e-9);
        Assert.Empty(new GraspPoseService().GetGraspPoses(AdultRest, MJointType.LeftWrist, Sphere(new MVector3(1, 1, 1), 0.04), false));
    }

    [Fact]
    public void Setup_gives_the_avatars_own_hand_and_dispose_forgets_it()
    {
        var service = new GraspPoseService();
        var tall = DefaultAvatar.Create(AvatarId, 2.0);
        var tallRest = Rest(tall);
        var ball = Sphere(new MVector3(0.25, 1.2, 0.35), 0.05);

        var standard = service.GetGraspPoses(tallRest, MJointType.RightWrist, ball, true);
        var standardHand = service.PlannerFor(AvatarId).Hand(HandSide.Right).HandLength;
        Assert.True(service.Setup(tall, null!).Successful);
        Assert.Equal("1", service.GetStatus()["AvatarsSetUp"]);
        var own = service.GetGraspPoses(tallRest, MJointType.RightWrist, ball, true);
        var ownHand = service.PlannerFor(AvatarId).Hand(HandSide.Right).HandLength;

        Assert.Equal(2.0 / DefaultAvatar.DefaultBodyHeight, ownHand / standardHand, 6);
        Assert.False(standard[0].ParentToConstraint.Position.Equals(own[0].ParentToConstraint.Position));
        Assert.True(service.Dispose(new Dictionary<string, string>(StringComparer.Ordinal) { ["AvatarID"] = AvatarId }).Successful);
        Assert.Equal("0", service.GetStatus()["AvatarsSetUp"]);
        Assert.Same(service.PlannerFor("someone"), service.PlannerFor(AvatarId));
    }

    [Fact]
    public void Bad_input_is_refused_with_a_reason()
    {
        var service = new GraspPoseService();
        AssertRefused(() => service.GetGraspPoses(null!, MJointType.RightWrist, SmallBox, true), "posture is null");
        var nan = new MAvatarPostureValues(AvatarId, [.. AdultRest.PostureData!]);
        nan.PostureData[30] = double.NaN;
        AssertRefused(() => service.GetGraspPoses(nan, MJointType.RightWrist, SmallBox, true), "index 30");
        AssertRefused(() => service.GetGraspPoses(new MAvatarPostureValues(AvatarId, [.. AdultRest.PostureData!.Take(257)]), MJointType.RightWrist, SmallBox, true), "257");
        AssertRefused(() => service.GetGraspPoses(AdultRest, MJointType.Undefined, SmallBox, true), "LeftWrist or RightWrist");
        AssertRefused(() => service.GetGraspPoses(AdultRest, MJointType.RightElbow, SmallBox, true), "RightElbow");
        AssertRefused(() => service.GetGraspPoses(AdultRest, (MJointType)2, SmallBox, true), "does not name a hand");
        AssertRefused(() => service.GetGraspPoses(AdultRest, MJointType.RightWrist, null!, true), "scene object is null");

        var bare = new MSceneObject("7", "Cup", new MTransform("7", new MVector3(0.2, 1, 0.3), new MQuaternion(0, 0, 0, 1)));
        AssertRefused(() => service.GetGraspPoses(AdultRest, MJointType.RightWrist, bare, true), "'Cup' (7) has no collider");
        var cone = new MSceneObject("8", "Cone", bare.Transform) { Collider = new MCollider("8", MColliderType.Cone) { ConeColliderProperties = new MConeColliderProperties(0.1, 0.2) } };
        AssertRefused(() => service.GetGraspPoses(AdultRest, MJointType.RightWrist, cone, true), "Cone collider");
        AssertRefused(() => service.GetGraspPoses(AdultRest, MJointType.RightWrist, Box(new MVector3(0.2, 1, 0.3), new MVector3(0.1, 0, 0.1)), true), "longer than zero");
        AssertRefused(() => service.GetGraspPoses(AdultRest, MJointType.RightWrist, Sphere(new MVector3(0.2, 1, 0.3), -0.1), true), "positive");
        AssertRefused(() => service.GetGraspPoses(AdultRest, MJointType.RightWrist, Box(new MVector3(double.NaN, 1, 0.3), new MVector3(0.1, 0.1, 0.1)), true), "finite");
        var noProperties = new MSceneObject("9", "Odd", bare.Transform) { Collider = new MCollider("9", MColliderType.Cylinder) };
        AssertRefused(() => service.GetGraspPoses(AdultRest, MJointType.RightWrist, noProperties, true), "without CylinderColliderProperties");
        var emptyMesh = new MSceneObject("10", "Mesh", bare.Transform) { Collider = new MCollider("10", MColliderType.Mesh) { MeshColliderProperties = new MMeshColliderProperties([], []) } };
        AssertRefused(() => service.GetGraspPoses(AdultRest, MJointType.RightWrist, emptyMesh, true), "without vertices");
        var partial = new MAvatarPostureValues(AvatarId, [.. AdultRest.PostureData!]) { PartialJointList = [MJointType.RightWrist] };
        AssertRefused(() => service.GetGraspPoses(partial, MJointType.RightWrist, SmallBox, true), "partial");

        Assert.False(service.Setup(null!, null!).Successful);
        var noHands = service.Setup(new MAvatarDescription("stub", new MAvatarPosture("stub", ISDescription.GetDefaultJointList().Take(8).ToList())), null!);
        Assert.False(noHands.Successful);
        Assert.Contains("'stub'", noHands.LogData[0], StringComparison.Ordinal);
    }

    [Fact]
    public async Task Concurrent_calls_answer_what_single_calls_answer()
    {
        var service = new GraspPoseService();
        var objects = new[]
        {
            SmallBox,
            Cylinder(new MVector3(0.2, 1.0, 0.3), 0.035, 0.24),
            Sphere(new MVector3(-0.2, 1.0, 0.3), 0.06),
            Box(new MVector3(0, 0.95, 0.35), new MVector3(0.4, 0.25, 0.3)),
        };
        var hands = new[] { MJointType.RightWrist, MJointType.LeftWrist };
        var cases = objects.SelectMany(o => hands.Select(h => (Object: o, Hand: h))).ToArray();
        var expected = cases.Select(c => service.GetGraspPoses(AdultRest, c.Hand, c.Object, true)).ToArray();

        var actual = await Task.WhenAll(cases.Select(c => Task.Run(() => service.GetGraspPoses(AdultRest, c.Hand, c.Object, true))));

        for (var i = 0; i < cases.Length; i++)
        {
            Assert.Equal(expected[i].Count, actual[i].Count);
            Assert.True(expected[i].Zip(actual[i]).All(p => p.First.Equals(p.Second)), $"case {i} differs");
        }
    }

    [Fact]
    public void Description_and_status()
    {
        var service = new GraspPoseService("grasp-1");
        Assert.Equal("graspPoseService", service.GetDescription().Name);
        Assert.Equal("grasp-1", service.GetDescription().ID);
        Assert.Equal("True", service.GetStatus()["Running"]);
        Assert.True(service.Setup(Adult, null!).Successful);
        Assert.True(service.Restart(null!).Successful);
        Assert.Equal("0", service.GetStatus()["AvatarsSetUp"]);
        Assert.Empty(service.Consume(null!));
    }

    private static void AssertRefused(Action call, string expected)
    {
        var error = Assert.ThrowsAny<ArgumentException>(call);
        Assert.Contains(expected, error.Message, StringComparison.Ordinal);
    }
}
