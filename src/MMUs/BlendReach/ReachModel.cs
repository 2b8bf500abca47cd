using System.Diagnostics;
using MMIStandard;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Table;

namespace MMUs.BlendReach;

/// <summary>What a target resolves to: blend parameters and weights, and how far the table is from the target.</summary>
internal sealed record ReachPlan(ReachSide Side, double U, double V, double[] Weights, double NearestDistance, int NearestIndex, V3 TargetInPelvis);

/// <summary>Clips and lookup tables of both arms for one avatar.</summary>
internal sealed class ReachModel
{
    /// <summary>A target farther than this from every table entry is out of reach (the paper's 0.1 m).</summary>
    public const double MaxTableDistance = 0.1;

    public ReachModel(ClipLibrary library, ReachTable rightTable, TimeSpan tableTime, string tableSource)
    {
        Library = library;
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

    /// <summary>Resolves a pelvis-frame target: nearest entry through the spatial index, then (optionally) parameters
    /// interpolated between the entries around it.</summary>
    public ReachPlan Plan(V3 targetInPelvis, ReachSide side, bool interpolate)
    {
        var table = Table(side);
        var (index, distance) = table.Nearest(targetInPelvis);
        var u = table.U(index);
        var v = table.V(index);
        if (interpolate)
        {
            (u, v, _) = table.Interpolate(targetInPelvis, index);
        }

        var weights = Library.Space.Weights(u, v);
        return new ReachPlan(side, u, v, weights, distance, index, targetInPelvis);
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
            if (V3.Distance(sa.Offset[ia], sb.Offset[ib]) > 1e-9 || !same)
            {
                return false;
            }
        }

        return a.ChainToWrist.Length == b.ChainToWrist.Length;
    }
}
