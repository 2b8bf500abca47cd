using System.Runtime.InteropServices;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Anatomy;
using static MMIServices.InverseKinematics.Solving.RotationMath;

namespace MMIServices.InverseKinematics.Solving;

/// <summary>
/// Analytic two-bone IK for one arm or leg with a chosen swivel. The distance root–target fixes the hinge angle (law of
/// cosines); the limb's one free parameter is then the swivel φ, a turn of the whole limb about the root–target line.
/// For each φ the root's rotation follows, and, when the end's rotation is given, the lower bone's twist (pronation)
/// and the end's swing (wrist or ankle). φ is picked to keep every one of those within human limits, as close as
/// possible to the natural swivel (elbow down and out, knee over the foot): 32 samples over the full turn, then
/// golden-section refinement around the best. Frame to frame (a small step from the input) the swivel is tracked from
/// the input's instead, so consecutive frames do not flip.
/// </summary>
internal static class LimbSolver
{
    private const int Samples = 32;

    private const int RefineIterations = 24;

    // Above this angle from hanging down the humeral rotation range widens, reaching ±180° with the arm straight up.
    private static readonly double WidenFrom = Rad(120);
    private static readonly double WidenFromCos = Math.Cos(WidenFrom);

    // Weight of squared limit violation (radians²) against the swivel preference in the refinement.
    private const double ViolationWeight = 1e6;

    // Violations below this (radians) count as none.
    private const double Feasible = 1e-9;

    private const double SampleStep = Math.PI * 2 / Samples;

    // Frame to frame the swivel moves at most this far per call unless a limit forces it (radians, 3°).
    private const double TrackingStep = 3 * Math.PI / 180;

    // Frame to frame no swivel or forearm twist changes by more than this per call (radians, 10°), even when a limit
    // or an unreachable rotation would ask for a jump; the target is then met a few frames later.
    private const double TrackingJump = 10 * Math.PI / 180;

    // A change of the end's rotation up to this counts as a frame-to-frame step; tracking fades out up to twice it.
    private static readonly double SmallTurn = Rad(20);

    // The input's swivel counts as the one to track from this weight on (a bent input limb, a small step).
    private const double TrackingWeight = 0.5;

    // When no swivel keeps the limb within its limits, the weight of squared violation against the swivel preference:
    // the limb then gets as close to the limits as it can without turning far from natural (0.1 rad costs like 26°).
    private const double InfeasibleWeight = 50;

    /// <summary>Solves the limb in place: sets root, middle and (with a rotation) end joint rotations in the pose and
    /// updates the globals of the limb's subtree.</summary>
    /// <param name="state">The solve's pose and globals (current for everything above the limb).</param>
    /// <param name="limb">The limb.</param>
    /// <param name="target">Wanted end position (metres, world).</param>
    /// <param name="targetRotation">Wanted end global rotation, or null to keep the end's local rotation.</param>
    public static void Solve(SolveState state, Limb limb, Vector3D target, QuaternionD? targetRotation)
    {
        var setup = Prepare(state, limb, target, targetRotation);
        var phiStar = setup.CurrentWeight >= TrackingWeight ? Track(in setup) : Search(in setup);
        Evaluate(in setup, phiStar, out var candidate);
        Apply(state, limb, in setup, in candidate);
    }

    /// <summary>The whole turn: the most natural feasible swivel, refined up to the limits' edge; when none is
    /// feasible, the best trade-off of violation against naturalness.</summary>
    private static double Search(in Setup setup)
    {
        var bestPhi = 0.0;
        var bestPreference = double.PositiveInfinity;
        var bestTradeOff = double.PositiveInfinity;
        var tradeOffPhi = 0.0;
        for (var k = 0; k < Samples; k++)
        {
            var phi = (-Math.PI) + ((k + 0.5) * 2 * Math.PI / Samples);
            var violation = Evaluate(in setup, phi, out var sample);
            if (violation <= Feasible && sample.Preference < bestPreference)
            {
                bestPhi = phi;
                bestPreference = sample.Preference;
            }

            var tradeOff = (InfeasibleWeight * violation * violation) + sample.Preference;
            if (tradeOff < bestTradeOff)
            {
                bestTradeOff = tradeOff;
                tradeOffPhi = phi;
            }
        }

        return double.IsFinite(bestPreference)
            ? Refine(in setup, bestPhi - SampleStep, bestPhi + SampleStep, ViolationWeight)
            : Refine(in setup, tradeOffPhi - SampleStep, tradeOffPhi + SampleStep, InfeasibleWeight);
    }

    /// <summary>Frame to frame (the target a small step from the input's hand, the input limb bent): the swivel stays
    /// within <see cref="TrackingStep"/> of the input's, drifting towards natural; it leaves that window only when no
    /// swivel in it is feasible, and then for the nearest feasible one (the smallest jump). When no swivel is feasible
    /// at all it stays in the window with the least violation, so an unmet stretch of a path is still smooth.</summary>
    private static double Track(in Setup setup)
    {
        var centre = setup.CurrentPhi;
        var windowPhi = double.NaN;
        var windowPreference = double.PositiveInfinity;
        for (var k = 0; k <= 8; k++)
        {
            var phi = centre + (TrackingStep * ((k / 4.0) - 1));
            var violation = Evaluate(in setup, phi, out var sample);
            if (violation <= Feasible && sample.Preference < windowPreference)
            {
                windowPhi = phi;
                windowPreference = sample.Preference;
            }
        }

        if (!double.IsNaN(windowPhi))
        {
            return Refine(in setup, Math.Max(centre - TrackingStep, windowPhi - (TrackingStep / 4)), Math.Min(centre + TrackingStep, windowPhi + (TrackingStep / 4)), ViolationWeight);
        }

        var nearest = double.NaN;
        var nearestDistance = double.PositiveInfinity;
        for (var k = 0; k < Samples; k++)
        {
            var phi = (-Math.PI) + ((k + 0.5) * 2 * Math.PI / Samples);
            var distance = Math.Abs(WrapPi(phi - centre));
            if (distance < nearestDistance && Evaluate(in setup, phi, out _) <= Feasible)
            {
                nearest = phi;
                nearestDistance = distance;
            }
        }

        if (!double.IsNaN(nearest))
        {
            // Towards the edge of the feasible region nearest to the input's swivel, but by at most TrackingJump per
            // call: a person's elbow does not flip between two frames, so a far region is approached over several.
            var towards = centre + WrapPi(nearest - centre);
            var edge = towards - (Math.Sign(towards - centre) * SampleStep);
            if (Math.Abs(towards - centre) > TrackingJump)
            {
                var limit = centre + (Math.Sign(towards - centre) * TrackingJump);
                return Refine(in setup, Math.Min(centre, limit), Math.Max(centre, limit), ViolationWeight);
            }

            return Refine(in setup, Math.Min(towards, edge), Math.Max(towards, edge), ViolationWeight);
        }

        return Refine(in setup, centre - TrackingStep, centre + TrackingStep, ViolationWeight);
    }

    private static Setup Prepare(SolveState state, Limb limb, Vector3D target, QuaternionD? targetRotation)
    {
        var s = state.Model;
        var gp = state.Positions;
        var gr = state.Rotations;
        var root = gp[limb.Root];
        var body = gr[limb.RootParent] * s.ZeroRotation[limb.RootParent].Conjugate;
        var toTarget = target - root;
        var distance = toTarget.Length;
        Vector3D u;
        if (distance > 1e-9)
        {
            u = toTarget / distance;
        }
        else
        {
            // The target is at the root: keep the current direction of the limb.
            u = (gp[limb.End] - root).Normalized();
            if (u.LengthSquared < 0.5)
            {
                u = body * Vector3D.UnitZ;
            }
        }

        var a = limb.Upper;
        var b = limb.Lower;
        var d = Math.Clamp(distance, limb.MinReach, limb.MaxReach);
        var cosAlpha = Math.Clamp(((a * a) + (d * d) - (b * b)) / (2 * a * d), -1, 1);
        var sinAlpha = Math.Sqrt(1 - (cosAlpha * cosAlpha));

        // The natural pole: the elbow down and out, the knee towards where the foot points (or forward).
        var pole = body * limb.PoleInBody;
        if (limb.Kind == LimbKind.Leg && targetRotation is { } footRotation)
        {
            pole = (footRotation * limb.FootForwardInEnd) + (body * Vector3D.UnitZ);
        }

        var v0 = Perpendicular(pole, u);
        var naturalWeight = pole.LengthSquared > 0 ? v0.Length / pole.Length : 0;
        if (v0.LengthSquared < 1e-18)
        {
            v0 = Perpendicular(body * Vector3D.UnitZ, u);
            if (v0.LengthSquared < 1e-18)
            {
                v0 = AnyPerpendicular(u);
            }
        }

        v0 = v0.Normalized();
        var w0 = Vector3D.Cross(u, v0);

        // The limb at φ = 0: the middle joint towards v0. Every other φ is this configuration turned about u.
        var upper = (u * cosAlpha) + (v0 * sinAlpha);
        var elbow = root + (upper * a);
        var lower = ((root + (u * d)) - elbow).Normalized();
        var hinge = Vector3D.Cross(v0, u);
        var rootGlobal = QuaternionD.Align(limb.BoneInRoot, limb.HingeInRoot, upper, hinge);
        var midFrame = rootGlobal * s.OffsetRotation[limb.Mid];
        var flexion = SignedAngle(midFrame * limb.TwistAxisInMid, lower, hinge);
        var hingeRotation = QuaternionD.FromAxisAngleRadians(limb.HingeInMid, flexion);

        // The input's swivel keeps consecutive frames from flipping. It counts when the input limb is bent enough to have
        // one and the target is near the input's end in position and rotation (a frame-to-frame step), and fades out
        // for larger jumps, where the input's elbow says nothing about the new reach.
        var inputLine = (gp[limb.End] - root).Normalized();
        var inputBend = Perpendicular(gp[limb.Mid] - root, inputLine).Length / (0.2 * a);
        var step = Vector3D.Distance(target, gp[limb.End]) / (0.25 * limb.MaxReach);
        var turn = targetRotation is { } wantedTurn ? (QuaternionD.AngleRadians(wantedTurn, gr[limb.End]) - SmallTurn) / SmallTurn : 0;
        var currentWeight = Math.Clamp(inputBend, 0, 1) * Math.Clamp(1 - step, 0, 1) * Math.Clamp(1 - turn, 0, 1);
        var currentOffset = Perpendicular(gp[limb.Mid] - root, u);
        var currentPhi = Math.Atan2(Vector3D.Dot(currentOffset, w0), Vector3D.Dot(currentOffset, v0));

        // Turning by φ about u is c + s·û: relative(φ) = N⁻¹·(c + s·û)·G0 = c·(N⁻¹·G0) + s·(N⁻¹·û·G0), and the end's
        // local rotation (untwisted lower bone) E(φ)⁻¹·T = c·(E0⁻¹·T) − s·(E0⁻¹·û·T).
        var axis = new QuaternionD(u.X, u.Y, u.Z, 0);
        var neutralInverse = (body * limb.RootNeutral).Conjugate;
        var endFrame = rootGlobal * s.OffsetRotation[limb.Mid] * hingeRotation * s.OffsetRotation[limb.End];
        var wanted = targetRotation ?? QuaternionD.Identity;

        // The upper bone at φ (Rodrigues): along u, plus cos φ and sin φ times its perpendicular parts, in body axes.
        var along = u * Vector3D.Dot(upper, u);
        var toBody = body.Conjugate;
        return new Setup
        {
            Limb = limb,
            U = u,
            RootGlobal0 = rootGlobal,
            Hinge = hingeRotation,
            RelativeCos = neutralInverse * rootGlobal,
            RelativeSin = neutralInverse * axis * rootGlobal,
            EndCos = endFrame.Conjugate * wanted,
            EndSin = endFrame.Conjugate * axis * wanted,
            Dir0 = toBody * along,
            Dir1 = toBody * (upper - along),
            Dir2 = toBody * Vector3D.Cross(u, upper),
            TargetRotation = targetRotation,
            NaturalWeight = naturalWeight,
            CurrentWeight = currentWeight,
            CurrentPhi = currentPhi,
            CurrentCos = Math.Cos(currentPhi),
            CurrentSin = Math.Sin(currentPhi),
            InputMidTwist = TwistSwing(state.Pose.Rotation[limb.Mid], limb.TwistAxisInMid, out _, out _),
        };
    }

    /// <summary>Golden-section search of <c>weight·violation² + preference</c> on [lo, hi]; the middle of the bracket
    /// is kept when the search found nothing better.</summary>
    private static double Refine(in Setup setup, double lo, double hi, double weight)
    {
        const double Ratio = 0.6180339887498949;
        var centre = (lo + hi) / 2;
        var x1 = hi - (Ratio * (hi - lo));
        var x2 = lo + (Ratio * (hi - lo));
        var f1 = Objective(in setup, x1, weight);
        var f2 = Objective(in setup, x2, weight);
        for (var i = 0; i < RefineIterations; i++)
        {
            if (f1 < f2)
            {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - (Ratio * (hi - lo));
                f1 = Objective(in setup, x1, weight);
            }
            else
            {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + (Ratio * (hi - lo));
                f2 = Objective(in setup, x2, weight);
            }
        }

        var refined = (lo + hi) / 2;
        return Objective(in setup, refined, weight) <= Objective(in setup, centre, weight) ? refined : centre;
    }

    private static double Objective(in Setup setup, double phi, double weight)
    {
        var violation = Evaluate(in setup, phi, out var candidate);
        return (weight * violation * violation) + candidate.Preference;
    }

    /// <summary>The limb at swivel φ and how far (radians, root-sum-square) it leaves human limits.</summary>
    /// <remarks>Turning the limb by φ about u is the quaternion c + s·û (c = cos φ/2, s = sin φ/2), so every rotation the
    /// limits look at is linear in (c, s) and was precomputed in <see cref="Prepare"/>: this runs per sample.</remarks>
    private static double Evaluate(in Setup setup, double phi, out Candidate candidate)
    {
        var limb = setup.Limb;
        var (s, c) = Math.SinCos(phi / 2);
        var cosPhi = (c * c) - (s * s);
        var sinPhi = 2 * s * c;

        // The root's rotation relative to its neutral, and the upper bone's direction in body axes.
        var relative = Blend(c, setup.RelativeCos, s, setup.RelativeSin);
        var rootTwist = TwistAngle(relative, limb.BoneInRoot);
        var dir = setup.Dir0 + (setup.Dir1 * cosPhi) + (setup.Dir2 * sinPhi);
        var violation2 = RootViolation2(limb, rootTwist, dir);

        var twist = 0.0;
        var swing = QuaternionD.Identity;
        if (setup.TargetRotation != null)
        {
            var endLocal = Blend(c, setup.EndCos, -s, setup.EndSin);
            twist = TwistSwing(endLocal, limb.TwistAxisInEnd, out _, out swing);
            var twistExcess = Math.Max(0, Math.Abs(twist) - limb.TwistLimit);
            var swingExcess = SwingExcess(limb, swing, out _);
            violation2 += (twistExcess * twistExcess) + (swingExcess * swingExcess);
        }

        candidate = new Candidate(phi, twist, swing, setup.Preference(cosPhi, sinPhi));
        return Math.Sqrt(violation2);
    }

    private static QuaternionD Blend(double a, QuaternionD p, double b, QuaternionD q) =>
        new((a * p.X) + (b * q.X), (a * p.Y) + (b * q.Y), (a * p.Z) + (b * q.Z), (a * p.W) + (b * q.W));

    /// <summary>The twist angle of a unit quaternion about a unit axis (radians, (−π, π]).</summary>
    private static double TwistAngle(QuaternionD q, Vector3D axis)
    {
        var along = (q.X * axis.X) + (q.Y * axis.Y) + (q.Z * axis.Z);
        return (along * along) + (q.W * q.W) < 1e-24 ? 0 : WrapPi(2 * Math.Atan2(along, q.W));
    }

    /// <summary>Squared violation of the root joint's limits: humeral or hip rotation, and where the upper bone points
    /// (<paramref name="dir"/>, in the body axes of the zero posture).</summary>
    private static double RootViolation2(Limb limb, double twist, Vector3D dir)
    {
        var lateral = Vector3D.Dot(dir, limb.Lateral);
        if (limb.Kind == LimbKind.Arm)
        {
            // The rotation measured from the arm hanging down is singular with the arm straight up: widen the range there.
            var limit = limb.RootTwistLimit;
            if (-dir.Y < WidenFromCos)
            {
                var fromDown = Math.Acos(Math.Clamp(-dir.Y, -1, 1));
                limit += (fromDown - WidenFrom) / (Math.PI - WidenFrom) * (Math.PI - limb.RootTwistLimit);
            }

            var twistExcess = Math.Max(0, Math.Abs(twist) - limit);
            var behind = Math.Max(0, -HumanLimits.ArmBehind - dir.Z);

            // Across the chest only in front of it; straight into the torso not at all.
            var across = Math.Max(0, -lateral - (0.35 + (0.9 * Math.Max(0, dir.Z))));

            return (twistExcess * twistExcess) + (behind * behind) + (across * across);
        }

        var hipTwistExcess = Math.Max(0, Math.Abs(twist) - limb.RootTwistLimit);
        var flexion = Math.Atan2(dir.Z, -dir.Y);
        var flexExcess = Math.Max(0, flexion - HumanLimits.HipFlexion) + Math.Max(0, -HumanLimits.HipExtension - flexion);
        var abduction = Math.Asin(Math.Clamp(lateral, -1, 1));
        var abductionExcess = Math.Max(0, abduction - HumanLimits.HipAbduction) + Math.Max(0, -HumanLimits.HipAdduction - abduction);
        return (hipTwistExcess * hipTwistExcess) + (flexExcess * flexExcess) + (abductionExcess * abductionExcess);
    }

    /// <summary>How far (radians) a wrist or ankle swing lies outside the elliptic range of flexion and deviation, and
    /// the closest swing inside it.</summary>
    private static double SwingExcess(Limb limb, QuaternionD swing, out QuaternionD clamped)
    {
        var rv = ToRotationVector(swing);
        var flex = Vector3D.Dot(rv, limb.FlexAxisInEnd);
        var dev = Vector3D.Dot(rv, limb.DevAxisInEnd);
        var ex = flex / (flex >= 0 ? limb.FlexPositive : limb.FlexNegative);
        var ey = dev / (dev >= 0 ? limb.DevPositive : limb.DevNegative);
        var r = Math.Sqrt((ex * ex) + (ey * ey));
        if (r <= 1)
        {
            clamped = swing;
            return 0;
        }

        var inside = (limb.FlexAxisInEnd * (flex / r)) + (limb.DevAxisInEnd * (dev / r));
        clamped = FromRotationVector(inside);
        return rv.Length - inside.Length;
    }

    private static void Apply(SolveState state, Limb limb, in Setup setup, in Candidate candidate)
    {
        var s = state.Model;
        var pose = state.Pose;
        var gr = state.Rotations;
        var rootFrame = s.Frame(limb.Root, gr);
        var rootGlobal = QuaternionD.FromAxisAngleRadians(setup.U, candidate.Phi) * setup.RootGlobal0;
        pose.SetRotation(limb.Root, rootFrame.Conjugate * rootGlobal);
        if (setup.TargetRotation != null)
        {
            // Twist the forearm (shank) within its range; the wrist (ankle) takes the swing within its range. What
            // neither may take is left unmet and shows in the rotation error.
            var twist = candidate.Twist;
            if (Math.Abs(twist) > limb.TwistLimit)
            {
                // Out of range: the nearer end of it, but where the required twist wraps past ±180° the end the input's
                // forearm is at, so the forearm does not flip from one end to the other between frames.
                var toPositive = Math.Abs(WrapPi(twist - limb.TwistLimit)) + (0.5 * Math.Abs(limb.TwistLimit - setup.InputMidTwist));
                var toNegative = Math.Abs(WrapPi(twist + limb.TwistLimit)) + (0.5 * Math.Abs(-limb.TwistLimit - setup.InputMidTwist));
                twist = toPositive <= toNegative ? limb.TwistLimit : -limb.TwistLimit;
            }

            if (setup.CurrentWeight >= TrackingWeight)
            {
                twist = setup.InputMidTwist + Math.Clamp(WrapPi(twist - setup.InputMidTwist), -TrackingJump, TrackingJump);
            }

            pose.SetRotation(limb.Mid, setup.Hinge * QuaternionD.FromAxisAngleRadians(limb.TwistAxisInMid, twist));
            SwingExcess(limb, candidate.Swing, out var swing);
            pose.SetRotation(limb.End, swing);
        }
        else
        {
            // Without a rotation target the forearm keeps its twist and the hand its local rotation.
            pose.SetRotation(limb.Mid, setup.Hinge * QuaternionD.FromAxisAngleRadians(limb.TwistAxisInMid, setup.InputMidTwist));
        }

        s.ForwardSubtree(limb.Root, pose, state.Positions, gr);
    }

    [StructLayout(LayoutKind.Auto)]
    private readonly record struct Candidate(double Phi, double Twist, QuaternionD Swing, double Preference);

    [StructLayout(LayoutKind.Auto)]
    private readonly struct Setup
    {
        public Limb Limb { get; init; }

        /// <summary>Unit direction root → target (the swivel axis).</summary>
        public Vector3D U { get; init; }

        /// <summary>Root joint's global rotation at φ = 0.</summary>
        public QuaternionD RootGlobal0 { get; init; }

        /// <summary>The middle joint's flexion, the same for every φ.</summary>
        public QuaternionD Hinge { get; init; }

        /// <summary>Root rotation relative to its neutral: the cos(φ/2) and sin(φ/2) parts.</summary>
        public QuaternionD RelativeCos { get; init; }

        public QuaternionD RelativeSin { get; init; }

        /// <summary>End joint's local rotation with the lower bone untwisted: the cos(φ/2) and −sin(φ/2) parts.</summary>
        public QuaternionD EndCos { get; init; }

        public QuaternionD EndSin { get; init; }

        /// <summary>Upper bone direction in body axes: constant, cos φ and sin φ parts.</summary>
        public Vector3D Dir0 { get; init; }

        public Vector3D Dir1 { get; init; }

        public Vector3D Dir2 { get; init; }

        public QuaternionD? TargetRotation { get; init; }

        public double NaturalWeight { get; init; }

        public double CurrentWeight { get; init; }

        public double CurrentPhi { get; init; }

        public double InputMidTwist { get; init; }

        public double CurrentCos { get; init; }

        public double CurrentSin { get; init; }

        /// <summary>Cost of a swivel (given as cos φ, sin φ): away from the natural pole, away from the input's swivel (a
        /// small floor keeps the choice defined when neither is).</summary>
        public double Preference(double cosPhi, double sinPhi) =>
            ((NaturalWeight + 0.01) * (1 - cosPhi)) + (CurrentWeight * (1 - ((cosPhi * CurrentCos) + (sinPhi * CurrentSin))));
    }
}
