using System.Runtime.InteropServices;
using MMIServices.CollisionDetection.Geometry;

namespace MMIServices.CollisionDetection.Floor;

/// <summary>
/// The heights a walking person occupies: from <see cref="Bottom"/> (the floor clearance — things lower than this,
/// such as the floor itself, a mat or a cable cover, are stepped over) to <see cref="Top"/> (the top of the head —
/// things entirely higher, such as a ceiling lamp, are walked under). World Y, metres, floor at Y = 0.
/// </summary>
[StructLayout(LayoutKind.Auto)]
public readonly record struct FloorBand
{
    /// <summary>Creates a band.</summary>
    /// <param name="bottom">Lowest occupied height (metres).</param>
    /// <param name="top">Highest occupied height (metres), above <paramref name="bottom"/>.</param>
    /// <exception cref="ArgumentException">A value is not finite or <paramref name="top"/> is not above <paramref name="bottom"/>.</exception>
    public FloorBand(double bottom, double top)
    {
        if (!double.IsFinite(bottom) || !double.IsFinite(top) || top <= bottom)
        {
            throw new ArgumentException($"The height band from {Invariant.Number(bottom)} m to {Invariant.Number(top)} m is empty; the top must be above the bottom.", nameof(top));
        }

        Bottom = bottom;
        Top = top;
    }

    /// <summary>Lowest occupied height (metres).</summary>
    public double Bottom { get; }

    /// <summary>Highest occupied height (metres).</summary>
    public double Top { get; }

    /// <summary>Whether a solid spanning heights [<paramref name="minY"/>, <paramref name="maxY"/>] reaches strictly into the
    /// band: a floor slab whose top is exactly at <see cref="Bottom"/>, or a shelf whose underside is exactly at
    /// <see cref="Top"/>, does not.</summary>
    /// <param name="minY">Lowest point of the solid (metres).</param>
    /// <param name="maxY">Highest point of the solid (metres).</param>
    /// <returns>True when part of the solid is inside the band.</returns>
    public bool Reaches(double minY, double maxY) => maxY > Bottom + ShapeQueries.ContactTolerance && minY < Top - ShapeQueries.ContactTolerance;
}
