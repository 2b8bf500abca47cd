using MMIStandard;

namespace MMICSharp.Common;

/// <summary>
/// The MOSIM intermediate skeleton: the default 64-joint zero posture every MMI avatar description starts from
/// (docs/wire.md §7.2). Offsets are <b>unit</b> lengths that anthropometric scaling replaces
/// (see <see cref="DefaultAvatar"/>); with all joints animated its PostureData has 258 values.
/// </summary>
public static class ISDescription
{
    /// <summary>Number of joints in <see cref="GetDefaultJointList"/>.</summary>
    public const int DefaultJointCount = 64;

    /// <summary>Number of PostureData values of the default joint list (18 joints × 7 + 33 × 4 + 13 × 0).</summary>
    public const int DefaultPostureValueCount = 258;

    /// <summary>Joint ID of the pelvis. MOSIM spells the ID "PelvisCenter" while the type is <see cref="MJointType.PelvisCentre"/>.</summary>
    public const string PelvisId = "PelvisCenter";

    // sqrt(1/2) rounded to single precision, as MOSIM writes it; the layout must match MOSIM bit for bit.
    private const double HalfSqrt2 = 0.707106769;

    private static readonly MQuaternion QIdentity = new(0, 0, 0, 1);
    private static readonly MQuaternion QRotY90 = new(0, HalfSqrt2, 0, HalfSqrt2);
    private static readonly MQuaternion QRotYM90 = new(0, -HalfSqrt2, 0, HalfSqrt2);
    private static readonly MQuaternion QRotYM180 = new(0, -1, 0, 0);
    private static readonly MQuaternion QRotZ180 = new(0, 0, 1, 0);
    private static readonly MQuaternion QRotX90 = new(HalfSqrt2, 0, 0, HalfSqrt2);
    private static readonly MQuaternion QRotXM90 = new(-HalfSqrt2, 0, 0, HalfSqrt2);

    /// <summary>Channels of a joint that translates and rotates: X, Y, Z translation (metres), then the rotation <b>W first</b>.</summary>
    /// <returns>A new list of 7 channels.</returns>
    public static List<MChannel> RootChannels() =>
        [MChannel.XOffset, MChannel.YOffset, MChannel.ZOffset, MChannel.WRotation, MChannel.XRotation, MChannel.YRotation, MChannel.ZRotation];

    /// <summary>Channels of a joint that only rotates: the rotation <b>W first</b>.</summary>
    /// <returns>A new list of 4 channels.</returns>
    public static List<MChannel> RotationChannels() => [MChannel.WRotation, MChannel.XRotation, MChannel.YRotation, MChannel.ZRotation];

    /// <summary>The 64 joints of the intermediate skeleton in depth-first pre-order (parents before children), with
    /// MOSIM's unit offsets, offset rotations and channels (docs/wire.md §7.2).</summary>
    /// <returns>A new list of new <see cref="MJoint"/> objects the caller may change.</returns>
    public static List<MJoint> GetDefaultJointList()
    {
        var joints = new List<MJoint>(DefaultJointCount);

        void Add(string id, MJointType type, string? parent, (double X, double Y, double Z) offset, MQuaternion rotation, List<MChannel> channels)
        {
            var joint = new MJoint(id, type, new MVector3(offset.X, offset.Y, offset.Z), rotation.Clone()) { Channels = channels };
            if (parent != null)
            {
                joint.Parent = parent;
            }

            joints.Add(joint);
        }

        Add("Root", MJointType.Root, null, (0, 0, 0), QIdentity, RootChannels());
        Add(PelvisId, MJointType.PelvisCentre, "Root", (0, 0, 0), QRotY90, RootChannels());
        Add("S1L5Joint", MJointType.S1L5Joint, PelvisId, (0, 0.18, 0), QIdentity, RootChannels());
        Add("T12L1Joint", MJointType.T12L1Joint, "S1L5Joint", (0, 0.15, 0), QIdentity, RootChannels());
        Add("T1T2Joint", MJointType.T1T2Joint, "T12L1Joint", (0, 0.43, 0), QIdentity, RootChannels());
        Add("C4C5Joint", MJointType.C4C5Joint, "T1T2Joint", (0, 0.11, 0), QIdentity, RootChannels());
        Add("HeadJoint", MJointType.HeadJoint, "C4C5Joint", (0, 0.13, 0), QRotYM180, RotationChannels());
        Add("HeadTip", MJointType.HeadTip, "HeadJoint", (0, 0.16, 0), QIdentity, []);

        AddArm(Add, "Left", QRotXM90.Multiply(QRotYM90), QRotY90, -1);
        AddArm(Add, "Right", QRotX90.Multiply(QRotY90), QRotYM90, 1);

        AddLeg(Add, "Left", -1);
        AddLeg(Add, "Right", 1);
        return joints;
    }

    /// <summary>An avatar description whose zero posture is <see cref="GetDefaultJointList"/> (unit offsets, not scaled).</summary>
    /// <param name="avatarID">The avatar ID to put into the description and its zero posture.</param>
    /// <returns>A new description with an empty Properties map.</returns>
    public static MAvatarDescription CreateDefaultDescription(string avatarID)
    {
        ArgumentNullException.ThrowIfNull(avatarID);
        return new MAvatarDescription(avatarID, new MAvatarPosture(avatarID, GetDefaultJointList())) { Properties = [] };
    }

    private delegate void AddJoint(string id, MJointType type, string? parent, (double X, double Y, double Z) offset, MQuaternion rotation, List<MChannel> channels);

    private static void AddArm(AddJoint add, string side, MQuaternion shoulderRotation, MQuaternion forearmRotation, int zSign)
    {
        var type = (string name) => Enum.Parse<MJointType>(side + name);
        add(side + "Shoulder", type("Shoulder"), "T1T2Joint", (0, 0, zSign), shoulderRotation, RootChannels());
        add(side + "Elbow", type("Elbow"), side + "Shoulder", (0, 1, 0), forearmRotation, RotationChannels());
        add(side + "Wrist", type("Wrist"), side + "Elbow", (0, 1, 0), forearmRotation, RotationChannels());

        // Fingers hang off the wrist in the order Middle, Index, Ring, Little (Proximal → Meta → Distal → Tip), then
        // the thumb (Mid → Meta → Carpal → Tip); the wrist's base offsets are assigned by scaling in that order.
        foreach (var finger in new[] { "Middle", "Index", "Ring", "Little" })
        {
            var prefix = side + finger;
            add(prefix + "Proximal", type(finger + "Proximal"), side + "Wrist", (0, 1, 0), QIdentity, RootChannels());
            add(prefix + "Meta", type(finger + "Meta"), prefix + "Proximal", (0, 1, 0), QIdentity, RotationChannels());
            add(prefix + "Distal", type(finger + "Distal"), prefix + "Meta", (0, 1, 0), QIdentity, RotationChannels());
            add(prefix + "Tip", type(finger + "Tip"), prefix + "Distal", (0, 0.03, 0), QIdentity, []);
        }

        var thumb = side + "Thumb";
        var thumbRotation = new MQuaternion(zSign * 0.3826834559, 0, 0, 0.9238795042);
        add(thumb + "Mid", type("ThumbMid"), side + "Wrist", (0, 1, 0), thumbRotation, RootChannels());
        add(thumb + "Meta", type("ThumbMeta"), thumb + "Mid", (0, 1, 0), QIdentity, RotationChannels());
        add(thumb + "Carpal", type("ThumbCarpal"), thumb + "Meta", (0, 1, 0), QIdentity, RotationChannels());
        add(thumb + "Tip", type("ThumbTip"), thumb + "Carpal", (0, 0.03, 0), QIdentity, []);
    }

    private static void AddLeg(AddJoint add, string side, int zSign)
    {
        var type = (string name) => Enum.Parse<MJointType>(side + name);
        add(side + "Hip", type("Hip"), PelvisId, (0, 0, zSign), QRotZ180, RotationChannels());
        add(side + "Knee", type("Knee"), side + "Hip", (0, 1, 0), QIdentity, RotationChannels());
        add(side + "Ankle", type("Ankle"), side + "Knee", (0, 1, 0), new MQuaternion(0, 0, -0.5373, 0.84339), RotationChannels());
        add(side + "Ball", type("Ball"), side + "Ankle", (0, 1, 0), new MQuaternion(0, 0, -0.2164396197, 0.9762960076), RotationChannels());
        add(side + "BallTip", type("BallTip"), side + "Ball", (0, 0.08, 0), QIdentity, []);
    }
}
