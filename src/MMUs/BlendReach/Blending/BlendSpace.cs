namespace MMUs.BlendReach.Blending;

/// <summary>A 3D blend space over reach direction × height × distance: the clips sit on the nodes of a rectilinear grid
/// (every combination of their distinct azimuths, elevations and reach distances is a clip), and a point of the
/// normalised parameter cube [0, 1]³ is blended from the eight clips at the corners of the grid cell around it, with
/// trilinear weights.</summary>
/// <remarks>
/// Parameter u runs along the azimuth axis (across the body to behind), v along elevation (down to up) and w along the
/// reach distance (bent elbow to extended); 0 and 1 are the first and last values of each axis, and the grid lines in
/// between are evenly spaced in parameter space. The weights are non-negative, sum to 1, are continuous everywhere and
/// 1 at a clip's own node, so the blend's end points interpolate the clips' end points cell by cell.
/// <para>Barycentric weights in tetrahedra (Kuhn's six per cell) were tried first and mix only four clips, but they fold
/// the reachable volume next to straight down: every clip of the bottom row reaches straight down, so in the half of
/// each tetrahedron family whose corners lie on that row the azimuth cannot change, and slivers between the grid's
/// azimuths became unreachable. Trilinear weights change the azimuth evenly at every height.</para>
/// </remarks>
public sealed class BlendSpace
{
    private readonly int[] _clipAtNode;

    /// <summary>Creates the blend space of clips at the given grid coordinates.</summary>
    /// <param name="positions">Per clip its azimuth (degrees), elevation (degrees) and reach (fraction of the arm
    /// length); together they must form a full grid of at least 2 × 2 × 2 nodes with one clip per node.</param>
    /// <exception cref="ArgumentException">The clips do not form such a grid (the message names a missing or doubled node).</exception>
    public BlendSpace(IReadOnlyList<(double Azimuth, double Elevation, double Reach)> positions)
    {
        ArgumentNullException.ThrowIfNull(positions);
        Azimuths = Axis(positions.Select(p => p.Azimuth), "azimuth");
        Elevations = Axis(positions.Select(p => p.Elevation), "elevation");
        Reaches = Axis(positions.Select(p => p.Reach), "reach");
        Count = positions.Count;
        var nodes = Azimuths.Count * Elevations.Count * Reaches.Count;
        if (nodes != Count)
        {
            throw new ArgumentException($"The {Count} clips do not form a grid: their {Azimuths.Count} azimuths × {Elevations.Count} elevations × {Reaches.Count} reaches need {nodes} clips, one per combination.", nameof(positions));
        }

        _clipAtNode = new int[nodes];
        Array.Fill(_clipAtNode, -1);
        for (var c = 0; c < Count; c++)
        {
            var (a, e, r) = positions[c];
            var node = Node(IndexOf(Azimuths, a), IndexOf(Elevations, e), IndexOf(Reaches, r));
            if (_clipAtNode[node] >= 0)
            {
                throw new ArgumentException($"Clips {_clipAtNode[node]} and {c} share the grid node (azimuth {a}, elevation {e}, reach {r}).", nameof(positions));
            }

            _clipAtNode[node] = c;
        }
    }

    /// <summary>Number of clips.</summary>
    public int Count { get; }

    /// <summary>The grid's azimuths in degrees, ascending (negative across the body, positive to the reaching side).</summary>
    public IReadOnlyList<double> Azimuths { get; }

    /// <summary>The grid's elevations in degrees, ascending (−90 straight down).</summary>
    public IReadOnlyList<double> Elevations { get; }

    /// <summary>The grid's reach distances as fractions of the arm length, ascending.</summary>
    public IReadOnlyList<double> Reaches { get; }

    /// <summary>Cells per axis: one less than the number of grid values.</summary>
    public (int U, int V, int W) Cells => (Azimuths.Count - 1, Elevations.Count - 1, Reaches.Count - 1);

    /// <summary>The clip at grid node (i, j, k).</summary>
    /// <param name="i">Azimuth index.</param>
    /// <param name="j">Elevation index.</param>
    /// <param name="k">Reach index.</param>
    /// <returns>The clip index.</returns>
    public int ClipAt(int i, int j, int k) => _clipAtNode[Node(i, j, k)];

    /// <summary>The normalised parameters of clip <paramref name="clip"/>'s node.</summary>
    /// <param name="clip">Clip index.</param>
    /// <returns>(u, v, w) in [0, 1]³.</returns>
    public (double U, double V, double W) Parameters(int clip)
    {
        var node = Array.IndexOf(_clipAtNode, clip);
        var k = node % Reaches.Count;
        var j = node / Reaches.Count % Elevations.Count;
        var i = node / Reaches.Count / Elevations.Count;
        return (i / (double)Cells.U, j / (double)Cells.V, k / (double)Cells.W);
    }

    /// <summary>The clip weights at (u, v, w): at most eight non-zero, non-negative, summing to 1. Parameters outside
    /// [0, 1] are clamped.</summary>
    /// <param name="u">Azimuth parameter.</param>
    /// <param name="v">Elevation parameter.</param>
    /// <param name="w">Reach parameter.</param>
    /// <param name="weights">Receives one weight per clip.</param>
    public void Weights(double u, double v, double w, Span<double> weights)
    {
        if (weights.Length < Count)
        {
            throw new ArgumentException($"The weight buffer holds {weights.Length} values; the space has {Count} clips.", nameof(weights));
        }

        weights[..Count].Clear();
        Span<int> clips = stackalloc int[8];
        Span<double> share = stackalloc double[8];
        Corners(u, v, w, clips, share);
        for (var n = 0; n < 8; n++)
        {
            weights[clips[n]] += share[n];
        }
    }

    /// <summary>Convenience overload returning a new array.</summary>
    /// <param name="u">Azimuth parameter.</param>
    /// <param name="v">Elevation parameter.</param>
    /// <param name="w">Reach parameter.</param>
    /// <returns>One weight per clip.</returns>
    public double[] Weights(double u, double v, double w)
    {
        var weights = new double[Count];
        Weights(u, v, w, weights);
        return weights;
    }

    /// <summary>The eight clips at the corners of the grid cell around (u, v, w) and their trilinear weights.</summary>
    /// <param name="u">Azimuth parameter, clamped to [0, 1].</param>
    /// <param name="v">Elevation parameter, clamped to [0, 1].</param>
    /// <param name="w">Reach parameter, clamped to [0, 1].</param>
    /// <param name="clips">Receives eight clip indices.</param>
    /// <param name="weights">Receives their weights (summing to 1).</param>
    public void Corners(double u, double v, double w, Span<int> clips, Span<double> weights)
    {
        var (cu, cv, cw) = Cells;
        var (i, fu) = Split(u, cu);
        var (j, fv) = Split(v, cv);
        var (k, fw) = Split(w, cw);
        for (var n = 0; n < 8; n++)
        {
            var du = (n >> 2) & 1;
            var dv = (n >> 1) & 1;
            var dw = n & 1;
            clips[n] = ClipAt(i + du, j + dv, k + dw);
            weights[n] = (du == 1 ? fu : 1 - fu) * (dv == 1 ? fv : 1 - fv) * (dw == 1 ? fw : 1 - fw);
        }
    }

    private int Node(int i, int j, int k) => (((i * Elevations.Count) + j) * Reaches.Count) + k;

    private static (int Cell, double Fraction) Split(double t, int cells)
    {
        var x = Math.Clamp(double.IsFinite(t) ? t : 0, 0, 1) * cells;
        var cell = Math.Min((int)Math.Floor(x), cells - 1);
        return (cell, x - cell);
    }

    private static double[] Axis(IEnumerable<double> values, string name)
    {
        var distinct = values.Distinct().Order().ToArray();
        if (distinct.Length < 2)
        {
            throw new ArgumentException($"The clips need at least two distinct {name} values; they have {distinct.Length}.", nameof(values));
        }

        if (distinct.Any(v => !double.IsFinite(v)))
        {
            throw new ArgumentException($"A clip's {name} is not a finite number.", nameof(values));
        }

        return distinct;
    }

    private static int IndexOf(IReadOnlyList<double> axis, double value)
    {
        for (var n = 0; n < axis.Count; n++)
        {
            if (axis[n] == value)
            {
                return n;
            }
        }

        return -1;
    }
}
