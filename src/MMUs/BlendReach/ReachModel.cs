using System.Diagnostics;
using MMICSharp.Common.Numerics;
using MMIStandard;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Table;

namespace MMUs.BlendReach;

/// <summary>What a target resolves to: blend parameters and weights, and how far the table is from the target.</summary>
internal sealed record ReachPlan(ReachSide Side, double U, double V, double[] Weights, double NearestDistance, int NearestIndex, Vector3D TargetInPelvis);

/// <summary>Clips and lookup tables of both arms for one avatar.</summary>
internal sealed class ReachModel
{
    /// <summary>A target farther than this from every table entry is out of reach (the paper's 0.1 m).</summary>
    public const double MaxTableDistance = 0.1;

    // Blenders of the pelvis-to-wrist chain only, and a scratch pose, for checking a plan against the real blend.
    private readonly ClipBlender _rightChain;
    private readonly ClipBlender _leftChain;
    private readonly Pose _scratch;

    public ReachModel(ClipLibrary library, ReachTable rightTable, TimeSpan tableTime, string tableSource)
    {
        Library = library;
        _rightChain = new ClipBlender(library.Right, library.RightArm.ChainToWrist[1..]);
        _leftChain = new ClipBlender(library.Left, library.LeftArm.ChainToWrist[1..]);
        _scratch = library.Skeleton.NewPose();
        RightTable = rightTable;
        LeftTable = rightTable.Mirrored();
        TableTime = tableTime;
        TableSource = tableSource;
    }

    public ClipLibrary Library { get; }

    public ReachTable RightTable { get; }

    public ReachTable LeftTable { get; }

    /// <summary>How long building (or reading) the right arm's table took at set-up.</summary>
    public TimeSpan TableTime { get; }

    /// <summary>"shipped" when the packaged CSV fitted the avatar, "rebuilt" when the table was sampled for it.</summary>
    public string TableSource { get; }

    public ReachTable Table(ReachSide side) => side == ReachSide.Left ? LeftTable : RightTable;

    /// <summary>Loads the clips onto <paramref name="avatar"/> and takes the shipped table if it was made for the same
    /// proportions, or samples a new one (about a tenth of a second) if the avatar's segments differ.</summary>
    public static ReachModel Create(string clipsFolder, string? shippedTable, MAvatarDescription avatar, BlendSpaceMode? mode = null)
    {
        var library = ClipLibrary.Load(clipsFolder, avatar);
        if (mode is { } m && m != library.Space.Mode)
        {
            library = ClipLibrary.FromClips(library.Skeleton, library.Right, m);
        }

        var watch = Stopwatch.StartNew();
        var defaultModel = new SkeletonModel(MMICSharp.Common.DefaultAvatar.Create());
        var fits = mode is null && shippedTable != null && File.Exists(shippedTable) && SameChain(library.RightArm, new ArmChain(defaultModel, ReachSide.Right));
        var table = fits ? ReachTable.ReadCsv(shippedTable!) : ReachTable.Build(library, ReachSide.Right);
        return new ReachModel(library, table, watch.Elapsed, fits ? "shipped" : "rebuilt");
    }

    /// <summary>Where the wrist ends up (pelvis frame) for blend parameters (u, v).</summary>
    public Vector3D WristAt(ReachSide side, double u, double v)
    {
        var weights = Library.Space.Weights(u, v);
        (side == ReachSide.Left ? _leftChain : _rightChain).Evaluate(weights, 1, _scratch);
        return Library.Arm(side).WristInPelvisFrame(_scratch);
    }

    /// <summary>Resolves a pelvis-frame target: nearest entry through the spatial index, then (optionally) parameters
    /// interpolated between the entries around it, then (optionally) polished on the real blend.</summary>
    /// <remarks>The polish matters where the table's bilinear patches fit the blend poorly: near the idle clip the
    /// polar blend changes direction fastest, and a grid cell there can be centimetres across. A few Gauss–Newton
    /// steps on the blend itself (finite differences, each step a handful of blend evaluations) close that gap.</remarks>
    public ReachPlan Plan(Vector3D targetInPelvis, ReachSide side, bool interpolate, bool polish = true)
    {
        var table = Table(side);
        var (index, distance) = table.Nearest(targetInPelvis);
        var u = table.U(index);
        var v = table.V(index);
        if (interpolate)
        {
            (u, v, _) = table.Interpolate(targetInPelvis, index);
            if (polish)
            {
                (u, v) = Polish(side, targetInPelvis, u, v);
            }
        }

        var weights = Library.Space.Weights(u, v);
        return new ReachPlan(side, u, v, weights, distance, index, targetInPelvis);
    }

    private (double U, double V) Polish(ReachSide side, Vector3D target, double u, double v)
    {
        const double tolerance = 2e-4;
        const double h = 1e-4;
        var error = (target - WristAt(side, u, v)).Length;
        for (var iteration = 0; iteration < 4 && error > tolerance; iteration++)
        {
            var p = WristAt(side, u, v);
            var hu = u + h <= 1 ? h : -h;
            var hv = v + h <= 1 ? h : -h;
            var du = (WristAt(side, u + hu, v) - p) / hu;
            var dv = (WristAt(side, u, v + hv) - p) / hv;
            var e = target - p;
            var a = Vector3D.Dot(du, du);
            var b = Vector3D.Dot(du, dv);
            var c = Vector3D.Dot(dv, dv);
            var det = (a * c) - (b * b);
            if (Math.Abs(det) < 1e-18)
            {
                break;
            }

            var su = ((c * Vector3D.Dot(du, e)) - (b * Vector3D.Dot(dv, e))) / det;
            var sv = ((a * Vector3D.Dot(dv, e)) - (b * Vector3D.Dot(du, e))) / det;

            // Accept only steps that help, halving them otherwise: the blend is only piecewise smooth.
            var improved = false;
            for (var scale = 1.0; scale > 0.05 && !improved; scale /= 2)
            {
                var nu = Math.Clamp(u + (scale * su), 0, 1);
                var nv = Math.Clamp(v + (scale * sv), 0, 1);
                var ne = (target - WristAt(side, nu, nv)).Length;
                if (ne < error)
                {
                    (u, v, error, improved) = (nu, nv, ne, true);
                }
            }

            if (!improved)
            {
                break;
            }
        }

        return (u, v);
    }

    private static bool SameChain(ArmChain a, ArmChain b)
    {
        var sa = a.Skeleton;
        var sb = b.Skeleton;
        foreach (var (ia, ib) in a.ChainToWrist.Zip(b.ChainToWrist))
        {
            // Component-wise: MOSIM's offset rotations are not exactly unit length, so angle formulas blur the comparison.
            var qa = sa.OffsetRotation[ia];
            var qb = sb.OffsetRotation[ib];
            var same = Math.Abs(qa.X - qb.X) < 1e-12 && Math.Abs(qa.Y - qb.Y) < 1e-12 && Math.Abs(qa.Z - qb.Z) < 1e-12 && Math.Abs(qa.W - qb.W) < 1e-12;
            if (Vector3D.Distance(sa.Offset[ia], sb.Offset[ib]) > 1e-9 || !same)
            {
                return false;
            }
        }

        return a.ChainToWrist.Length == b.ChainToWrist.Length;
    }
}
