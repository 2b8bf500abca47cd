using System.Globalization;
using MMIStandard;

namespace MMICSharp.Common;

/// <summary>
/// A ready-made <see cref="MAvatarDescription"/> of a standard adult: MOSIM's 64-joint intermediate skeleton
/// (<see cref="ISDescription.GetDefaultJointList"/>, same joints, channels and 258-value PostureData layout) with
/// realistic segment lengths instead of unit offsets, so MMU developers and tests need not build one by hand.
/// </summary>
/// <remarks>
/// The unit offsets are scaled the way MOSIM's retargeting does it (docs/wire.md §7.5), but from standard
/// anthropometric proportions of body height H (after Drillis &amp; Contini and Winter's segment tables, with the arm
/// lengths chosen so that the fingertip-to-fingertip arm span equals H). In the zero posture the avatar stands at the
/// origin on the ground plane y = 0, faces +Z (Unity forward) with its left side towards −X, and holds its arms
/// out sideways (T-pose). Heights of joint centres: hip 0.530 H, shoulder 0.810 H, head joint (skull base) 0.913 H,
/// top of head H, ankle 0.039 H; balls and toe tips rest on the ground.
/// </remarks>
public static class DefaultAvatar
{
    /// <summary>Default body height in metres (a standard adult).</summary>
    public const double DefaultBodyHeight = 1.75;

    /// <summary>Key in <see cref="MAvatarDescription.Properties"/> that records the body height (metres, invariant culture).</summary>
    public const string BodyHeightProperty = "BodyHeight";

    /// <summary>Height of the hip joint centres (and the pelvis joint) as a fraction of body height.</summary>
    public const double HipHeightRatio = 0.530;

    /// <summary>Height of the head joint (skull base) as a fraction of body height.</summary>
    public const double HeadJointHeightRatio = 0.913;

    /// <summary>Height of the shoulder joint centres as a fraction of body height.</summary>
    public const double ShoulderHeightRatio = 0.810;

    /// <summary>Half the distance between the shoulder joint centres, as a fraction of body height.</summary>
    public const double ShoulderHalfWidthRatio = 0.090;

    /// <summary>Half the distance between the hip joint centres, as a fraction of body height.</summary>
    public const double HipHalfWidthRatio = 0.051;

    /// <summary>Upper arm (shoulder to elbow) as a fraction of body height.</summary>
    public const double UpperArmRatio = 0.163;

    /// <summary>Forearm (elbow to wrist) as a fraction of body height.</summary>
    public const double ForearmRatio = 0.139;

    /// <summary>Hand (wrist to middle fingertip) as a fraction of body height.</summary>
    public const double HandRatio = 0.108;

    /// <summary>Thigh (hip to knee) as a fraction of body height.</summary>
    public const double ThighRatio = 0.245;

    /// <summary>Shank (knee to ankle) as a fraction of body height.</summary>
    public const double ShankRatio = 0.246;

    /// <summary>Ball of the foot to toe tip as a fraction of body height.</summary>
    public const double ToeRatio = 0.046;

    // Spine segments as fractions of pelvis-to-head-joint height (MOSIM's unit Y offsets, they add up to 1).
    private static readonly (string Id, double Fraction)[] Spine =
        [("S1L5Joint", 0.18), ("T12L1Joint", 0.15), ("T1T2Joint", 0.43), ("C4C5Joint", 0.11), ("HeadJoint", 0.13)];

    // Per finger: wrist-to-knuckle offset (Y along the hand, Z across it) and the three phalanx lengths, all × H.
    // The palm and phalanges of the middle finger add up to HandRatio.
    private static readonly (string Finger, double Palm, double Across, double P1, double P2, double P3)[] Fingers =
        [
            ("Middle", 0.054, 0.0, 0.026, 0.016, 0.012),
            ("Index", 0.052, 0.0114, 0.024, 0.014, 0.011),
            ("Ring", 0.050, -0.0114, 0.024, 0.015, 0.011),
            ("Little", 0.047, -0.0229, 0.019, 0.011, 0.010),
        ];

    /// <summary>Creates the description of a standard adult of the given body height.</summary>
    /// <param name="avatarId">Avatar ID of the description and its zero posture; default "default".</param>
    /// <param name="bodyHeightMetres">Standing height in metres (ground to top of head); default 1.75.</param>
    /// <returns>A new description; Properties holds <see cref="BodyHeightProperty"/>.</returns>
    /// <exception cref="ArgumentException"><paramref name="avatarId"/> is null or empty, or the height is not a positive finite number.</exception>
    public static MAvatarDescription Create(string avatarId = "default", double bodyHeightMetres = DefaultBodyHeight)
    {
        if (string.IsNullOrEmpty(avatarId))
        {
            throw new ArgumentException("The avatar ID must not be empty.", nameof(avatarId));
        }

        if (!double.IsFinite(bodyHeightMetres) || bodyHeightMetres <= 0)
        {
            throw new ArgumentOutOfRangeException(nameof(bodyHeightMetres), bodyHeightMetres, "The body height must be a positive number of metres.");
        }

        var h = bodyHeightMetres;
        var joints = ISDescription.GetDefaultJointList();
        var byId = joints.ToDictionary(j => j.ID, StringComparer.Ordinal);
        void Set(string id, double x, double y, double z) => byId[id].Position = new MVector3(x, y, z);

        Set(ISDescription.PelvisId, 0, HipHeightRatio * h, 0);

        var spineLength = (HeadJointHeightRatio - HipHeightRatio) * h;
        var t1t2Height = HipHeightRatio * h;
        foreach (var (id, fraction) in Spine)
        {
            Set(id, 0, fraction * spineLength, 0);
            if (id is "S1L5Joint" or "T12L1Joint" or "T1T2Joint")
            {
                t1t2Height += fraction * spineLength;
            }
        }

        Set("HeadTip", 0, (1 - HeadJointHeightRatio) * h, 0);

        foreach (var (side, sign) in new[] { ("Left", -1.0), ("Right", 1.0) })
        {
            // T1T2's frame keeps Y vertical, so the shoulder's Y offset is just the height difference (as B.5 does it).
            Set(side + "Shoulder", 0, (ShoulderHeightRatio * h) - t1t2Height, sign * ShoulderHalfWidthRatio * h);
            Set(side + "Elbow", 0, UpperArmRatio * h, 0);
            Set(side + "Wrist", 0, ForearmRatio * h, 0);

            // The two wrist frames are not mirror images across the body's midplane: local +Z points backward in the
            // left hand and forward in the right one, so the across-the-hand offsets change sign to keep the thumb
            // and index finger in front on both hands.
            var forward = sign;
            foreach (var (finger, palm, across, p1, p2, p3) in Fingers)
            {
                Set(side + finger + "Proximal", 0, palm * h, forward * across * h);
                Set(side + finger + "Meta", 0, p1 * h, 0);
                Set(side + finger + "Distal", 0, p2 * h, 0);
                Set(side + finger + "Tip", 0, p3 * h, 0);
            }

            Set(side + "ThumbMid", 0, 0.0114 * h, forward * 0.0114 * h);
            Set(side + "ThumbMeta", 0, 0.020 * h, 0);
            Set(side + "ThumbCarpal", 0, 0.017 * h, 0);
            Set(side + "ThumbTip", 0, 0.015 * h, 0);

            Set(side + "Hip", 0, 0, sign * HipHalfWidthRatio * h);
            Set(side + "Knee", 0, ThighRatio * h, 0);
            Set(side + "Ankle", 0, ShankRatio * h, 0);
            Set(side + "BallTip", 0, ToeRatio * h, 0);
        }

        PutBallsOnTheGround(avatarId, joints);

        var description = new MAvatarDescription(avatarId, new MAvatarPosture(avatarId, joints))
        {
            Properties = new Dictionary<string, string>(StringComparer.Ordinal) { [BodyHeightProperty] = h.ToString("R", CultureInfo.InvariantCulture) },
        };
        return description;
    }

    /// <summary>Sets the ankle-to-ball offsets so that the balls of the feet touch y = 0 exactly in the zero posture: the
    /// foot points down and forward at the angle of the ankle's offset rotation, and the drop is measured with the same
    /// forward kinematics the skeleton uses (MOSIM's rounded rotation constants make it differ slightly from the segment sum).</summary>
    private static void PutBallsOnTheGround(string avatarId, List<MJoint> joints)
    {
        var probe = new IntermediateSkeleton();
        probe.InitializeAnthropometry(new MAvatarDescription(avatarId, new MAvatarPosture(avatarId, joints)));
        foreach (var (ankle, ball) in new[] { (MJointType.LeftAnkle, "LeftBall"), (MJointType.RightAnkle, "RightBall") })
        {
            var ankleHeight = probe.GetGlobalJointPosition(avatarId, ankle).Y;
            var drop = -probe.GetGlobalJointRotation(avatarId, ankle).Multiply(new MVector3(0, 1, 0)).Y;
            joints.First(j => string.Equals(j.ID, ball, StringComparison.Ordinal)).Position = new MVector3(0, ankleHeight / drop, 0);
        }
    }
}
