using System.Runtime.InteropServices;

namespace MMIServices.CollisionDetection.Floor;

/// <summary>A point or direction on the floor plane: the world X and Z coordinates (metres) of the MMI frame, whose Y
/// axis points up.</summary>
/// <param name="X">World X (metres).</param>
/// <param name="Z">World Z (metres).</param>
[StructLayout(LayoutKind.Auto)]
public readonly record struct Vector2D(double X, double Z)
{
    /// <summary>(0, 0).</summary>
    public static readonly Vector2D Zero = new(0, 0);

    /// <summary>Euclidean length.</summary>
    public double Length => Math.Sqrt((X * X) + (Z * Z));

    /// <summary>Squared length.</summary>
    public double LengthSquared => (X * X) + (Z * Z);

    /// <summary>Whether both coordinates are finite.</summary>
    public bool IsFinite => double.IsFinite(X) && double.IsFinite(Z);

    /// <summary>Sum.</summary>
    /// <param name="a">First.</param>
    /// <param name="b">Second.</param>
    /// <returns>a + b.</returns>
    public static Vector2D operator +(Vector2D a, Vector2D b) => new(a.X + b.X, a.Z + b.Z);

    /// <summary>Difference.</summary>
    /// <param name="a">First.</param>
    /// <param name="b">Second.</param>
    /// <returns>a − b.</returns>
    public static Vector2D operator -(Vector2D a, Vector2D b) => new(a.X - b.X, a.Z - b.Z);

    /// <summary>Scaling.</summary>
    /// <param name="a">The vector.</param>
    /// <param name="s">The factor.</param>
    /// <returns>a·s.</returns>
    public static Vector2D operator *(Vector2D a, double s) => new(a.X * s, a.Z * s);

    /// <summary>Dot product.</summary>
    /// <param name="a">First.</param>
    /// <param name="b">Second.</param>
    /// <returns>a·b.</returns>
    public static double Dot(Vector2D a, Vector2D b) => (a.X * b.X) + (a.Z * b.Z);

    /// <summary>The scalar cross product a.X·b.Z − a.Z·b.X: positive when b is counter-clockwise from a seen with X to
    /// the right and Z up.</summary>
    /// <param name="a">First.</param>
    /// <param name="b">Second.</param>
    /// <returns>The cross product.</returns>
    public static double Cross(Vector2D a, Vector2D b) => (a.X * b.Z) - (a.Z * b.X);

    /// <summary>Distance between two points.</summary>
    /// <param name="a">First.</param>
    /// <param name="b">Second.</param>
    /// <returns>|a − b|.</returns>
    public static double Distance(Vector2D a, Vector2D b) => (a - b).Length;

    /// <summary>Linear interpolation a + (b − a)·t.</summary>
    /// <param name="a">Value at 0.</param>
    /// <param name="b">Value at 1.</param>
    /// <param name="t">Parameter.</param>
    /// <returns>The point.</returns>
    public static Vector2D Lerp(Vector2D a, Vector2D b, double t) => new(a.X + ((b.X - a.X) * t), a.Z + ((b.Z - a.Z) * t));
}
