using MMICSharp.Common.Numerics;

namespace MMIServices.CollisionDetection.Geometry;

/// <summary>Closest points between points and segments, the core of every rounded-shape query.</summary>
internal static class SegmentMath
{
    // Squared lengths below this count as a point: a segment of 1e-15 m has no usable direction.
    private const double PointLengthSquared = 1e-30;

    /// <summary>The parameter t ∈ [0, 1] of the point of segment a→b nearest to <paramref name="p"/>.</summary>
    public static double ClosestParameter(Vector3D p, Vector3D a, Vector3D b)
    {
        var d = b - a;
        var l = d.LengthSquared;
        return l <= PointLengthSquared ? 0 : Math.Clamp(Vector3D.Dot(p - a, d) / l, 0, 1);
    }

    /// <summary>The closest points of segments p1→q1 and p2→q2: parameters <paramref name="s"/>, <paramref name="t"/>
    /// (each in [0, 1]) and the points; returns the squared distance between them. Parallel segments get one of
    /// their (equally close) pairs.</summary>
    public static double ClosestPoints(Vector3D p1, Vector3D q1, Vector3D p2, Vector3D q2, out double s, out double t, out Vector3D c1, out Vector3D c2)
    {
        var d1 = q1 - p1;
        var d2 = q2 - p2;
        var r = p1 - p2;
        var a = d1.LengthSquared;
        var e = d2.LengthSquared;
        var f = Vector3D.Dot(d2, r);
        if (a <= PointLengthSquared && e <= PointLengthSquared)
        {
            s = 0;
            t = 0;
        }
        else if (a <= PointLengthSquared)
        {
            s = 0;
            t = Math.Clamp(f / e, 0, 1);
        }
        else
        {
            var c = Vector3D.Dot(d1, r);
            if (e <= PointLengthSquared)
            {
                t = 0;
                s = Math.Clamp(-c / a, 0, 1);
            }
            else
            {
                var b = Vector3D.Dot(d1, d2);
                var denominator = (a * e) - (b * b);

                // Nearly parallel segments: any s works for the infinite lines, so start from s = 0 and let the
                // clamping below find the closest pair of the finite segments.
                s = denominator > 1e-12 * a * e ? Math.Clamp(((b * f) - (c * e)) / denominator, 0, 1) : 0;
                t = ((b * s) + f) / e;
                if (t < 0)
                {
                    t = 0;
                    s = Math.Clamp(-c / a, 0, 1);
                }
                else if (t > 1)
                {
                    t = 1;
                    s = Math.Clamp((b - c) / a, 0, 1);
                }
            }
        }

        c1 = p1 + (d1 * s);
        c2 = p2 + (d2 * t);
        return (c1 - c2).LengthSquared;
    }

    /// <summary>A unit vector perpendicular to <paramref name="axis"/>, as close as possible to
    /// <paramref name="preferred"/> (then to world up, then to world X).</summary>
    public static Vector3D Perpendicular(Vector3D axis, Vector3D preferred)
    {
        var n = axis.Normalized();
        foreach (var candidate in new[] { preferred, Vector3D.UnitY, Vector3D.UnitX, Vector3D.UnitZ })
        {
            var p = candidate - (n * Vector3D.Dot(candidate, n));
            if (p.LengthSquared > 1e-12 * Math.Max(1, candidate.LengthSquared))
            {
                return p.Normalized();
            }
        }

        return Vector3D.UnitY;
    }
}
