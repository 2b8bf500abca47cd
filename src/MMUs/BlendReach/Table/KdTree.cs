using MMICSharp.Common.Numerics;

namespace MMUs.BlendReach.Table;

/// <summary>A static 3-d tree over points for nearest-neighbour queries in O(log n) on average, so a reach target is
/// matched against the table without scanning its eighteen thousand entries.</summary>
internal sealed class KdTree
{
    private readonly Vector3D[] _points;
    private readonly int[] _order;
    private readonly int[] _axis;
    private readonly double[] _x;
    private readonly double[] _y;
    private readonly double[] _z;
    private readonly double[] _split;

    /// <remarks>An array is kept, not copied (the table's own positions; the tree never changes them).</remarks>
    public KdTree(IReadOnlyList<Vector3D> points)
    {
        _points = points as Vector3D[] ?? [.. points];
        _order = Enumerable.Range(0, _points.Length).ToArray();
        _axis = new int[_points.Length];
        Build(0, _points.Length, 0);

        // Flat copies in tree order: the search touches only these arrays, no indirection.
        _x = new double[_points.Length];
        _y = new double[_points.Length];
        _z = new double[_points.Length];
        _split = new double[_points.Length];
        for (var k = 0; k < _points.Length; k++)
        {
            var p = _points[_order[k]];
            _x[k] = p.X;
            _y[k] = p.Y;
            _z[k] = p.Z;
            _split[k] = p[_axis[k]];
        }
    }

    public int Count => _points.Length;

    /// <summary>Index (into the constructor's list) of the point nearest to <paramref name="query"/>, and the distance.</summary>
    public (int Index, double Distance) Nearest(Vector3D query)
    {
        var best = -1;
        var bestSq = double.PositiveInfinity;
        Search(0, _points.Length, query, ref best, ref bestSq);
        return (best, Math.Sqrt(bestSq));
    }

    private void Build(int lo, int hi, int depth)
    {
        if (hi - lo <= 0)
        {
            return;
        }

        // Split on the axis of largest spread: the table is a curved volume, so a fixed axis cycle would be unbalanced.
        var axis = SpreadAxis(lo, hi);
        var mid = (lo + hi) / 2;
        Array.Sort(_order, lo, hi - lo, Comparer<int>.Create((a, b) =>
        {
            var c = _points[a][axis].CompareTo(_points[b][axis]);
            return c != 0 ? c : a.CompareTo(b);
        }));
        _axis[mid] = axis;
        Build(lo, mid, depth + 1);
        Build(mid + 1, hi, depth + 1);
    }

    private int SpreadAxis(int lo, int hi)
    {
        Span<double> min = [double.MaxValue, double.MaxValue, double.MaxValue];
        Span<double> max = [double.MinValue, double.MinValue, double.MinValue];
        for (var k = lo; k < hi; k++)
        {
            var p = _points[_order[k]];
            for (var a = 0; a < 3; a++)
            {
                min[a] = Math.Min(min[a], p[a]);
                max[a] = Math.Max(max[a], p[a]);
            }
        }

        var axis = 0;
        for (var a = 1; a < 3; a++)
        {
            if (max[a] - min[a] > max[axis] - min[axis])
            {
                axis = a;
            }
        }

        return axis;
    }

    private void Search(int lo, int hi, Vector3D q, ref int best, ref double bestSq)
    {
        while (hi > lo)
        {
            var mid = (lo + hi) >> 1;
            var dx = _x[mid] - q.X;
            var dy = _y[mid] - q.Y;
            var dz = _z[mid] - q.Z;
            var d = (dx * dx) + (dy * dy) + (dz * dz);
            var index = _order[mid];
            if (d < bestSq || (d == bestSq && index < best))
            {
                bestSq = d;
                best = index;
            }

            var diff = _axis[mid] switch { 0 => q.X, 1 => q.Y, _ => q.Z } - _split[mid];
            if (diff < 0)
            {
                Search(lo, mid, q, ref best, ref bestSq);
                if (diff * diff > bestSq)
                {
                    return;
                }

                lo = mid + 1;
            }
            else
            {
                Search(mid + 1, hi, q, ref best, ref bestSq);
                if (diff * diff > bestSq)
                {
                    return;
                }

                hi = mid;
            }
        }
    }
}
