using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Skeleton;
using MMIStandard;
using static MMIServices.InverseKinematics.Solving.RotationMath;

namespace MMIServices.InverseKinematics.Anatomy;

/// <summary>Arm or leg.</summary>
internal enum LimbKind
{
    Arm,
    Leg,
}

/// <summary>
/// One two-bone limb (shoulder–elbow–wrist or hip–knee–ankle) with its anatomical axes, all derived from the zero
/// posture, which the intermediate skeleton defines as a T-pose facing +Z with palms down and legs straight. Body axes
/// of the zero posture: right = +X, up = +Y, forward = +Z. Axes named "…InRoot/InMid/InEnd" are in that joint's own
/// local frame (the frame its PostureData rotation is applied in is the parent's; these are after it).
/// </summary>
internal sealed class Limb
{
    private static readonly Vector3D Up = Vector3D.UnitY;
    private static readonly Vector3D Forward = Vector3D.UnitZ;

    private Limb(SkeletonModel s, LimbKind kind, bool left, int root, int mid, int end, int endChild)
    {
        Kind = kind;
        IsLeft = left;
        Root = root;
        Mid = mid;
        End = end;
        RootParent = s.Parent[root];
        Upper = s.Offset[mid].Length;
        Lower = s.Offset[end].Length;
        BoneInRoot = s.Offset[mid].Normalized();
        TwistAxisInMid = s.Offset[end].Normalized();
        TwistAxisInEnd = s.OffsetRotation[end].Conjugate * TwistAxisInMid;

        var u0 = (s.ZeroPosition[mid] - s.ZeroPosition[root]).Normalized();
        var f0 = (s.ZeroPosition[end] - s.ZeroPosition[mid]).Normalized();
        Lateral = new Vector3D(Math.Sign(s.ZeroPosition[root].X - s.ZeroPosition[RootParent].X), 0, 0);
        if (Lateral.LengthSquared < 0.5)
        {
            Lateral = new Vector3D(left ? -1 : 1, 0, 0);
        }

        // Elbow flexion brings the forearm forward (in the palms-down T-pose the crease faces forward); knee flexion
        // takes the shank backward. A positive turn about a × b turns a towards b.
        var bendTowards = kind == LimbKind.Arm ? Forward : -Forward;
        var hinge0 = Vector3D.Cross(u0, bendTowards).Normalized();
        HingeInMid = s.ZeroRotation[mid].Conjugate * hinge0;
        HingeInRoot = s.OffsetRotation[mid] * HingeInMid;

        Vector3D flex0, dev0;
        if (kind == LimbKind.Arm)
        {
            // Palm faces down, thumb forward in the zero posture: flexion turns the hand towards the palm, radial
            // deviation towards the thumb.
            flex0 = Vector3D.Cross(f0, -Up);
            dev0 = Vector3D.Cross(f0, Forward);
            FlexPositive = HumanLimits.WristFlexion;
            FlexNegative = HumanLimits.WristExtension;
            DevPositive = HumanLimits.WristRadial;
            DevNegative = HumanLimits.WristUlnar;
            TwistLimit = HumanLimits.ForearmTwist;
            MaxFlexion = HumanLimits.ElbowFlexionMax;
            RootTwistLimit = HumanLimits.HumeralTwist;

            // Humeral rotation is measured from the arm hanging down with the crease forward.
            RootNeutral = QuaternionD.FromTo(u0, -Up) * s.ZeroRotation[root];
            PoleInBody = (-Up) + (Lateral * 0.5);
            FootForwardInEnd = Vector3D.Zero;
        }
        else
        {
            // Plantarflexion turns the foot (ankle → ball) downwards; inversion turns the sole towards the midline.
            var foot0 = endChild >= 0 ? (s.ZeroPosition[endChild] - s.ZeroPosition[end]).Normalized() : Forward;
            flex0 = Vector3D.Cross(foot0, -Up);
            dev0 = Vector3D.Cross(-Up, -Lateral);
            FlexPositive = HumanLimits.AnklePlantar;
            FlexNegative = HumanLimits.AnkleDorsal;
            DevPositive = HumanLimits.AnkleInversion;
            DevNegative = HumanLimits.AnkleEversion;
            TwistLimit = HumanLimits.ShankTwist;
            MaxFlexion = HumanLimits.KneeFlexionMax;
            RootTwistLimit = HumanLimits.HipTwist;
            RootNeutral = s.ZeroRotation[root];
            PoleInBody = Forward;
            FootForwardInEnd = s.ZeroRotation[end].Conjugate * Forward;
        }

        FlexAxisInEnd = s.ZeroRotation[end].Conjugate * Perpendicular(flex0, f0).Normalized();
        DevAxisInEnd = s.ZeroRotation[end].Conjugate * Perpendicular(dev0, f0).Normalized();

        // With the flexion limit the end cannot come closer to the root than the far side of a triangle whose angle
        // at the middle joint is 180° − MaxFlexion.
        MinReach = Math.Sqrt(Math.Max(0, (Upper * Upper) + (Lower * Lower) + (2 * Upper * Lower * Math.Cos(MaxFlexion))));
    }

    public LimbKind Kind { get; }

    public bool IsLeft { get; }

    /// <summary>Shoulder or hip.</summary>
    public int Root { get; }

    /// <summary>Elbow or knee.</summary>
    public int Mid { get; }

    /// <summary>Wrist or ankle.</summary>
    public int End { get; }

    /// <summary>The joint the limb hangs from (T1T2 or the pelvis); its body rotation is the limb's reference.</summary>
    public int RootParent { get; }

    /// <summary>Root to middle joint (metres).</summary>
    public double Upper { get; }

    /// <summary>Middle joint to end (metres).</summary>
    public double Lower { get; }

    /// <summary>Closest distance root–end the flexion limit allows (metres).</summary>
    public double MinReach { get; }

    /// <summary>Furthest distance root–end (metres), the limb straight.</summary>
    public double MaxReach => Upper + Lower;

    /// <summary>The upper bone's direction in the root's frame.</summary>
    public Vector3D BoneInRoot { get; }

    /// <summary>The hinge axis (positive turn = flexion) of the middle joint, in the root's frame.</summary>
    public Vector3D HingeInRoot { get; }

    /// <summary>The hinge axis in the middle joint's frame.</summary>
    public Vector3D HingeInMid { get; }

    /// <summary>The lower bone's direction in the middle joint's frame: the forearm's pronation axis.</summary>
    public Vector3D TwistAxisInMid { get; }

    /// <summary>The lower bone's direction in the end joint's frame.</summary>
    public Vector3D TwistAxisInEnd { get; }

    /// <summary>Wrist flexion / ankle plantarflexion axis in the end joint's frame.</summary>
    public Vector3D FlexAxisInEnd { get; }

    /// <summary>Radial deviation / inversion axis in the end joint's frame.</summary>
    public Vector3D DevAxisInEnd { get; }

    /// <summary>Outwards from the body's midline (±X in the zero posture).</summary>
    public Vector3D Lateral { get; }

    /// <summary>Where the elbow or knee naturally points, in body axes: the elbow down and out, the knee forward.</summary>
    public Vector3D PoleInBody { get; }

    /// <summary>The foot's forward direction in the ankle's frame (legs only).</summary>
    public Vector3D FootForwardInEnd { get; }

    /// <summary>Global rotation of the root joint in its neutral reference (zero-posture body axes).</summary>
    public QuaternionD RootNeutral { get; }

    public double MaxFlexion { get; }

    /// <summary>Lower-bone twist (pronation/supination, foot rotation) each way from neutral.</summary>
    public double TwistLimit { get; }

    public double FlexPositive { get; }

    public double FlexNegative { get; }

    public double DevPositive { get; }

    public double DevNegative { get; }

    public double RootTwistLimit { get; }

    /// <summary>The limb of the given side and kind, or null with a reason when the skeleton lacks it.</summary>
    public static Limb? TryCreate(SkeletonModel s, LimbKind kind, bool left, out string reason)
    {
        var side = left ? "Left" : "Right";
        var names = kind == LimbKind.Arm ? new[] { "Shoulder", "Elbow", "Wrist", "MiddleProximal" } : new[] { "Hip", "Knee", "Ankle", "Ball" };
        var indices = names.Select(n => s.IndexOf(Enum.Parse<MJointType>(side + n))).ToArray();
        for (var k = 0; k < 3; k++)
        {
            if (indices[k] < 0)
            {
                reason = $"the skeleton has no {side}{names[k]} joint";
                return null;
            }
        }

        if (s.Parent[indices[1]] != indices[0] || s.Parent[indices[2]] != indices[1] || s.Parent[indices[0]] < 0)
        {
            reason = $"{side}{names[0]}, {side}{names[1]} and {side}{names[2]} are not a parent–child chain below another joint";
            return null;
        }

        if (s.HasTranslationChannels[indices[1]] || s.HasTranslationChannels[indices[2]] || !s.HasRotationChannels[indices[0]]
            || !s.HasRotationChannels[indices[1]] || !s.HasRotationChannels[indices[2]])
        {
            reason = $"{side}{names[0]}–{names[2]} need rotation channels and no translation channels on the {names[1]} and {names[2]}";
            return null;
        }

        if (s.Offset[indices[1]].Length < 1e-6 || s.Offset[indices[2]].Length < 1e-6)
        {
            reason = $"a bone of the {side.ToLowerInvariant()} {kind.ToString().ToLowerInvariant()} has zero length";
            return null;
        }

        var endChild = indices[3] >= 0 && s.Parent[indices[3]] == indices[2] ? indices[3] : -1;
        reason = string.Empty;
        return new Limb(s, kind, left, indices[0], indices[1], indices[2], endChild);
    }
}
