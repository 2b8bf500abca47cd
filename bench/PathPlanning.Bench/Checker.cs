using MMICSharp.Common.Numerics;

namespace PathPlanning.Bench;

/// <summary>
/// Collision check of a standing person against the generated shapes, written from the raw numbers and independent of
/// the library: the person is a vertical cylinder of radius r over heights [bottom, top] at a floor point, and touches a
/// shape when some point of the shape is inside the cylinder.
/// </summary>
internal static class Checker
{
    /// <summary>How far (metres) the person at (x, z) stays from the obstacle: negative when overlapping; +∞ when the
    /// obstacle is entirely outside the height band.</summary>
    public static double Clearance(Obstacle o, double x, double z, double radius, double bottom, double top) => o.Kind switch
    {
        "box" => BoxClearance(o, x, z, radius, bottom, top),
        _ => RoundedClearance(o, x, z, radius, bottom, top),
    };

    private static double BoxClearance(Obstacle o, double x, double z, double radius, double bottom, double top)
    {
        // Upright box: its footprint in the band is its turned rectangle, whenever its height range reaches into the band.
        if (o.Center.Y + o.Half.Y <= bottom || o.Center.Y - o.Half.Y >= top)
        {
            return double.PositiveInfinity;
        }

        var q = QuaternionD.FromCoordinateAxisDegrees(1, o.Yaw);
        var local = q.Conjugate * new Vector3D(x - o.Center.X, 0, z - o.Center.Z);
        var dx = Math.Max(0, Math.Abs(local.X) - o.Half.X);
        var dz = Math.Max(0, Math.Abs(local.Z) - o.Half.Z);
        return Math.Sqrt((dx * dx) + (dz * dz)) - radius;
    }

    // Ball swept along a segment: overlap when the segment comes within the ball's radius of the cylinder. The distance
    // from a point of the segment to the (convex) cylinder is convex along the segment, so golden-section search finds
    // its minimum.
    private static double RoundedClearance(Obstacle o, double x, double z, double radius, double bottom, double top)
    {
        if (Math.Max(o.A.Y, o.B.Y) + o.Radius <= bottom || Math.Min(o.A.Y, o.B.Y) - o.Radius >= top)
        {
            return double.PositiveInfinity;
        }

        double ToCylinder(double t)
        {
            var p = Vector3D.Lerp(o.A, o.B, t);
            var h = Math.Max(0, Math.Sqrt(((p.X - x) * (p.X - x)) + ((p.Z - z) * (p.Z - z))) - radius);
            var v = Math.Max(0, Math.Max(bottom - p.Y, p.Y - top));
            return Math.Sqrt((h * h) + (v * v));
        }

        double lo = 0, hi = 1;
        var golden = (Math.Sqrt(5) - 1) / 2;
        var m1 = hi - (golden * (hi - lo));
        var m2 = lo + (golden * (hi - lo));
        double f1 = ToCylinder(m1), f2 = ToCylinder(m2);
        for (var i = 0; i < 80; i++)
        {
            if (f1 < f2)
            {
                hi = m2;
                m2 = m1;
                f2 = f1;
                m1 = hi - (golden * (hi - lo));
                f1 = ToCylinder(m1);
            }
            else
            {
                lo = m1;
                m1 = m2;
                f1 = f2;
                m2 = lo + (golden * (hi - lo));
                f2 = ToCylinder(m2);
            }
        }

        var best = Math.Min(Math.Min(f1, f2), Math.Min(ToCylinder(0), ToCylinder(1)));
        return best - o.Radius;
    }
}
