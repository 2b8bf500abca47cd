using System.Runtime.InteropServices;
using MMICSharp.Common.Numerics;

namespace MMIServices.CollisionDetection.Geometry;

/// <summary>
/// How far shape A reaches into shape B: the minimal translation of A that separates the two (after it they only
/// touch). <see cref="Direction"/> is the unit direction in which <b>A</b> must move — it points away from B — and
/// <see cref="Depth"/> the distance (metres). Moving B by −<see cref="Vector"/> separates them just as well.
/// </summary>
/// <param name="Depth">The penetration depth in metres; 0 when the shapes are apart or only touch.</param>
/// <param name="Direction">Unit direction to move A along; <see cref="Vector3D.Zero"/> when <paramref name="Depth"/> is 0.</param>
[StructLayout(LayoutKind.Auto)]
public readonly record struct Penetration(double Depth, Vector3D Direction)
{
    /// <summary>No penetration: depth 0, direction zero.</summary>
    public static readonly Penetration None = new(0, Vector3D.Zero);

    /// <summary>The translation of A that separates the shapes: <see cref="Direction"/> · <see cref="Depth"/> (metres);
    /// the zero vector when they do not overlap.</summary>
    public Vector3D Vector => Direction * Depth;

    /// <summary>Whether the shapes overlap by more than <see cref="ShapeQueries.ContactTolerance"/>.</summary>
    public bool IsOverlap => Depth > ShapeQueries.ContactTolerance;
}

/// <summary>The point of a shape nearest to a segment, and where on the segment it is closest.</summary>
/// <param name="Distance">Gap between the segment and the shape (metres); 0 when the segment touches or enters it.</param>
/// <param name="SegmentParameter">Parameter t ∈ [0, 1] of the segment point nearest to the shape (start + t·(end −
/// start)); when the segment enters the shape, the parameter where it first does.</param>
/// <param name="PointOnShape">The shape's point nearest to the segment (the entry point when it enters the shape).</param>
[StructLayout(LayoutKind.Auto)]
public readonly record struct SegmentProximity(double Distance, double SegmentParameter, Vector3D PointOnShape);
