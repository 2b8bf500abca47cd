using System.Globalization;
using CsvHelper;
using CsvHelper.Configuration;
using MMICSharp.Common.Numerics;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;

namespace MMUs.BlendReach.Table;

/// <summary>The lookup table: the 3D blend space sampled on a regular grid of normalised parameters (u azimuth, v
/// elevation, w reach distance) and, for each sample, where the wrist ends up relative to the pelvis (right, up, forward
/// of the pelvis, in metres). The samples fill the reachable volume, so a target inside it lies inside one of the
/// table's cells.</summary>
internal sealed class ReachTable
{
    /// <summary>Samples per blend-space cell along each axis: 8 puts the samples 2–5 cm apart on an adult.</summary>
    public const int DefaultSamplesPerCell = 8;

    // The six tetrahedra of a cube (Kuhn's triangulation, as in the blend space): each is a walk from corner (0,0,0)
    // to (1,1,1) along the three axes in one order.
    private static readonly int[][] KuhnOrders = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];

    private readonly KdTree _index;

    public ReachTable((int U, int V, int W) divisions, Vector3D[] positions)
    {
        var (du, dv, dw) = divisions;
        if (du < 1 || dv < 1 || dw < 1 || positions.Length != (du + 1) * (dv + 1) * (dw + 1))
        {
            throw new ArgumentException($"A table of {du} × {dv} × {dw} divisions has {(du + 1) * (dv + 1) * (dw + 1)} entries, not {positions.Length}.", nameof(positions));
        }

        Divisions = divisions;
        Positions = positions;
        _index = new KdTree(positions);
    }

    /// <summary>Steps along u, v and w.</summary>
    public (int U, int V, int W) Divisions { get; }

    /// <summary>Entry (i, j, k) is at <see cref="Index"/>(i, j, k), with u = i / Divisions.U, v = j / Divisions.V,
    /// w = k / Divisions.W.</summary>
    public Vector3D[] Positions { get; }

    public int Count => Positions.Length;

    public int Index(int i, int j, int k) => (((i * (Divisions.V + 1)) + j) * (Divisions.W + 1)) + k;

    public (int I, int J, int K) Node(int index)
    {
        var k = index % (Divisions.W + 1);
        var j = index / (Divisions.W + 1) % (Divisions.V + 1);
        var i = index / (Divisions.W + 1) / (Divisions.V + 1);
        return (i, j, k);
    }

    public double U(int index) => Node(index).I / (double)Divisions.U;

    public double V(int index) => Node(index).J / (double)Divisions.V;

    public double W(int index) => Node(index).K / (double)Divisions.W;

    public Vector3D At(int i, int j, int k) => Positions[Index(i, j, k)];

    /// <summary>Samples the blend space of one arm: every grid point's weights, the blend at the end of the motion and
    /// the wrist position in the pelvis frame.</summary>
    public static ReachTable Build(ClipLibrary library, ReachSide side, int samplesPerCell = DefaultSamplesPerCell)
    {
        var arm = library.Arm(side);
        var blender = library.ChainBlender(side);
        var space = library.Space;
        var (cu, cv, cw) = space.Cells;
        var divisions = (U: cu * samplesPerCell, V: cv * samplesPerCell, W: cw * samplesPerCell);
        var nv = divisions.V + 1;
        var nw = divisions.W + 1;
        var positions = new Vector3D[(divisions.U + 1) * nv * nw];

        // Rows are independent; the build machines have two cores, more threads would not help.
        Parallel.For(0, divisions.U + 1, new ParallelOptions { MaxDegreeOfParallelism = Math.Min(Environment.ProcessorCount, 4) }, i =>
        {
            var pose = library.Skeleton.NewPose();
            var weights = new double[space.Count];
            for (var j = 0; j < nv; j++)
            {
                for (var k = 0; k < nw; k++)
                {
                    space.Weights(i / (double)divisions.U, j / (double)divisions.V, k / (double)divisions.W, weights);
                    blender.Evaluate(weights, 1, pose);
                    positions[(((i * nv) + j) * nw) + k] = arm.WristInPelvisFrame(pose);
                }
            }
        });
        return new ReachTable(divisions, positions);
    }

    /// <summary>The table of the other arm: the same parameters, positions mirrored across the midplane.</summary>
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
    /// the eight table cells that share the nearest entry are split into tetrahedra, and the parameters are the
    /// barycentric combination of the tetrahedron that contains the target (or, for a target outside them all, of the
    /// point of the closest one nearest to it).</summary>
    /// <remarks>Where the table's cells are thin wedges the nearest entry is not always a corner of the cell that holds
    /// the target; the search then widens to the 64 cells around it, and near straight down, where every azimuth meets,
    /// to the rows of all azimuths there.</remarks>
    /// <returns>The parameters and the distance from the target to where the table's linear interpolation puts the wrist.</returns>
    public (double U, double V, double W, double Residual) Interpolate(Vector3D target, int nearest)
    {
        var (i0, j0, k0) = Node(nearest);
        var best = (U: U(nearest), V: V(nearest), W: W(nearest), Residual: Vector3D.Distance(Positions[nearest], target));
        if (Guess(target, i0, j0, k0, ref best))
        {
            return best;
        }

        Search(target, (i0 - 1, i0), (j0 - 1, j0), (k0 - 1, k0), ref best);
        if (best.Residual > 1e-9)
        {
            Search(target, (i0 - 2, i0 + 1), (j0 - 2, j0 + 1), (k0 - 2, k0 + 1), ref best);
        }

        // Close to straight down the entries of all azimuths crowd together, so the nearest one may belong to any of
        // them: search the whole azimuth range of the rows there.
        if (best.Residual > 1e-9 && j0 <= PoleRows)
        {
            Search(target, (0, Divisions.U - 1), (0, j0 + 1), (k0 - 1, k0), ref best);
        }

        return best;
    }

    /// <summary>The usual case in a step or two: the table's local derivatives at the nearest entry say in which cell,
    /// and by the order of the fractions in which of its tetrahedra, the target lies. When that tetrahedron does not hold
    /// it, its own linear map (extended beyond it) gives a better guess, as a Newton step on the piecewise linear table
    /// would; when one holds it, the answer is exact and the search is over.</summary>
    private bool Guess(Vector3D target, int i0, int j0, int k0, ref (double U, double V, double W, double Residual) best)
    {
        var p = At(i0, j0, k0);
        var su = Math.Min(i0 + 1, Divisions.U) - Math.Max(i0 - 1, 0);
        var sv = Math.Min(j0 + 1, Divisions.V) - Math.Max(j0 - 1, 0);
        var sw = Math.Min(k0 + 1, Divisions.W) - Math.Max(k0 - 1, 0);
        var du = (At(Math.Min(i0 + 1, Divisions.U), j0, k0) - At(Math.Max(i0 - 1, 0), j0, k0)) / su;
        var dv = (At(i0, Math.Min(j0 + 1, Divisions.V), k0) - At(i0, Math.Max(j0 - 1, 0), k0)) / sv;
        var dw = (At(i0, j0, Math.Min(k0 + 1, Divisions.W)) - At(i0, j0, Math.Max(k0 - 1, 0))) / sw;
        if (!Barycentric(target, p, p + du, p + dv, p + dw, out var gu, out var gv, out var gw))
        {
            return false;
        }

        Span<double> g = [i0 + gu, j0 + gv, k0 + gw];
        Span<int> corner = stackalloc int[3];
        Span<double> fraction = stackalloc double[3];
        Span<int> order = stackalloc int[3];
        Span<int> node = stackalloc int[3];
        for (var step = 0; step < 3; step++)
        {
            corner[0] = Cell(g[0], Divisions.U);
            corner[1] = Cell(g[1], Divisions.V);
            corner[2] = Cell(g[2], Divisions.W);
            for (var a = 0; a < 3; a++)
            {
                fraction[a] = g[a] - corner[a];
                order[a] = a;
            }

            if (fraction[order[0]] < fraction[order[1]])
            {
                (order[0], order[1]) = (order[1], order[0]);
            }

            if (fraction[order[1]] < fraction[order[2]])
            {
                (order[1], order[2]) = (order[2], order[1]);
            }

            if (fraction[order[0]] < fraction[order[1]])
            {
                (order[0], order[1]) = (order[1], order[0]);
            }

            corner.CopyTo(node);
            var p0 = At(node[0], node[1], node[2]);
            node[order[0]]++;
            var p1 = At(node[0], node[1], node[2]);
            node[order[1]]++;
            var p2 = At(node[0], node[1], node[2]);
            node[order[2]]++;
            var p3 = At(node[0], node[1], node[2]);
            if (!Barycentric(target, p0, p1, p2, p3, out var l1, out var l2, out var l3))
            {
                return false;
            }

            // The parameters this tetrahedron's linear map gives the target, inside it or not.
            g[0] = corner[0];
            g[1] = corner[1];
            g[2] = corner[2];
            g[order[0]] += l1 + l2 + l3;
            g[order[1]] += l2 + l3;
            g[order[2]] += l3;
            const double slack = -1e-12;
            if (l1 >= slack && l2 >= slack && l3 >= slack && l1 + l2 + l3 <= 1 - slack)
            {
                best = (g[0] / Divisions.U, g[1] / Divisions.V, g[2] / Divisions.W, Vector3D.Distance(p0 + ((p1 - p0) * l1) + ((p2 - p0) * l2) + ((p3 - p0) * l3), target));
                return true;
            }
        }

        return false;
    }

    private static int Cell(double x, int divisions) => double.IsFinite(x) ? Math.Clamp((int)Math.Floor(x), 0, divisions - 1) : 0;

    /// <summary>How many rows of entries above straight down the lookup treats as close to it.</summary>
    private int PoleRows => Math.Max(2, Divisions.V / 6);

    private void Search(Vector3D target, (int From, int To) cellsU, (int From, int To) cellsV, (int From, int To) cellsW, ref (double U, double V, double W, double Residual) best)
    {
        Span<int> corner = stackalloc int[3];
        Span<int> node = stackalloc int[3];
        Span<double> t = stackalloc double[3];
        for (var ci = cellsU.From; ci <= cellsU.To; ci++)
        {
            for (var cj = cellsV.From; cj <= cellsV.To; cj++)
            {
                for (var ck = cellsW.From; ck <= cellsW.To; ck++)
                {
                    if (ci < 0 || cj < 0 || ck < 0 || ci >= Divisions.U || cj >= Divisions.V || ck >= Divisions.W)
                    {
                        continue;
                    }

                    corner[0] = ci;
                    corner[1] = cj;
                    corner[2] = ck;
                    foreach (var order in KuhnOrders)
                    {
                        corner.CopyTo(node);
                        var p0 = At(node[0], node[1], node[2]);
                        node[order[0]]++;
                        var p1 = At(node[0], node[1], node[2]);
                        node[order[1]]++;
                        var p2 = At(node[0], node[1], node[2]);
                        node[order[2]]++;
                        var p3 = At(node[0], node[1], node[2]);
                        if (!Barycentric(target, p0, p1, p2, p3, out var l1, out var l2, out var l3))
                        {
                            continue;
                        }

                        // Outside the tetrahedron: fall back to the clamped coordinates, a point of the tetrahedron near the target.
                        if (l1 < 0 || l2 < 0 || l3 < 0 || l1 + l2 + l3 > 1)
                        {
                            (l1, l2, l3) = (Math.Max(0, l1), Math.Max(0, l2), Math.Max(0, l3));
                            var sum = l1 + l2 + l3;
                            if (sum > 1)
                            {
                                (l1, l2, l3) = (l1 / sum, l2 / sum, l3 / sum);
                            }
                        }

                        var residual = Vector3D.Distance(p0 + ((p1 - p0) * l1) + ((p2 - p0) * l2) + ((p3 - p0) * l3), target);
                        if (residual < best.Residual)
                        {
                            // Each step along an axis adds its barycentric share of one division to that parameter.
                            t[0] = corner[0];
                            t[1] = corner[1];
                            t[2] = corner[2];
                            t[order[0]] += l1 + l2 + l3;
                            t[order[1]] += l2 + l3;
                            t[order[2]] += l3;
                            best = (t[0] / Divisions.U, t[1] / Divisions.V, t[2] / Divisions.W, residual);
                        }
                    }
                }
            }
        }
    }

    /// <summary>How many of the table's tetrahedra are inverted (negative volume where their neighbours are positive):
    /// a fold, where one target would have two sets of parameters. Degenerate ones, smaller than
    /// <paramref name="degenerateVolume"/> (1 mm³ by default; straight down, where every azimuth meets), are counted apart.</summary>
    public (int Positive, int Negative, int Degenerate) Orientations(double degenerateVolume = 1e-9)
    {
        var (positive, negative, degenerate) = (0, 0, 0);
        Span<int> node = stackalloc int[3];
        for (var i = 0; i < Divisions.U; i++)
        {
            for (var j = 0; j < Divisions.V; j++)
            {
                for (var k = 0; k < Divisions.W; k++)
                {
                    foreach (var order in KuhnOrders)
                    {
                        node[0] = i;
                        node[1] = j;
                        node[2] = k;
                        var p0 = At(node[0], node[1], node[2]);
                        node[order[0]]++;
                        var p1 = At(node[0], node[1], node[2]);
                        node[order[1]]++;
                        var p2 = At(node[0], node[1], node[2]);
                        node[order[2]]++;
                        var p3 = At(node[0], node[1], node[2]);

                        // An odd permutation of the axes mirrors the walk, so its volume counts with the other sign.
                        var parity = order[0] == 0 ? (order[1] == 1 ? 1 : -1) : order[0] == 1 ? (order[1] == 2 ? 1 : -1) : (order[1] == 0 ? 1 : -1);
                        var volume = parity * Vector3D.Dot(p1 - p0, Vector3D.Cross(p2 - p0, p3 - p0)) / 6;
                        if (Math.Abs(volume) < degenerateVolume)
                        {
                            degenerate++;
                        }
                        else if (volume > 0)
                        {
                            positive++;
                        }
                        else
                        {
                            negative++;
                        }
                    }
                }
            }
        }

        return (positive, negative, degenerate);
    }

    private static bool Barycentric(Vector3D x, Vector3D p0, Vector3D p1, Vector3D p2, Vector3D p3, out double l1, out double l2, out double l3)
    {
        // Solve [p1−p0, p2−p0, p3−p0]·λ = x − p0 by Cramer's rule.
        var a = p1 - p0;
        var b = p2 - p0;
        var c = p3 - p0;
        var r = x - p0;
        var bc = Vector3D.Cross(b, c);
        var det = Vector3D.Dot(a, bc);
        if (Math.Abs(det) < 1e-15)
        {
            (l1, l2, l3) = (0, 0, 0);
            return false;
        }

        l1 = Vector3D.Dot(r, bc) / det;
        l2 = Vector3D.Dot(a, Vector3D.Cross(r, c)) / det;
        l3 = Vector3D.Dot(a, Vector3D.Cross(b, r)) / det;
        return true;
    }

    public void WriteCsv(string path)
    {
        using var writer = new StreamWriter(path, false, new System.Text.UTF8Encoding(false)) { NewLine = "\n" };
        WriteCsv(writer);
    }

    /// <summary>Writes the table as CSV: columns u, v, right, up, forward, w (the reach parameter is the last column, so
    /// the first five keep the meaning they had in the 2D table: parameters first, then the wrist position).</summary>
    public void WriteCsv(TextWriter textWriter)
    {
        using var csv = new CsvWriter(textWriter, new CsvConfiguration(CultureInfo.InvariantCulture) { NewLine = "\n" }, leaveOpen: true);
        csv.WriteHeader<Row>();
        csv.NextRecord();
        for (var n = 0; n < Positions.Length; n++)
        {
            csv.WriteRecord(new Row(Format(U(n), 5), Format(V(n), 5), Format(Positions[n].X, 6), Format(Positions[n].Y, 6), Format(Positions[n].Z, 6), Format(W(n), 5)));
            csv.NextRecord();
        }
    }

    /// <summary>Reads a table written by <see cref="WriteCsv(string)"/>.</summary>
    /// <exception cref="InvalidDataException">The file is not such a table; the message says what is wrong.</exception>
    public static ReachTable ReadCsv(string path)
    {
        using var reader = new StreamReader(path);
        using var csv = new CsvReader(reader, new CsvConfiguration(CultureInfo.InvariantCulture) { PrepareHeaderForMatch = args => args.Header.ToLowerInvariant() });
        List<Row> rows;
        try
        {
            rows = csv.GetRecords<Row>().ToList();
        }
        catch (CsvHelperException e)
        {
            throw new InvalidDataException($"{path} is not a reach table (columns u, v, right, up, forward, w): {e.Message}", e);
        }

        var values = rows.Select(r => (U: Parse(r.U, path), V: Parse(r.V, path), W: Parse(r.W, path))).ToList();
        var divisions = (U: values.Select(v => v.U).Distinct().Count() - 1, V: values.Select(v => v.V).Distinct().Count() - 1, W: values.Select(v => v.W).Distinct().Count() - 1);
        var positions = new Vector3D[rows.Count];
        var filled = new bool[rows.Count];
        var table = (divisions.U + 1) * (divisions.V + 1) * (divisions.W + 1);
        if (table != rows.Count || divisions.U < 1 || divisions.V < 1 || divisions.W < 1)
        {
            throw new InvalidDataException($"{path} has {rows.Count} rows, which is not a full grid of its {divisions.U + 1} × {divisions.V + 1} × {divisions.W + 1} parameter values.");
        }

        for (var n = 0; n < rows.Count; n++)
        {
            var i = (int)Math.Round(values[n].U * divisions.U);
            var j = (int)Math.Round(values[n].V * divisions.V);
            var k = (int)Math.Round(values[n].W * divisions.W);
            var index = (((i * (divisions.V + 1)) + j) * (divisions.W + 1)) + k;
            if (filled[index])
            {
                throw new InvalidDataException($"{path}: row {n + 2} repeats the entry u = {rows[n].U}, v = {rows[n].V}, w = {rows[n].W}.");
            }

            filled[index] = true;
            positions[index] = new Vector3D(Parse(rows[n].Right, path), Parse(rows[n].Up, path), Parse(rows[n].Forward, path));
        }

        return new ReachTable(divisions, positions);
    }

    private static double Parse(string text, string path) =>
        double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out var value) && double.IsFinite(value)
            ? value
            : throw new InvalidDataException($"{path}: '{text}' is not a number.");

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
        [property: CsvHelper.Configuration.Attributes.Name("forward")] string Forward,
        [property: CsvHelper.Configuration.Attributes.Name("w")] string W);
}
