using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Geometry;

namespace CollisionDetection.Tests;

/// <summary>Support functions h(u) = max over the solid of u·x, an independent description of each shape that the
/// tests check distances and penetrations against (for convex A and B, the overlap along u is h_A(u) + h_B(−u), and
/// the penetration depth is its minimum over all directions).</summary>
internal static class Support
{
    public static double Of(in ConvexShape s, Vector3D u)
    {
        switch (s.Kind)
        {
            case ShapeKind.Box:
                var x = s.Rotation * Vector3D.UnitX;
                var y = s.Rotation * Vector3D.UnitY;
                var z = s.Rotation * Vector3D.UnitZ;
                return Vector3D.Dot(s.Center, u)
                    + (s.HalfExtents.X * Math.Abs(Vector3D.Dot(x, u)))
                    + (s.HalfExtents.Y * Math.Abs(Vector3D.Dot(y, u)))
                    + (s.HalfExtents.Z * Math.Abs(Vector3D.Dot(z, u)));
            default:
                return Math.Max(Vector3D.Dot(s.SegmentStart, u), Vector3D.Dot(s.SegmentEnd, u)) + s.Radius;
        }
    }

    /// <summary>The overlap of the projections onto u (negative: a gap).</summary>
    public static double Overlap(in ConvexShape a, in ConvexShape b, Vector3D u) => Of(a, u) + Of(b, -u);

    public static IEnumerable<Vector3D> Directions(int count, int seed)
    {
        var random = new Random(seed);
        for (var i = 0; i < count; i++)
        {
            Vector3D v;
            do
            {
                v = new Vector3D((random.NextDouble() * 2) - 1, (random.NextDouble() * 2) - 1, (random.NextDouble() * 2) - 1);
            }
            while (v.LengthSquared > 1 || v.LengthSquared < 1e-6);

            yield return v.Normalized();
        }

        yield return Vector3D.UnitX;
        yield return -Vector3D.UnitX;
        yield return Vector3D.UnitY;
        yield return -Vector3D.UnitY;
        yield return Vector3D.UnitZ;
        yield return -Vector3D.UnitZ;
    }

    public static ConvexShape RandomShape(Random random)
    {
        Vector3D P(double spread) => new((random.NextDouble() - 0.5) * spread, (random.NextDouble() - 0.5) * spread, (random.NextDouble() - 0.5) * spread);
        switch (random.Next(3))
        {
            case 0:
                return ConvexShape.Sphere(P(1.5), 0.05 + (random.NextDouble() * 0.5));
            case 1:
                var c = P(1.5);
                var half = P(1.2);
                return ConvexShape.Capsule(c - half, c + half, 0.02 + (random.NextDouble() * 0.4));
            default:
                var q = new QuaternionD((random.NextDouble() * 2) - 1, (random.NextDouble() * 2) - 1, (random.NextDouble() * 2) - 1, (random.NextDouble() * 2) - 1);
                return ConvexShape.Box(P(1.5), q, new Vector3D(0.05 + random.NextDouble() * 0.6, 0.05 + random.NextDouble() * 0.6, 0.05 + random.NextDouble() * 0.6));
        }
    }
}
