using MMUs.BlendReach.Kinematics;

namespace MMUs.BlendReach.Table;

/// <summary>A static 3-d tree over points for nearest-neighbour queries in O(log n) on average, so a reach target is
/// matched against the table without scanning its ten thousand entries.</summary>
internal sealed class KdTree
{
    private readonly V3[] _points;
    private readonly int[] _order;
    private readonly int[] _axis;

    public KdTree(IReadOnlyList<V3> points)
    {
        _points = [.. points];
        _order = Enumerable.Range(0, _points.Length).ToArray();
        _axis = new int[_points.Length];
        Build(0, _points.Length, 0);
    }

    public int Count => _points.Length;

    /// <summary>Index (into the constructor's list) of the point nearest to <paramref name="query"/>, and the distance.</summary>
    public (int Index, double Distance) Nearest(V3 query)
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

        // Split on the axis of largest spread: the table is a curved sheet, so a fixed axis cycle would be unbalanced.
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

    private void Search(int lo, int hi, V3 q, ref int best, ref double bestSq)
    {
        if (hi <= lo)
        {
            return;
        }

        var mid = (lo + hi) / 2;
        var index = _order[mid];
        var p = _points[index];
        var d = (p - q).LengthSquared;
        if (d < bestSq || (d == bestSq && index < best))
        {
            bestSq = d;
            best = index;
        }

        var axis = _axis[mid];
        var diff = q[axis] - p[axis];
        if (diff < 0)
        {
            Search(lo, mid, q, ref best, ref bestSq);
            if (diff * diff <= bestSq)
            {
                Search(mid + 1, hi, q, ref best, ref bestSq);
            }
        }
        else
        {
            Search(mid + 1, hi, q, ref best, ref bestSq);
            if (diff * diff <= bestSq)
            {
                Search(lo, mid, q, ref best, ref bestSq);
            }
        }
    }
}
