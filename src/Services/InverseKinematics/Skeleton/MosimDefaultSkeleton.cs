using MMICSharp.Common;
using MMIStandard;

namespace MMIServices.InverseKinematics.Skeleton;

/// <summary>
/// MOSIM's default intermediate skeleton with its default proportions: the avatar a MOSIM target engine describes
/// when it does not scale the skeleton to a character (pelvis 0.92 m above the root, right shoulder at about
/// (0.18, 1.437, 0), upper arm 0.30 m and forearm 0.26 m, thigh 0.42 m, shank 0.41 m). The IK answers with it for an
/// avatar it was never set up for, since a posture alone carries the joint angles but not the segment lengths.
/// </summary>
/// <remarks>Joints, channels and offset rotations are those of <see cref="ISDescription.GetDefaultJointList"/> (the
/// 258-value PostureData layout); only the offset positions differ from its unit lengths.</remarks>
public static class MosimDefaultSkeleton
{
    /// <summary>Height of the pelvis joint above the root in the zero posture (metres).</summary>
    public const double PelvisHeight = 0.92;

    /// <summary>Pelvis-to-head-joint length the spine fractions of the intermediate skeleton are applied to (metres).</summary>
    public const double SpineLength = 0.68;

    // Offset position per joint ID (metres, in the parent's global frame); joints not listed keep (0, 0, 0).
    private static readonly Dictionary<string, (double X, double Y, double Z)> Offsets = BuildOffsets();

    /// <summary>The description of an avatar with MOSIM's default skeleton.</summary>
    /// <param name="avatarId">The avatar ID of the description and its zero posture.</param>
    /// <returns>A new description with 64 joints and an empty Properties map.</returns>
    /// <exception cref="ArgumentException"><paramref name="avatarId"/> is null or empty.</exception>
    public static MAvatarDescription CreateDescription(string avatarId)
    {
        if (string.IsNullOrEmpty(avatarId))
        {
            throw new ArgumentException("The avatar ID must not be empty.", nameof(avatarId));
        }

        var joints = ISDescription.GetDefaultJointList();
        foreach (var joint in joints)
        {
            var (x, y, z) = Offsets.GetValueOrDefault(joint.ID);
            joint.Position = new MVector3(x, y, z);
        }

        return new MAvatarDescription(avatarId, new MAvatarPosture(avatarId, joints)) { Properties = [] };
    }

    private static Dictionary<string, (double X, double Y, double Z)> BuildOffsets()
    {
        var offsets = new Dictionary<string, (double X, double Y, double Z)>(StringComparer.Ordinal)
        {
            [ISDescription.PelvisId] = (0, PelvisHeight, 0),
            ["S1L5Joint"] = (0, 0.18 * SpineLength, 0),
            ["T12L1Joint"] = (0, 0.15 * SpineLength, 0),
            ["T1T2Joint"] = (0, 0.43 * SpineLength, 0),
            ["C4C5Joint"] = (0, 0.11 * SpineLength, 0),
            ["HeadJoint"] = (0, 0.13 * SpineLength, 0),
            ["HeadTip"] = (0, 0.16, 0),
        };

        // Finger chains: wrist to proximal, proximal to meta, meta to distal, distal to tip (metres, along the hand).
        var fingers = new (string Name, double Palm, double P1, double P2, double Tip)[]
        {
            ("Middle", 0.095, 0.045, 0.03, 0.03),
            ("Index", 0.09, 0.04, 0.025, 0.03),
            ("Ring", 0.085, 0.04, 0.025, 0.03),
            ("Little", 0.08, 0.03, 0.02, 0.03),
        };

        foreach (var (side, sign) in new[] { ("Left", -1.0), ("Right", 1.0) })
        {
            offsets[side + "Shoulder"] = (0, 0, sign * 0.18);
            offsets[side + "Elbow"] = (0, 0.30, 0);
            offsets[side + "Wrist"] = (0, 0.26, 0);
            foreach (var (name, palm, p1, p2, tip) in fingers)
            {
                offsets[side + name + "Proximal"] = (0, palm, 0);
                offsets[side + name + "Meta"] = (0, p1, 0);
                offsets[side + name + "Distal"] = (0, p2, 0);
                offsets[side + name + "Tip"] = (0, tip, 0);
            }

            offsets[side + "ThumbMid"] = (0, 0.04, 0);
            offsets[side + "ThumbMeta"] = (0, 0.035, 0);
            offsets[side + "ThumbCarpal"] = (0, 0.03, 0);
            offsets[side + "ThumbTip"] = (0, 0.03, 0);
            offsets[side + "Hip"] = (0, 0, sign * 0.09);
            offsets[side + "Knee"] = (0, 0.42, 0);
            offsets[side + "Ankle"] = (0, 0.41, 0);
            offsets[side + "Ball"] = (0, 0.13, 0);
            offsets[side + "BallTip"] = (0, 0.08, 0);
        }

        return offsets;
    }
}
