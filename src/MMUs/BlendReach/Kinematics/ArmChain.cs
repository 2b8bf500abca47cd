using MMICSharp.Common.Numerics;
using MMIStandard;

namespace MMUs.BlendReach.Kinematics;

/// <summary>The joints a reach drives on one side and the analytic two-bone arm IK on them.</summary>
internal sealed class ArmChain
{
    public ArmChain(SkeletonModel skeleton, ReachSide side)
    {
        Skeleton = skeleton;
        Side = side;
        var left = side == ReachSide.Left;
        Pelvis = skeleton[MJointType.PelvisCentre];
        Spine = [skeleton[MJointType.S1L5Joint], skeleton[MJointType.T12L1Joint], skeleton[MJointType.T1T2Joint]];
        Shoulder = skeleton[left ? MJointType.LeftShoulder : MJointType.RightShoulder];
        Elbow = skeleton[left ? MJointType.LeftElbow : MJointType.RightElbow];
        Wrist = skeleton[left ? MJointType.LeftWrist : MJointType.RightWrist];
        var prefix = left ? "Left" : "Right";
        var hand = new List<int>();
        for (var i = 0; i < skeleton.Count; i++)
        {
            var name = skeleton.Types[i].ToString();
            if (name.StartsWith(prefix, StringComparison.Ordinal) && IsFinger(name))
            {
                hand.Add(i);
            }
        }

        Driven = [.. Spine, Shoulder, Elbow, Wrist, .. hand];
        UpperLength = Vector3D.Distance(skeleton.ZeroGlobalPosition[Shoulder], skeleton.ZeroGlobalPosition[Elbow]);
        LowerLength = Vector3D.Distance(skeleton.ZeroGlobalPosition[Elbow], skeleton.ZeroGlobalPosition[Wrist]);

        // The elbow's hinge in the upper arm's own frame, from the zero posture (a T-pose): with the humerus in neutral
        // rotation, flexing the elbow brings the forearm forward (+Z), so the hinge is upper-arm direction × forward.
        var d0 = (skeleton.ZeroGlobalPosition[Elbow] - skeleton.ZeroGlobalPosition[Shoulder]).Normalized();
        var hinge0 = Vector3D.Cross(d0, Vector3D.UnitZ).Normalized();
        HingeInUpperArm = skeleton.ZeroGlobalRotation[Shoulder].Inverse * hinge0;
        ChainToWrist = BuildChain(skeleton, Wrist);
    }

    public SkeletonModel Skeleton { get; }

    public ReachSide Side { get; }

    public int Pelvis { get; }

    public int[] Spine { get; }

    public int Shoulder { get; }

    public int Elbow { get; }

    public int Wrist { get; }

    /// <summary>Every joint whose local values the reach sets: the spine to T1T2, the arm and the hand.</summary>
    public int[] Driven { get; }

    /// <summary>Pelvis → … → wrist, root excluded, for a partial forward pass.</summary>
    public int[] ChainToWrist { get; }

    public double UpperLength { get; }

    public double LowerLength { get; }

    public Vector3D HingeInUpperArm { get; }

    /// <summary>Wrist position in the pelvis frame (right, up, forward as in the zero posture), computed from the
    /// pelvis down the chain only (the table's hot path).</summary>
    public Vector3D WristInPelvisFrame(Pose pose)
    {
        var s = Skeleton;
        var gr = BodyAxes(pose, out var pelvisRotation);
        var gp = Vector3D.Zero;
        var rot = pelvisRotation;
        for (var k = 1; k < ChainToWrist.Length; k++)
        {
            var i = ChainToWrist[k];
            var frame = rot * s.OffsetRotation[i];
            gp = (rot * s.Offset[i]) + (frame * pose.Translation[i]) + gp;
            rot = frame * pose.Rotation[i];
        }

        return gr.Inverse * gp;
    }

    /// <summary>The pelvis' body axes <c>B = G_pelvis·G0_pelvis⁻¹</c> (right, up, forward are B·X, B·Y, B·Z).</summary>
    public QuaternionD BodyAxes(Pose pose, out QuaternionD pelvisRotation)
    {
        var s = Skeleton;
        var root = s.Parent[Pelvis];
        var rootRotation = root < 0 ? QuaternionD.Identity : s.OffsetRotation[root] * pose.Rotation[root];
        pelvisRotation = rootRotation * s.OffsetRotation[Pelvis] * pose.Rotation[Pelvis];
        return pelvisRotation * s.ZeroGlobalRotation[Pelvis].Inverse;
    }

    /// <summary>Sets shoulder and elbow so the wrist reaches <paramref name="target"/> (world), with the elbow displaced
    /// from the shoulder–wrist line towards <paramref name="pole"/> (world direction). The wrist keeps its local
    /// rotation, so the hand follows the forearm. Targets out of reach are approached along the same line.</summary>
    public void SolveIk(Pose pose, Vector3D target, Vector3D pole, Vector3D[] gp, QuaternionD[] gr)
    {
        var s = Skeleton;
        s.Forward(pose, gp, gr);
        var shoulderPos = gp[Shoulder];
        var parentRot = gr[s.Parent[Shoulder]];
        var a = UpperLength;
        var b = LowerLength;
        var toTarget = target - shoulderPos;
        var d = Math.Clamp(toTarget.Length, Math.Abs(a - b) + 1e-6, (a + b) * 0.9999);
        var u = toTarget.Normalized();
        var v = (pole - (u * Vector3D.Dot(pole, u))).Normalized();
        if (v.LengthSquared < 0.5)
        {
            v = Vector3D.Cross(u, Vector3D.UnitX).Normalized();
        }

        var cosBeta = Math.Clamp(((a * a) + (d * d) - (b * b)) / (2 * a * d), -1, 1);
        var beta = Math.Acos(cosBeta);
        var elbowPos = shoulderPos + (((u * Math.Cos(beta)) + (v * Math.Sin(beta))) * a);
        var wristPos = shoulderPos + (u * d);
        var upperDir = (elbowPos - shoulderPos).Normalized();
        var lowerDir = (wristPos - elbowPos).Normalized();

        // cross(upper, lower) = −cross(u, v)·(positive factor) for any bend, so this hinge never flips near a straight arm.
        var hinge = -Vector3D.Cross(u, v).Normalized();

        var shoulderFrame = parentRot * s.OffsetRotation[Shoulder];
        var shoulderGlobal = QuaternionD.Align(shoulderFrame * Vector3D.UnitY, shoulderFrame * HingeInUpperArm, upperDir, hinge) * shoulderFrame;
        pose.Rotation[Shoulder] = s.LocalFromGlobal(Shoulder, parentRot, shoulderGlobal);
        shoulderGlobal = shoulderFrame * pose.Rotation[Shoulder];

        var elbowFrame = shoulderGlobal * s.OffsetRotation[Elbow];
        var elbowGlobal = QuaternionD.Align(elbowFrame * Vector3D.UnitY, shoulderGlobal * HingeInUpperArm, lowerDir, hinge) * elbowFrame;
        pose.Rotation[Elbow] = s.LocalFromGlobal(Elbow, shoulderGlobal, elbowGlobal);
    }

    /// <summary>The direction (world) in which the elbow currently sits off the shoulder–wrist line.</summary>
    public Vector3D CurrentPole(Vector3D[] gp)
    {
        var u = (gp[Wrist] - gp[Shoulder]).Normalized();
        var e = gp[Elbow] - gp[Shoulder];
        return (e - (u * Vector3D.Dot(e, u))).Normalized();
    }

    private static bool IsFinger(string name) =>
        name.Contains("Thumb", StringComparison.Ordinal) || name.Contains("Index", StringComparison.Ordinal) || name.Contains("Middle", StringComparison.Ordinal)
        || name.Contains("Ring", StringComparison.Ordinal) || name.Contains("Little", StringComparison.Ordinal);

    private static int[] BuildChain(SkeletonModel s, int joint)
    {
        var chain = new List<int>();
        for (var j = joint; j >= 0; j = s.Parent[j])
        {
            chain.Add(j);
        }

        chain.Reverse();
        var pelvisIndex = chain.IndexOf(s[MJointType.PelvisCentre]);
        return [.. chain.Skip(pelvisIndex)];
    }
}

/// <summary>Which hand reaches.</summary>
internal enum ReachSide
{
    Right,
    Left,
}
