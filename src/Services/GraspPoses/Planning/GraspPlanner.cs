using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;

namespace MMIServices.GraspPoses;

/// <summary>
/// Finds the ways an avatar's hand can grasp a scene object and orders them by how well they suit the avatar's current
/// posture. Works for any object with a box, cylinder, sphere, capsule or mesh collider (meshes by their bounds).
/// Thread-safe: a planner holds only immutable data, so one instance serves concurrent calls.
/// </summary>
/// <remarks>
/// <para><b>Candidates.</b> The palm is laid on the object with its surface touching it and its normal against the
/// surface normal, the fingers along the surface; then the fingers close (<see cref="HandClosure"/>). Surfaces facing
/// down (normal more than 45° below horizontal) are left out, as the object usually rests on them.</para>
/// <list type="bullet">
/// <item><description>Box (and mesh bounds): every other face, fingers along each of its four edge directions. When the
/// face is no longer along the fingers than palm plus fingers, the knuckles are placed just past the far edge so the
/// fingers wrap over it (a power grasp); on longer faces the palm lies flat at the face's centre.</description></item>
/// <item><description>Cylinder: the palm on the curved side in 12 directions around the axis (the first one facing the
/// shoulder), fingers around the circumference either way, at the middle of a short cylinder and at the height nearest
/// the hand along a long one (over two hand lengths); and on each
/// end face in 8 finger directions, wrapping over the rim when the end is small enough.</description></item>
/// <item><description>Sphere: 8 directions around it at the height of its centre (the first facing the shoulder) and
/// the top, 4 finger directions each.</description></item>
/// <item><description>Capsule: its cylindrical part like a cylinder, and its end caps like the top of a sphere.</description></item>
/// </list>
/// <para><b>Order.</b> Each candidate scores <c>1.0·approach + 0.5·facing + 0.6·fingers away + 0.3·thumb up +
/// 0.5·alignment − 0.8·distance − 0.2·turn − 2.0·overreach + 0.3·touching</c>, where approach is 1 when the straight
/// line from the hand's shoulder to the wrist target does not pass through the object (the hand need not reach around
/// it), facing the cosine between the surface normal and the direction to the shoulder (the palm comes from the
/// avatar's side), alignment the elongation of the object (1 − second-longest / longest extent) times the cosine
/// between the thumb side and the object's longest extent (a power grasp holds a bottle or a handle across its length), fingers away the cosine between the fingers and the horizontal direction from the shoulder to the
/// contact (the fingers continue the forearm rather than point back at the avatar), thumb up the upward component of the thumb side for side grasps, distance how far the wrist must
/// move and overreach how far the wrist target lies beyond the arm's length (both in arm lengths), turn the wrist's
/// rotation in half turns, and touching the fraction of fingers that touch the object. Candidates whose palm would be
/// pressed into the object or whose fingers would start inside it are left out.</para>
/// <para><b>repositionHand = false</b> keeps the wrist where the posture has it and only closes the fingers: one
/// candidate of kind <see cref="GraspKind.Current"/>, or none when no finger can touch the object from there.</para>
/// </remarks>
public sealed class GraspPlanner
{
    // Weights of the suitability terms (see the remarks).
    private const double ApproachWeight = 1.0;
    private const double FacingWeight = 0.5;
    private const double FingersAwayWeight = 0.6;
    private const double ThumbUpWeight = 0.3;
    private const double AlignmentWeight = 0.5;
    private const double DistanceWeight = 0.8;
    private const double TurnWeight = 0.2;
    private const double OverreachWeight = 2.0;
    private const double TouchingWeight = 0.3;

    // Surfaces whose outward normal has a vertical component below −cos 45° face down; above +cos 45° they are tops.
    private const double VerticalCosine = 0.7071;

    // A palm pressed deeper than this into the object disqualifies a candidate (metres).
    private const double PalmTolerance = 0.002;

    private static readonly Vector3D Up = Vector3D.UnitY;

    private readonly MAvatarDescription _avatar;
    private readonly HandModel _left;
    private readonly HandModel _right;
    private readonly double _leftArm;
    private readonly double _rightArm;

    /// <summary>Creates a planner for one avatar.</summary>
    /// <param name="avatar">The avatar's description (e.g. <see cref="DefaultAvatar.Create"/>); it is copied.</param>
    /// <exception cref="ArgumentException">The description is null or malformed, or lacks the intermediate skeleton's hands.</exception>
    public GraspPlanner(MAvatarDescription avatar)
    {
        if (avatar == null)
        {
            throw new ArgumentException("The avatar description is null.", nameof(avatar));
        }

        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        _avatar = skeleton.GetAvatarDescription(avatar.AvatarID);
        _left = HandModel.Create(_avatar, HandSide.Left);
        _right = HandModel.Create(_avatar, HandSide.Right);
        _leftArm = Vector3D.Distance(Vector3D.From(skeleton.GetGlobalJointPosition(avatar.AvatarID, MJointType.LeftShoulder)), Vector3D.From(skeleton.GetGlobalJointPosition(avatar.AvatarID, MJointType.LeftWrist)));
        _rightArm = Vector3D.Distance(Vector3D.From(skeleton.GetGlobalJointPosition(avatar.AvatarID, MJointType.RightShoulder)), Vector3D.From(skeleton.GetGlobalJointPosition(avatar.AvatarID, MJointType.RightWrist)));
    }

    /// <summary>The model of one of the avatar's hands.</summary>
    /// <param name="hand">Which hand.</param>
    /// <returns>The hand model.</returns>
    public HandModel Hand(HandSide hand) => hand == HandSide.Left ? _left : _right;

    /// <summary>The grasps of one hand, best first (see the remarks).</summary>
    /// <param name="posture">The avatar's current posture (full PostureData in the layout of the description).</param>
    /// <param name="hand">Which hand.</param>
    /// <param name="sceneObject">The object to grasp; it needs a collider.</param>
    /// <param name="repositionHand">True (the default): move the hand to grasps on the object. False: keep the wrist
    /// where it is and only close the fingers.</param>
    /// <returns>A new list, best first; empty when nothing can be grasped.</returns>
    /// <exception cref="ArgumentException">Bad posture values, a posture of another length than the description, or an
    /// object without a supported collider; the message says which.</exception>
    public IReadOnlyList<GraspCandidate> Plan(MAvatarPostureValues posture, HandSide hand, MSceneObject sceneObject, bool repositionHand = true)
    {
        var model = Hand(hand);
        var shape = GraspShape.FromSceneObject(sceneObject);
        var state = PostureState.Read(_avatar, posture, hand, model);
        return repositionHand ? Reposition(model, shape, state) : InPlace(model, shape, state);
    }

    /// <summary>Grasps with both hands on opposite sides of the object and the fingers of both pointing the same way,
    /// best first. Each pair scores the sum of its two hands' suitability, plus 0.5 when the left hand is on the
    /// avatar's left of the right hand.</summary>
    /// <param name="posture">The avatar's current posture.</param>
    /// <param name="sceneObject">The object to grasp; it needs a collider.</param>
    /// <returns>A new list, best first; empty when the object has no opposite surfaces to hold.</returns>
    /// <exception cref="ArgumentException">As for <see cref="Plan"/>.</exception>
    public IReadOnlyList<TwoHandedGrasp> PlanTwoHanded(MAvatarPostureValues posture, MSceneObject sceneObject)
    {
        var shape = GraspShape.FromSceneObject(sceneObject);
        var leftState = PostureState.Read(_avatar, posture, HandSide.Left, _left);
        var rightState = PostureState.Read(_avatar, posture, HandSide.Right, _right);
        var lefts = Reposition(_left, shape, leftState);
        var rights = Reposition(_right, shape, rightState);
        var leftOfRight = leftState.Shoulder - rightState.Shoulder;

        var pairs = new List<TwoHandedGrasp>();
        foreach (var left in lefts)
        {
            foreach (var right in rights)
            {
                var opposite = Vector3D.Dot(Vector3D.From(left.ContactNormal), Vector3D.From(right.ContactNormal)) < -0.95;
                var parallel = Vector3D.Dot(Vector3D.From(left.FingerDirection), Vector3D.From(right.FingerDirection)) > 0.95;
                if (opposite && parallel)
                {
                    var sides = Vector3D.Dot(Vector3D.From(left.ContactPoint) - Vector3D.From(right.ContactPoint), leftOfRight) > 0 ? 0.5 : 0;
                    pairs.Add(new TwoHandedGrasp(left, right, left.Suitability + right.Suitability + sides));
                }
            }
        }

        return [.. pairs.OrderByDescending(p => p.Suitability)];
    }

    private List<GraspCandidate> Reposition(HandModel hand, GraspShape shape, PostureState state)
    {
        var candidates = new List<GraspCandidate>();
        foreach (var placement in Placements(hand, shape, state))
        {
            var normal = placement.Normal.Normalized();
            var fingers = placement.Fingers.Normalized();
            var palm = -normal;
            var rotation = hand.WristRotationFor(fingers, palm);
            var wrist = placement.Contact - (rotation * placement.Anchor) - (palm * hand.PalmOffset);
            var closure = HandClosure.Close(hand, wrist, rotation, shape, state.FingerTranslations);
            if (closure.PalmClearance < -PalmTolerance || closure.FingersStartingInside.Count > 0)
            {
                continue;
            }

            var kind = Vector3D.Dot(normal, Up) > VerticalCosine ? GraspKind.Top : GraspKind.Side;
            candidates.Add(new GraspCandidate(kind, placement.Contact.ToMVector3(), normal.ToMVector3(), fingers.ToMVector3(), closure, Score(hand, shape, state, kind, placement.Contact, normal, fingers, wrist, rotation, closure)));
        }

        return [.. candidates.OrderByDescending(c => c.Suitability)];
    }

    private List<GraspCandidate> InPlace(HandModel hand, GraspShape shape, PostureState state)
    {
        var closure = HandClosure.Close(hand, state.WristPosition, state.WristRotation, shape, state.FingerTranslations);
        if (closure.TouchingFingers.Count == 0)
        {
            return [];
        }

        var palm = state.WristRotation * hand.PalmNormal;
        var contact = state.WristPosition + (state.WristRotation * hand.PalmCentre) + (palm * hand.PalmOffset);
        var normal = Gradient(shape, contact);
        var fingers = state.WristRotation * hand.FingerDirection;
        var score = Score(hand, shape, state, GraspKind.Current, contact, normal, fingers, state.WristPosition, state.WristRotation, closure);
        return [new GraspCandidate(GraspKind.Current, contact.ToMVector3(), normal.ToMVector3(), fingers.ToMVector3(), closure, score)];
    }

    private double Score(HandModel hand, GraspShape shape, PostureState state, GraspKind kind, Vector3D contact, Vector3D normal, Vector3D fingers, Vector3D wrist, QuaternionD rotation, HandClosureResult closure)
    {
        var arm = hand.Hand == HandSide.Left ? _leftArm : _rightArm;
        var approach = shape.SegmentDistance(state.Shoulder, wrist) >= 0 ? 1 : 0;
        var toShoulder = (state.Shoulder - contact).Normalized();
        var facing = Vector3D.Dot(normal, toShoulder);
        // Only the horizontal part: reaching down or up, the forearm still points forward, so fingers along it keep
        // the wrist straight, while vertical fingers are neither.
        var reach = -toShoulder;
        var fingersAway = Vector3D.Dot(fingers, new Vector3D(reach.X, 0, reach.Z).Normalized());
        var thumbSide = rotation * hand.ThumbSide;
        var thumbUp = kind == GraspKind.Side ? Vector3D.Dot(thumbSide, Up) : 0;
        var (longAxis, elongation) = shape.LongAxis();
        var alignment = elongation * Math.Abs(Vector3D.Dot(thumbSide, longAxis));
        var distance = Vector3D.Distance(wrist, state.WristPosition) / arm;
        var turn = QuaternionD.AngleRadians(rotation, state.WristRotation) / Math.PI;
        var overreach = Math.Max(0, Vector3D.Distance(wrist, state.Shoulder) - arm) / arm;
        var touching = closure.TouchingFingers.Count / (double)HandSides.Fingers.Count;
        return (ApproachWeight * approach) + (FacingWeight * facing) + (FingersAwayWeight * fingersAway) + (ThumbUpWeight * thumbUp)
            + (AlignmentWeight * alignment) - (DistanceWeight * distance) - (TurnWeight * turn) - (OverreachWeight * overreach)
            + (TouchingWeight * touching);
    }

    private static IEnumerable<Placement> Placements(HandModel hand, GraspShape shape, PostureState state) => shape switch
    {
        BoxShape box => BoxPlacements(hand, box),
        CylinderShape cylinder => CylinderPlacements(hand, cylinder, state),
        SphereShape sphere => SpherePlacements(hand, sphere, state),
        CapsuleShape capsule => CapsulePlacements(hand, capsule, state),
        _ => [],
    };

    private static IEnumerable<Placement> BoxPlacements(HandModel hand, BoxShape box)
    {
        for (var faceAxis = 0; faceAxis < 3; faceAxis++)
        {
            foreach (var faceSign in new[] { 1.0, -1.0 })
            {
                var normal = box.Axis(faceAxis) * faceSign;
                if (Vector3D.Dot(normal, Up) < -VerticalCosine)
                {
                    continue;
                }

                var faceCentre = box.Centre + (normal * box.HalfExtents[faceAxis]);
                for (var fingerAxis = 0; fingerAxis < 3; fingerAxis++)
                {
                    if (fingerAxis == faceAxis)
                    {
                        continue;
                    }

                    foreach (var fingerSign in new[] { 1.0, -1.0 })
                    {
                        var fingers = box.Axis(fingerAxis) * fingerSign;
                        yield return OnFace(hand, faceCentre, normal, fingers, box.HalfExtents[fingerAxis]);
                    }
                }
            }
        }
    }

    private static IEnumerable<Placement> CylinderPlacements(HandModel hand, CylinderShape cylinder, PostureState state)
    {
        var axis = cylinder.Axis;
        var (reference, across) = Perpendiculars(axis, state.Shoulder - cylinder.Centre);
        var height = AlongAxis(hand, cylinder.Centre, axis, cylinder.HalfHeight, state);
        for (var i = 0; i < 12; i++)
        {
            var angle = i * Math.PI / 6;
            var radial = (reference * Math.Cos(angle)) + (across * Math.Sin(angle));
            if (Vector3D.Dot(radial, Up) < -VerticalCosine)
            {
                continue;
            }

            var contact = cylinder.Centre + (axis * height) + (radial * cylinder.Radius);
            var tangent = Vector3D.Cross(axis, radial).Normalized();
            yield return new Placement(contact, radial, tangent, hand.PalmCentre);
            yield return new Placement(contact, radial, -tangent, hand.PalmCentre);
        }

        foreach (var sign in new[] { 1.0, -1.0 })
        {
            var normal = axis * sign;
            if (Vector3D.Dot(normal, Up) < -VerticalCosine)
            {
                continue;
            }

            var capCentre = cylinder.Centre + (normal * cylinder.HalfHeight);
            for (var i = 0; i < 8; i++)
            {
                var angle = i * Math.PI / 4;
                var fingers = (reference * Math.Cos(angle)) + (across * Math.Sin(angle));
                yield return OnFace(hand, capCentre, normal, fingers, cylinder.Radius);
            }
        }
    }

    private static IEnumerable<Placement> SpherePlacements(HandModel hand, SphereShape sphere, PostureState state)
    {
        var (reference, across) = Perpendiculars(Up, state.Shoulder - sphere.Centre);
        var radials = Enumerable.Range(0, 8).Select(i => (reference * Math.Cos(i * Math.PI / 4)) + (across * Math.Sin(i * Math.PI / 4))).Append(Up);
        foreach (var radial in radials)
        {
            var tangent = radial == Up ? reference : Vector3D.Cross(Up, radial).Normalized();
            var other = Vector3D.Cross(radial, tangent).Normalized();
            var contact = sphere.Centre + (radial * sphere.Radius);
            foreach (var fingers in new[] { tangent, -tangent, other, -other })
            {
                yield return new Placement(contact, radial, fingers, hand.PalmCentre);
            }
        }
    }

    private static IEnumerable<Placement> CapsulePlacements(HandModel hand, CapsuleShape capsule, PostureState state)
    {
        var axis = capsule.Axis;
        var (reference, across) = Perpendiculars(axis, state.Shoulder - capsule.Centre);
        var height = AlongAxis(hand, capsule.Centre, axis, capsule.HalfLength + (hand.PalmWidth / 2), state);
        for (var i = 0; i < 12; i++)
        {
            var angle = i * Math.PI / 6;
            var radial = (reference * Math.Cos(angle)) + (across * Math.Sin(angle));
            if (Vector3D.Dot(radial, Up) < -VerticalCosine)
            {
                continue;
            }

            var contact = capsule.Centre + (axis * height) + (radial * capsule.Radius);
            var tangent = Vector3D.Cross(axis, radial).Normalized();
            yield return new Placement(contact, radial, tangent, hand.PalmCentre);
            yield return new Placement(contact, radial, -tangent, hand.PalmCentre);
        }

        foreach (var sign in new[] { 1.0, -1.0 })
        {
            var normal = axis * sign;
            if (Vector3D.Dot(normal, Up) < -VerticalCosine)
            {
                continue;
            }

            var pole = capsule.Centre + (normal * (capsule.HalfLength + capsule.Radius));
            for (var i = 0; i < 8; i++)
            {
                var angle = i * Math.PI / 4;
                yield return new Placement(pole, normal, (reference * Math.Cos(angle)) + (across * Math.Sin(angle)), hand.PalmCentre);
            }
        }
    }

    /// <summary>The palm on a flat face: wrapped over the far edge when the face is short enough for the fingers to
    /// reach past it, otherwise flat at the face's centre.</summary>
    private static Placement OnFace(HandModel hand, Vector3D faceCentre, Vector3D normal, Vector3D fingers, double halfLengthAlongFingers)
    {
        if (2 * halfLengthAlongFingers > hand.PalmLength + hand.FingerLength)
        {
            return new Placement(faceCentre, normal, fingers, hand.PalmCentre);
        }

        // The knuckles go just past the edge, so that the first finger bones can bend down along the next face.
        var nearestKnuckle = hand.Knuckles.Min(k => Vector3D.Dot(k, hand.FingerDirection));
        var anchor = (hand.FingerDirection * nearestKnuckle) + (hand.ThumbSide * Vector3D.Dot(hand.PalmCentre, hand.ThumbSide));
        var contact = faceCentre + (fingers.Normalized() * (halfLengthAlongFingers + (1.2 * hand.FingerRadius)));
        return new Placement(contact, normal, fingers, anchor);
    }

    /// <summary>Where along a shape's axis the palm goes: the middle of a short shape (up to two hand lengths, such as a
    /// bottle or a can, which is held away from whatever it stands on); along a longer one (a pole, a rail) the palm
    /// centre's current height along it, kept far enough from the ends for the palm to fit.</summary>
    private static double AlongAxis(HandModel hand, Vector3D centre, Vector3D axis, double halfHeight, PostureState state)
    {
        var room = halfHeight - (hand.PalmWidth / 2);
        if (room <= 0 || halfHeight <= hand.HandLength)
        {
            return 0;
        }

        var palm = state.WristPosition + (state.WristRotation * hand.PalmCentre);
        return Math.Clamp(Vector3D.Dot(palm - centre, axis), -room, room);
    }

    /// <summary>Two unit vectors perpendicular to <paramref name="axis"/> and to each other, the first as close as
    /// possible to <paramref name="preferred"/>.</summary>
    private static (Vector3D Reference, Vector3D Across) Perpendiculars(Vector3D axis, Vector3D preferred)
    {
        var reference = (preferred - (axis * Vector3D.Dot(preferred, axis))).Normalized();
        if (reference == Vector3D.Zero)
        {
            var helper = Math.Abs(axis.X) < 0.9 ? Vector3D.UnitX : Vector3D.UnitZ;
            reference = (helper - (axis * Vector3D.Dot(helper, axis))).Normalized();
        }

        return (reference, Vector3D.Cross(axis, reference).Normalized());
    }

    /// <summary>The outward direction of the surface nearest a point (the signed distance's gradient).</summary>
    private static Vector3D Gradient(GraspShape shape, Vector3D point)
    {
        const double h = 1e-5;
        var gradient = new Vector3D(
            shape.SignedDistance(point + new Vector3D(h, 0, 0)) - shape.SignedDistance(point - new Vector3D(h, 0, 0)),
            shape.SignedDistance(point + new Vector3D(0, h, 0)) - shape.SignedDistance(point - new Vector3D(0, h, 0)),
            shape.SignedDistance(point + new Vector3D(0, 0, h)) - shape.SignedDistance(point - new Vector3D(0, 0, h)));
        var normal = gradient.Normalized();
        return normal == Vector3D.Zero ? Up : normal;
    }

    /// <summary>Where and how the palm is laid on the object: the surface point, its outward normal, the finger
    /// direction, and the point of the hand (in the wrist's frame, in the joint plane) that goes over the contact.</summary>
    private sealed record Placement(Vector3D Contact, Vector3D Normal, Vector3D Fingers, Vector3D Anchor);
}
