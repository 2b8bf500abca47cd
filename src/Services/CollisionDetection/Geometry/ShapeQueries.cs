using MMICSharp.Common.Numerics;

namespace MMIServices.CollisionDetection.Geometry;

/// <summary>
/// Exact proximity queries between <see cref="ConvexShape"/>s: separation distance, penetration (minimal translation
/// of A), overlap, closest points. Every pair of sphere, capsule and box is exact up to rounding:
/// </summary>
/// <remarks>
/// <list type="bullet">
/// <item>Spheres and capsules are balls swept along segments, so a pair of them is the closest points of two segments
/// against the sum of the radii.</item>
/// <item>Sphere or capsule against a box: when the core segment misses the box, the closest points of segment and box
/// (the segment's ends against the box, the segment against the box's 12 edges); when it enters the box, the
/// separating-axis test on the box's 3 axes and the 3 cross products of the segment with them — the face normals of
/// the Minkowski difference, so the smallest overlap plus the radius is the exact depth.</item>
/// <item>Box against box: the separating-axis test on the 15 axes for overlap depth; the distance of separated boxes
/// from corners against boxes and the 144 edge pairs.</item>
/// </list>
/// Shapes whose overlap is at most <see cref="ContactTolerance"/> only touch: they do not collide and their
/// penetration is <see cref="Penetration.None"/>. All methods are pure and thread-safe.
/// </remarks>
public static class ShapeQueries
{
    /// <summary>Overlaps up to this depth (1 nm) count as touching, not colliding, so that shapes placed exactly
    /// against each other are not reported as colliding because of rounding.</summary>
    public const double ContactTolerance = 1e-9;

    // Core points closer than this give no usable direction between them.
    private const double DirectionEpsilon = 1e-12;

    /// <summary>The gap between two shapes (metres): 0 when they touch or overlap.</summary>
    /// <param name="a">First shape.</param>
    /// <param name="b">Second shape.</param>
    /// <returns>The Euclidean distance between the closest points of the two solids.</returns>
    public static double Distance(in ConvexShape a, in ConvexShape b) => Evaluate(a, b).Distance;

    /// <summary>The penetration of <paramref name="a"/> into <paramref name="b"/>: the minimal translation of A that
    /// separates them (see <see cref="Penetration"/> for the direction convention).</summary>
    /// <param name="a">The shape that would be moved.</param>
    /// <param name="b">The shape it is pushed out of.</param>
    /// <returns>The penetration; <see cref="Penetration.None"/> when the overlap is at most <see cref="ContactTolerance"/>.</returns>
    public static Penetration Penetrate(in ConvexShape a, in ConvexShape b)
    {
        var result = Evaluate(a, b);
        return result.Depth > ContactTolerance ? new Penetration(result.Depth, result.Direction) : Penetration.None;
    }

    /// <summary>Whether two shapes overlap by more than <see cref="ContactTolerance"/> (touching is no overlap).</summary>
    /// <param name="a">First shape.</param>
    /// <param name="b">Second shape.</param>
    /// <returns>True when they collide.</returns>
    public static bool Overlaps(in ConvexShape a, in ConvexShape b) =>
        a.Bounds.Overlaps(b.Bounds) && Evaluate(a, b).Depth > ContactTolerance;

    /// <summary>The point of <paramref name="shape"/> nearest to <paramref name="point"/>.</summary>
    /// <param name="shape">The shape.</param>
    /// <param name="point">A point (metres, world frame).</param>
    /// <returns>The nearest point of the solid; <paramref name="point"/> itself when it is inside.</returns>
    public static Vector3D ClosestPoint(in ConvexShape shape, Vector3D point)
    {
        if (shape.Kind == ShapeKind.Box)
        {
            return new BoxFrame(shape).ClosestPoint(point, out _);
        }

        var t = SegmentMath.ClosestParameter(point, shape.SegmentStart, shape.SegmentEnd);
        var core = Vector3D.Lerp(shape.SegmentStart, shape.SegmentEnd, t);
        var d = (point - core).Length;
        return d <= shape.Radius ? point : core + ((point - core) * (shape.Radius / d));
    }

    /// <summary>The distance from a point to a shape (metres); 0 inside.</summary>
    /// <param name="shape">The shape.</param>
    /// <param name="point">A point (metres, world frame).</param>
    /// <returns>The distance.</returns>
    public static double DistanceToPoint(in ConvexShape shape, Vector3D point)
    {
        if (shape.Kind == ShapeKind.Box)
        {
            new BoxFrame(shape).ClosestPoint(point, out var distance);
            return distance;
        }

        var t = SegmentMath.ClosestParameter(point, shape.SegmentStart, shape.SegmentEnd);
        return Math.Max(0, (point - Vector3D.Lerp(shape.SegmentStart, shape.SegmentEnd, t)).Length - shape.Radius);
    }

    /// <summary>How close the segment from <paramref name="start"/> to <paramref name="end"/> comes to a shape.</summary>
    /// <param name="shape">The shape.</param>
    /// <param name="start">Start of the segment (metres, world frame).</param>
    /// <param name="end">End of the segment.</param>
    /// <returns>The gap, where on the segment it is smallest and the shape's nearest point.</returns>
    public static SegmentProximity ProximityToSegment(in ConvexShape shape, Vector3D start, Vector3D end)
    {
        if (shape.Kind != ShapeKind.Box)
        {
            var squared = SegmentMath.ClosestPoints(start, end, shape.SegmentStart, shape.SegmentEnd, out var s, out _, out var onSegment, out var core);
            var dc = Math.Sqrt(squared);
            if (dc > shape.Radius)
            {
                return new SegmentProximity(dc - shape.Radius, s, core + ((onSegment - core) * (shape.Radius / dc)));
            }

            // The nearest segment point is inside; report where the segment first enters the rounded shape.
            var entry = FirstInside(shape, start, end, s);
            return new SegmentProximity(0, entry, Vector3D.Lerp(start, end, entry));
        }

        var box = new BoxFrame(shape);
        if (box.ClipSegment(start, end, out var t0, out _))
        {
            return new SegmentProximity(0, t0, Vector3D.Lerp(start, end, t0));
        }

        var distance = SegmentBoxClosest(start, end, box, out var x, out var y);
        return new SegmentProximity(distance, SegmentMath.ClosestParameter(x, start, end), y);
    }

    /// <summary>Distance, depth and direction of one pair, with the pair put into a canonical order.</summary>
    internal static (double Distance, double Depth, Vector3D Direction) Evaluate(in ConvexShape a, in ConvexShape b)
    {
        if (a.IsRounded && b.IsRounded)
        {
            return RoundedRounded(a, b);
        }

        if (a.IsRounded)
        {
            return RoundedBox(a, b);
        }

        if (b.IsRounded)
        {
            var swapped = RoundedBox(b, a);
            return (swapped.Distance, swapped.Depth, -swapped.Direction);
        }

        return BoxBox(a, b);
    }

    private static (double Distance, double Depth, Vector3D Direction) RoundedRounded(in ConvexShape a, in ConvexShape b)
    {
        var squared = SegmentMath.ClosestPoints(a.SegmentStart, a.SegmentEnd, b.SegmentStart, b.SegmentEnd, out _, out _, out var ca, out var cb);
        var dc = Math.Sqrt(squared);
        var sum = a.Radius + b.Radius;
        if (dc >= sum)
        {
            return (dc - sum, 0, Vector3D.Zero);
        }

        var direction = dc > DirectionEpsilon ? (ca - cb) / dc : CrossingCoresDirection(a, b);
        return (0, sum - dc, direction);
    }

    // The cores touch or cross: their Minkowski difference is flat (a parallelogram, a segment or a point), so the way
    // out is perpendicular to it and the depth is just the sum of the radii.
    private static Vector3D CrossingCoresDirection(in ConvexShape a, in ConvexShape b)
    {
        var da = a.SegmentEnd - a.SegmentStart;
        var db = b.SegmentEnd - b.SegmentStart;
        var preferred = a.Center - b.Center;
        var hasA = da.LengthSquared > 1e-30;
        var hasB = db.LengthSquared > 1e-30;
        if (hasA && hasB)
        {
            var n = Vector3D.Cross(da, db);
            if (n.LengthSquared > 1e-12 * da.LengthSquared * db.LengthSquared)
            {
                n = n.Normalized();
                var side = Vector3D.Dot(n, preferred);
                return side < 0 || (side == 0 && n.Y < 0) ? -n : n;
            }
        }

        if (hasA || hasB)
        {
            return SegmentMath.Perpendicular(hasA ? da : db, preferred);
        }

        return preferred.LengthSquared > 1e-30 ? preferred.Normalized() : Vector3D.UnitY;
    }

    private static (double Distance, double Depth, Vector3D Direction) RoundedBox(in ConvexShape rounded, in ConvexShape boxShape)
    {
        var box = new BoxFrame(boxShape);
        var p0 = rounded.SegmentStart;
        var p1 = rounded.SegmentEnd;
        if (!box.ClipSegment(p0, p1, out _, out _))
        {
            var dc = SegmentBoxClosest(p0, p1, box, out var onSegment, out var onBox);
            if (dc >= rounded.Radius)
            {
                return (dc - rounded.Radius, 0, Vector3D.Zero);
            }

            if (dc > DirectionEpsilon)
            {
                return (0, rounded.Radius - dc, (onSegment - onBox) / dc);
            }
        }

        var (coreDepth, direction) = SegmentBoxSeparation(p0, p1, box);
        return (0, coreDepth + rounded.Radius, direction);
    }

    /// <summary>The smallest push of the segment out of the box over the face normals of their Minkowski difference.</summary>
    private static (double Depth, Vector3D Direction) SegmentBoxSeparation(Vector3D p0, Vector3D p1, in BoxFrame box)
    {
        var d = p1 - p0;
        var best = double.PositiveInfinity;
        var bestDirection = Vector3D.UnitY;
        Span<Vector3D> axes = stackalloc Vector3D[6];
        var count = 0;
        for (var k = 0; k < 3; k++)
        {
            axes[count++] = box.Axis(k);
        }

        if (d.LengthSquared > 1e-30)
        {
            for (var k = 0; k < 3; k++)
            {
                var n = Vector3D.Cross(d, box.Axis(k));
                if (n.LengthSquared > 1e-12 * d.LengthSquared)
                {
                    axes[count++] = n.Normalized();
                }
            }
        }

        var preferred = ((p0 + p1) * 0.5) - box.Center;
        for (var i = 0; i < count; i++)
        {
            var n = axes[i];
            var s0 = Vector3D.Dot(n, p0);
            var s1 = Vector3D.Dot(n, p1);
            var c = Vector3D.Dot(n, box.Center);
            var h = box.Reach(n);
            var pushPositive = c + h - Math.Min(s0, s1);
            var pushNegative = Math.Max(s0, s1) - (c - h);
            var positive = pushPositive < pushNegative || (pushPositive == pushNegative && Vector3D.Dot(n, preferred) >= 0);
            var push = positive ? pushPositive : pushNegative;
            if (push < best)
            {
                best = push;
                bestDirection = positive ? n : -n;
            }
        }

        return (Math.Max(0, best), bestDirection);
    }

    /// <summary>The distance between a segment and a box it does not enter, with the closest points.</summary>
    private static double SegmentBoxClosest(Vector3D p0, Vector3D p1, in BoxFrame box, out Vector3D onSegment, out Vector3D onBox)
    {
        onSegment = p0;
        onBox = box.ClosestPoint(p0, out var best);
        if ((p1 - p0).LengthSquared <= 1e-30)
        {
            return best;
        }

        var y1 = box.ClosestPoint(p1, out var d1);
        if (d1 < best)
        {
            best = d1;
            onSegment = p1;
            onBox = y1;
        }

        Span<Vector3D> corners = stackalloc Vector3D[8];
        box.Corners(corners);
        var bestSquared = best * best;
        for (var e = 0; e < 12; e++)
        {
            var (ia, ib) = BoxFrame.Edge(e);
            var squared = SegmentMath.ClosestPoints(p0, p1, corners[ia], corners[ib], out _, out _, out var x, out var y);
            if (squared < bestSquared)
            {
                bestSquared = squared;
                onSegment = x;
                onBox = y;
            }
        }

        return Math.Sqrt(bestSquared);
    }

    private static (double Distance, double Depth, Vector3D Direction) BoxBox(in ConvexShape aShape, in ConvexShape bShape)
    {
        var a = new BoxFrame(aShape);
        var b = new BoxFrame(bShape);
        Span<Vector3D> axes = stackalloc Vector3D[15];
        var count = 0;
        for (var i = 0; i < 3; i++)
        {
            axes[count++] = a.Axis(i);
        }

        for (var i = 0; i < 3; i++)
        {
            axes[count++] = b.Axis(i);
        }

        for (var i = 0; i < 3; i++)
        {
            for (var j = 0; j < 3; j++)
            {
                // Parallel edge pairs give no axis of their own; the face normals already cover that case.
                var n = Vector3D.Cross(a.Axis(i), b.Axis(j));
                if (n.LengthSquared > 1e-12)
                {
                    axes[count++] = n.Normalized();
                }
            }
        }

        var preferred = a.Center - b.Center;
        var best = double.PositiveInfinity;
        var bestDirection = Vector3D.UnitY;
        for (var i = 0; i < count; i++)
        {
            var n = axes[i];
            var ca = Vector3D.Dot(n, a.Center);
            var ra = a.Reach(n);
            var cb = Vector3D.Dot(n, b.Center);
            var rb = b.Reach(n);
            var pushPositive = cb + rb - (ca - ra);
            var pushNegative = ca + ra - (cb - rb);
            if (pushPositive < 0 || pushNegative < 0)
            {
                return (BoxBoxDistance(a, b), 0, Vector3D.Zero);
            }

            var positive = pushPositive < pushNegative || (pushPositive == pushNegative && Vector3D.Dot(n, preferred) >= 0);
            var push = positive ? pushPositive : pushNegative;
            if (push < best)
            {
                best = push;
                bestDirection = positive ? n : -n;
            }
        }

        return (0, best, bestDirection);
    }

    /// <summary>The distance between two separated boxes: the closest pair of convex polytopes is always a corner
    /// against the other solid or an edge against an edge.</summary>
    private static double BoxBoxDistance(in BoxFrame a, in BoxFrame b)
    {
        Span<Vector3D> ca = stackalloc Vector3D[8];
        Span<Vector3D> cb = stackalloc Vector3D[8];
        a.Corners(ca);
        b.Corners(cb);
        var best = double.PositiveInfinity;
        for (var i = 0; i < 8; i++)
        {
            b.ClosestPoint(ca[i], out var d);
            best = Math.Min(best, d);
            a.ClosestPoint(cb[i], out d);
            best = Math.Min(best, d);
        }

        var bestSquared = best * best;
        for (var i = 0; i < 12; i++)
        {
            var (a0, a1) = BoxFrame.Edge(i);
            for (var j = 0; j < 12; j++)
            {
                var (b0, b1) = BoxFrame.Edge(j);
                var squared = SegmentMath.ClosestPoints(ca[a0], ca[a1], cb[b0], cb[b1], out _, out _, out _, out _);
                bestSquared = Math.Min(bestSquared, squared);
            }
        }

        return Math.Sqrt(bestSquared);
    }

    // The segment's nearest point to the rounded shape's core is inside the shape; the distance to the core along the
    // segment is convex, so the first parameter inside is found by bisection on [0, s].
    private static double FirstInside(in ConvexShape shape, Vector3D start, Vector3D end, double inside)
    {
        if (DistanceToPoint(shape, start) <= 0)
        {
            return 0;
        }

        double lo = 0, hi = inside;
        for (var i = 0; i < 60; i++)
        {
            var mid = (lo + hi) * 0.5;
            if (DistanceToPoint(shape, Vector3D.Lerp(start, end, mid)) <= 0)
            {
                hi = mid;
            }
            else
            {
                lo = mid;
            }
        }

        return hi;
    }
}
