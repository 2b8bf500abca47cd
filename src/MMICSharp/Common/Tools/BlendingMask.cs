using MMIStandard;

namespace MMICSharp.Common.Tools;

/// <summary>
/// Ready-made blending masks for <see cref="Blending.PerformBlend(IntermediateSkeleton, MAvatarPostureValues, MAvatarPostureValues, float, Dictionary{MJointType, BlendProperty})"/>.
/// Every mask lists <b>every</b> <see cref="MJointType"/> (a joint missing from a mask would blend fully), and every
/// property returns a new dictionary the caller may change.
/// </summary>
public static class BlendingMask
{
    private static readonly MJointType[] AllJoints = Enum.GetValues<MJointType>();

    private static readonly HashSet<MJointType> LeftArm =
        [MJointType.LeftShoulder, MJointType.LeftElbow, MJointType.LeftWrist, .. Range(MJointType.LeftThumbMid, MJointType.LeftLittleTip)];

    private static readonly HashSet<MJointType> RightArm =
        [MJointType.RightShoulder, MJointType.RightElbow, MJointType.RightWrist, .. Range(MJointType.RightThumbMid, MJointType.RightLittleTip)];

    private static readonly HashSet<MJointType> LeftLeg =
        [MJointType.LeftHip, MJointType.LeftKnee, MJointType.LeftAnkle, MJointType.LeftBall, MJointType.LeftBallTip];

    private static readonly HashSet<MJointType> RightLeg =
        [MJointType.RightHip, MJointType.RightKnee, MJointType.RightAnkle, MJointType.RightBall, MJointType.RightBallTip];

    private static readonly HashSet<MJointType> Trunk =
        [MJointType.S1L5Joint, MJointType.T12L1Joint, MJointType.T1T2Joint, MJointType.C4C5Joint, MJointType.HeadJoint, MJointType.HeadTip, MJointType.MidEye];

    /// <summary>Rotations of the left shoulder, elbow, wrist and fingers; nothing else.</summary>
    public static Dictionary<MJointType, BlendProperty> LeftArmRotations => Rotations(LeftArm);

    /// <summary>Rotations of the right shoulder, elbow, wrist and fingers; nothing else.</summary>
    public static Dictionary<MJointType, BlendProperty> RightArmRotations => Rotations(RightArm);

    /// <summary>Rotations of the spine, neck, head and both arms (above the pelvis); nothing else.</summary>
    public static Dictionary<MJointType, BlendProperty> UpperBodyRotations => Rotations([.. Trunk, .. LeftArm, .. RightArm]);

    /// <summary>Rotations of the pelvis and both legs; nothing else.</summary>
    public static Dictionary<MJointType, BlendProperty> LowerBodyRotations => Rotations([MJointType.PelvisCentre, .. LeftLeg, .. RightLeg]);

    /// <summary>Rotations of the left hip, knee, ankle and ball; nothing else.</summary>
    public static Dictionary<MJointType, BlendProperty> LeftLegRotations => Rotations(LeftLeg);

    /// <summary>Rotations of the right hip, knee, ankle and ball; nothing else.</summary>
    public static Dictionary<MJointType, BlendProperty> RightLegRotations => Rotations(RightLeg);

    /// <summary>Every joint's rotation (including the root's); no translations.</summary>
    public static Dictionary<MJointType, BlendProperty> RotationsOnly => Build(_ => new BlendProperty(0, 1));

    /// <summary>Every joint's translation (including the root's); no rotations.</summary>
    public static Dictionary<MJointType, BlendProperty> PositionsOnly => Build(_ => new BlendProperty(1, 0));

    /// <summary>The root's translation and rotation plus every other joint's rotation.</summary>
    public static Dictionary<MJointType, BlendProperty> RootTransformAndRotations =>
        Build(t => t == MJointType.Root ? new BlendProperty(1, 1) : new BlendProperty(0, 1));

    /// <summary>Every joint's rotation except the root's; no translations.</summary>
    public static Dictionary<MJointType, BlendProperty> LocalRotationsOnly =>
        Build(t => t == MJointType.Root ? new BlendProperty(0, 0) : new BlendProperty(0, 1));

    /// <summary>Every joint's translation except the root's; no rotations.</summary>
    public static Dictionary<MJointType, BlendProperty> LocalPositionsOnly =>
        Build(t => t == MJointType.Root ? new BlendProperty(0, 0) : new BlendProperty(1, 0));

    /// <summary>Nothing blends: the result is the source posture.</summary>
    public static Dictionary<MJointType, BlendProperty> None => Build(_ => new BlendProperty(0, 0));

    /// <summary>Everything blends (the same as passing no mask).</summary>
    public static Dictionary<MJointType, BlendProperty> All => Build(_ => new BlendProperty(1, 1));

    /// <summary>Only the root's translation and rotation.</summary>
    public static Dictionary<MJointType, BlendProperty> RootTransformOnly =>
        Build(t => t == MJointType.Root ? new BlendProperty(1, 1) : new BlendProperty(0, 0));

    private static Dictionary<MJointType, BlendProperty> Rotations(HashSet<MJointType> joints) =>
        Build(t => joints.Contains(t) ? new BlendProperty(0, 1) : new BlendProperty(0, 0));

    private static Dictionary<MJointType, BlendProperty> Build(Func<MJointType, BlendProperty> weights) =>
        AllJoints.ToDictionary(t => t, weights);

    private static IEnumerable<MJointType> Range(MJointType first, MJointType last) =>
        AllJoints.Where(t => t >= first && t <= last);
}
