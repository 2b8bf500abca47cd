using MMICSharp.Common.Numerics;
using MMUs.BlendReach.Kinematics;

namespace MMUs.BlendReach.Synthesis;

/// <summary>Synthesises natural right-arm reaches on the intermediate skeleton, standing in for motion capture: the
/// wrist moves with minimum-jerk timing (Flash &amp; Hogan 1985) along an arc about the shoulder from the rest pose to
/// the reach point, the arm is solved
/// with analytic two-bone IK with the elbow swivelled down, out and back, the shoulder lifts and protracts a little, and
/// the torso turns and leans in proportion to the progress of the reach.</summary>
internal sealed class ReachSynthesizer
{
    public const double FrameRate = 30;

    private readonly SkeletonModel _skeleton;
    private readonly ArmChain _arm;
    private readonly Vector3D[] _gp;
    private readonly QuaternionD[] _gr;

    public ReachSynthesizer(SkeletonModel skeleton)
    {
        _skeleton = skeleton;
        _arm = new ArmChain(skeleton, ReachSide.Right);
        _gp = new Vector3D[skeleton.Count];
        _gr = new QuaternionD[skeleton.Count];
    }

    /// <summary>Minimum-jerk progress 10τ³ − 15τ⁴ + 6τ⁵: zero velocity and acceleration at both ends.</summary>
    public static double MinimumJerk(double tau)
    {
        tau = Math.Clamp(tau, 0, 1);
        return tau * tau * tau * (10 + (tau * ((6 * tau) - 15)));
    }

    /// <summary>Like <see cref="Synthesize"/>, but lengthens the motion until no joint turns more than
    /// <paramref name="maxDegreesPerFrame"/> between two frames: large reaches take longer, as they do for people.</summary>
    public (List<Pose> Frames, ReachClipSpec Spec) SynthesizePaced(ReachClipSpec spec, double maxDegreesPerFrame = 8)
    {
        var frames = Synthesize(spec);
        for (var attempt = 0; attempt < 5; attempt++)
        {
            var turn = MaxTurnDegrees(frames);
            if (turn <= maxDegreesPerFrame)
            {
                break;
            }

            spec = spec with { DurationSeconds = Math.Round(spec.DurationSeconds * turn / maxDegreesPerFrame * 1.02, 2) };
            frames = Synthesize(spec);
        }

        return (frames, spec);
    }

    /// <summary>The largest change of any joint's global rotation between two consecutive frames, in degrees.</summary>
    public double MaxTurnDegrees(IReadOnlyList<Pose> frames)
    {
        var a = new QuaternionD[_skeleton.Count];
        var b = new QuaternionD[_skeleton.Count];
        var gp = new Vector3D[_skeleton.Count];
        var max = 0.0;
        _skeleton.Forward(frames[0], gp, a);
        for (var f = 1; f < frames.Count; f++)
        {
            _skeleton.Forward(frames[f], gp, b);
            for (var j = 0; j < _skeleton.Count; j++)
            {
                max = Math.Max(max, QuaternionD.AngleRadians(a[j], b[j]) * 180 / Math.PI);
            }

            (a, b) = (b, a);
        }

        return max;
    }

    /// <summary>The frames of one clip at <see cref="FrameRate"/>, both ends included.</summary>
    public List<Pose> Synthesize(ReachClipSpec spec)
    {
        var count = (int)Math.Round(spec.DurationSeconds * FrameRate) + 1;
        var armLength = _arm.UpperLength + _arm.LowerLength;
        var shoulder0 = _skeleton.ZeroGlobalPosition[_arm.Shoulder];
        var rest = shoulder0 + (new Vector3D(0.05, -0.965, 0.07) * armLength);
        var az = spec.AzimuthDegrees * Math.PI / 180;
        var el = spec.ElevationDegrees * Math.PI / 180;
        var direction = new Vector3D(Math.Sin(az) * Math.Cos(el), Math.Sin(el), Math.Cos(az) * Math.Cos(el));
        var goal = spec.IsIdle ? rest : shoulder0 + (direction * (spec.ReachFraction * armLength));

        // Bow the path away from the body so reaches across and behind do not cut through the hip.
        var outward = new Vector3D(1, 0.2, spec.AzimuthDegrees > 100 ? -0.3 : 0.2).Normalized();
        // The elbow's swivel is measured from a reference carried along with the arm direction (parallel transport from
        // one base direction), which is smooth everywhere except straight across the back, where a right arm never
        // points; the swivel angle is interpolated between the natural elbow directions at the start and the end.
        // A fixed pole instead flips the swivel, and twists the forearm by tens of degrees in a frame, when the arm
        // sweeps past the pole.
        var swivelStart = SwivelAngle(rest - shoulder0, Pole(spec, 0));
        var swivelEnd = SwivelAngle(goal - shoulder0, Pole(spec, 1));
        if (swivelEnd - swivelStart > Math.PI)
        {
            swivelEnd -= 2 * Math.PI;
        }
        else if (swivelEnd - swivelStart < -Math.PI)
        {
            swivelEnd += 2 * Math.PI;
        }

        var frames = new List<Pose>(count);
        for (var f = 0; f < count; f++)
        {
            var s = spec.IsIdle ? 0 : MinimumJerk(f / (double)(count - 1));
            var pose = _skeleton.NewPose();
            ApplyTorso(pose, spec, s);
            ApplyShoulder(pose, spec, s);
            // Around the shoulder rather than straight: the straight line from a hanging arm to a high target passes
            // close to the shoulder, where the arm's direction (and the humerus with it) would whip round.
            var direction0 = (rest - shoulder0).Normalized();
            var direction1 = (goal - shoulder0).Normalized();
            var radius = ((1 - s) * (rest - shoulder0).Length) + (s * (goal - shoulder0).Length);
            var arc = shoulder0 + (Slerp(direction0, direction1, s) * radius);
            var wrist = arc + (outward * (0.03 * Math.Sin(Math.PI * s) * (spec.IsIdle ? 0 : 1)));
            _skeleton.Forward(pose, _gp, _gr);
            var u = (wrist - _gp[_arm.Shoulder]).Normalized();
            var pole = QuaternionD.FromAxisAngleRadians(u, swivelStart + ((swivelEnd - swivelStart) * s)) * ReferencePole(u);
            _arm.SolveIk(pose, wrist, pole, _gp, _gr);

            // A slight wrist extension as the hand approaches, as when preparing to grasp.
            _skeleton.Forward(pose, _gp, _gr);
            var wristFrame = _gr[_arm.Elbow] * _skeleton.OffsetRotation[_arm.Wrist];
            var hinge = _gr[_arm.Shoulder] * _arm.HingeInUpperArm;
            var extension = QuaternionD.FromAxisAngleRadians(hinge, -0.25 * s);
            pose.Rotation[_arm.Wrist] = _skeleton.LocalFromGlobal(_arm.Wrist, _gr[_arm.Elbow], extension * wristFrame);
            frames.Add(pose);
        }

        return frames;
    }

    private static readonly Vector3D SwivelBase = new Vector3D(1, 0.2, 0.6).Normalized();
    private static readonly Vector3D SwivelBasePole = Orthogonal(new Vector3D(0, -1, -0.3), SwivelBase);

    private static Vector3D Slerp(Vector3D a, Vector3D b, double t)
    {
        var angle = Math.Acos(Math.Clamp(Vector3D.Dot(a, b), -1, 1));
        if (angle < 1e-9)
        {
            return a;
        }

        var sin = Math.Sin(angle);
        return (a * (Math.Sin((1 - t) * angle) / sin)) + (b * (Math.Sin(t * angle) / sin));
    }

    private static Vector3D Orthogonal(Vector3D v, Vector3D axis)
    {
        var a = axis.Normalized();
        return (v - (a * Vector3D.Dot(v, a))).Normalized();
    }

    private static Vector3D ReferencePole(Vector3D armDirection) => QuaternionD.FromTo(SwivelBase, armDirection) * SwivelBasePole;

    private static double SwivelAngle(Vector3D armDirection, Vector3D pole)
    {
        var u = armDirection.Normalized();
        var r = ReferencePole(u);
        var p = Orthogonal(pole, u);
        return Math.Atan2(Vector3D.Dot(Vector3D.Cross(r, p), u), Vector3D.Dot(r, p));
    }

    private static Vector3D Pole(ReachClipSpec spec, double s)
    {
        // The elbow hangs down and slightly back at rest; for high reaches it swings outwards.
        var up = Math.Max(0, spec.ElevationDegrees) / 48.0 * s;
        return new Vector3D(0.35 + (0.5 * up), -1 + (0.3 * up), -0.35).Normalized();
    }

    private void ApplyTorso(Pose pose, ReachClipSpec spec, double s)
    {
        // Turn (about up), lean (about right) and side lean (about forward) in the body frame, spread over the three
        // spine joints in the proportions of their mobility; each joint takes its share of the cumulative rotation.
        const double toRad = Math.PI / 180;
        var total = QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, spec.TwistDegrees * toRad * s)
            * QuaternionD.FromAxisAngleRadians(Vector3D.UnitX, spec.LeanDegrees * toRad * s)
            * QuaternionD.FromAxisAngleRadians(Vector3D.UnitZ, -spec.SideLeanDegrees * toRad * s);
        var shares = new[] { 0.25, 0.6, 1.0 };
        var spine = _arm.Spine;
        _skeleton.Forward(pose, _gp, _gr);
        var parentGlobal = _gr[_skeleton.Parent[spine[0]]];
        for (var k = 0; k < spine.Length; k++)
        {
            var j = spine[k];
            var delta = QuaternionD.Slerp(QuaternionD.Identity, total, shares[k]);
            var global = delta * _skeleton.ZeroGlobalRotation[j];
            pose.Rotation[j] = _skeleton.LocalFromGlobal(j, parentGlobal, global);
            parentGlobal = parentGlobal * _skeleton.OffsetRotation[j] * pose.Rotation[j];
        }
    }

    private void ApplyShoulder(Pose pose, ReachClipSpec spec, double s)
    {
        // Shoulder girdle: elevation for high reaches, protraction for reaches in front; a centimetre or two.
        if (spec.IsIdle)
        {
            return;
        }

        var up = 0.02 * Math.Max(0, spec.ElevationDegrees / 48.0) * s;
        var forward = 0.015 * Math.Max(0, Math.Cos(spec.AzimuthDegrees * Math.PI / 180)) * s;
        var back = 0.01 * Math.Max(0, -Math.Cos(spec.AzimuthDegrees * Math.PI / 180)) * s;
        _skeleton.Forward(pose, _gp, _gr);
        var shoulder = _arm.Shoulder;
        var parentGlobal = _gr[_skeleton.Parent[shoulder]];
        var bodyDelta = parentGlobal * _skeleton.ZeroGlobalRotation[_skeleton.Parent[shoulder]].Inverse;
        var world = bodyDelta * new Vector3D(0, up, forward - back);
        pose.Translation[shoulder] = (parentGlobal * _skeleton.OffsetRotation[shoulder]).Inverse * world;
    }
}
