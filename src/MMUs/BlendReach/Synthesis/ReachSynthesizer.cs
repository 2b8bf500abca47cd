using MMICSharp.Common.Numerics;
using MMUs.BlendReach.Kinematics;

namespace MMUs.BlendReach.Synthesis;

/// <summary>Synthesises natural right-arm reaches on the intermediate skeleton, standing in for motion capture: the
/// wrist moves with minimum-jerk timing (Flash &amp; Hogan 1985) along an arc about the shoulder from the rest pose to
/// the reach point, the arm is solved with analytic two-bone IK with the elbow swivelled down, out and back, the
/// shoulder lifts and protracts a little, and the torso turns and leans in proportion to the progress of the reach.</summary>
internal sealed class ReachSynthesizer
{
    public const double FrameRate = 30;

    /// <summary>The farthest the wrist goes from the shoulder on the way, as a fraction of the arm length.</summary>
    public const double MaxReach = 0.985;

    /// <summary>The wrist at rest, from the shoulder, in arm lengths: hanging, slightly forward and out.</summary>
    public static readonly Vector3D RestDirection = new(0.05, -0.965, 0.07);

    // The elbow's swivel is measured from a reference direction carried along with the arm (parallel transport from one
    // base arm direction, forward-out-down, where the natural elbow points down-back-out). The transport is smooth for
    // every arm direction except the one opposite the base, up and across behind the head, where a right arm never
    // points. A fixed pole, or "as low as possible", instead flips the elbow somewhere a right arm does reach (the
    // hairy-ball theorem: a tangent direction field on the sphere must vanish somewhere), and blends of clips on both
    // sides of such a flip twist the forearm.
    private static readonly Vector3D SwivelBase = Direction(45, -45);
    private static readonly Vector3D SwivelBasePole = Orthogonal(new Vector3D(0.3, -1, -0.5), SwivelBase);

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

    /// <summary>Unit direction of azimuth and elevation in degrees (the avatar's frame: +X right, +Y up, +Z forward).</summary>
    public static Vector3D Direction(double azimuthDegrees, double elevationDegrees)
    {
        var az = azimuthDegrees * Math.PI / 180;
        var el = elevationDegrees * Math.PI / 180;
        return new Vector3D(Math.Sin(az) * Math.Cos(el), Math.Sin(el), Math.Cos(az) * Math.Cos(el));
    }

    /// <summary>Minimum-jerk progress 10τ³ − 15τ⁴ + 6τ⁵: zero velocity and acceleration at both ends.</summary>
    public static double MinimumJerk(double tau)
    {
        tau = Math.Clamp(tau, 0, 1);
        return tau * tau * tau * (10 + (tau * ((6 * tau) - 15)));
    }

    /// <summary>Where the elbow naturally points, away from the shoulder–wrist line, when the wrist is in direction
    /// <paramref name="armDirection"/> from the right shoulder: down, back and a little out for most reaches, further
    /// out across the body and low down, out and forward overhead.</summary>
    /// <remarks>The transported reference already points down and back in front of the body and out above it; a bias
    /// towards the outside (and forward across the body) keeps the elbow clear of the torso. The bias depends on the
    /// direction only, faded out near straight down, so the clips of the grid's bottom row, which all reach straight
    /// down, get the same elbow. Low down across the body the across bias gives way: there the elbow stays back and
    /// out as it is straight down, because a blend of two clips whose elbows differ a lot swings the arm's direction
    /// off the line between them, which left targets a few degrees across from straight down out of reach.</remarks>
    public static Vector3D NaturalPole(Vector3D armDirection)
    {
        var u = armDirection.Normalized();
        var horizontal = Math.Sqrt((u.X * u.X) + (u.Z * u.Z));
        var fade = Math.Clamp(horizontal / 0.3, 0, 1);
        var azimuth = Math.Atan2(u.X, u.Z) * 180 / Math.PI;
        var elevation = Math.Asin(Math.Clamp(u.Y, -1, 1)) * 180 / Math.PI;
        var across = Math.Clamp(-azimuth / 45, 0, 1) * fade;
        var behind = Math.Clamp((azimuth - 90) / 35, 0, 1) * fade;
        var low = Math.Clamp(-elevation / 50, 0, 1);
        var high = Math.Clamp(elevation / 70, 0, 1);
        var bias = (0.35 + (0.6 * across * (1 - (0.9 * low))) + (0.3 * low) + (0.5 * behind)) * (1 - high);
        var outward = Orthogonal(new Vector3D(1, 0, 0.6 * across), u);
        return (ReferencePole(u) + (outward * bias)).Normalized();
    }

    /// <summary>Like <see cref="Synthesize"/>, but lengthens the motion until no joint turns more than
    /// <paramref name="maxDegreesPerFrame"/> between two frames: large reaches take longer, as they do for people.</summary>
    public (List<Pose> Frames, double Duration) SynthesizePaced(ReachClipSpec spec, double maxDegreesPerFrame = 8)
    {
        var duration = NaturalDuration(spec);
        var frames = Synthesize(spec, duration);
        for (var attempt = 0; attempt < 6; attempt++)
        {
            var turn = MaxTurnDegrees(frames);
            if (turn <= maxDegreesPerFrame)
            {
                break;
            }

            duration = Math.Round(duration * turn / maxDegreesPerFrame * 1.02, 2);
            frames = Synthesize(spec, duration);
        }

        return (frames, duration);
    }

    /// <summary>A reach's duration before pacing: about a second, longer the farther the hand travels.</summary>
    public double NaturalDuration(ReachClipSpec spec)
    {
        var rest = RestDirection.Normalized();
        var goal = Direction(spec.AzimuthDegrees, spec.ElevationDegrees);
        var angle = Math.Acos(Math.Clamp(Vector3D.Dot(rest, goal), -1, 1));
        return Math.Round(1.0 + (0.5 * angle / Math.PI) + (0.3 * Math.Abs(RestDirection.Length - spec.ReachFraction)), 2);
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

    /// <summary>The frames of one clip of <paramref name="durationSeconds"/> at <see cref="FrameRate"/>, both ends included.</summary>
    public List<Pose> Synthesize(ReachClipSpec spec, double durationSeconds)
    {
        var count = Math.Max(2, (int)Math.Round(durationSeconds * FrameRate) + 1);
        var armLength = _arm.UpperLength + _arm.LowerLength;
        var shoulder0 = _skeleton.ZeroGlobalPosition[_arm.Shoulder];
        var rest = shoulder0 + (RestDirection * armLength);
        var goalDirection = Direction(spec.AzimuthDegrees, spec.ElevationDegrees);
        var goal = shoulder0 + (goalDirection * (spec.ReachFraction * armLength));

        // Bow the path away from the body (forward when reaching across, back when reaching behind) so the hand does
        // not cut through the hip or the belly on its way.
        var across = Math.Clamp(-goalDirection.X / 0.7, 0, 1);
        var outward = new Vector3D(1 - (0.8 * across), 0.2, spec.AzimuthDegrees > 100 ? -0.3 : 0.3 + (0.7 * across)).Normalized();
        var swivelStart = SwivelAngle(rest - shoulder0, NaturalPole(rest - shoulder0));
        var swivelEnd = SwivelAngle(goal - shoulder0, NaturalPole(goal - shoulder0));
        if (swivelEnd - swivelStart > Math.PI)
        {
            swivelEnd -= 2 * Math.PI;
        }
        else if (swivelEnd - swivelStart < -Math.PI)
        {
            swivelEnd += 2 * Math.PI;
        }

        var direction0 = (rest - shoulder0).Normalized();
        var closest = ClosestApproach(rest - shoulder0, goal - shoulder0) / armLength;
        var straightness = Math.Clamp((closest - 0.2) / 0.25, 0, 0.8);
        var frames = new List<Pose>(count);
        for (var f = 0; f < count; f++)
        {
            var s = MinimumJerk(f / (double)(count - 1));
            var pose = _skeleton.NewPose();
            ApplyTorso(pose, goalDirection, spec.ReachFraction, s);
            ApplyShoulder(pose, goalDirection, s);

            // People move the hand along a nearly straight line; but the straight line from a hanging arm to a high
            // target passes close to the shoulder, where the arm's direction (and the humerus with it) would whip
            // round, so such paths bend into an arc about the shoulder.
            var radius = ((1 - s) * (rest - shoulder0).Length) + (s * (goal - shoulder0).Length);
            var arc = shoulder0 + (Slerp(direction0, goalDirection, s) * radius);
            var line = rest + ((goal - rest) * s);
            var wrist = arc + ((line - arc) * straightness) + (outward * (0.03 * Math.Sin(Math.PI * s)));
            _skeleton.Forward(pose, _gp, _gr);

            // Never quite straight: with the bow and the moving shoulder the path can pass beyond the arm's length, and
            // an arm the IK holds straight there would bend again all at once when the path comes back.
            var fromShoulder = wrist - _gp[_arm.Shoulder];
            if (fromShoulder.Length > MaxReach * armLength)
            {
                wrist = _gp[_arm.Shoulder] + (fromShoulder.Normalized() * (MaxReach * armLength));
            }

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

    /// <summary>How close the segment from <paramref name="a"/> to <paramref name="b"/> passes to the origin.</summary>
    private static double ClosestApproach(Vector3D a, Vector3D b)
    {
        var d = b - a;
        var t = d.LengthSquared < 1e-18 ? 0 : Math.Clamp(-Vector3D.Dot(a, d) / d.LengthSquared, 0, 1);
        return (a + (d * t)).Length;
    }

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

    private void ApplyTorso(Pose pose, Vector3D goal, double reach, double s)
    {
        // The torso helps in proportion to how far and where the hand goes: it turns towards reaches behind and across,
        // leans forward for reaches in front and low, and sideways for reaches low at the side. Turn (about up), lean
        // (about right) and side lean (about forward) in the body frame, spread over the three spine joints in the
        // proportions of their mobility; each joint takes its share of the cumulative rotation.
        const double toRad = Math.PI / 180;
        var horizontal = Math.Sqrt((goal.X * goal.X) + (goal.Z * goal.Z));
        var azimuth = Math.Atan2(goal.X, goal.Z) / toRad;
        var twist = horizontal * (azimuth >= 0 ? 0.15 * Math.Max(0, azimuth - 30) : 0.25 * azimuth) * (0.4 + (0.6 * reach));
        var lean = 7 * Math.Max(0, goal.Z) * (0.5 + Math.Max(0, -goal.Y)) * reach;
        var sideLean = 4 * Math.Max(0, goal.X) * Math.Max(0, -goal.Y) * reach;
        var total = QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, twist * toRad * s)
            * QuaternionD.FromAxisAngleRadians(Vector3D.UnitX, lean * toRad * s)
            * QuaternionD.FromAxisAngleRadians(Vector3D.UnitZ, -sideLean * toRad * s);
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

    private void ApplyShoulder(Pose pose, Vector3D goal, double s)
    {
        // Shoulder girdle: elevation for high reaches, protraction for reaches in front, retraction behind; 1–2 cm.
        var up = 0.02 * Math.Max(0, goal.Y) * s;
        var forward = 0.015 * Math.Max(0, goal.Z) * s;
        var back = 0.01 * Math.Max(0, -goal.Z) * s;
        _skeleton.Forward(pose, _gp, _gr);
        var shoulder = _arm.Shoulder;
        var parentGlobal = _gr[_skeleton.Parent[shoulder]];
        var bodyDelta = parentGlobal * _skeleton.ZeroGlobalRotation[_skeleton.Parent[shoulder]].Inverse;
        var world = bodyDelta * new Vector3D(0, up, forward - back);
        pose.Translation[shoulder] = (parentGlobal * _skeleton.OffsetRotation[shoulder]).Inverse * world;
    }
}
