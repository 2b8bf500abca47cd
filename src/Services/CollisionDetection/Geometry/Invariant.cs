using System.Globalization;
using MMICSharp.Common.Numerics;

namespace MMIServices.CollisionDetection.Geometry;

/// <summary>Culture-invariant text for numbers and vectors in error messages and logs.</summary>
public static class Invariant
{
    /// <summary>A number as the shortest round-trip text with '.' as decimal separator.</summary>
    /// <param name="value">The number.</param>
    /// <returns>The text, e.g. "0.3" or "NaN".</returns>
    public static string Number(double value) => value.ToString("R", CultureInfo.InvariantCulture);

    /// <summary>A vector as "(x, y, z)".</summary>
    /// <param name="value">The vector.</param>
    /// <returns>The text.</returns>
    public static string Vector(Vector3D value) => $"({Number(value.X)}, {Number(value.Y)}, {Number(value.Z)})";
}
