using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIServices.Common;
using MMIStandard;

namespace MMIServices.GraspPoses;

/// <summary>
/// Closes a hand around a scene object: the local finger joint rotations of the intermediate skeleton that curl every
/// finger from the open (straight, zero-posture) hand toward the palm until it touches the object, without entering it.
/// A grasp MMU sets them with <see cref="IntermediateSkeleton.SetLocalJointRotation"/> (or
/// <see cref="HandClosureResult.ApplyTo"/>), directly or blended in over time.
/// </summary>
/// <remarks>
/// <para>Each finger is a chain of three flexing joints whose bones are capsules of radius
/// <see cref="HandModel.FingerRadius"/>. All three joints of a finger bend together, each toward its limit (fingers
/// 85°, 95°, 65°; thumb 50°, 50°, 70°, proximal to distal). When a bone touches the object, it and the joints before it
/// stop and the joints after it go on bending, so the finger wraps around edges and curved surfaces; a finger that
/// touches nothing closes fully. Contacts are located to a few hundredths of a millimetre. The object's shape comes from its collider
/// (boxes, cylinders, spheres, capsules; mesh colliders by their bounds). Fingers do not collide with each other or
/// with the palm.</para>
/// <para>A finger that is already inside the object in the open hand (the hand was placed into the object) stays
/// open and is listed in <see cref="HandClosureResult.FingersStartingInside"/>.</para>
/// </remarks>
public static class HandClosure
{
    // Each bending step moves every active joint by 1/18 of its range (at most 5.3°, under a centimetre at a fingertip):
    // to pass through an object between two steps a finger would have to move more than its own thickness (1.7 cm) plus
    // the object's. A contact is then located by bisection to 1/4096 of a step.
    private const int Steps = 18;
    private const int BisectionSteps = 12;

    /// <summary>Closes the hand of an avatar in a posture around a scene object.</summary>
    /// <param name="avatar">The avatar's description (segment lengths, joint offsets).</param>
    /// <param name="posture">The avatar's posture: it places the wrist; its finger rotations are ignored (the closure
    /// starts from the open hand), its finger translation channels are kept.</param>
    /// <param name="hand">Which hand.</param>
    /// <param name="sceneObject">The object; it needs a collider.</param>
    /// <returns>The finger rotations and where the fingertips end up.</returns>
    /// <exception cref="ArgumentException">A null or malformed argument, a partial posture or one whose length is not
    /// the description's, an object without a supported collider.</exception>
    /// <remarks>The posture is read in the layout of <paramref name="avatar"/> whatever its AvatarID.</remarks>
    public static HandClosureResult Close(MAvatarDescription avatar, MAvatarPostureValues posture, HandSide hand, MSceneObject sceneObject)
    {
        var model = HandModel.Create(avatar, hand);
        var shape = GraspShape.FromSceneObject(sceneObject);
        var state = PostureState.Read(avatar, posture, hand, model);
        return Close(model, state.WristPosition, state.WristRotation, shape, state.FingerTranslations);
    }

    /// <summary>Closes a hand whose wrist is at a given global pose around a scene object.</summary>
    /// <param name="hand">The hand (see <see cref="HandModel.Create"/>).</param>
    /// <param name="wrist">The wrist joint's global position (metres) and rotation, as the skeleton reports them.</param>
    /// <param name="sceneObject">The object; it needs a collider.</param>
    /// <returns>The finger rotations and where the fingertips end up.</returns>
    /// <exception cref="ArgumentException">A null or non-finite argument, or an object without a supported collider.</exception>
    public static HandClosureResult Close(HandModel hand, MTransform wrist, MSceneObject sceneObject)
    {
        if (hand == null)
        {
            throw new ArgumentException("The hand model is null.", nameof(hand));
        }

        Require.Transform(wrist, nameof(wrist));
        var shape = GraspShape.FromSceneObject(sceneObject);
        return Close(hand, Vector3D.From(wrist.Position), QuaternionD.From(wrist.Rotation).Normalized(), shape, null);
    }

    /// <summary>The closure for a wrist pose; <paramref name="translations"/> holds each finger's joint translation
    /// channels (null: zero).</summary>
    internal static HandClosureResult Close(HandModel hand, Vector3D wristPosition, QuaternionD wristRotation, GraspShape shape, Vector3D[][]? translations)
    {
        var rotations = new Dictionary<MJointType, MQuaternion>();
        var tips = new Dictionary<MJointType, MVector3>();
        var touching = new List<Finger>();
        var inside = new List<Finger>();
        Span<Vector3D> points = stackalloc Vector3D[4];
        for (var f = 0; f < hand.Chains.Length; f++)
        {
            var chain = hand.Chains[f];
            var fingerTranslations = translations?[f];
            var (angles, touched, startsInside) = CloseFinger(hand, f, wristPosition, wristRotation, shape, fingerTranslations);
            for (var j = 0; j < 3; j++)
            {
                rotations[chain.Joints[j]] = chain.Flexion(j, angles[j]).ToMQuaternion();
            }

            hand.FingerPoints(f, wristPosition, wristRotation, angles, fingerTranslations, points);
            tips[chain.Joints[3]] = points[3].ToMVector3();
            if (touched)
            {
                touching.Add(HandSides.Fingers[f]);
            }

            if (startsInside)
            {
                inside.Add(HandSides.Fingers[f]);
            }
        }

        return new HandClosureResult(hand.Hand, wristPosition.ToMVector3(), wristRotation.ToMQuaternion(), rotations, tips, touching, inside, PalmClearance(hand, wristPosition, wristRotation, shape));
    }

    /// <summary>How far the palm surface is from the object: the smallest distance of the wrist, palm centre and
    /// knuckles from the surface, minus <see cref="HandModel.PalmOffset"/>. Negative when the palm is pressed into it.</summary>
    internal static double PalmClearance(HandModel hand, Vector3D wristPosition, QuaternionD wristRotation, GraspShape shape)
    {
        var smallest = Math.Min(shape.SignedDistance(wristPosition), shape.SignedDistance(wristPosition + (wristRotation * hand.PalmCentre)));
        foreach (var knuckle in hand.Knuckles)
        {
            smallest = Math.Min(smallest, shape.SignedDistance(wristPosition + (wristRotation * knuckle)));
        }

        return smallest - hand.PalmOffset;
    }

    private static (double[] Angles, bool Touched, bool StartsInside) CloseFinger(HandModel hand, int finger, Vector3D wristPosition, QuaternionD wristRotation, GraspShape shape, Vector3D[]? translations)
    {
        var chain = hand.Chains[finger];
        var radius = hand.FingerRadius;
        var angles = new double[3];
        Span<Vector3D> points = stackalloc Vector3D[4];
        hand.FingerPoints(finger, wristPosition, wristRotation, angles, translations, points);

        // A finger whose whole reach stays clear of the object closes fully without a collision test.
        var reach = chain.Length + (translations?.Sum(t => t.Length) ?? 0);
        if (shape.SignedDistance(points[0]) > reach + radius)
        {
            return ([.. chain.Limits], false, false);
        }

        if (FirstBlockedBone(hand, finger, wristPosition, wristRotation, angles, translations, shape, 0) >= 0)
        {
            return (angles, false, true);
        }

        var touched = false;
        var firstMoving = 0;
        var trial = new double[3];
        var candidate = new double[3];
        while (firstMoving < 3)
        {
            var moved = false;
            for (var j = 0; j < 3; j++)
            {
                trial[j] = angles[j];
                if (j >= firstMoving && angles[j] < chain.Limits[j])
                {
                    trial[j] = Math.Min(chain.Limits[j], angles[j] + (chain.Limits[j] / Steps));
                    moved = true;
                }
            }

            if (!moved)
            {
                break;
            }

            if (FirstBlockedBone(hand, finger, wristPosition, wristRotation, trial, translations, shape, firstMoving) < 0)
            {
                Array.Copy(trial, angles, 3);
                continue;
            }

            // The last free and the first blocked fraction of this step bracket the contact.
            var lo = 0.0;
            var hi = 1.0;
            for (var i = 0; i < BisectionSteps; i++)
            {
                var mid = (lo + hi) / 2;
                Interpolate(angles, trial, mid, candidate);
                if (FirstBlockedBone(hand, finger, wristPosition, wristRotation, candidate, translations, shape, firstMoving) < 0)
                {
                    lo = mid;
                }
                else
                {
                    hi = mid;
                }
            }

            Interpolate(angles, trial, hi, candidate);
            var blocked = FirstBlockedBone(hand, finger, wristPosition, wristRotation, candidate, translations, shape, firstMoving);
            Interpolate(angles, trial, lo, candidate);
            Array.Copy(candidate, angles, 3);
            touched = true;

            // The blocked bone and the joints that carry it stop; the joints beyond it keep bending.
            firstMoving = blocked < 0 ? 3 : blocked + 1;
        }

        return (angles, touched, false);
    }

    private static void Interpolate(double[] from, double[] to, double t, double[] result)
    {
        for (var j = 0; j < 3; j++)
        {
            result[j] = from[j] + ((to[j] - from[j]) * t);
        }
    }

    /// <summary>The first bone (0 = from the first joint to the second) from <paramref name="firstBone"/> on that comes
    /// closer to the object than the finger radius, or −1.</summary>
    private static int FirstBlockedBone(HandModel hand, int finger, Vector3D wristPosition, QuaternionD wristRotation, double[] angles, Vector3D[]? translations, GraspShape shape, int firstBone)
    {
        Span<Vector3D> points = stackalloc Vector3D[4];
        hand.FingerPoints(finger, wristPosition, wristRotation, angles, translations, points);
        for (var bone = firstBone; bone < 3; bone++)
        {
            if (shape.SegmentDistance(points[bone], points[bone + 1], hand.FingerRadius) < hand.FingerRadius)
            {
                return bone;
            }
        }

        return -1;
    }
}

/// <summary>
/// Where the fingers of one hand end up when it closes around an object (<see cref="HandClosure"/>): the local rotation
/// of every flexing finger joint and the fingertip positions, for the wrist pose it was computed for.
/// </summary>
public sealed class HandClosureResult
{
    internal HandClosureResult(
        HandSide hand,
        MVector3 wristPosition,
        MQuaternion wristRotation,
        Dictionary<MJointType, MQuaternion> localRotations,
        Dictionary<MJointType, MVector3> tipPositions,
        IReadOnlyList<Finger> touchingFingers,
        IReadOnlyList<Finger> fingersStartingInside,
        double palmClearance)
    {
        Hand = hand;
        WristPosition = wristPosition;
        WristRotation = wristRotation;
        LocalRotations = localRotations;
        TipPositions = tipPositions;
        TouchingFingers = touchingFingers;
        FingersStartingInside = fingersStartingInside;
        PalmClearance = palmClearance;
    }

    /// <summary>Which hand.</summary>
    public HandSide Hand { get; }

    /// <summary>The wrist's global position the closure was computed for (metres).</summary>
    public MVector3 WristPosition { get; }

    /// <summary>The wrist's global rotation the closure was computed for.</summary>
    public MQuaternion WristRotation { get; }

    /// <summary>The local rotation (the joint's rotation channels) of the fifteen flexing finger joints of the hand
    /// (<see cref="HandSides.FingerJoints"/>); identity for a joint that stays straight.</summary>
    public Dictionary<MJointType, MQuaternion> LocalRotations { get; }

    /// <summary>Global positions (metres) of the five fingertip joints (<see cref="HandSides.Tips"/>) with the closed
    /// fingers. A touching fingertip lies about <see cref="HandModel.FingerRadius"/> from the surface.</summary>
    public Dictionary<MJointType, MVector3> TipPositions { get; }

    /// <summary>The fingers that touch the object.</summary>
    public IReadOnlyList<Finger> TouchingFingers { get; }

    /// <summary>The fingers that were inside the object already with the hand open, and so were left open.</summary>
    public IReadOnlyList<Finger> FingersStartingInside { get; }

    /// <summary>Distance of the palm surface from the object (metres): about zero when the palm rests on it, negative
    /// when the wrist pose presses the palm into it.</summary>
    public double PalmClearance { get; }

    /// <summary>Applies the finger rotations to a posture: sets it on the skeleton, sets every finger joint's local
    /// rotation and reads the posture back.</summary>
    /// <param name="skeleton">A skeleton that knows <c>posture.AvatarID</c> (e.g. an MMU's SkeletonAccess).</param>
    /// <param name="posture">The posture to close the hand in; not changed.</param>
    /// <returns>New posture values with the closed hand.</returns>
    /// <exception cref="ArgumentException">A null argument or a posture the skeleton refuses.</exception>
    public MAvatarPostureValues ApplyTo(MSkeletonAccess.Iface skeleton, MAvatarPostureValues posture)
    {
        if (skeleton == null)
        {
            throw new ArgumentException("The skeleton is null.", nameof(skeleton));
        }

        Require.PostureValues(posture, nameof(posture));
        skeleton.SetChannelData(posture);
        foreach (var (joint, rotation) in LocalRotations)
        {
            skeleton.SetLocalJointRotation(posture.AvatarID, joint, rotation);
        }

        return skeleton.RecomputeCurrentPostureValues(posture.AvatarID);
    }
}

/// <summary>The wrist pose, shoulder and finger translations of one hand in a posture, read with the avatar's skeleton.</summary>
internal sealed class PostureState
{
    private PostureState(Vector3D wristPosition, QuaternionD wristRotation, Vector3D shoulder, Vector3D[][] fingerTranslations)
    {
        WristPosition = wristPosition;
        WristRotation = wristRotation;
        Shoulder = shoulder;
        FingerTranslations = fingerTranslations;
    }

    public Vector3D WristPosition { get; }

    public QuaternionD WristRotation { get; }

    public Vector3D Shoulder { get; }

    public Vector3D[][] FingerTranslations { get; }

    /// <exception cref="ArgumentException">Bad posture values, or a posture of another avatar or length than the description.</exception>
    public static PostureState Read(MAvatarDescription avatar, MAvatarPostureValues posture, HandSide hand, HandModel model)
    {
        Require.PostureValues(posture, nameof(posture));
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var id = avatar.AvatarID;
        var expected = skeleton.GetCurrentPostureValues(id).PostureData!.Count;
        if (posture.PartialJointList is { Count: > 0 })
        {
            throw new ArgumentException($"The posture of avatar '{posture.AvatarID}' is partial (PartialJointList); a full posture is needed to place the hand.", nameof(posture));
        }

        if (posture.PostureData.Count != expected)
        {
            throw new ArgumentException(
                $"The posture of avatar '{posture.AvatarID}' has {posture.PostureData.Count} PostureData values, but the avatar description has {expected}.",
                nameof(posture));
        }

        skeleton.SetChannelData(new MAvatarPostureValues(id, posture.PostureData));
        var translations = model.Chains
            .Select(c => c.Joints.Select(j => Vector3D.From(skeleton.GetLocalJointPosition(id, j))).ToArray())
            .ToArray();
        return new PostureState(
            Vector3D.From(skeleton.GetGlobalJointPosition(id, HandSides.Wrist(hand))),
            QuaternionD.From(skeleton.GetGlobalJointRotation(id, HandSides.Wrist(hand))).Normalized(),
            Vector3D.From(skeleton.GetGlobalJointPosition(id, HandSides.Shoulder(hand))),
            translations);
    }
}
