using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;

namespace MMIServices.GraspPoses;

/// <summary>
/// The geometry of one hand of an avatar, derived from its intermediate-skeleton description in the zero posture: the
/// hand frame in the wrist joint's own axes (finger direction, palm normal, thumb side), the finger chains with their
/// flexion axes, and the sizes grasping needs. With it, a global wrist rotation (as the skeleton and every MOSIM wrist
/// target use it) can be built so that the palm faces a given direction and the fingers point along another.
/// </summary>
/// <remarks>
/// <para>The frame comes from the joints, not from assumptions about the skeleton's axes: the finger direction is the
/// mean direction of the four straight fingers (knuckle, the <c>*Proximal</c> joint, to tip); the thumb side points from the
/// little finger's knuckle to the index finger's, made perpendicular to the fingers; the palm normal follows from the
/// two by the anatomy of the hand (looking at a right palm with the fingers up, the thumb is on the right), which in
/// the left-handed MMI frame is <c>fingers × thumb side</c> for the right hand and <c>thumb side × fingers</c> for the
/// left. For MOSIM's intermediate skeleton in its T-pose this gives palms facing down with the thumbs forward.</para>
/// <para>Each finger flexes about the axis <c>finger direction × palm normal</c> (the thumb about
/// <c>thumb direction × palm normal</c>), expressed in each joint's own frame, so that positive angles curl the finger
/// toward the palm side. The sizes scale with the hand length (wrist to middle fingertip): the palm surface lies
/// <see cref="PalmOffset"/> = 8 % of it in front of the plane of the hand's joints, and fingers are capsules of radius
/// <see cref="FingerRadius"/> = 4.5 % of it around their bones (1.5 cm and 0.85 cm for a hand of 19 cm).</para>
/// </remarks>
public sealed class HandModel
{
    /// <summary><see cref="PalmOffset"/> as a fraction of <see cref="HandLength"/>.</summary>
    public const double PalmOffsetRatio = 0.08;

    /// <summary><see cref="FingerRadius"/> as a fraction of <see cref="HandLength"/>.</summary>
    public const double FingerRadiusRatio = 0.045;

    // Flexion limits in degrees per joint, proximal to distal, of the fingers and of the thumb.
    private static readonly double[] FingerLimits = [85, 95, 65];
    private static readonly double[] ThumbLimits = [50, 50, 70];

    private readonly QuaternionD _zeroWristRotation;

    private HandModel(HandSide hand, QuaternionD zeroWristRotation, Vector3D fingers, Vector3D thumbSide, Vector3D palmNormal, FingerChain[] chains, Vector3D[] knuckles, double handLength)
    {
        Hand = hand;
        _zeroWristRotation = zeroWristRotation;
        FingerDirection = fingers;
        ThumbSide = thumbSide;
        PalmNormal = palmNormal;
        Chains = chains;
        Knuckles = knuckles;
        HandLength = handLength;
        PalmOffset = PalmOffsetRatio * handLength;
        FingerRadius = FingerRadiusRatio * handLength;
        var meanKnuckle = knuckles.Aggregate(Vector3D.Zero, (sum, k) => sum + k) / knuckles.Length;
        PalmLength = Vector3D.Dot(meanKnuckle, fingers);
        PalmWidth = Math.Abs(Vector3D.Dot(knuckles[0] - knuckles[^1], thumbSide)) + (2 * FingerRadius);
        PalmCentre = meanKnuckle * 0.5;
        FingerLength = chains.Skip(1).Max(c => c.Length);
    }

    /// <summary>Which hand.</summary>
    public HandSide Hand { get; }

    /// <summary>Direction of the straight fingers, a unit vector in the wrist joint's frame.</summary>
    public Vector3D FingerDirection { get; }

    /// <summary>Direction out of the palm (where a grasped object is), a unit vector in the wrist joint's frame.</summary>
    public Vector3D PalmNormal { get; }

    /// <summary>Direction across the hand toward the thumb and index finger, a unit vector in the wrist joint's frame.</summary>
    public Vector3D ThumbSide { get; }

    /// <summary>Wrist to middle fingertip in the zero posture, in metres.</summary>
    public double HandLength { get; }

    /// <summary>Wrist to the knuckle line along <see cref="FingerDirection"/>, in metres.</summary>
    public double PalmLength { get; }

    /// <summary>Width of the palm across the knuckles including the finger flesh, in metres.</summary>
    public double PalmWidth { get; }

    /// <summary>Longest of the four fingers, knuckle to tip along its bones, in metres.</summary>
    public double FingerLength { get; }

    /// <summary>Distance from the plane of the hand's joints to the palm surface, in metres.</summary>
    public double PalmOffset { get; }

    /// <summary>Radius of the finger capsules around the bones, in metres; a fingertip joint in contact lies this far
    /// from the surface it touches.</summary>
    public double FingerRadius { get; }

    /// <summary>Centre of the palm in the joint plane, in the wrist joint's frame (metres).</summary>
    internal Vector3D PalmCentre { get; }

    /// <summary>The four knuckles (index, middle, ring, little) in the wrist joint's frame (metres).</summary>
    internal Vector3D[] Knuckles { get; }

    /// <summary>The five finger chains, thumb first.</summary>
    internal FingerChain[] Chains { get; }

    /// <summary>Derives the model of one hand from an avatar description.</summary>
    /// <param name="avatar">The avatar's description (e.g. <see cref="DefaultAvatar.Create"/>); it needs the wrist and
    /// the four joints of every finger of that hand, each the child of the one before, as in the intermediate skeleton.</param>
    /// <param name="hand">Which hand.</param>
    /// <returns>The model.</returns>
    /// <exception cref="ArgumentException">The description is null or malformed, or its hand lacks joints or has no extent.</exception>
    public static HandModel Create(MAvatarDescription avatar, HandSide hand)
    {
        if (avatar == null)
        {
            throw new ArgumentException("The avatar description is null.", nameof(avatar));
        }

        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var joints = skeleton.GetJoints(avatar.AvatarID);
        Joint Find(MJointType type) => joints.FirstOrDefault(j => j.Type == type)
            ?? throw new ArgumentException($"The avatar '{avatar.AvatarID}' has no joint {type}; grasping needs the intermediate skeleton's hand.", nameof(avatar));

        var wrist = Find(HandSides.Wrist(hand));
        var wristRotation = QuaternionD.From(wrist.GlobalRotation).Normalized();
        var wristPosition = Vector3D.From(wrist.GlobalPosition);
        var toLocal = wristRotation.Conjugate;

        var chainJoints = HandSides.Fingers.Select(f => HandSides.Chain(hand, f).Select(Find).ToArray()).ToArray();
        for (var f = 0; f < chainJoints.Length; f++)
        {
            for (var j = 0; j < chainJoints[f].Length; j++)
            {
                var expectedParent = j == 0 ? wrist : chainJoints[f][j - 1];
                if (!ReferenceEquals(chainJoints[f][j].Parent, expectedParent))
                {
                    throw new ArgumentException($"Joint {chainJoints[f][j].Type} of avatar '{avatar.AvatarID}' is not a child of {expectedParent.Type}, as the intermediate skeleton's hand needs.", nameof(avatar));
                }
            }
        }

        var knucklesWorld = chainJoints.Skip(1).Select(c => Vector3D.From(c[0].GlobalPosition)).ToArray();
        var fingers = chainJoints.Skip(1)
            .Select(c => (Vector3D.From(c[^1].GlobalPosition) - Vector3D.From(c[0].GlobalPosition)).Normalized())
            .Aggregate(Vector3D.Zero, (sum, d) => sum + d)
            .Normalized();
        var across = knucklesWorld[0] - knucklesWorld[^1];
        var thumbSide = (across - (fingers * Vector3D.Dot(across, fingers))).Normalized();
        if (fingers == Vector3D.Zero || thumbSide == Vector3D.Zero)
        {
            throw new ArgumentException($"The {hand} hand of avatar '{avatar.AvatarID}' has no extent in its zero posture; its knuckles must lie apart from the wrist and from each other.", nameof(avatar));
        }

        var palmNormal = hand == HandSide.Right ? Vector3D.Cross(fingers, thumbSide) : Vector3D.Cross(thumbSide, fingers);

        var chains = new FingerChain[chainJoints.Length];
        for (var f = 0; f < chainJoints.Length; f++)
        {
            var chain = chainJoints[f];
            var direction = (Vector3D.From(chain[^1].GlobalPosition) - Vector3D.From(chain[0].GlobalPosition)).Normalized();
            var axisWorld = Vector3D.Cross(direction, palmNormal).Normalized();
            var limits = f == 0 ? ThumbLimits : FingerLimits;
            var axes = new Vector3D[3];
            for (var j = 0; j < 3; j++)
            {
                var parentRotation = QuaternionD.From(chain[j].Parent!.GlobalRotation);
                var frame = (parentRotation * QuaternionD.From(chain[j].OffsetRotation)).Normalized();
                axes[j] = (frame.Conjugate * axisWorld).Normalized();
            }

            chains[f] = new FingerChain(
                [.. chain.Select(j => j.Type)],
                [.. chain.Select(j => Vector3D.From(j.OffsetPosition))],
                [.. chain.Select(j => QuaternionD.From(j.OffsetRotation))],
                axes,
                [.. limits.Select(d => d * Math.PI / 180)],
                chain.Skip(1).Sum(j => Vector3D.From(j.OffsetPosition).Length));
        }

        var handLength = Vector3D.Distance(Vector3D.From(chainJoints[2][^1].GlobalPosition), wristPosition);
        return new HandModel(
            hand,
            wristRotation,
            toLocal * fingers,
            toLocal * thumbSide,
            toLocal * palmNormal,
            chains,
            [.. knucklesWorld.Select(k => toLocal * (k - wristPosition))],
            handLength);
    }

    /// <summary>The global wrist rotation (as <see cref="IntermediateSkeleton.GetGlobalJointRotation"/> reports it) that
    /// points the fingers along <paramref name="fingerDirection"/> and the palm toward <paramref name="palmNormal"/>.</summary>
    /// <param name="fingerDirection">World direction of the straight fingers; any length.</param>
    /// <param name="palmNormal">World direction out of the palm; made perpendicular to the fingers.</param>
    /// <returns>A unit rotation.</returns>
    public QuaternionD WristRotationFor(Vector3D fingerDirection, Vector3D palmNormal) =>
        QuaternionD.Align(FingerDirection, PalmNormal, fingerDirection, palmNormal).Normalized();

    /// <summary>The wrist rotation of the zero posture (the frame the local directions are given in).</summary>
    internal QuaternionD ZeroWristRotation => _zeroWristRotation;

    /// <summary>Forward kinematics of one finger: the positions (metres, world) of its four joints, tip last, for a
    /// wrist pose, three flexion angles (radians) and the translation channels of its joints (null: zero).</summary>
    internal void FingerPoints(int finger, Vector3D wristPosition, QuaternionD wristRotation, ReadOnlySpan<double> angles, Vector3D[]? translations, Span<Vector3D> points)
    {
        var chain = Chains[finger];
        var parentRotation = wristRotation;
        var parentPosition = wristPosition;
        for (var j = 0; j < 4; j++)
        {
            var frame = parentRotation * chain.OffsetRotations[j];
            var position = (parentRotation * chain.Offsets[j]) + parentPosition;
            if (translations != null)
            {
                position += frame * translations[j];
            }

            var rotation = j < 3 ? frame * chain.Flexion(j, angles[j]) : frame;
            points[j] = position;
            parentRotation = rotation;
            parentPosition = position;
        }
    }
}

/// <summary>One finger of a <see cref="HandModel"/>: its four joints (three that flex, then the tip) with their
/// zero-posture offsets and each flexing joint's axis in its own frame and its limit.</summary>
internal sealed class FingerChain
{
    public FingerChain(MJointType[] joints, Vector3D[] offsets, QuaternionD[] offsetRotations, Vector3D[] axes, double[] limits, double length)
    {
        Joints = joints;
        Offsets = offsets;
        OffsetRotations = offsetRotations;
        Axes = axes;
        Limits = limits;
        Length = length;
    }

    /// <summary>The joint types, first joint to tip.</summary>
    public MJointType[] Joints { get; }

    /// <summary>Offset positions from each joint's parent (metres).</summary>
    public Vector3D[] Offsets { get; }

    /// <summary>Offset rotations of each joint.</summary>
    public QuaternionD[] OffsetRotations { get; }

    /// <summary>Flexion axis of the three flexing joints, each in its joint's frame.</summary>
    public Vector3D[] Axes { get; }

    /// <summary>Largest flexion of the three flexing joints, radians.</summary>
    public double[] Limits { get; }

    /// <summary>Sum of the three bone lengths, first joint to tip (metres): no point of the finger, however bent, is
    /// farther than this from its first joint.</summary>
    public double Length { get; }

    /// <summary>The local rotation of a flexing joint bent by <paramref name="radians"/>.</summary>
    public QuaternionD Flexion(int joint, double radians) => QuaternionD.FromAxisAngleRadians(Axes[joint], radians);
}
