using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Geometry;

namespace MMIServices.CollisionDetection.Floor;

/// <summary>The kinds of <see cref="Footprint"/>.</summary>
public enum FootprintKind
{
    /// <summary>A convex polygon (<see cref="Footprint.Vertices"/>, counter-clockwise with X right and Z up).</summary>
    Polygon = 0,

    /// <summary>All points within <see cref="Footprint.Radius"/> of the segment <see cref="Footprint.SegmentStart"/> →
    /// <see cref="Footprint.SegmentEnd"/>: a disc when the two are equal.</summary>
    Stadium = 1,
}

/// <summary>
/// The region of the floor plane a solid occupies within a <see cref="FloorBand"/>: its part between the band's bottom
/// and top, seen from above. A person standing at a point of the floor, modelled as a vertical cylinder of radius r over
/// the band, touches the solid exactly when the point is within r of the footprint.
/// </summary>
/// <remarks>
/// <see cref="Of"/> is exact for boxes (the box cut by the two horizontal planes, projected: a convex polygon),
/// spheres (a disc whose radius shrinks when only a cap reaches into the band), vertical capsules (a disc) and
/// horizontal capsules (a stadium). For a tilted capsule it is the stadium over the part of its core segment within
/// a radius of the band, which contains the exact footprint (it overestimates slightly near the band's ends).
/// </remarks>
public sealed class Footprint
{
    private readonly Vector2D[] _vertices;
    private readonly Vector2D[] _edges;
    private readonly double[] _inverseEdgeLengthSquared;

    private Footprint(FootprintKind kind, Vector2D[] vertices, Vector2D start, Vector2D end, double radius, Rect2D bounds)
    {
        Kind = kind;
        _vertices = vertices;
        _edges = new Vector2D[vertices.Length];
        _inverseEdgeLengthSquared = new double[vertices.Length];
        for (var i = 0; i < vertices.Length; i++)
        {
            _edges[i] = vertices[i + 1 == vertices.Length ? 0 : i + 1] - vertices[i];
            var l = _edges[i].LengthSquared;
            _inverseEdgeLengthSquared[i] = l > 1e-30 ? 1 / l : 0;
        }

        SegmentStart = start;
        SegmentEnd = end;
        Radius = radius;
        Bounds = bounds;
    }

    /// <summary>The kind of region.</summary>
    public FootprintKind Kind { get; }

    /// <summary>The polygon's corners, counter-clockwise (at least 3); empty for a stadium.</summary>
    public IReadOnlyList<Vector2D> Vertices => _vertices;

    /// <summary>One end of a stadium's core segment.</summary>
    public Vector2D SegmentStart { get; }

    /// <summary>The other end of a stadium's core segment.</summary>
    public Vector2D SegmentEnd { get; }

    /// <summary>A stadium's radius (metres); 0 for a polygon.</summary>
    public double Radius { get; }

    /// <summary>The bounding rectangle.</summary>
    public Rect2D Bounds { get; }

    /// <summary>A stadium: the points within <paramref name="radius"/> of a segment (a disc when the ends are equal).</summary>
    /// <param name="start">One end of the segment.</param>
    /// <param name="end">The other end.</param>
    /// <param name="radius">The radius (metres, ≥ 0).</param>
    /// <returns>The footprint.</returns>
    /// <exception cref="ArgumentException">A value is not finite or the radius is negative.</exception>
    public static Footprint Stadium(Vector2D start, Vector2D end, double radius)
    {
        if (!start.IsFinite || !end.IsFinite || !double.IsFinite(radius) || radius < 0)
        {
            throw new ArgumentException("A stadium needs finite ends and a non-negative radius.", nameof(radius));
        }

        var bounds = Rect2D.Around(start, end).Inflate(radius);
        return new Footprint(FootprintKind.Stadium, [], start, end, radius, bounds);
    }

    /// <summary>The convex hull of points: a polygon, or a stadium of radius 0 when the points are collinear.</summary>
    /// <param name="points">At least one finite point.</param>
    /// <returns>The footprint.</returns>
    /// <exception cref="ArgumentException">No points, or a point is not finite.</exception>
    public static Footprint ConvexHull(IEnumerable<Vector2D> points)
    {
        ArgumentNullException.ThrowIfNull(points);
        var p = points.ToArray();
        if (p.Length == 0 || Array.Exists(p, q => !q.IsFinite))
        {
            throw new ArgumentException("A convex hull needs at least one point, all finite.", nameof(points));
        }

        Array.Sort(p, (a, b) => a.X != b.X ? a.X.CompareTo(b.X) : a.Z.CompareTo(b.Z));
        var hull = new Vector2D[p.Length * 2];
        var k = 0;

        // Andrew's monotone chain: lower hull left to right, then upper hull right to left, dropping collinear points.
        for (var i = 0; i < p.Length; i++)
        {
            while (k >= 2 && Vector2D.Cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0)
            {
                k--;
            }

            hull[k++] = p[i];
        }

        for (int i = p.Length - 2, lower = k + 1; i >= 0; i--)
        {
            while (k >= lower && Vector2D.Cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0)
            {
                k--;
            }

            hull[k++] = p[i];
        }

        var count = Math.Max(1, k - 1);
        var extent = Rect2D.Empty;
        foreach (var q in p)
        {
            extent = extent.Union(q);
        }

        var area2 = 0.0;
        for (var i = 0; i < count; i++)
        {
            area2 += Vector2D.Cross(hull[i], hull[(i + 1) % count]);
        }

        // Below this area the hull is a sliver whose orientation tests are rounding noise: a segment serves as well.
        var scale = Math.Max(extent.Width, extent.Depth);
        if (count < 3 || area2 <= 1e-12 * scale * scale)
        {
            return Stadium(p[0], p[^1], 0);
        }

        return new Footprint(FootprintKind.Polygon, hull[..count], default, default, 0, extent);
    }

    /// <summary>The footprint of a solid within a height band, or null when the solid does not reach into the band
    /// (<see cref="FloorBand.Reaches"/>).</summary>
    /// <param name="shape">The solid.</param>
    /// <param name="band">The heights that count.</param>
    /// <returns>The footprint or null.</returns>
    public static Footprint? Of(in ConvexShape shape, FloorBand band)
    {
        var bounds = shape.Bounds;
        if (!band.Reaches(bounds.Min.Y, bounds.Max.Y))
        {
            return null;
        }

        return shape.Kind switch
        {
            ShapeKind.Box => OfBox(shape, band),
            _ => OfRounded(shape, band),
        };
    }

    /// <summary>The distance from a point to the region (metres); 0 inside or on the border.</summary>
    /// <param name="p">The point.</param>
    /// <returns>The distance.</returns>
    public double DistanceTo(Vector2D p)
    {
        if (Kind == FootprintKind.Stadium)
        {
            return Math.Max(0, PointSegmentDistance(p, SegmentStart, SegmentEnd) - Radius);
        }

        // One pass: the point is inside when it is on the inner side of every edge; otherwise the nearest edge point
        // is the answer. Squared distances until the end, so there is one square root per call.
        var inside = true;
        var best = double.PositiveInfinity;
        var last = _vertices.Length - 1;
        for (var i = 0; i <= last; i++)
        {
            var a = _vertices[i];
            var e = _edges[i];
            var wx = p.X - a.X;
            var wz = p.Z - a.Z;
            if ((e.X * wz) - (e.Z * wx) < 0)
            {
                inside = false;
            }

            var t = Math.Clamp(((wx * e.X) + (wz * e.Z)) * _inverseEdgeLengthSquared[i], 0, 1);
            var dx = wx - (e.X * t);
            var dz = wz - (e.Z * t);
            best = Math.Min(best, (dx * dx) + (dz * dz));
        }

        return inside ? 0 : Math.Sqrt(best);
    }

    /// <summary>The distance from the segment <paramref name="a"/> → <paramref name="b"/> to the region (metres); 0 when
    /// the segment touches or crosses it.</summary>
    /// <param name="a">Start of the segment.</param>
    /// <param name="b">End of the segment.</param>
    /// <returns>The distance.</returns>
    public double DistanceToSegment(Vector2D a, Vector2D b)
    {
        if (Kind == FootprintKind.Stadium)
        {
            return Math.Max(0, SegmentSegmentDistance(a, b, SegmentStart, SegmentEnd) - Radius);
        }

        if (DistanceTo(a) == 0 || DistanceTo(b) == 0)
        {
            return 0;
        }

        var best = double.PositiveInfinity;
        for (var i = 0; i < _vertices.Length; i++)
        {
            best = Math.Min(best, SegmentSegmentDistance(a, b, _vertices[i], _vertices[i + 1 == _vertices.Length ? 0 : i + 1]));
        }

        return best;
    }

    /// <summary>The distance from a point to a segment on the floor plane.</summary>
    /// <param name="p">The point.</param>
    /// <param name="a">Start of the segment.</param>
    /// <param name="b">End of the segment.</param>
    /// <returns>The distance (metres).</returns>
    public static double PointSegmentDistance(Vector2D p, Vector2D a, Vector2D b)
    {
        var d = b - a;
        var l = d.LengthSquared;
        var t = l <= 1e-30 ? 0 : Math.Clamp(Vector2D.Dot(p - a, d) / l, 0, 1);
        return Vector2D.Distance(p, Vector2D.Lerp(a, b, t));
    }

    /// <summary>The distance between two segments on the floor plane; 0 when they touch or cross.</summary>
    /// <param name="a">Start of the first segment.</param>
    /// <param name="b">End of the first segment.</param>
    /// <param name="c">Start of the second segment.</param>
    /// <param name="d">End of the second segment.</param>
    /// <returns>The distance (metres).</returns>
    public static double SegmentSegmentDistance(Vector2D a, Vector2D b, Vector2D c, Vector2D d)
    {
        if (SegmentsIntersect(a, b, c, d))
        {
            return 0;
        }

        return Math.Min(
            Math.Min(PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d)),
            Math.Min(PointSegmentDistance(c, a, b), PointSegmentDistance(d, a, b)));
    }

    private static bool SegmentsIntersect(Vector2D a, Vector2D b, Vector2D c, Vector2D d)
    {
        var d1 = Vector2D.Cross(b - a, c - a);
        var d2 = Vector2D.Cross(b - a, d - a);
        var d3 = Vector2D.Cross(d - c, a - c);
        var d4 = Vector2D.Cross(d - c, b - c);
        if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        {
            return true;
        }

        // Touching and collinear cases are caught by the point-to-segment distances being 0.
        return false;
    }

    private static Footprint OfBox(in ConvexShape shape, FloorBand band)
    {
        var box = new BoxFrame(shape);
        Span<Vector3D> corners = stackalloc Vector3D[8];
        box.Corners(corners);
        var points = new List<Vector2D>(24);
        foreach (var c in corners)
        {
            if (c.Y >= band.Bottom && c.Y <= band.Top)
            {
                points.Add(new Vector2D(c.X, c.Z));
            }
        }

        for (var e = 0; e < 12; e++)
        {
            var (ia, ib) = BoxFrame.Edge(e);
            AddCrossing(corners[ia], corners[ib], band.Bottom, points);
            AddCrossing(corners[ia], corners[ib], band.Top, points);
        }

        if (points.Count == 0)
        {
            // Only possible through rounding at the band's edges: fall back to the whole box, which contains the cut.
            foreach (var c in corners)
            {
                points.Add(new Vector2D(c.X, c.Z));
            }
        }

        return ConvexHull(points);
    }

    private static void AddCrossing(Vector3D a, Vector3D b, double height, List<Vector2D> points)
    {
        if ((a.Y < height && b.Y > height) || (a.Y > height && b.Y < height))
        {
            var t = (height - a.Y) / (b.Y - a.Y);
            points.Add(new Vector2D(a.X + ((b.X - a.X) * t), a.Z + ((b.Z - a.Z) * t)));
        }
    }

    private static Footprint? OfRounded(in ConvexShape shape, FloorBand band)
    {
        var r = shape.Radius;
        var p0 = shape.SegmentStart;
        var p1 = shape.SegmentEnd;

        // The part of the core segment within r of the band: only balls around it can reach into the band.
        double t0 = 0, t1 = 1;
        var dy = p1.Y - p0.Y;
        if (Math.Abs(dy) > 1e-15)
        {
            var ta = (band.Bottom - r - p0.Y) / dy;
            var tb = (band.Top + r - p0.Y) / dy;
            t0 = Math.Max(0, Math.Min(ta, tb));
            t1 = Math.Min(1, Math.Max(ta, tb));
            if (t0 > t1)
            {
                return null;
            }
        }

        var a = Vector3D.Lerp(p0, p1, t0);
        var b = Vector3D.Lerp(p0, p1, t1);
        var low = Math.Min(a.Y, b.Y);
        var high = Math.Max(a.Y, b.Y);
        var gap = high < band.Bottom ? band.Bottom - high : low > band.Top ? low - band.Top : 0;
        var radius = Math.Sqrt(Math.Max(0, (r * r) - (gap * gap)));
        if (radius <= ShapeQueries.ContactTolerance && gap > 0)
        {
            return null;
        }

        return Stadium(new Vector2D(a.X, a.Z), new Vector2D(b.X, b.Z), radius);
    }
}
