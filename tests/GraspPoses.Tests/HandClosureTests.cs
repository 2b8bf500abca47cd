using MMICSharp.Common;
using MMIServices.GraspPoses;
using MMIStandard;
using static GraspPoses.Tests.TestScene;

namespace GraspPoses.Tests;

public class HandClosureTests
{
    private static readonly MAvatarDescription Adult = Avatar();
    private static readonly MAvatarPostureValues AdultRest = Rest(Adult);

    /// <summary>The hanging hand of the rest posture, open.</summary>
    private static PlacedHand Hanging(HandSide hand)
    {
        var skeleton = Skeleton(Adult);
        skeleton.SetChannelData(AdultRest);
        var wrist = HandSides.Wrist(hand);
        return Place(Adult, AdultRest, hand, skeleton.GetGlobalJointPosition(AvatarId, wrist), skeleton.GetGlobalJointRotation(AvatarId, wrist), null);
    }

    /// <summary>Objects in front of the hanging palm, clear of the open hand: boxes turned about the palm normal,
    /// cylinders across the palm, spheres, at 1 to 5 cm from the palm's bones.</summary>
    public static TheoryData<HandSide, int> Cases()
    {
        var data = new TheoryData<HandSide, int>();
        for (var i = 0; i < 12; i++)
        {
            data.Add(HandSide.Right, i);
            data.Add(HandSide.Left, i);
        }

        return data;
    }

    private static MSceneObject ObjectInFrontOf(PlacedHand hand, int seed)
    {
        var random = new Random(seed);
        var normal = hand.PalmNormal;
        var fingers = hand.FingerDirection;
        var gap = 0.01 + (0.04 * random.NextDouble());
        var along = (random.NextDouble() - 0.3) * 0.12;
        var spin = random.NextDouble() * 180;
        var facing = MQuaternionExtensions.AngleAxis(spin, normal).Multiply(Align(normal, fingers));
        switch (seed % 3)
        {
            case 0:
                {
                    var size = new MVector3(0.03 + (0.15 * random.NextDouble()), 0.03 + (0.15 * random.NextDouble()), 0.02 + (0.1 * random.NextDouble()));
                    var centre = hand.PalmCentre.Add(fingers.Multiply(along)).Add(normal.Multiply(gap + (size.Z / 2)));
                    return Box(centre, size, facing);
                }

            case 1:
                {
                    var radius = 0.015 + (0.05 * random.NextDouble());
                    var centre = hand.PalmCentre.Add(fingers.Multiply(along)).Add(normal.Multiply(gap + radius));
                    return Cylinder(centre, radius, 0.3, MQuaternionExtensions.AngleAxis(spin, normal).Multiply(MQuaternionExtensions.FromToRotation(new MVector3(0, 1, 0), Perpendicular(normal))));
                }

            default:
                {
                    var radius = 0.02 + (0.06 * random.NextDouble());
                    return Sphere(hand.PalmCentre.Add(fingers.Multiply(along)).Add(normal.Multiply(gap + radius)), radius);
                }
        }
    }

    [Theory]
    [MemberData(nameof(Cases))]
    public void Closing_around_an_object_leaves_every_fingertip_and_bone_outside_it(HandSide hand, int seed)
    {
        var open = Hanging(hand);
        var sceneObject = ObjectInFrontOf(open, seed);
        foreach (var position in open.Joints.Values)
        {
            Assert.True(Distance(sceneObject, position) > 0, "test set-up: the open hand must be clear of the object");
        }

        var result = HandClosure.Close(Adult, AdultRest, hand, sceneObject);

        Assert.Empty(result.FingersStartingInside);
        Assert.Equal(15, result.LocalRotations.Count);
        var closed = Place(Adult, AdultRest, hand, open.Wrist, Wrist(hand), result.LocalRotations);
        foreach (var finger in HandSides.Fingers)
        {
            Assert.True(Distance(sceneObject, closed.Tip(finger)) >= 0, $"the {finger} tip is inside the object");
            for (var bone = 0; bone < 3; bone++)
            {
                for (var t = 0.0; t <= 1; t += 0.05)
                {
                    var point = closed.Joint(finger, bone).Multiply(1 - t).Add(closed.Joint(finger, bone + 1).Multiply(t));
                    Assert.True(Distance(sceneObject, point) >= 0, $"bone {bone} of the {finger} enters the object");
                }
            }
        }

        // The fingers that touch really end at the surface.
        Assert.NotEmpty(result.TouchingFingers);
        Assert.True(closed.Tips.Count(tip => Distance(sceneObject, tip) < 0.02) >= result.TouchingFingers.Count - 2);
    }

    [Fact]
    public void ApplyTo_gives_a_posture_whose_fingertips_are_where_the_closure_says()
    {
        var open = Hanging(HandSide.Right);
        var sceneObject = ObjectInFrontOf(open, 3);
        var result = HandClosure.Close(Adult, AdultRest, HandSide.Right, sceneObject);

        var skeleton = Skeleton(Adult);
        var closedPosture = result.ApplyTo(skeleton, AdultRest);
        var check = Skeleton(Adult);
        check.SetChannelData(closedPosture);
        foreach (var (tip, position) in result.TipPositions)
        {
            Assert.True(check.GetGlobalJointPosition(AvatarId, tip).Subtract(position).Magnitude() < 1e-6, $"{tip} differs");
        }

        // Only finger rotations changed.
        var fingerJoints = HandSides.FingerJoints(HandSide.Right).ToHashSet();
        foreach (var joint in Enum.GetValues<MJointType>().Where(j => j != MJointType.Undefined && !fingerJoints.Contains(j) && j != MJointType.MidEye))
        {
            var before = Skeleton(Adult);
            before.SetChannelData(AdultRest);
            Assert.Equal(before.GetLocalJointRotation(AvatarId, joint), check.GetLocalJointRotation(AvatarId, joint));
        }
    }

    [Fact]
    public void A_hand_far_from_the_object_closes_fully_and_touches_nothing()
    {
        var far = Box(new MVector3(2, 2, 2), new MVector3(0.1, 0.1, 0.1));
        var result = HandClosure.Close(Adult, AdultRest, HandSide.Left, far);
        Assert.Empty(result.TouchingFingers);
        var open = Hanging(HandSide.Left);
        var closed = Place(Adult, AdultRest, HandSide.Left, open.Wrist, Wrist(HandSide.Left), result.LocalRotations);

        // Every fingertip curls to the palm side of the hand and back toward the wrist.
        foreach (var finger in HandSides.Fingers)
        {
            Assert.True(closed.Tip(finger).Subtract(open.Wrist).Dot(open.PalmNormal) > 0.01, $"the {finger} does not curl toward the palm");
            Assert.True(closed.Tip(finger).Subtract(open.Wrist).Dot(open.FingerDirection) < open.Tip(finger).Subtract(open.Wrist).Dot(open.FingerDirection) - 0.03);
        }
    }

    [Fact]
    public void A_finger_placed_inside_the_object_stays_open()
    {
        var open = Hanging(HandSide.Right);
        var aroundIndexTip = Sphere(open.Tip(Finger.Index), 0.012);
        var result = HandClosure.Close(Adult, AdultRest, HandSide.Right, aroundIndexTip);
        Assert.Contains(Finger.Index, result.FingersStartingInside);
        foreach (var joint in HandSides.Chain(HandSide.Right, Finger.Index).Take(3))
        {
            Assert.True(MQuaternionExtensions.Angle(MQuaternionExtensions.Identity(), result.LocalRotations[joint]) < 1e-9);
        }
    }

    [Fact]
    public void The_wrist_pose_overload_matches_the_posture_overload()
    {
        var open = Hanging(HandSide.Right);
        var sceneObject = ObjectInFrontOf(open, 4);
        var fromPosture = HandClosure.Close(Adult, AdultRest, HandSide.Right, sceneObject);
        var model = HandModel.Create(Adult, HandSide.Right);
        var fromWrist = HandClosure.Close(model, new MTransform("wrist", open.Wrist, Wrist(HandSide.Right)), sceneObject);
        foreach (var (joint, rotation) in fromPosture.LocalRotations)
        {
            Assert.True(MQuaternionExtensions.Angle(rotation, fromWrist.LocalRotations[joint]) < 1e-6, $"{joint} differs");
        }
    }

    [Fact]
    public void Bad_input_is_refused()
    {
        var box = Box(new MVector3(0.3, 0.8, 0.1), new MVector3(0.1, 0.1, 0.1));
        var model = HandModel.Create(Adult, HandSide.Right);
        Assert.Throws<ArgumentException>(() => HandClosure.Close(null!, AdultRest, HandSide.Right, box));
        Assert.Throws<ArgumentException>(() => HandClosure.Close(Adult, null!, HandSide.Right, box));
        Assert.Throws<ArgumentException>(() => HandClosure.Close(Adult, AdultRest, HandSide.Right, null!));
        Assert.Throws<ArgumentException>(() => HandClosure.Close(model, new MTransform("w", new MVector3(double.NaN, 0, 0), new MQuaternion(0, 0, 0, 1)), box));
        Assert.Throws<ArgumentException>(() => HandClosure.Close(model, new MTransform("w", new MVector3(0, 0, 0), new MQuaternion(0, 0, 0, 0)), box));
        Assert.Throws<ArgumentException>(() => HandClosure.Close(null!, new MTransform("w", new MVector3(0, 0, 0), new MQuaternion(0, 0, 0, 1)), box));
        var noHands = new MAvatarDescription("stub", new MAvatarPosture("stub", ISDescription.GetDefaultJointList().Take(8).ToList()));
        var error = Assert.Throws<ArgumentException>(() => HandModel.Create(noHands, HandSide.Left));
        Assert.Contains("LeftWrist", error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void In_the_t_pose_the_palms_face_down_with_the_thumbs_forward()
    {
        var skeleton = Skeleton(Adult);
        foreach (var hand in new[] { HandSide.Left, HandSide.Right })
        {
            var model = HandModel.Create(Adult, hand);
            var rotation = MMICSharp.Common.Numerics.QuaternionD.From(skeleton.GetGlobalJointRotation(AvatarId, HandSides.Wrist(hand))).Normalized();
            var palm = rotation * model.PalmNormal;
            var thumb = rotation * model.ThumbSide;
            var fingers = rotation * model.FingerDirection;
            Assert.True(palm.Y < -0.999, $"{hand} palm {palm}");
            Assert.True(thumb.Z > 0.999, $"{hand} thumb side {thumb}");
            Assert.True(fingers.X * (hand == HandSide.Right ? 1 : -1) > 0.999, $"{hand} fingers {fingers}");

            // A wrist turned by WristRotationFor points fingers and palm where asked.
            var wanted = model.WristRotationFor(new(0, 0, 1), new(1, 0, 0));
            Assert.True((wanted * model.FingerDirection).Z > 0.999999);
            Assert.True((wanted * model.PalmNormal).X > 0.999999);
        }
    }

    private static MQuaternion Wrist(HandSide hand)
    {
        var skeleton = Skeleton(Adult);
        skeleton.SetChannelData(AdultRest);
        return skeleton.GetGlobalJointRotation(AvatarId, HandSides.Wrist(hand));
    }

    /// <summary>A rotation taking the object's +Z to <paramref name="normal"/> and +X toward <paramref name="fingers"/>.</summary>
    private static MQuaternion Align(MVector3 normal, MVector3 fingers)
    {
        var first = MQuaternionExtensions.FromToRotation(new MVector3(0, 0, 1), normal);
        var x = first.Multiply(new MVector3(1, 0, 0));
        var wantedX = fingers.Subtract(normal.Multiply(fingers.Dot(normal))).Normalize();
        var angle = Math.Atan2(x.Cross(wantedX).Dot(normal), x.Dot(wantedX)) * 180 / Math.PI;
        return MQuaternionExtensions.AngleAxis(angle, normal).Multiply(first);
    }

    private static MVector3 Perpendicular(MVector3 v)
    {
        var helper = Math.Abs(v.X) < 0.9 ? new MVector3(1, 0, 0) : new MVector3(0, 0, 1);
        return v.Cross(helper).Normalize();
    }
}
