using System.Globalization;
using CsvHelper;
using CsvHelper.Configuration;
using MMICSharp.Common.Numerics;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;

namespace MMUs.BlendReach.Table;

/// <summary>The paper's lookup table: the blend space sampled on a regular grid of normalised parameters and, for each
/// sample, where the wrist ends up relative to the pelvis (right, up, forward of the pelvis, in metres).</summary>
internal sealed class ReachTable
{
    public const int DefaultDivisions = 100;

    private readonly KdTree _index;

    public ReachTable(int divisions, Vector3D[] positions)
    {
        if (positions.Length != (divisions + 1) * (divisions + 1))
        {
            throw new ArgumentException($"A table of {divisions} divisions has {(divisions + 1) * (divisions + 1)} entries, not {positions.Length}.", nameof(positions));
        }

        Divisions = divisions;
        Positions = positions;
        _index = new KdTree(positions);
    }

    /// <summary>Steps per axis; 100 gives the 0.01 spacing and 101 × 101 entries.</summary>
    public int Divisions { get; }

    /// <summary>Entry (i, j) is at index i·(Divisions+1) + j, with u = i / Divisions and v = j / Divisions.</summary>
    public Vector3D[] Positions { get; }

    public int Count => Positions.Length;

    public double U(int index) => index / (Divisions + 1) / (double)Divisions;

    public double V(int index) => index % (Divisions + 1) / (double)Divisions;

    public Vector3D At(int i, int j) => Positions[(i * (Divisions + 1)) + j];

    /// <summary>Samples the blend space of one arm: every grid point's weights, the blend at the end of the motion and
    /// the wrist position in the pelvis frame.</summary>
    public static ReachTable Build(ClipLibrary library, ReachSide side, int divisions = DefaultDivisions)
    {
        var arm = library.Arm(side);
        // Only the joints between pelvis and wrist decide where the wrist ends up; the fingers need not be blended.
        var blender = new ClipBlender(library.Clips(side), arm.ChainToWrist[1..]);
        var space = library.Space;
        var n = divisions + 1;
        var positions = new Vector3D[n * n];

        // Rows are independent; two threads are what the build machines have, more would not help.
        Parallel.For(0, n, new ParallelOptions { MaxDegreeOfParallelism = Math.Min(Environment.ProcessorCount, 4) }, i =>
        {
            var pose = library.Skeleton.NewPose();
            var weights = new double[space.Count];
            for (var j = 0; j < n; j++)
            {
                space.Weights(i / (double)divisions, j / (double)divisions, weights);
                blender.Evaluate(weights, 1, pose);
                positions[(i * n) + j] = arm.WristInPelvisFrame(pose);
            }
        });
        return new ReachTable(divisions, positions);
    }

    /// <summary>The table of the other arm: the same weights, positions mirrored across the midplane.</summary>
    public ReachTable Mirrored() => new(Divisions, Positions.Select(p => new Vector3D(-p.X, p.Y, p.Z)).ToArray());

    /// <summary>The entry nearest to <paramref name="target"/> (pelvis frame).</summary>
    public (int Index, double Distance) Nearest(Vector3D target) => _index.Nearest(target);

    /// <summary>The entry nearest to <paramref name="target"/> by scanning all entries (for checking the index).</summary>
    public (int Index, double Distance) NearestByScan(Vector3D target)
    {
        var best = -1;
        var bestSq = double.PositiveInfinity;
        for (var k = 0; k < Positions.Length; k++)
        {
            var d = (Positions[k] - target).LengthSquared;
            if (d < bestSq)
            {
                bestSq = d;
                best = k;
            }
        }

        return (best, Math.Sqrt(bestSq));
    }

    /// <summary>Blend parameters for <paramref name="target"/>, interpolated between the entries around the nearest one:
    /// the table is a grid in (u, v), so the four grid cells that share the nearest entry are bilinear patches of wrist
    /// positions, and the parameters are found by inverting the best-fitting patch (Gauss–Newton, clamped to the cell).</summary>
    public (double U, double V, double Residual) Interpolate(Vector3D target, int nearest)
    {
        var n = Divisions + 1;
        var i0 = nearest / n;
        var j0 = nearest % n;
        var bestU = i0 / (double)Divisions;
        var bestV = j0 / (double)Divisions;
        var bestResidual = Vector3D.Distance(Positions[nearest], target);
        for (var di = -1; di <= 0; di++)
        {
            for (var dj = -1; dj <= 0; dj++)
            {
                var ci = i0 + di;
                var cj = j0 + dj;
                if (ci < 0 || cj < 0 || ci >= Divisions || cj >= Divisions)
                {
                    continue;
                }

                var (s, t, r) = InvertCell(ci, cj, target);
                if (r < bestResidual)
                {
                    bestResidual = r;
                    bestU = (ci + s) / Divisions;
                    bestV = (cj + t) / Divisions;
                }
            }
        }

        return (bestU, bestV, bestResidual);
    }

    private (double S, double T, double Residual) InvertCell(int i, int j, Vector3D target)
    {
        var p00 = At(i, j);
        var p10 = At(i + 1, j);
        var p01 = At(i, j + 1);
        var p11 = At(i + 1, j + 1);
        double s = 0.5, t = 0.5;
        for (var iteration = 0; iteration < 6; iteration++)
        {
            var p = Bilinear(p00, p10, p01, p11, s, t);
            var ds = ((p10 - p00) * (1 - t)) + ((p11 - p01) * t);
            var dt = ((p01 - p00) * (1 - s)) + ((p11 - p10) * s);
            var e = target - p;

            // Normal equations of the 3×2 least-squares step.
            var a = Vector3D.Dot(ds, ds);
            var b = Vector3D.Dot(ds, dt);
            var c = Vector3D.Dot(dt, dt);
            var det = (a * c) - (b * b);
            if (Math.Abs(det) < 1e-18)
            {
                break;
            }

            var rs = Vector3D.Dot(ds, e);
            var rt = Vector3D.Dot(dt, e);
            s = Math.Clamp(s + (((c * rs) - (b * rt)) / det), 0, 1);
            t = Math.Clamp(t + (((a * rt) - (b * rs)) / det), 0, 1);
        }

        return (s, t, Vector3D.Distance(Bilinear(p00, p10, p01, p11, s, t), target));
    }

    private static Vector3D Bilinear(Vector3D p00, Vector3D p10, Vector3D p01, Vector3D p11, double s, double t) =>
        (p00 * ((1 - s) * (1 - t))) + (p10 * (s * (1 - t))) + (p01 * ((1 - s) * t)) + (p11 * (s * t));

    public void WriteCsv(string path)
    {
        using var writer = new StreamWriter(path, false, new System.Text.UTF8Encoding(false)) { NewLine = "\n" };
        WriteCsv(writer);
    }

    public void WriteCsv(TextWriter textWriter)
    {
        using var csv = new CsvWriter(textWriter, new CsvConfiguration(CultureInfo.InvariantCulture) { NewLine = "\n" }, leaveOpen: true);
        csv.WriteHeader<Row>();
        csv.NextRecord();
        for (var k = 0; k < Positions.Length; k++)
        {
            csv.WriteRecord(new Row(Format(U(k), 2), Format(V(k), 2), Format(Positions[k].X, 6), Format(Positions[k].Y, 6), Format(Positions[k].Z, 6)));
            csv.NextRecord();
        }
    }

    public static ReachTable ReadCsv(string path)
    {
        using var reader = new StreamReader(path);
        using var csv = new CsvReader(reader, new CsvConfiguration(CultureInfo.InvariantCulture) { PrepareHeaderForMatch = args => args.Header.ToLowerInvariant() });
        var rows = csv.GetRecords<Row>().ToList();
        var divisions = (int)Math.Round(Math.Sqrt(rows.Count)) - 1;
        var positions = new Vector3D[rows.Count];
        foreach (var row in rows)
        {
            var u = double.Parse(row.U, CultureInfo.InvariantCulture);
            var v = double.Parse(row.V, CultureInfo.InvariantCulture);
            var i = (int)Math.Round(u * divisions);
            var j = (int)Math.Round(v * divisions);
            positions[(i * (divisions + 1)) + j] = new Vector3D(
                double.Parse(row.Right, CultureInfo.InvariantCulture),
                double.Parse(row.Up, CultureInfo.InvariantCulture),
                double.Parse(row.Forward, CultureInfo.InvariantCulture));
        }

        return new ReachTable(divisions, positions);
    }

    private static string Format(double value, int decimals)
    {
        var rounded = Math.Round(value, decimals, MidpointRounding.AwayFromZero);
        return (rounded == 0 ? 0.0 : rounded).ToString("F" + decimals.ToString(CultureInfo.InvariantCulture), CultureInfo.InvariantCulture);
    }

    /// <summary>One CSV row: the normalised blend parameters and the wrist position relative to the pelvis.</summary>
    internal sealed record Row(
        [property: CsvHelper.Configuration.Attributes.Name("u")] string U,
        [property: CsvHelper.Configuration.Attributes.Name("v")] string V,
        [property: CsvHelper.Configuration.Attributes.Name("right")] string Right,
        [property: CsvHelper.Configuration.Attributes.Name("up")] string Up,
        [property: CsvHelper.Configuration.Attributes.Name("forward")] string Forward);
}
