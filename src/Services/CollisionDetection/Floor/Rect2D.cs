using System.Runtime.InteropServices;

namespace MMIServices.CollisionDetection.Floor;

/// <summary>An axis-aligned rectangle on the floor plane (world X and Z, metres), closed on all sides.</summary>
/// <param name="MinX">Smallest X.</param>
/// <param name="MinZ">Smallest Z.</param>
/// <param name="MaxX">Largest X.</param>
/// <param name="MaxZ">Largest Z.</param>
[StructLayout(LayoutKind.Auto)]
public readonly record struct Rect2D(double MinX, double MinZ, double MaxX, double MaxZ)
{
    /// <summary>The empty rectangle: the union with anything is that thing.</summary>
    public static readonly Rect2D Empty = new(double.PositiveInfinity, double.PositiveInfinity, double.NegativeInfinity, double.NegativeInfinity);

    /// <summary>Whether the rectangle contains no point.</summary>
    public bool IsEmpty => !(MinX <= MaxX && MinZ <= MaxZ);

    /// <summary>Extent along X (metres); 0 when empty.</summary>
    public double Width => IsEmpty ? 0 : MaxX - MinX;

    /// <summary>Extent along Z (metres); 0 when empty.</summary>
    public double Depth => IsEmpty ? 0 : MaxZ - MinZ;

    /// <summary>The rectangle of two corner points.</summary>
    /// <param name="a">One point.</param>
    /// <param name="b">Another point.</param>
    /// <returns>The smallest rectangle containing both.</returns>
    public static Rect2D Around(Vector2D a, Vector2D b) => new(Math.Min(a.X, b.X), Math.Min(a.Z, b.Z), Math.Max(a.X, b.X), Math.Max(a.Z, b.Z));

    /// <summary>Whether the point lies in the closed rectangle.</summary>
    /// <param name="p">The point.</param>
    /// <returns>True when inside or on the border.</returns>
    public bool Contains(Vector2D p) => p.X >= MinX && p.X <= MaxX && p.Z >= MinZ && p.Z <= MaxZ;

    /// <summary>Whether two closed rectangles share a point.</summary>
    /// <param name="other">The other rectangle.</param>
    /// <returns>True when they intersect (touching counts).</returns>
    public bool Intersects(in Rect2D other) => MinX <= other.MaxX && other.MinX <= MaxX && MinZ <= other.MaxZ && other.MinZ <= MaxZ;

    /// <summary>The common part of two rectangles.</summary>
    /// <param name="other">The other rectangle.</param>
    /// <returns>The intersection; possibly empty.</returns>
    public Rect2D Intersect(in Rect2D other) => new(Math.Max(MinX, other.MinX), Math.Max(MinZ, other.MinZ), Math.Min(MaxX, other.MaxX), Math.Min(MaxZ, other.MaxZ));

    /// <summary>The smallest rectangle containing this one and <paramref name="other"/>.</summary>
    /// <param name="other">The other rectangle.</param>
    /// <returns>The union's bounds.</returns>
    public Rect2D Union(in Rect2D other) => new(Math.Min(MinX, other.MinX), Math.Min(MinZ, other.MinZ), Math.Max(MaxX, other.MaxX), Math.Max(MaxZ, other.MaxZ));

    /// <summary>The smallest rectangle containing this one and the point.</summary>
    /// <param name="p">The point.</param>
    /// <returns>The grown rectangle.</returns>
    public Rect2D Union(Vector2D p) => new(Math.Min(MinX, p.X), Math.Min(MinZ, p.Z), Math.Max(MaxX, p.X), Math.Max(MaxZ, p.Z));

    /// <summary>The rectangle grown by <paramref name="margin"/> on every side.</summary>
    /// <param name="margin">The margin (metres).</param>
    /// <returns>The grown rectangle; an empty one stays empty.</returns>
    public Rect2D Inflate(double margin) => IsEmpty ? this : new(MinX - margin, MinZ - margin, MaxX + margin, MaxZ + margin);
}
