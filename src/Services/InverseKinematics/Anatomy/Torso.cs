using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Skeleton;
using MMIStandard;

namespace MMIServices.InverseKinematics.Anatomy;

/// <summary>
/// The spine (S1L5 → T12L1 → T1T2) and the neck and head (C4C5 → HeadJoint) of the intermediate skeleton, with the
/// anatomical axes of each joint in its own frame and how a bend of the whole spine is shared between its joints.
/// </summary>
internal sealed class Torso
{
    // Share of the spine's flexion, side bend and axial rotation per joint (lumbar bends most, thoracic twists most).
    private static readonly (double Flex, double Lateral, double Axial)[] Shares =
        [(0.40, 0.35, 0.20), (0.30, 0.35, 0.35), (0.30, 0.30, 0.45)];

    private Torso(SkeletonModel s, int pelvis, int[] spine, int neck, int head)
    {
        Pelvis = pelvis;
        Spine = spine;
        Top = spine[^1];
        Neck = neck;
        Head = head;
        FlexAxis = new Vector3D[spine.Length];
        LateralAxis = new Vector3D[spine.Length];
        AxialAxis = new Vector3D[spine.Length];
        Share = new (double, double, double)[spine.Length];
        for (var k = 0; k < spine.Length; k++)
        {
            var toLocal = s.ZeroRotation[spine[k]].Conjugate;
            FlexAxis[k] = toLocal * BodyFlexAxis;
            LateralAxis[k] = toLocal * BodyLateralAxis;
            AxialAxis[k] = toLocal * BodyAxialAxis;
            Share[k] = Shares[k];
        }
    }

    /// <summary>Bending forward turns up towards forward: a positive turn about right (+X).</summary>
    public static Vector3D BodyFlexAxis { get; } = Vector3D.UnitX;

    /// <summary>Bending to the right turns up towards right: a positive turn about up × right = −Z.</summary>
    public static Vector3D BodyLateralAxis { get; } = -Vector3D.UnitZ;

    /// <summary>Turning to the right turns forward towards right: a positive turn about +Y.</summary>
    public static Vector3D BodyAxialAxis { get; } = Vector3D.UnitY;

    /// <summary>The pelvis joint the spine starts from.</summary>
    public int Pelvis { get; }

    /// <summary>S1L5, T12L1, T1T2.</summary>
    public int[] Spine { get; }

    /// <summary>T1T2, which carries the shoulders and the neck.</summary>
    public int Top { get; }

    /// <summary>C4C5, or −1.</summary>
    public int Neck { get; }

    /// <summary>HeadJoint, or −1.</summary>
    public int Head { get; }

    /// <summary>Per spine joint: the flexion axis in its frame.</summary>
    public Vector3D[] FlexAxis { get; }

    /// <summary>Per spine joint: the side-bend axis in its frame.</summary>
    public Vector3D[] LateralAxis { get; }

    /// <summary>Per spine joint: the axial-rotation axis in its frame.</summary>
    public Vector3D[] AxialAxis { get; }

    /// <summary>Per spine joint: its share of the spine's flexion, side bend and axial rotation.</summary>
    public (double Flex, double Lateral, double Axial)[] Share { get; }

    /// <summary>The torso of the skeleton, or null when it lacks the spine chain.</summary>
    public static Torso? TryCreate(SkeletonModel s)
    {
        var pelvis = s.IndexOf(MJointType.PelvisCentre);
        var spine = new[] { s.IndexOf(MJointType.S1L5Joint), s.IndexOf(MJointType.T12L1Joint), s.IndexOf(MJointType.T1T2Joint) };
        if (pelvis < 0 || spine.Any(i => i < 0) || s.Parent[spine[0]] != pelvis || s.Parent[spine[1]] != spine[0] || s.Parent[spine[2]] != spine[1]
            || spine.Any(i => !s.HasRotationChannels[i]))
        {
            return null;
        }

        var neck = s.IndexOf(MJointType.C4C5Joint);
        var head = s.IndexOf(MJointType.HeadJoint);
        if (neck < 0 || head < 0 || s.Parent[neck] != spine[2] || s.Parent[head] != neck || !s.HasRotationChannels[neck] || !s.HasRotationChannels[head])
        {
            neck = -1;
            head = -1;
        }

        return new Torso(s, pelvis, spine, neck, head);
    }
}
