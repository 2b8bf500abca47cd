using System.Runtime.InteropServices;
using MMICSharp.Common.Numerics;

namespace MMIServices.CollisionDetection.Geometry;

/// <summary>The kinds of <see cref="ConvexShape"/>.</summary>
public enum ShapeKind
{
    /// <summary>A ball: all points within <see cref="ConvexShape.Radius"/> of <see cref="ConvexShape.Center"/>.</summary>
    Sphere = 0,

    /// <summary>All points within <see cref="ConvexShape.Radius"/> of the segment from
    /// <see cref="ConvexShape.SegmentStart"/> to <see cref="ConvexShape.SegmentEnd"/> (a cylinder with hemispherical caps).</summary>
    Capsule = 1,

    /// <summary>An oriented box: <see cref="ConvexShape.Center"/>, <see cref="ConvexShape.Rotation"/> and
    /// <see cref="ConvexShape.HalfExtents"/> along the rotated X, Y and Z axes.</summary>
    Box = 2,
}

/// <summary>
/// A solid convex primitive placed in the MMI world frame (Unity's: left-handed, Y up, metres): a sphere, a capsule or
/// an oriented box. Spheres and capsules are one family internally (a ball swept along a segment of length zero or
/// more), which is what makes every pair's distance and penetration exact (see <see cref="ShapeQueries"/>).
/// </summary>
/// <remarks>Shapes are immutable values; the factories refuse non-finite numbers and negative sizes, so no query on a
/// shape can produce NaN.</remarks>
[StructLayout(LayoutKind.Auto)]
public readonly record struct ConvexShape
{
    private ConvexShape(ShapeKind kind, Vector3D start, Vector3D end, double radius, QuaternionD rotation, Vector3D halfExtents)
    {
        Kind = kind;
        SegmentStart = start;
        SegmentEnd = end;
        Radius = radius;
        Rotation = rotation;
        HalfExtents = halfExtents;
    }

    /// <summary>What kind of primitive this is.</summary>
    public ShapeKind Kind { get; }

    /// <summary>The centre: the sphere's or box's centre, the midpoint of a capsule's segment (metres, world frame).</summary>
    public Vector3D Center => Kind == ShapeKind.Box ? SegmentStart : (SegmentStart + SegmentEnd) * 0.5;

    /// <summary>One end of the core segment of a capsule; for a sphere and a box, the centre.</summary>
    public Vector3D SegmentStart { get; }

    /// <summary>The other end of the core segment of a capsule; for a sphere and a box, the centre.</summary>
    public Vector3D SegmentEnd { get; }

    /// <summary>The radius of a sphere or capsule (metres); 0 for a box.</summary>
    public double Radius { get; }

    /// <summary>The orientation of a box (unit quaternion); identity for spheres and capsules.</summary>
    public QuaternionD Rotation { get; }

    /// <summary>Half the edge lengths of a box along its own X, Y, Z axes (metres); zero for spheres and capsules.</summary>
    public Vector3D HalfExtents { get; }

    /// <summary>Whether this is a sphere or capsule (a ball swept along a segment), as opposed to a box.</summary>
    public bool IsRounded => Kind != ShapeKind.Box;

    /// <summary>The world-axis-aligned bounding box.</summary>
    public Aabb Bounds
    {
        get
        {
            if (Kind != ShapeKind.Box)
            {
                var r = new Vector3D(Radius, Radius, Radius);
                var min = new Vector3D(Math.Min(SegmentStart.X, SegmentEnd.X), Math.Min(SegmentStart.Y, SegmentEnd.Y), Math.Min(SegmentStart.Z, SegmentEnd.Z));
                var max = new Vector3D(Math.Max(SegmentStart.X, SegmentEnd.X), Math.Max(SegmentStart.Y, SegmentEnd.Y), Math.Max(SegmentStart.Z, SegmentEnd.Z));
                return new Aabb(min - r, max + r);
            }

            var box = new BoxFrame(this);
            var reach = new Vector3D(
                (Math.Abs(box.AxisX.X) * box.Extents.X) + (Math.Abs(box.AxisY.X) * box.Extents.Y) + (Math.Abs(box.AxisZ.X) * box.Extents.Z),
                (Math.Abs(box.AxisX.Y) * box.Extents.X) + (Math.Abs(box.AxisY.Y) * box.Extents.Y) + (Math.Abs(box.AxisZ.Y) * box.Extents.Z),
                (Math.Abs(box.AxisX.Z) * box.Extents.X) + (Math.Abs(box.AxisY.Z) * box.Extents.Y) + (Math.Abs(box.AxisZ.Z) * box.Extents.Z));
            return new Aabb(SegmentStart - reach, SegmentStart + reach);
        }
    }

    /// <summary>A sphere.</summary>
    /// <param name="center">Centre (metres, world frame).</param>
    /// <param name="radius">Radius (metres, ≥ 0; 0 is a point).</param>
    /// <returns>The sphere.</returns>
    /// <exception cref="ArgumentException">A value is not finite or the radius is negative.</exception>
    public static ConvexShape Sphere(Vector3D center, double radius)
    {
        RequireFinite(center, nameof(center));
        RequireSize(radius, nameof(radius));
        return new ConvexShape(ShapeKind.Sphere, center, center, radius, QuaternionD.Identity, Vector3D.Zero);
    }

    /// <summary>A capsule: every point within <paramref name="radius"/> of the segment from <paramref name="start"/> to
    /// <paramref name="end"/>. Its total length is |end − start| + 2·radius.</summary>
    /// <param name="start">One end of the core segment (metres, world frame).</param>
    /// <param name="end">The other end; equal to <paramref name="start"/> gives a sphere-shaped capsule.</param>
    /// <param name="radius">Radius (metres, ≥ 0; 0 is a line segment).</param>
    /// <returns>The capsule.</returns>
    /// <exception cref="ArgumentException">A value is not finite or the radius is negative.</exception>
    public static ConvexShape Capsule(Vector3D start, Vector3D end, double radius)
    {
        RequireFinite(start, nameof(start));
        RequireFinite(end, nameof(end));
        RequireSize(radius, nameof(radius));
        return new ConvexShape(ShapeKind.Capsule, start, end, radius, QuaternionD.Identity, Vector3D.Zero);
    }

    /// <summary>An oriented box.</summary>
    /// <param name="center">Centre (metres, world frame).</param>
    /// <param name="rotation">Orientation; any non-zero norm (it is normalised).</param>
    /// <param name="halfExtents">Half the edge lengths along the box's own X, Y and Z axes (metres, each ≥ 0).</param>
    /// <returns>The box.</returns>
    /// <exception cref="ArgumentException">A value is not finite, an extent is negative or the rotation is zero.</exception>
    public static ConvexShape Box(Vector3D center, QuaternionD rotation, Vector3D halfExtents)
    {
        RequireFinite(center, nameof(center));
        RequireSize(halfExtents.X, nameof(halfExtents));
        RequireSize(halfExtents.Y, nameof(halfExtents));
        RequireSize(halfExtents.Z, nameof(halfExtents));
        var norm = Math.Sqrt(QuaternionD.Dot(rotation, rotation));
        if (!double.IsFinite(norm) || norm < 1e-9)
        {
            throw new ArgumentException($"The box rotation is not a rotation (its norm is {Invariant.Number(norm)}).", nameof(rotation));
        }

        return new ConvexShape(ShapeKind.Box, center, center, 0, rotation.Normalized(), halfExtents);
    }

    /// <summary>The same shape moved by <paramref name="offset"/>.</summary>
    /// <param name="offset">The translation (metres).</param>
    /// <returns>The moved shape.</returns>
    public ConvexShape Translated(Vector3D offset) =>
        new(Kind, SegmentStart + offset, SegmentEnd + offset, Radius, Rotation, HalfExtents);

    /// <summary>The shape in words and invariant numbers, e.g. "Sphere (0, 1, 0) r 0.5".</summary>
    /// <returns>The text.</returns>
    /// <remarks>Written out because the compiler's record text would print <see cref="Rotation"/> through
    /// <c>QuaternionD</c>'s own record text, which recurses through its <c>Conjugate</c> property without end.</remarks>
    public override string ToString() => Kind switch
    {
        ShapeKind.Sphere => $"Sphere {Invariant.Vector(Center)} r {Invariant.Number(Radius)}",
        ShapeKind.Capsule => $"Capsule {Invariant.Vector(SegmentStart)}–{Invariant.Vector(SegmentEnd)} r {Invariant.Number(Radius)}",
        _ => $"Box {Invariant.Vector(Center)} half {Invariant.Vector(HalfExtents)} rotation ({Invariant.Number(Rotation.X)}, {Invariant.Number(Rotation.Y)}, {Invariant.Number(Rotation.Z)}, {Invariant.Number(Rotation.W)})",
    };

    private static void RequireFinite(Vector3D v, string name)
    {
        if (!double.IsFinite(v.X) || !double.IsFinite(v.Y) || !double.IsFinite(v.Z))
        {
            throw new ArgumentException($"The point {Invariant.Vector(v)} is not finite.", name);
        }
    }

    private static void RequireSize(double value, string name)
    {
        if (!double.IsFinite(value) || value < 0)
        {
            throw new ArgumentException($"The size {Invariant.Number(value)} is not a non-negative number of metres.", name);
        }
    }
}
