namespace MMICSharp.Common.Numerics;

/// <summary>
/// An immutable double-precision 3D vector value type for hot loops (forward kinematics, clip conversion), where the
/// IDL's <see cref="global::MMIStandard.MVector3"/> is a mutable heap object and its extension methods allocate on
/// every call. Axes follow the MMI world frame, which is Unity's: left-handed, Y up, Z forward. Lengths are in whatever
/// unit the components are (metres in MMI).
/// </summary>
/// <param name="X">X component (right in the MMI frame).</param>
/// <param name="Y">Y component (up).</param>
/// <param name="Z">Z component (forward).</param>
[System.Runtime.InteropServices.StructLayout(System.Runtime.InteropServices.LayoutKind.Auto)]
public readonly record struct Vector3D(double X, double Y, double Z)
{
    /// <summary>Below this length <see cref="Normalized"/> treats a vector as zero: dividing by a smaller length would
    /// only amplify rounding noise into an arbitrary direction.</summary>
    public const double ZeroLength = 1e-15;

    /// <summary>The zero vector (0, 0, 0).</summary>
    public static readonly Vector3D Zero = new(0, 0, 0);

    /// <summary>The unit X axis (1, 0, 0).</summary>
    public static readonly Vector3D UnitX = new(1, 0, 0);

    /// <summary>The unit Y axis (0, 1, 0), up in the MMI frame.</summary>
    public static readonly Vector3D UnitY = new(0, 1, 0);

    /// <summary>The unit Z axis (0, 0, 1), forward in the MMI frame.</summary>
    public static readonly Vector3D UnitZ = new(0, 0, 1);

    /// <summary>Component-wise sum.</summary>
    /// <param name="a">First summand.</param>
    /// <param name="b">Second summand.</param>
    /// <returns><c>a + b</c>.</returns>
    public static Vector3D operator +(Vector3D a, Vector3D b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);

    /// <summary>Component-wise difference.</summary>
    /// <param name="a">Minuend.</param>
    /// <param name="b">Subtrahend.</param>
    /// <returns><c>a − b</c>.</returns>
    public static Vector3D operator -(Vector3D a, Vector3D b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);

    /// <summary>Negation.</summary>
    /// <param name="a">The vector.</param>
    /// <returns><c>−a</c>.</returns>
    public static Vector3D operator -(Vector3D a) => new(-a.X, -a.Y, -a.Z);

    /// <summary>Scales a vector.</summary>
    /// <param name="a">The vector.</param>
    /// <param name="s">The scale factor.</param>
    /// <returns><c>a·s</c>.</returns>
    public static Vector3D operator *(Vector3D a, double s) => new(a.X * s, a.Y * s, a.Z * s);

    /// <summary>Scales a vector.</summary>
    /// <param name="s">The scale factor.</param>
    /// <param name="a">The vector.</param>
    /// <returns><c>s·a</c>, identical to <c>a·s</c>.</returns>
    public static Vector3D operator *(double s, Vector3D a) => new(a.X * s, a.Y * s, a.Z * s);

    /// <summary>Divides every component by a scalar.</summary>
    /// <param name="a">The vector.</param>
    /// <param name="s">The divisor; zero gives infinite or NaN components, as IEEE division does.</param>
    /// <returns><c>a / s</c>.</returns>
    public static Vector3D operator /(Vector3D a, double s) => new(a.X / s, a.Y / s, a.Z / s);

    /// <summary>Euclidean length.</summary>
    public double Length => Math.Sqrt((X * X) + (Y * Y) + (Z * Z));

    /// <summary>Squared Euclidean length (no square root, for comparisons).</summary>
    public double LengthSquared => (X * X) + (Y * Y) + (Z * Z);

    /// <summary>A component by index.</summary>
    /// <param name="axis">0 for X, 1 for Y, 2 for Z.</param>
    /// <returns>The component.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="axis"/> is not 0, 1 or 2.</exception>
    public double this[int axis] => axis switch
    {
        0 => X,
        1 => Y,
        2 => Z,
        _ => throw new ArgumentOutOfRangeException(nameof(axis), axis, "The axis must be 0 (X), 1 (Y) or 2 (Z)."),
    };

    /// <summary>The unit vector in the same direction.</summary>
    /// <returns>This vector divided by its length; <see cref="Zero"/> when the length is at most
    /// <see cref="ZeroLength"/> (or NaN).</returns>
    public Vector3D Normalized()
    {
        var l = Length;
        return l > ZeroLength ? this / l : Zero;
    }

    /// <summary>The reflection through the YZ plane, (−X, Y, Z): the change between Unity's left-handed axes and the
    /// right-handed axes most other tools (BVH, glTF) use.</summary>
    /// <returns>The mirrored vector.</returns>
    public Vector3D MirrorX() => new(-X, Y, Z);

    /// <summary>Dot product.</summary>
    /// <param name="a">First vector.</param>
    /// <param name="b">Second vector.</param>
    /// <returns><c>a·b</c>.</returns>
    public static double Dot(Vector3D a, Vector3D b) => (a.X * b.X) + (a.Y * b.Y) + (a.Z * b.Z);

    /// <summary>Cross product with the usual component formula (the same as Unity's <c>Vector3.Cross</c>; in the
    /// left-handed MMI frame <c>Cross(UnitX, UnitY) = UnitZ</c> follows the left-hand rule).</summary>
    /// <param name="a">First vector.</param>
    /// <param name="b">Second vector.</param>
    /// <returns><c>a × b</c>.</returns>
    public static Vector3D Cross(Vector3D a, Vector3D b) =>
        new((a.Y * b.Z) - (a.Z * b.Y), (a.Z * b.X) - (a.X * b.Z), (a.X * b.Y) - (a.Y * b.X));

    /// <summary>Euclidean distance between two points.</summary>
    /// <param name="a">First point.</param>
    /// <param name="b">Second point.</param>
    /// <returns><c>|a − b|</c>.</returns>
    public static double Distance(Vector3D a, Vector3D b) => (a - b).Length;

    /// <summary>Linear interpolation <c>a + (b − a)·t</c>.</summary>
    /// <param name="a">Value at t = 0.</param>
    /// <param name="b">Value at t = 1.</param>
    /// <param name="t">Interpolation parameter; not clamped, so values outside [0, 1] extrapolate.</param>
    /// <returns>The interpolated vector.</returns>
    public static Vector3D Lerp(Vector3D a, Vector3D b, double t) => a + ((b - a) * t);

    /// <summary>Copies an IDL vector.</summary>
    /// <param name="vector">The vector.</param>
    /// <returns>A vector with the same components.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="vector"/> is null.</exception>
    public static Vector3D From(global::MMIStandard.MVector3 vector)
    {
        ArgumentNullException.ThrowIfNull(vector);
        return new(vector.X, vector.Y, vector.Z);
    }

    /// <summary>Copies this vector into a new IDL vector.</summary>
    /// <returns>A new <see cref="global::MMIStandard.MVector3"/> with the same components.</returns>
    public global::MMIStandard.MVector3 ToMVector3() => new(X, Y, Z);
}
