using MMIStandard;

namespace MMIServices.GraspPoses;

/// <summary>Which hand of the avatar.</summary>
public enum HandSide
{
    /// <summary>The left hand (joints <c>Left*</c>).</summary>
    Left,

    /// <summary>The right hand (joints <c>Right*</c>).</summary>
    Right,
}

/// <summary>A finger of a hand, in the order of MOSIM's grasp constraints after the wrist.</summary>
public enum Finger
{
    /// <summary>The thumb (joints <c>ThumbMid</c>, <c>ThumbMeta</c>, <c>ThumbCarpal</c>, <c>ThumbTip</c>).</summary>
    Thumb,

    /// <summary>The index finger (joints <c>IndexProximal</c>, <c>IndexMeta</c>, <c>IndexDistal</c>, <c>IndexTip</c>).</summary>
    Index,

    /// <summary>The middle finger.</summary>
    Middle,

    /// <summary>The ring finger.</summary>
    Ring,

    /// <summary>The little finger.</summary>
    Little,
}

/// <summary>The intermediate-skeleton joints of each hand, and which <see cref="MJointType"/> values name a hand.</summary>
public static class HandSides
{
    /// <summary>The fingers in the order of MOSIM's grasp constraints after the wrist: thumb, index, middle, ring, little.</summary>
    public static IReadOnlyList<Finger> Fingers { get; } = Enum.GetValues<Finger>();

    /// <summary>The hand a joint type names, as <c>MGraspPoseService.GetGraspPoses</c> accepts it: <c>LeftWrist</c> and
    /// <c>RightWrist</c>, and every finger joint of either hand (<c>LeftThumbMid</c> … <c>LeftLittleTip</c>,
    /// <c>RightThumbMid</c> … <c>RightLittleTip</c>). MJointType has no <c>LeftHand</c>/<c>RightHand</c>; the wrist is
    /// the usual choice.</summary>
    /// <param name="handType">The joint type.</param>
    /// <returns>The hand.</returns>
    /// <exception cref="ArgumentException">Any other joint type (e.g. <c>Undefined</c>, an elbow, or the numeric value of
    /// <c>MEndeffectorType.LeftHand</c>/<c>RightHand</c>).</exception>
    public static HandSide FromJointType(MJointType handType)
    {
        if (handType == MJointType.LeftWrist || handType is >= MJointType.LeftThumbMid and <= MJointType.LeftLittleTip)
        {
            return HandSide.Left;
        }

        if (handType == MJointType.RightWrist || handType is >= MJointType.RightThumbMid and <= MJointType.RightLittleTip)
        {
            return HandSide.Right;
        }

        throw new ArgumentException(
            $"{handType} does not name a hand; give LeftWrist or RightWrist (or a finger joint of that hand, e.g. RightIndexTip).",
            nameof(handType));
    }

    /// <summary>The wrist joint of a hand.</summary>
    /// <param name="hand">The hand.</param>
    /// <returns><c>LeftWrist</c> or <c>RightWrist</c>.</returns>
    public static MJointType Wrist(HandSide hand) => hand == HandSide.Left ? MJointType.LeftWrist : MJointType.RightWrist;

    /// <summary>The shoulder joint of a hand's arm.</summary>
    /// <param name="hand">The hand.</param>
    /// <returns><c>LeftShoulder</c> or <c>RightShoulder</c>.</returns>
    public static MJointType Shoulder(HandSide hand) => hand == HandSide.Left ? MJointType.LeftShoulder : MJointType.RightShoulder;

    /// <summary>The five fingertip joints of a hand, thumb first, then index, middle, ring and little.</summary>
    /// <param name="hand">The hand.</param>
    /// <returns>A new array of five joint types.</returns>
    public static MJointType[] Tips(HandSide hand) => [.. Fingers.Select(f => Chain(hand, f)[3])];

    /// <summary>The rotating finger joints of a hand (three per finger, proximal to distal: <c>ThumbMid</c>,
    /// <c>ThumbMeta</c>, <c>ThumbCarpal</c>; <c>IndexProximal</c>, <c>IndexMeta</c>, <c>IndexDistal</c>; …), thumb first.</summary>
    /// <param name="hand">The hand.</param>
    /// <returns>A new array of fifteen joint types.</returns>
    public static MJointType[] FingerJoints(HandSide hand) => [.. Fingers.SelectMany(f => Chain(hand, f).Take(3))];

    /// <summary>The four joints of one finger from the hand outward, ending with its tip.</summary>
    /// <param name="hand">The hand.</param>
    /// <param name="finger">The finger.</param>
    /// <returns>A new array of four joint types, e.g. <c>RightIndexProximal</c>, <c>RightIndexMeta</c>,
    /// <c>RightIndexDistal</c>, <c>RightIndexTip</c>.</returns>
    public static MJointType[] Chain(HandSide hand, Finger finger) => finger == Finger.Thumb
        ? [Joint(hand, "ThumbMid"), Joint(hand, "ThumbMeta"), Joint(hand, "ThumbCarpal"), Joint(hand, "ThumbTip")]
        : [Joint(hand, $"{finger}Proximal"), Joint(hand, $"{finger}Meta"), Joint(hand, $"{finger}Distal"), Joint(hand, $"{finger}Tip")];

    private static MJointType Joint(HandSide hand, string name) => Enum.Parse<MJointType>(hand + name);
}
