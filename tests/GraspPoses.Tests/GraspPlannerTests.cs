using MMIServices.GraspPoses;
using MMIStandard;
using static GraspPoses.Tests.TestScene;

namespace GraspPoses.Tests;

public class GraspPlannerTests
{
    private static readonly MAvatarDescription Adult = Avatar();
    private static readonly MAvatarPostureValues AdultRest = Rest(Adult);
    private static readonly GraspPlanner AdultPlanner = new(Adult);

    public static TheoryData<double, double, double, double, double, double> Boxes => new()
    {
        // size x, y, z (m), rotation about x, y, z (degrees)
        { 0.08, 0.08, 0.08, 0, 0, 0 },
        { 0.12, 0.20, 0.10, 0, 0, 0 },
        { 0.30, 0.08, 0.15, 0, 35, 20 },
        { 0.40, 0.25, 0.30, 0, 0, 0 },
        { 0.06, 0.25, 0.06, 15, -40, 0 },
        { 0.20, 0.04, 0.28, 0, 60, 0 },
    };

    [Theory]
    [MemberData(nameof(Boxes))]
    public void The_palm_rests_on_a_face_of_the_box_and_no_finger_enters_it(double sx, double sy, double sz, double rx, double ry, double rz)
    {
        var box = Box(new MVector3(0.22, 1.0, 0.45), new MVector3(sx, sy, sz), Euler(rx, ry, rz));
        var candidates = AdultPlanner.Plan(AdultRest, HandSide.Right, box);

        Assert.NotEmpty(candidates);
        Assert.Contains(candidates, c => c.Kind == GraspKind.Side);
        foreach (var grasp in candidates)
        {
            var open = Open(Adult, AdultRest, grasp);
            var normal = open.PalmNormal;
            var (face, faceNormal, halfSizes) = FaceAgainst(box, normal);

            // The palm faces the face it lies on, its bones 0.5 to 3 cm above the face, its centre over the face.
            Assert.True(normal.Dot(faceNormal) < -Math.Cos(2 * Math.PI / 180), $"palm normal {normal} is not against face normal {faceNormal}");
            var centre = open.PalmCentre;
            var height = centre.Subtract(face).Dot(faceNormal);
            Assert.InRange(height, 0.005, 0.03);
            var (u, v) = InFace(box, faceNormal, centre.Subtract(face));
            Assert.True(Math.Abs(u) <= halfSizes.U + 1e-9 && Math.Abs(v) <= halfSizes.V + 1e-9, $"palm centre ({u:0.000}, {v:0.000}) m is off the face ±({halfSizes.U:0.000}, {halfSizes.V:0.000})");

            AssertNothingInside(box, Closed(Adult, AdultRest, grasp));
        }
    }

    [Theory]
    [MemberData(nameof(Boxes))]
    public void The_fingertips_of_the_best_grasps_close_on_the_box(double sx, double sy, double sz, double rx, double ry, double rz)
    {
        var box = Box(new MVector3(0.22, 1.0, 0.45), new MVector3(sx, sy, sz), Euler(rx, ry, rz));
        foreach (var grasp in AdultPlanner.Plan(AdultRest, HandSide.Right, box).Take(3))
        {
            var near = Closed(Adult, AdultRest, grasp).Tips.Count(tip => Distance(box, tip) < 0.02);
            Assert.True(near >= 4, $"only {near} of 5 fingertips are within 2 cm of the box");
        }
    }

    public static TheoryData<double, double, double, double> Cylinders => new()
    {
        // radius, height (m), tilt about x and z (degrees)
        { 0.035, 0.24, 0, 0 },
        { 0.02, 0.5, 0, 0 },
        { 0.05, 0.12, 0, 0 },
        { 0.03, 0.6, 0, 90 },
        { 0.04, 0.3, 30, 20 },
    };

    [Theory]
    [MemberData(nameof(Cylinders))]
    public void The_palm_rests_on_the_cylinder_and_the_fingers_wrap_it(double radius, double height, double rx, double rz)
    {
        var cylinder = Cylinder(new MVector3(0.2, 1.0, 0.4), radius, height, Euler(rx, 0, rz));
        var axis = cylinder.Transform.Rotation.Multiply(new MVector3(0, 1, 0));
        var candidates = AdultPlanner.Plan(AdultRest, HandSide.Right, cylinder);

        Assert.Contains(candidates, c => c.Kind == GraspKind.Side);
        foreach (var grasp in candidates)
        {
            var open = Open(Adult, AdultRest, grasp);
            var normal = open.PalmNormal;
            var offset = open.PalmCentre.Subtract(cylinder.Transform.Position);
            var along = offset.Dot(axis);
            if (Math.Abs(normal.Dot(axis)) > 0.99)
            {
                // On an end face: palm against it, 0.5 to 3 cm above it, centre over it.
                Assert.True(normal.Dot(axis) * Math.Sign(along) < -0.999);
                Assert.InRange(Math.Abs(along) - (height / 2), 0.005, 0.03);
                Assert.True(offset.Subtract(axis.Multiply(along)).Magnitude() <= radius);
            }
            else
            {
                // On the curved side: palm toward the axis, 0.5 to 3 cm outside the surface, within its length.
                var radial = offset.Subtract(axis.Multiply(along));
                Assert.True(normal.Dot(radial.Normalize()) < -Math.Cos(3 * Math.PI / 180), $"palm normal {normal} does not face the axis");
                Assert.InRange(radial.Magnitude() - radius, 0.005, 0.03);
                Assert.True(Math.Abs(along) <= height / 2);
            }

            AssertNothingInside(cylinder, Closed(Adult, AdultRest, grasp));
        }

        var best = Closed(Adult, AdultRest, candidates[0]).Tips.Count(tip => Distance(cylinder, tip) < 0.02);
        Assert.True(best >= 4, $"only {best} of 5 fingertips of the best grasp are within 2 cm of the cylinder");
    }

    [Fact]
    public void A_bottle_is_held_from_the_side_with_the_thumb_up_and_a_flat_box_from_the_top()
    {
        var bottle = Cylinder(new MVector3(0.2, 1.0, 0.4), 0.035, 0.24);
        var best = AdultPlanner.Plan(AdultRest, HandSide.Right, bottle)[0];
        Assert.Equal(GraspKind.Side, best.Kind);
        var open = Open(Adult, AdultRest, best);
        var thumbSide = open.Joint(Finger.Index, 0).Subtract(open.Joint(Finger.Little, 0)).Normalize();
        Assert.True(thumbSide.Y > 0.9, $"thumb side {thumbSide} does not point up");

        var tray = Box(new MVector3(0.2, 0.95, 0.4), new MVector3(0.12, 0.03, 0.1));
        Assert.Equal(GraspKind.Top, AdultPlanner.Plan(AdultRest, HandSide.Right, tray)[0].Kind);
    }

    [Theory]
    [InlineData(0.2, 1.05, 0.3, HandSide.Right)]
    [InlineData(-0.2, 1.05, 0.3, HandSide.Left)]
    [InlineData(0.3, 1.2, 0.25, HandSide.Right)]
    [InlineData(0.0, 1.05, 0.3, HandSide.Left)]
    public void The_best_grasp_comes_from_the_avatars_side_within_reach(double x, double y, double z, HandSide hand)
    {
        var box = Box(new MVector3(x, y, z), new MVector3(0.12, 0.2, 0.1));
        var best = AdultPlanner.Plan(AdultRest, hand, box)[0];
        var skeleton = Skeleton(Adult);
        skeleton.SetChannelData(AdultRest);
        var shoulder = skeleton.GetGlobalJointPosition(AvatarId, HandSides.Shoulder(hand));
        var arm = ArmLength(Adult, hand);

        var open = Open(Adult, AdultRest, best);
        var (face, faceNormal, _) = FaceAgainst(box, open.PalmNormal);
        Assert.True(faceNormal.Dot(shoulder.Subtract(face)) >= 0, "the palm lies on a face turned away from the shoulder");
        var away = box.Transform.Position.Subtract(shoulder);
        var fingers = open.FingerDirection;
        Assert.True((fingers.X * away.X) + (fingers.Z * away.Z) >= -1e-9, "the fingers point back toward the avatar");
        Assert.True(best.WristPosition.Subtract(shoulder).Magnitude() <= arm, "the wrist target is out of reach");
    }

    [Fact]
    public void Candidates_are_ordered_and_include_side_and_top_grasps()
    {
        var box = Box(new MVector3(0.22, 1.0, 0.45), new MVector3(0.12, 0.2, 0.1));
        var candidates = AdultPlanner.Plan(AdultRest, HandSide.Right, box);
        Assert.Contains(candidates, c => c.Kind == GraspKind.Top);
        Assert.Contains(candidates, c => c.Kind == GraspKind.Side);
        Assert.Equal(candidates.OrderByDescending(c => c.Suitability).Select(c => c.Suitability), candidates.Select(c => c.Suitability));
        // No face that faces down is offered: the box stands on it.
        Assert.All(candidates, c => Assert.True(Open(Adult, AdultRest, c).PalmNormal.Y < 0.71));
    }

    [Theory]
    [InlineData(0.40, 0.25, 0.30, 0.0)]
    [InlineData(0.30, 0.20, 0.25, 25.0)]
    [InlineData(0.50, 0.30, 0.12, 0.0)]
    public void Both_hands_hold_a_box_on_opposite_faces(double sx, double sy, double sz, double yaw)
    {
        var box = Box(new MVector3(0, 0.95, 0.45), new MVector3(sx, sy, sz), Euler(0, yaw, 0));
        var pairs = AdultPlanner.PlanTwoHanded(AdultRest, box);

        Assert.NotEmpty(pairs);
        var pair = pairs[0];
        Assert.Equal(HandSide.Left, pair.Left.Hand);
        Assert.Equal(HandSide.Right, pair.Right.Hand);
        var left = Open(Adult, AdultRest, pair.Left);
        var right = Open(Adult, AdultRest, pair.Right);
        Assert.True(left.PalmNormal.Dot(right.PalmNormal) < -0.999, "the palms do not face each other");
        Assert.True(left.PalmCentre.X < right.PalmCentre.X, "the left hand is not on the avatar's left");
        foreach (var (hand, grasp) in new[] { (left, pair.Left), (right, pair.Right) })
        {
            var (face, faceNormal, _) = FaceAgainst(box, hand.PalmNormal);
            Assert.InRange(hand.PalmCentre.Subtract(face).Dot(faceNormal), 0.005, 0.03);
            AssertNothingInside(box, Closed(Adult, AdultRest, grasp));
        }
    }

    [Theory]
    [InlineData(1.5)]
    [InlineData(2.0)]
    public void Spheres_and_capsules_get_palms_on_their_surface(double height)
    {
        var avatar = Avatar(height);
        var rest = Rest(avatar);
        var planner = new GraspPlanner(avatar);
        var shoulderHeight = 0.81 * height;
        foreach (var shape in new[] { Sphere(new MVector3(0.2, shoulderHeight - 0.35, 0.35), 0.06), Capsule(new MVector3(0.2, shoulderHeight - 0.35, 0.35), 0.03, 0.3) })
        {
            var candidates = planner.Plan(rest, HandSide.Right, shape);
            Assert.NotEmpty(candidates);
            foreach (var grasp in candidates)
            {
                var open = Open(avatar, rest, grasp);
                var centre = open.PalmCentre;
                var gap = Distance(shape, centre);
                Assert.InRange(gap, 0.005, 0.03);

                // The palm faces the surface: a step along the palm normal comes closer to it.
                Assert.True(Distance(shape, centre.Add(open.PalmNormal.Multiply(0.005))) < gap - 0.004);
                AssertNothingInside(shape, Closed(avatar, rest, grasp));
            }
        }
    }

    [Fact]
    public void A_mesh_collider_is_grasped_by_its_bounds()
    {
        var corners = new List<MVector3>();
        foreach (var x in new[] { -0.05, 0.05 })
        {
            foreach (var y in new[] { -0.1, 0.1 })
            {
                foreach (var z in new[] { -0.04, 0.04 })
                {
                    corners.Add(new MVector3(x + 0.01, y, z));
                }
            }
        }

        var mesh = new MSceneObject("mesh", "Mesh", new MTransform("mesh", new MVector3(0.2, 1.0, 0.4), Euler(0, 20, 0)))
        {
            Collider = new MCollider("mesh", MColliderType.Mesh) { MeshColliderProperties = new MMeshColliderProperties(corners, [0, 1, 2]) },
        };
        var equivalent = Box(mesh.Transform.Position.Add(mesh.Transform.Rotation.Multiply(new MVector3(0.01, 0, 0))), new MVector3(0.1, 0.2, 0.08), mesh.Transform.Rotation);

        var fromMesh = AdultPlanner.Plan(AdultRest, HandSide.Right, mesh);
        var fromBox = AdultPlanner.Plan(AdultRest, HandSide.Right, equivalent);
        Assert.Equal(fromBox.Count, fromMesh.Count);
        for (var i = 0; i < fromBox.Count; i++)
        {
            Assert.True(fromBox[i].WristPosition.Subtract(fromMesh[i].WristPosition).Magnitude() < 1e-9);
        }
    }

    [Fact]
    public void Without_repositioning_the_wrist_stays_and_only_the_fingers_close()
    {
        var skeleton = Skeleton(Adult);
        skeleton.SetChannelData(AdultRest);
        var wrist = skeleton.GetGlobalJointPosition(AvatarId, MJointType.RightWrist);
        var rotation = skeleton.GetGlobalJointRotation(AvatarId, MJointType.RightWrist);
        var hanging = Place(Adult, AdultRest, HandSide.Right, wrist, rotation, null);

        // A box held against the hanging palm: its face 1.5 cm in front of the palm's bones.
        var normal = hanging.PalmNormal;
        var boxCentre = hanging.PalmCentre.Add(normal.Multiply(0.015 + 0.05));
        var box = Box(boxCentre, new MVector3(0.1, 0.1, 0.1), MQuaternionExtensions.FromToRotation(new MVector3(1, 0, 0), normal));

        var inPlace = AdultPlanner.Plan(AdultRest, HandSide.Right, box, repositionHand: false);
        var grasp = Assert.Single(inPlace);
        Assert.Equal(GraspKind.Current, grasp.Kind);
        Assert.True(grasp.WristPosition.Subtract(wrist).Magnitude() < 1e-9);
        Assert.True(MQuaternionExtensions.Angle(grasp.WristRotation, rotation.Normalized()) < 1e-6);
        var closed = Closed(Adult, AdultRest, grasp);
        AssertNothingInside(box, closed);
        Assert.True(closed.Tips.Count(t => Distance(box, t) < 0.02) >= 4);

        var far = Box(new MVector3(0.3, 1.2, 0.8), new MVector3(0.1, 0.1, 0.1));
        Assert.Empty(AdultPlanner.Plan(AdultRest, HandSide.Right, far, repositionHand: false));
        Assert.NotEmpty(AdultPlanner.Plan(AdultRest, HandSide.Right, far, repositionHand: true));
    }

    [Theory]
    [InlineData(0.01)]
    [InlineData(2.0)]
    public void Tiny_and_huge_boxes_give_finite_grasps_without_penetration(double side)
    {
        var box = Box(new MVector3(0.25, 1.0 + (side / 2), 0.45 + (side / 2)), new MVector3(side, side, side));
        var candidates = AdultPlanner.Plan(AdultRest, HandSide.Right, box);
        Assert.NotEmpty(candidates);
        foreach (var grasp in candidates)
        {
            Assert.All(grasp.ToConstraints(), c => Assert.True(double.IsFinite(c.ParentToConstraint.Position.X + c.ParentToConstraint.Position.Y + c.ParentToConstraint.Position.Z)));
            AssertNothingInside(box, Closed(Adult, AdultRest, grasp));
        }
    }

    [Fact]
    public void An_object_at_the_shoulder_gives_finite_grasps()
    {
        var skeleton = Skeleton(Adult);
        skeleton.SetChannelData(AdultRest);
        var shoulder = skeleton.GetGlobalJointPosition(AvatarId, MJointType.RightShoulder);
        foreach (var shape in new[] { Sphere(shoulder, 0.05), Cylinder(shoulder, 0.03, 0.2) })
        {
            foreach (var grasp in AdultPlanner.Plan(AdultRest, HandSide.Right, shape))
            {
                Assert.True(double.IsFinite(grasp.Suitability));
                Assert.True(double.IsFinite(grasp.WristRotation.W) && double.IsFinite(grasp.WristPosition.X));
            }
        }
    }

    /// <summary>The box face whose outward normal is most nearly opposite the palm normal: its centre, normal, and half
    /// sizes along its two in-plane axes.</summary>
    private static (MVector3 Centre, MVector3 Normal, (double U, double V) Half) FaceAgainst(MSceneObject box, MVector3 palmNormal)
    {
        var rotation = box.Transform.Rotation;
        var size = box.Collider!.BoxColliderProperties!.Size;
        var axes = new[] { new MVector3(1, 0, 0), new MVector3(0, 1, 0), new MVector3(0, 0, 1) };
        var halves = new[] { size.X / 2, size.Y / 2, size.Z / 2 };
        var best = (Axis: 0, Sign: 1.0, Dot: double.MaxValue);
        for (var a = 0; a < 3; a++)
        {
            foreach (var sign in new[] { 1.0, -1.0 })
            {
                var dot = rotation.Multiply(axes[a]).Multiply(sign).Dot(palmNormal);
                if (dot < best.Dot)
                {
                    best = (a, sign, dot);
                }
            }
        }

        var normal = rotation.Multiply(axes[best.Axis]).Multiply(best.Sign);
        var others = Enumerable.Range(0, 3).Where(a => a != best.Axis).ToArray();
        return (box.Transform.Position.Add(normal.Multiply(halves[best.Axis])), normal, (halves[others[0]], halves[others[1]]));
    }

    /// <summary>Coordinates of an offset along the two in-plane axes of the face with the given normal (same order as
    /// <see cref="FaceAgainst"/>).</summary>
    private static (double U, double V) InFace(MSceneObject box, MVector3 faceNormal, MVector3 offset)
    {
        var rotation = box.Transform.Rotation;
        var axes = new[] { new MVector3(1, 0, 0), new MVector3(0, 1, 0), new MVector3(0, 0, 1) }.Select(a => rotation.Multiply(a)).ToArray();
        var faceAxis = Enumerable.Range(0, 3).OrderByDescending(a => Math.Abs(axes[a].Dot(faceNormal))).First();
        var others = Enumerable.Range(0, 3).Where(a => a != faceAxis).ToArray();
        return (offset.Dot(axes[others[0]]), offset.Dot(axes[others[1]]));
    }

    private static void AssertNothingInside(MSceneObject sceneObject, PlacedHand hand)
    {
        foreach (var (joint, position) in hand.Joints)
        {
            Assert.True(Distance(sceneObject, position) >= 0, $"{joint} is {-Distance(sceneObject, position):0.0000} m inside the object");
        }

        // Along the bones too, not only at the joints.
        foreach (var finger in HandSides.Fingers)
        {
            for (var bone = 0; bone < 3; bone++)
            {
                for (var t = 0.1; t < 1; t += 0.1)
                {
                    var point = hand.Joint(finger, bone).Multiply(1 - t).Add(hand.Joint(finger, bone + 1).Multiply(t));
                    Assert.True(Distance(sceneObject, point) >= 0, $"the {finger} finger's bone {bone} enters the object");
                }
            }
        }
    }

    private static double ArmLength(MAvatarDescription avatar, HandSide hand)
    {
        var skeleton = Skeleton(avatar);
        return skeleton.GetGlobalJointPosition(AvatarId, HandSides.Shoulder(hand)).Subtract(skeleton.GetGlobalJointPosition(AvatarId, HandSides.Wrist(hand))).Magnitude();
    }
}
