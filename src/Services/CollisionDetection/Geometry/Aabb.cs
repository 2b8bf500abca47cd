using System.Runtime.InteropServices;
using MMICSharp.Common.Numerics;

namespace MMIServices.CollisionDetection.Geometry;

/// <summary>An axis-aligned box in the MMI world frame (metres), used as a cheap first test before exact queries.</summary>
/// <param name="Min">The corner with the smallest coordinates.</param>
/// <param name="Max">The corner with the largest coordinates; no component is below <paramref name="Min"/>'s.</param>
[StructLayout(LayoutKind.Auto)]
public readonly record struct Aabb(Vector3D Min, Vector3D Max)
{
    /// <summary>The centre of the box.</summary>
    public Vector3D Center => (Min + Max) * 0.5;

    /// <summary>The edge lengths of the box (metres).</summary>
    public Vector3D Size => Max - Min;

    /// <summary>Whether two boxes share at least one point (touching counts).</summary>
    /// <param name="other">The other box.</param>
    /// <returns>True when the closed boxes intersect.</returns>
    public bool Overlaps(in Aabb other) =>
        Min.X <= other.Max.X && other.Min.X <= Max.X &&
        Min.Y <= other.Max.Y && other.Min.Y <= Max.Y &&
        Min.Z <= other.Max.Z && other.Min.Z <= Max.Z;

    /// <summary>The box moved by <paramref name="offset"/>.</summary>
    /// <param name="offset">The translation (metres).</param>
    /// <returns>The moved box.</returns>
    public Aabb Translated(Vector3D offset) => new(Min + offset, Max + offset);

    /// <summary>The box grown by <paramref name="margin"/> on every side.</summary>
    /// <param name="margin">The margin (metres); negative values shrink the box.</param>
    /// <returns>The grown box.</returns>
    public Aabb Inflated(double margin)
    {
        var m = new Vector3D(margin, margin, margin);
        return new Aabb(Min - m, Max + m);
    }

    /// <summary>The smallest box containing both boxes.</summary>
    /// <param name="a">First box.</param>
    /// <param name="b">Second box.</param>
    /// <returns>The union's bounding box.</returns>
    public static Aabb Union(in Aabb a, in Aabb b) => new(
        new Vector3D(Math.Min(a.Min.X, b.Min.X), Math.Min(a.Min.Y, b.Min.Y), Math.Min(a.Min.Z, b.Min.Z)),
        new Vector3D(Math.Max(a.Max.X, b.Max.X), Math.Max(a.Max.Y, b.Max.Y), Math.Max(a.Max.Z, b.Max.Z)));
}
