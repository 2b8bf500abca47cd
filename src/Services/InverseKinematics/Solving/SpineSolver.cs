using System.Runtime.InteropServices;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Anatomy;
using static MMIServices.InverseKinematics.Solving.RotationMath;

namespace MMIServices.InverseKinematics.Solving;

/// <summary>A hand target the spine may help with.</summary>
/// <param name="Limb">The arm.</param>
/// <param name="Target">Wanted wrist position (metres, world).</param>
/// <param name="Weight">Effective weight (1 for a must).</param>
[StructLayout(LayoutKind.Auto)]
internal readonly record struct SpineHandTarget(Limb Limb, Vector3D Target, double Weight);

/// <summary>
/// Bends and twists the spine and moves the shoulder girdles for hand targets beyond a comfortable reach, and bends the
/// spine for head position targets: a damped least-squares (Levenberg–Marquardt) fit of three spine angles — flexion,
/// side bend, axial rotation of the whole spine, shared between S1L5, T12L1 and T1T2 — and, per hand that needs it, the
/// shoulder's elevation and protraction (its translation channels, as the clavicle moves it), to the hands' reach
/// deficits and the head's position error, within human ranges. The arms are solved afterwards from the new shoulders.
/// Spine and shoulders are left untouched (bit for bit) when no hand is beyond comfortable reach and the head has no
/// position target.
/// </summary>
internal static class SpineSolver
{
    /// <summary>Hand targets within this fraction of the arm's length from the shoulder need no help from the spine.</summary>
    public const double ComfortableReach = 0.9;

    // Keeps the motion as small as meets the targets: 1 rad of spine bend costs like 1 mm of error, and so does 10 cm of
    // shoulder movement, so the girdle moves first and the spine bends for what is left.
    private const double SpineRegularisation = 0.001;
    private const double GirdleRegularisation = 0.01;

    // Shoulder girdle range in body axes (metres): elevation up / depression down, protraction forward / retraction back.
    private const double Elevation = 0.08;
    private const double Depression = 0.02;
    private const double Protraction = 0.08;
    private const double Retraction = 0.03;

    private const int MaxIterations = 30;

    private const double MaxSpineStep = 0.2;
    private const double MaxGirdleStep = 0.02;

    /// <summary>Solves the spine and girdles in place (pose and globals of the torso's subtree). Returns whether they moved.</summary>
    /// <param name="state">The solve's pose and globals.</param>
    /// <param name="torso">The spine.</param>
    /// <param name="hands">Hand targets; those within comfortable reach are left to the arms.</param>
    /// <param name="headTarget">For a head position goal: the closest allowed head position to a given one (a point
    /// target, or the closest point of a region), so the spine minimises the distance to the region itself.</param>
    /// <param name="headWeight">Effective weight of the head goal.</param>
    public static bool Solve(SolveState state, Torso torso, IReadOnlyList<SpineHandTarget> hands, Func<Vector3D, Vector3D>? headTarget, double headWeight)
    {
        var s = state.Model;
        var pose = state.Pose;
        var gp = state.Positions;
        var gr = state.Rotations;
        var needy = hands.Where(h => Vector3D.Distance(h.Target, gp[h.Limb.Root]) > ComfortableReach * h.Limb.MaxReach).ToList();
        if (headTarget == null && needy.Count == 0)
        {
            return false;
        }

        var spineInput = new QuaternionD[torso.Spine.Length];
        for (var k = 0; k < torso.Spine.Length; k++)
        {
            spineInput[k] = pose.Rotation[torso.Spine[k]];
        }

        // Girdles: only for hands that need help and whose shoulder has translation channels.
        var girdles = needy.Where(h => s.HasTranslationChannels[h.Limb.Root] && s.Parent[h.Limb.Root] == torso.Top).Select(h => h.Limb.Root).Distinct().ToArray();
        var girdleInput = girdles.Select(j => pose.Translation[j]).ToArray();
        var girdleChanged = girdles.Select(j => pose.Changed[j]).ToArray();

        var evaluate = EvaluationOrder(state, torso, hands);
        var n = 3 + (2 * girdles.Length);
        var residualCount = needy.Count + (headTarget != null ? 3 : 0) + n;
        var residual = new double[residualCount];
        var (lo, hi) = Ranges(state, torso, girdles);
        var p = new double[n];
        var trial = new double[n];
        var jacobian = new double[residualCount, n];
        var cost = Residuals(p);
        var damping = 1e-3;
        var converged = false;
        for (var iteration = 0; iteration < MaxIterations && cost > 1e-20 && !converged; iteration++)
        {
            var baseResidual = (double[])residual.Clone();
            for (var c = 0; c < n; c++)
            {
                const double Step = 1e-6;
                Array.Copy(p, trial, n);
                trial[c] += Step;
                Residuals(trial);
                for (var r = 0; r < residualCount; r++)
                {
                    jacobian[r, c] = (residual[r] - baseResidual[r]) / Step;
                }
            }

            var improved = false;
            for (var attempt = 0; attempt < 12 && !improved; attempt++)
            {
                // Bounds: a parameter at a bound that the step pushes further out is held there and the step is
                // recomputed without it (a projected step that clamps after the fact stalls at the first bound).
                var free = new bool[n];
                Array.Fill(free, true);
                var delta = DampedStep(jacobian, baseResidual, damping, free);
                for (var pass = 0; pass < n; pass++)
                {
                    var changed = false;
                    for (var c = 0; c < n; c++)
                    {
                        if (free[c] && ((p[c] >= hi[c] && delta[c] > 0) || (p[c] <= lo[c] && delta[c] < 0)))
                        {
                            free[c] = false;
                            changed = true;
                        }
                    }

                    if (!changed)
                    {
                        break;
                    }

                    delta = DampedStep(jacobian, baseResidual, damping, free);
                }

                // A trust region: one residual against several parameters makes the Gauss–Newton step long and its
                // linearisation poor, so no step turns the spine more than 0.2 rad or moves a shoulder more than 2 cm.
                var scale = 1.0;
                for (var c = 0; c < n; c++)
                {
                    var limit = c < 3 ? MaxSpineStep : MaxGirdleStep;
                    scale = Math.Min(scale, limit / Math.Max(Math.Abs(delta[c]), 1e-300));
                }

                var moved = 0.0;
                for (var c = 0; c < n; c++)
                {
                    trial[c] = Math.Clamp(p[c] + (delta[c] * scale), lo[c], hi[c]);
                    moved += Math.Abs(trial[c] - p[c]);
                }

                var trialCost = Residuals(trial);
                if (trialCost < cost)
                {
                    Array.Copy(trial, p, n);
                    cost = trialCost;
                    damping = Math.Max(damping / 3, 1e-9);
                    improved = true;
                    converged = moved < 1e-9;
                }
                else
                {
                    damping *= 4;
                }
            }

            converged |= !improved;
        }

        Residuals(p);
        var spineMoved = p[0] != 0 || p[1] != 0 || p[2] != 0;
        for (var k = 0; k < torso.Spine.Length; k++)
        {
            if (spineMoved)
            {
                pose.Changed[torso.Spine[k]] = true;
            }
            else
            {
                pose.Rotation[torso.Spine[k]] = spineInput[k];
            }
        }

        for (var g = 0; g < girdles.Length; g++)
        {
            var girdleMoved = p[3 + (2 * g)] != 0 || p[4 + (2 * g)] != 0;
            if (girdleMoved)
            {
                pose.Changed[girdles[g]] = true;
            }
            else
            {
                pose.Translation[girdles[g]] = girdleInput[g];
                pose.Changed[girdles[g]] = girdleChanged[g];
            }
        }

        s.ForwardSubtree(torso.Spine[0], pose, gp, gr);
        return spineMoved || p.Skip(3).Any(x => x != 0);

        // Sets spine bend and girdle offsets to x, recomputes the joints the residuals read, returns the squared norm.
        double Residuals(double[] x)
        {
            for (var k = 0; k < torso.Spine.Length; k++)
            {
                var (flex, lateral, axial) = torso.Share[k];
                var rv = (torso.FlexAxis[k] * (flex * x[0])) + (torso.LateralAxis[k] * (lateral * x[1])) + (torso.AxialAxis[k] * (axial * x[2]));
                pose.Rotation[torso.Spine[k]] = (spineInput[k] * FromRotationVector(rv)).Normalized();
            }

            var index = 0;
            foreach (var joint in evaluate)
            {
                var g = Array.IndexOf(girdles, joint);
                if (g >= 0)
                {
                    // The girdle offset is in body axes of the torso top (up, forward); the channel is in the shoulder's frame.
                    var body = gr[torso.Top] * s.ZeroRotation[torso.Top].Conjugate;
                    var world = body * new Vector3D(0, x[3 + (2 * g)], x[4 + (2 * g)]);
                    pose.Translation[joint] = girdleInput[g] + (s.Frame(joint, gr).Conjugate * world);
                }

                s.ForwardJoint(joint, pose, gp, gr);
            }

            foreach (var hand in needy)
            {
                var distance = Vector3D.Distance(hand.Target, gp[hand.Limb.Root]);
                residual[index++] = hand.Weight * Math.Max(0, distance - (ComfortableReach * hand.Limb.MaxReach));
            }

            if (headTarget != null)
            {
                var error = headTarget(gp[torso.Head]) - gp[torso.Head];
                residual[index++] = headWeight * error.X;
                residual[index++] = headWeight * error.Y;
                residual[index++] = headWeight * error.Z;
            }

            for (var c = 0; c < n; c++)
            {
                residual[index++] = (c < 3 ? SpineRegularisation : GirdleRegularisation) * x[c];
            }

            var sum = 0.0;
            foreach (var r in residual)
            {
                sum += r * r;
            }

            return sum;
        }
    }

    /// <summary>The spine joints and every joint between T1T2 and the joints the residuals read, parents first.</summary>
    private static List<int> EvaluationOrder(SolveState state, Torso torso, IReadOnlyList<SpineHandTarget> hands)
    {
        var s = state.Model;
        var set = new SortedSet<int>(torso.Spine);
        var needed = hands.Select(h => h.Limb.Root).ToList();
        if (torso.Head >= 0)
        {
            needed.Add(torso.Head);
        }

        foreach (var joint in needed)
        {
            for (var j = joint; j >= 0 && !torso.Spine.Contains(j); j = s.Parent[j])
            {
                set.Add(j);
            }
        }

        return [.. set];
    }

    /// <summary>How far the spine may still bend from its current posture, per angle (radians), and each girdle may
    /// still move from where its translation channels put it (metres, body axes of the chest); the ranges are a
    /// person's, measured from the zero posture, so repeated calls do not add up, and every range includes 0.</summary>
    private static (double[] Lo, double[] Hi) Ranges(SolveState state, Torso torso, int[] girdles)
    {
        var s = state.Model;
        var gr = state.Rotations;
        var n = 3 + (2 * girdles.Length);
        var pelvisBody = gr[torso.Pelvis] * s.ZeroRotation[torso.Pelvis].Conjugate;
        var topBody = gr[torso.Top] * s.ZeroRotation[torso.Top].Conjugate;
        var bend = ToRotationVector(pelvisBody.Conjugate * topBody);
        var flex = Vector3D.Dot(bend, Torso.BodyFlexAxis);
        var lateral = Vector3D.Dot(bend, Torso.BodyLateralAxis);
        var axial = Vector3D.Dot(bend, Torso.BodyAxialAxis);
        var lo = new double[n];
        var hi = new double[n];
        lo[0] = Math.Min(0, -HumanLimits.SpineExtension - flex);
        lo[1] = Math.Min(0, -HumanLimits.SpineLateral - lateral);
        lo[2] = Math.Min(0, -HumanLimits.SpineAxial - axial);
        hi[0] = Math.Max(0, HumanLimits.SpineFlexion - flex);
        hi[1] = Math.Max(0, HumanLimits.SpineLateral - lateral);
        hi[2] = Math.Max(0, HumanLimits.SpineAxial - axial);
        for (var g = 0; g < girdles.Length; g++)
        {
            // Where the input's translation channels already put the shoulder, in chest axes (up = Y, forward = Z).
            var joint = girdles[g];
            var offset = topBody.Conjugate * (s.Frame(joint, gr) * state.Pose.Translation[joint]);
            var c = 3 + (2 * g);
            (lo[c], hi[c]) = (Math.Min(0, -Depression - offset.Y), Math.Max(0, Elevation - offset.Y));
            (lo[c + 1], hi[c + 1]) = (Math.Min(0, -Retraction - offset.Z), Math.Max(0, Protraction - offset.Z));
        }

        return (lo, hi);
    }

    /// <summary>Solves (JᵀJ + λ·diag(JᵀJ) + λ·10⁻⁶·I)·δ = −Jᵀr for the free parameters (δ = 0 for held ones) by
    /// Gaussian elimination with partial pivoting.</summary>
    private static double[] DampedStep(double[,] j, double[] r, double damping, bool[] free)
    {
        var n = free.Length;
        var a = new double[n, n + 1];
        var rows = r.Length;
        for (var c1 = 0; c1 < n; c1++)
        {
            var g = 0.0;
            for (var row = 0; row < rows; row++)
            {
                g -= j[row, c1] * r[row];
            }

            a[c1, n] = g;
            for (var c2 = 0; c2 < n; c2++)
            {
                var sum = 0.0;
                for (var row = 0; row < rows; row++)
                {
                    sum += j[row, c1] * j[row, c2];
                }

                a[c1, c2] = sum;
            }

            a[c1, c1] += (damping * a[c1, c1]) + (damping * 1e-6);
        }

        for (var c = 0; c < n; c++)
        {
            if (!free[c])
            {
                // A held parameter: its row becomes δ_c = 0, its column drops out of the other rows.
                for (var k = 0; k <= n; k++)
                {
                    a[c, k] = 0;
                }

                for (var row = 0; row < n; row++)
                {
                    a[row, c] = 0;
                }

                a[c, c] = 1;
            }
        }

        for (var col = 0; col < n; col++)
        {
            var pivot = col;
            for (var row = col + 1; row < n; row++)
            {
                if (Math.Abs(a[row, col]) > Math.Abs(a[pivot, col]))
                {
                    pivot = row;
                }
            }

            if (Math.Abs(a[pivot, col]) < 1e-300)
            {
                return new double[n];
            }

            for (var k = col; k <= n; k++)
            {
                (a[col, k], a[pivot, k]) = (a[pivot, k], a[col, k]);
            }

            for (var row = col + 1; row < n; row++)
            {
                var factor = a[row, col] / a[col, col];
                for (var k = col; k <= n; k++)
                {
                    a[row, k] -= factor * a[col, k];
                }
            }
        }

        var x = new double[n];
        for (var row = n - 1; row >= 0; row--)
        {
            var sum = a[row, n];
            for (var k = row + 1; k < n; k++)
            {
                sum -= a[row, k] * x[k];
            }

            x[row] = sum / a[row, row];
        }

        return x;
    }
}
