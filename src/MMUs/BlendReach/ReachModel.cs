using MMICSharp.Common.Numerics;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Table;

namespace MMUs.BlendReach;

/// <summary>What a target resolves to: blend parameters and weights, how far the table's nearest entry is, how far from
/// the target the blend will put the wrist (<paramref name="PredictedError"/>, metres), and how far the target is from
/// the nearest point the blend reaches at all (<paramref name="Gap"/>, metres; what decides whether it is in reach).</summary>
internal sealed record ReachPlan(ReachSide Side, double U, double V, double W, double[] Weights, double NearestDistance, int NearestIndex, Vector3D TargetInPelvis, double PredictedError, double Gap);

/// <summary>Clips of both arms and the lookup table (the right arm's; the left arm's is its mirror image) for one avatar
/// shape. Immutable and thread-safe, so MMU instances of avatars with the same proportions share one
/// (<see cref="ReachModelCache"/>).</summary>
internal sealed class ReachModel
{
    /// <summary>A target the blend cannot bring the wrist closer to than this is out of reach, metres.</summary>
    public const double MaxReachError = 0.025;

    /// <summary>Loads the clips onto <paramref name="avatar"/> and takes the shipped table if it was made for the same
    /// proportions, or samples a new one if they differ. Use <see cref="ReachModelCache"/>, which does this once per
    /// avatar shape.</summary>
    public static ReachModel Create(string clipsFolder, string? shippedTable, MMIStandard.MAvatarDescription avatar, bool shippedTableFits)
    {
        var watch = System.Diagnostics.Stopwatch.StartNew();
        var library = ClipLibrary.Load(clipsFolder, avatar);
        var fits = shippedTableFits && shippedTable != null && File.Exists(shippedTable);
        var table = fits ? ReachTable.ReadCsv(shippedTable!) : ReachTable.Build(library, ReachSide.Right);
        var (cu, cv, cw) = library.Space.Cells;
        var expected = (cu * ReachTable.DefaultSamplesPerCell, cv * ReachTable.DefaultSamplesPerCell, cw * ReachTable.DefaultSamplesPerCell);
        if (table.Divisions != expected)
        {
            throw new InvalidDataException($"{shippedTable} has {table.Divisions} divisions, the clips' blend space needs {expected}; rebuild the MMU.");
        }

        return new ReachModel(library, table, watch.Elapsed, fits ? "shipped" : "rebuilt");
    }

    public ReachModel(ClipLibrary library, ReachTable rightTable, TimeSpan tableTime, string tableSource)
    {
        Library = library;
        RightTable = rightTable;
        TableTime = tableTime;
        TableSource = tableSource;
    }

    public ClipLibrary Library { get; }

    /// <summary>The right arm's table; the left arm's is its mirror image.</summary>
    public ReachTable RightTable { get; }


    /// <summary>How long loading the clips and building (or reading) the right arm's table took.</summary>
    public TimeSpan TableTime { get; }

    /// <summary>"shipped" when the packaged CSV fitted the avatar, "rebuilt" when the table was sampled for it.</summary>
    public string TableSource { get; }


    /// <summary>Where the wrist ends up (pelvis frame) for blend parameters (u, v, w).</summary>
    public Vector3D WristAt(ReachSide side, double u, double v, double w) => WristAt(side, u, v, w, Library.Skeleton.NewPose(), new double[Library.Space.Count]);

    /// <summary>Resolves a pelvis-frame target: nearest entry through the spatial index, then (optionally) parameters
    /// interpolated in the table's tetrahedra around it, then (optionally) polished on the real blend.</summary>
    /// <remarks>The table's linear interpolation is within a millimetre or two of the blend; the polish (a few
    /// Levenberg–Marquardt steps on the blend itself) removes the rest, and tells how close the blend can get to a
    /// target outside the reachable volume. The predicted error is always that of the polished parameters, so whether
    /// a target is in reach does not depend on <paramref name="interpolate"/>.</remarks>
    public ReachPlan Plan(Vector3D targetInPelvis, ReachSide side, bool interpolate, bool polish = true)
    {
        // The left arm's table is the right one's mirror image (the same parameters, x negated), so a left target is
        // looked up mirrored in the right table instead of keeping a second table and index.
        var table = RightTable;
        var query = side == ReachSide.Left ? new Vector3D(-targetInPelvis.X, targetInPelvis.Y, targetInPelvis.Z) : targetInPelvis;
        var pose = Library.Skeleton.NewPose();
        var weights = new double[Library.Space.Count];
        var (index, distance) = table.Nearest(query);
        var (u, v, w, _) = table.Interpolate(query, index);
        var error = Vector3D.Distance(targetInPelvis, WristAt(side, u, v, w, pose, weights));
        if (polish)
        {
            (u, v, w, error) = Polish(side, targetInPelvis, u, v, w, error, pose, weights);
        }

        var gap = error;
        if (!interpolate)
        {
            (u, v, w) = (table.U(index), table.V(index), table.W(index));
            error = Vector3D.Distance(targetInPelvis, WristAt(side, u, v, w, pose, weights));
        }

        return new ReachPlan(side, u, v, w, Library.Space.Weights(u, v, w), distance, index, targetInPelvis, error, gap);
    }

    private Vector3D WristAt(ReachSide side, double u, double v, double w, Pose scratch, double[] weights)
    {
        Library.Space.Weights(u, v, w, weights);
        Library.ChainBlender(side).Evaluate(weights, 1, scratch);
        return Library.Arm(side).WristInPelvisFrame(scratch);
    }

    private (double U, double V, double W, double Error) Polish(ReachSide side, Vector3D target, double u, double v, double w, double error, Pose pose, double[] weights)
    {
        const double tolerance = 1e-4;
        const double h = 1e-4;
        Span<double> p = [u, v, w];
        Span<double> trial = stackalloc double[3];
        Span<Vector3D> jacobian = stackalloc Vector3D[3];
        var damping = 1e-6;
        for (var iteration = 0; iteration < 10 && error > tolerance; iteration++)
        {
            var at = WristAt(side, p[0], p[1], p[2], pose, weights);
            for (var axis = 0; axis < 3; axis++)
            {
                p.CopyTo(trial);
                var step = p[axis] + h <= 1 ? h : -h;
                trial[axis] += step;
                jacobian[axis] = (WristAt(side, trial[0], trial[1], trial[2], pose, weights) - at) / step;
            }

            // Levenberg–Marquardt: (JᵀJ + λ·diag)·δ = Jᵀe. Straight down, where every azimuth meets, JᵀJ is singular
            // and the damping picks the smallest step.
            var e = target - at;
            var improved = false;
            for (var attempt = 0; attempt < 8 && !improved; attempt++)
            {
                if (!SolveNormalEquations(jacobian, e, damping, trial))
                {
                    damping *= 10;
                    continue;
                }

                var nu = Math.Clamp(p[0] + trial[0], 0, 1);
                var nv = Math.Clamp(p[1] + trial[1], 0, 1);
                var nw = Math.Clamp(p[2] + trial[2], 0, 1);
                var ne = Vector3D.Distance(target, WristAt(side, nu, nv, nw, pose, weights));
                if (ne < error)
                {
                    (p[0], p[1], p[2], error, improved) = (nu, nv, nw, ne, true);
                    damping = Math.Max(1e-9, damping / 10);
                }
                else
                {
                    damping *= 10;
                }
            }

            if (!improved)
            {
                break;
            }
        }

        return (p[0], p[1], p[2], error);
    }

    private static bool SolveNormalEquations(ReadOnlySpan<Vector3D> j, Vector3D e, double damping, Span<double> step)
    {
        // The symmetric 3×3 system, solved by Cramer's rule.
        var a00 = Vector3D.Dot(j[0], j[0]);
        var a11 = Vector3D.Dot(j[1], j[1]);
        var a22 = Vector3D.Dot(j[2], j[2]);
        var a01 = Vector3D.Dot(j[0], j[1]);
        var a02 = Vector3D.Dot(j[0], j[2]);
        var a12 = Vector3D.Dot(j[1], j[2]);
        a00 += damping * (a00 + 1e-12);
        a11 += damping * (a11 + 1e-12);
        a22 += damping * (a22 + 1e-12);
        var b0 = Vector3D.Dot(j[0], e);
        var b1 = Vector3D.Dot(j[1], e);
        var b2 = Vector3D.Dot(j[2], e);
        var c00 = (a11 * a22) - (a12 * a12);
        var c01 = (a02 * a12) - (a01 * a22);
        var c02 = (a01 * a12) - (a02 * a11);
        var det = (a00 * c00) + (a01 * c01) + (a02 * c02);
        if (!(Math.Abs(det) > 1e-30))
        {
            return false;
        }

        var c11 = (a00 * a22) - (a02 * a02);
        var c12 = (a01 * a02) - (a00 * a12);
        var c22 = (a00 * a11) - (a01 * a01);
        step[0] = ((c00 * b0) + (c01 * b1) + (c02 * b2)) / det;
        step[1] = ((c01 * b0) + (c11 * b1) + (c12 * b2)) / det;
        step[2] = ((c02 * b0) + (c12 * b1) + (c22 * b2)) / det;
        return double.IsFinite(step[0]) && double.IsFinite(step[1]) && double.IsFinite(step[2]);
    }
}
