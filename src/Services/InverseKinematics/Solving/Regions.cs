using MMICSharp.Common.Numerics;

namespace MMIServices.InverseKinematics.Solving;

/// <summary>Closest points of translation regions and closest rotations of Euler-angle regions, in a goal's frame.</summary>
internal static class Regions
{
    /// <summary>The point of the goal's position region closest to <paramref name="world"/> (world coordinates).</summary>
    public static Vector3D ClosestPosition(IKGoal goal, Vector3D world)
    {
        var region = goal.TranslationRegion;
        if (region == null)
        {
            return goal.FramePosition;
        }

        var local = goal.FrameRotation.Conjugate * (world - goal.FramePosition);
        var closest = region.Shape == IKRegionShape.Box ? ClosestInBox(region, local) : ClosestInEllipsoid(region, local);
        return goal.FramePosition + (goal.FrameRotation * closest);
    }

    /// <summary>Distance of <paramref name="world"/> from the goal's position target or region (metres).</summary>
    public static double PositionError(IKGoal goal, Vector3D world) => Vector3D.Distance(world, ClosestPosition(goal, world));

    /// <summary>The rotation of the goal's rotation region closest (per Euler angle) to <paramref name="world"/>.</summary>
    public static QuaternionD ClosestRotation(IKGoal goal, QuaternionD world)
    {
        var region = goal.RotationRegion;
        if (region == null)
        {
            return goal.FrameRotation;
        }

        var relative = goal.FrameRotation.Conjugate * world;
        var (x, y, z) = ToEuler(relative);
        x = ClampAngle(x, region.MinX, region.MaxX);
        y = ClampAngle(y, region.MinY, region.MaxY);
        z = ClampAngle(z, region.MinZ, region.MaxZ);
        return goal.FrameRotation * FromEuler(x, y, z);
    }

    /// <summary>Angle between <paramref name="world"/> and the goal's rotation target or region (radians).</summary>
    public static double RotationError(IKGoal goal, QuaternionD world) => RotationMath.Angle(world, ClosestRotation(goal, world));

    /// <summary>Unity Euler angles in degrees, each in (−180, 180]: <c>q = qY·qX·qZ</c>.</summary>
    public static (double X, double Y, double Z) ToEuler(QuaternionD q)
    {
        q = q.Normalized();
        double x = q.X, y = q.Y, z = q.Z, w = q.W;
        var m12 = 2 * ((y * z) - (w * x));
        var m02 = 2 * ((x * z) + (w * y));
        var m22 = 1 - (2 * ((x * x) + (y * y)));
        var cosPitch = Math.Sqrt((m02 * m02) + (m22 * m22));
        var pitch = Math.Atan2(-m12, cosPitch);
        double yaw, roll;
        if (cosPitch < 1e-9)
        {
            roll = 0;
            yaw = Math.Atan2(-2 * ((x * z) - (w * y)), 1 - (2 * ((y * y) + (z * z))));
        }
        else
        {
            yaw = Math.Atan2(m02, m22);
            roll = Math.Atan2(2 * ((x * y) + (w * z)), 1 - (2 * ((x * x) + (z * z))));
        }

        return (Degrees(pitch), Degrees(yaw), Degrees(roll));
    }

    /// <summary>The rotation of Unity Euler angles in degrees: <c>qY·qX·qZ</c>.</summary>
    public static QuaternionD FromEuler(double x, double y, double z) =>
        QuaternionD.FromCoordinateAxisDegrees(1, y) * QuaternionD.FromCoordinateAxisDegrees(0, x) * QuaternionD.FromCoordinateAxisDegrees(2, z);

    private static double Degrees(double radians) => radians * 180 / Math.PI;

    /// <summary>An angle (degrees) moved into [min, max] along the shorter way round; a range of 360° or more is free.</summary>
    private static double ClampAngle(double angle, double min, double max)
    {
        if (max - min >= 360)
        {
            return angle;
        }

        // The range may be given anywhere on the circle (e.g. [170, 190]); test the angle's equivalents.
        for (var k = -2; k <= 2; k++)
        {
            var candidate = angle + (360 * k);
            if (candidate >= min && candidate <= max)
            {
                return candidate;
            }
        }

        var toMin = Math.Abs(RotationMath.WrapPi(RotationMath.Rad(angle - min)));
        var toMax = Math.Abs(RotationMath.WrapPi(RotationMath.Rad(angle - max)));
        return toMin <= toMax ? min : max;
    }

    private static Vector3D ClosestInBox(IKTranslationRegion r, Vector3D p) =>
        new(Math.Clamp(p.X, r.MinX, r.MaxX), Math.Clamp(p.Y, r.MinY, r.MaxY), Math.Clamp(p.Z, r.MinZ, r.MaxZ));

    /// <summary>The closest point of an axis-aligned ellipsoid inscribed in the box (exact, by bisection on the
    /// Lagrange multiplier; Eberly, "Distance from a point to an ellipse, an ellipsoid, or a hyperellipsoid").
    /// Infinite semi-axes leave their coordinate free, zero ones pin it to the centre.</summary>
    private static Vector3D ClosestInEllipsoid(IKTranslationRegion r, Vector3D p)
    {
        Span<double> centre = [Centre(r.MinX, r.MaxX), Centre(r.MinY, r.MaxY), Centre(r.MinZ, r.MaxZ)];
        Span<double> semi = [(r.MaxX - r.MinX) / 2, (r.MaxY - r.MinY) / 2, (r.MaxZ - r.MinZ) / 2];
        Span<double> y = [p.X - centre[0], p.Y - centre[1], p.Z - centre[2]];
        Span<double> result = [0, 0, 0];

        var inside = 0.0;
        var finiteAxes = 0;
        var minSemi = double.PositiveInfinity;
        for (var i = 0; i < 3; i++)
        {
            if (double.IsPositiveInfinity(semi[i]))
            {
                result[i] = y[i];
            }
            else if (semi[i] > 0)
            {
                inside += y[i] * y[i] / (semi[i] * semi[i]);
                finiteAxes++;
                minSemi = Math.Min(minSemi, semi[i]);
            }
            else
            {
                // A flat axis: the region has no extent there.
                inside += y[i] == 0 ? 0 : double.PositiveInfinity;
            }
        }

        if (inside <= 1)
        {
            return p;
        }

        if (finiteAxes > 0)
        {
            // Solve Σ (eᵢyᵢ / (t + eᵢ²))² = 1 for t ≥ 0 (the point is outside); the root lies below t1.
            var sum = 0.0;
            for (var i = 0; i < 3; i++)
            {
                if (semi[i] > 0 && double.IsFinite(semi[i]))
                {
                    sum += semi[i] * semi[i] * y[i] * y[i];
                }
            }

            double lo = 0, hi = Math.Max(0, Math.Sqrt(sum) - (minSemi * minSemi)) + 1e-12;
            for (var iteration = 0; iteration < 200 && hi - lo > 1e-15 * Math.Max(1, hi); iteration++)
            {
                var t = (lo + hi) / 2;
                var f = -1.0;
                for (var i = 0; i < 3; i++)
                {
                    if (semi[i] > 0 && double.IsFinite(semi[i]))
                    {
                        var q = semi[i] * y[i] / (t + (semi[i] * semi[i]));
                        f += q * q;
                    }
                }

                if (f > 0)
                {
                    lo = t;
                }
                else
                {
                    hi = t;
                }
            }

            var root = (lo + hi) / 2;
            for (var i = 0; i < 3; i++)
            {
                if (semi[i] > 0 && double.IsFinite(semi[i]))
                {
                    result[i] = semi[i] * semi[i] * y[i] / (root + (semi[i] * semi[i]));
                }
            }
        }

        return new Vector3D(result[0] + centre[0], result[1] + centre[1], result[2] + centre[2]);
    }

    private static double Centre(double min, double max)
    {
        // An axis infinite on both sides has no centre; it is free anyway (its semi-axis is infinite).
        if (double.IsInfinity(min) || double.IsInfinity(max))
        {
            return double.IsInfinity(min) && double.IsInfinity(max) ? 0 : (double.IsInfinity(min) ? max : min);
        }

        return (min + max) / 2;
    }
}
