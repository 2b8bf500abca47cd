using System.Diagnostics.CodeAnalysis;

namespace MMIStandard;

/// <summary>
/// Vector helpers MMUs call on <see cref="MVector3"/> (source-compatible with MOSIM's MMICSharp).
/// All vectors are in the MMI world frame: Unity's, left-handed, Y up, metres. Every method returns a new
/// instance and leaves its arguments unchanged.
/// </summary>
public static class MVector3Extensions
{
    /// <summary>Below this length a vector counts as zero, so direction-based results fall back to defined values.</summary>
    internal const double ZeroLength = 1e-12;

    /// <summary>Euclidean length of <paramref name="vector"/> in its own unit (usually metres).</summary>
    /// <param name="vector">The vector.</param>
    /// <returns>The length as <see cref="float"/>, because MOSIM MMUs store it in <c>float</c> variables.</returns>
    public static float Magnitude(this MVector3 vector)
    {
        ArgumentNullException.ThrowIfNull(vector);
        return (float)Length(vector);
    }

    /// <summary>Component-wise difference <paramref name="v1"/> − <paramref name="v2"/>.</summary>
    /// <param name="v1">Minuend.</param>
    /// <param name="v2">Subtrahend.</param>
    /// <returns>A new vector.</returns>
    public static MVector3 Subtract(this MVector3 v1, MVector3 v2)
    {
        ArgumentNullException.ThrowIfNull(v1);
        ArgumentNullException.ThrowIfNull(v2);
        return new MVector3(v1.X - v2.X, v1.Y - v2.Y, v1.Z - v2.Z);
    }

    /// <summary>Component-wise sum <paramref name="v1"/> + <paramref name="v2"/>.</summary>
    /// <param name="v1">First summand.</param>
    /// <param name="v2">Second summand.</param>
    /// <returns>A new vector.</returns>
    public static MVector3 Add(this MVector3 v1, MVector3 v2)
    {
        ArgumentNullException.ThrowIfNull(v1);
        ArgumentNullException.ThrowIfNull(v2);
        return new MVector3(v1.X + v2.X, v1.Y + v2.Y, v1.Z + v2.Z);
    }

    /// <summary>The unit vector pointing in the direction of <paramref name="vector"/>.</summary>
    /// <param name="vector">The vector to normalise; it is not changed.</param>
    /// <returns>A new unit vector, or a new zero vector when <paramref name="vector"/> is (nearly) zero or not finite.</returns>
    /// <remarks>Deviation from MOSIM: MOSIM divides by the magnitude and returns NaN components for a zero vector.
    /// A zero vector has no direction, so this returns the zero vector, which callers can test for.</remarks>
    public static MVector3 Normalize(this MVector3 vector)
    {
        ArgumentNullException.ThrowIfNull(vector);
        var length = Length(vector);
        if (!(length > ZeroLength) || double.IsInfinity(length))
        {
            return new MVector3(0, 0, 0);
        }

        return new MVector3(vector.X / length, vector.Y / length, vector.Z / length);
    }

    /// <summary>Scales <paramref name="vector"/> by <paramref name="scalar"/>.</summary>
    /// <param name="vector">The vector.</param>
    /// <param name="scalar">Scale factor (unitless).</param>
    /// <returns>A new vector.</returns>
    public static MVector3 Multiply(this MVector3 vector, double scalar)
    {
        ArgumentNullException.ThrowIfNull(vector);
        return new MVector3(vector.X * scalar, vector.Y * scalar, vector.Z * scalar);
    }

    /// <summary>Divides every component of <paramref name="vector"/> by <paramref name="scalar"/>.</summary>
    /// <param name="vector">The vector.</param>
    /// <param name="scalar">The divisor.</param>
    /// <returns>A new vector; a zero vector when <paramref name="scalar"/> is zero.</returns>
    /// <remarks>Deviation from MOSIM: dividing by zero would give infinities or NaN; the zero vector is a defined result.</remarks>
    public static MVector3 Divide(this MVector3 vector, float scalar)
    {
        ArgumentNullException.ThrowIfNull(vector);
        if (scalar == 0f || float.IsNaN(scalar))
        {
            return new MVector3(0, 0, 0);
        }

        return new MVector3(vector.X / scalar, vector.Y / scalar, vector.Z / scalar);
    }

    /// <summary>Copies <paramref name="vector"/>.</summary>
    /// <param name="vector">The vector, or null.</param>
    /// <returns>A new vector with the same components, or null when <paramref name="vector"/> is null.</returns>
    [return: NotNullIfNotNull(nameof(vector))]
    public static MVector3? Clone(this MVector3? vector)
    {
        return vector == null ? null : new MVector3(vector.X, vector.Y, vector.Z);
    }

    /// <summary>The components as a list [X, Y, Z].</summary>
    /// <param name="vector">The vector.</param>
    /// <returns>A new list of three values.</returns>
    public static List<double> GetValues(this MVector3 vector)
    {
        ArgumentNullException.ThrowIfNull(vector);
        return [vector.X, vector.Y, vector.Z];
    }

    /// <summary>Builds a vector from <paramref name="values"/>[0..2] (X, Y, Z).</summary>
    /// <param name="values">At least three values.</param>
    /// <returns>A new vector.</returns>
    /// <exception cref="ArgumentException">Fewer than three values.</exception>
    public static MVector3 ToMVector3(this List<double> values)
    {
        ArgumentNullException.ThrowIfNull(values);
        if (values.Count < 3)
        {
            throw new ArgumentException($"A vector needs 3 values (X, Y, Z), got {values.Count}.", nameof(values));
        }

        return new MVector3(values[0], values[1], values[2]);
    }

    /// <summary>Euclidean distance between two points (in their unit, usually metres).</summary>
    /// <param name="vector1">First point.</param>
    /// <param name="vector2">Second point.</param>
    /// <returns>The distance.</returns>
    public static double Distance(MVector3 vector1, MVector3 vector2)
    {
        return Length(Subtract(vector1, vector2));
    }

    /// <summary>Linear interpolation <c>from + (to − from)·t</c>.</summary>
    /// <param name="from">Value at t = 0.</param>
    /// <param name="to">Value at t = 1.</param>
    /// <param name="t">Interpolation parameter; not clamped, so values outside [0, 1] extrapolate.</param>
    /// <returns>A new vector.</returns>
    public static MVector3 Lerp(this MVector3 from, MVector3 to, float t)
    {
        ArgumentNullException.ThrowIfNull(from);
        ArgumentNullException.ThrowIfNull(to);
        return new MVector3(from.X + ((to.X - from.X) * t), from.Y + ((to.Y - from.Y) * t), from.Z + ((to.Z - from.Z) * t));
    }

    /// <summary>Unsigned angle between two directions, in <b>degrees</b> (0 to 180).</summary>
    /// <param name="from">First direction.</param>
    /// <param name="to">Second direction.</param>
    /// <returns>The angle in degrees; 0 when either vector is zero.</returns>
    /// <remarks>Deviation from MOSIM: a zero vector gives 0 instead of NaN.</remarks>
    public static double Angle(this MVector3 from, MVector3 to)
    {
        ArgumentNullException.ThrowIfNull(from);
        ArgumentNullException.ThrowIfNull(to);
        var denominator = Length(from) * Length(to);
        if (!(denominator > ZeroLength * ZeroLength))
        {
            return 0;
        }

        var cosine = System.Math.Clamp(Dot(from, to) / denominator, -1.0, 1.0);
        return System.Math.Acos(cosine) * (180.0 / System.Math.PI);
    }

    /// <summary>Cross product <paramref name="v1"/> × <paramref name="v2"/> (the usual component formula; in
    /// Unity's left-handed frame it follows the left-hand rule).</summary>
    /// <param name="v1">Left operand.</param>
    /// <param name="v2">Right operand.</param>
    /// <returns>A new vector.</returns>
    public static MVector3 Cross(this MVector3 v1, MVector3 v2)
    {
        ArgumentNullException.ThrowIfNull(v1);
        ArgumentNullException.ThrowIfNull(v2);
        return new MVector3(
            (v1.Y * v2.Z) - (v1.Z * v2.Y),
            (v1.Z * v2.X) - (v1.X * v2.Z),
            (v1.X * v2.Y) - (v1.Y * v2.X));
    }

    /// <summary>Dot product.</summary>
    /// <param name="v1">Left operand.</param>
    /// <param name="v2">Right operand.</param>
    /// <returns>The scalar product.</returns>
    public static double Dot(this MVector3 v1, MVector3 v2)
    {
        ArgumentNullException.ThrowIfNull(v1);
        ArgumentNullException.ThrowIfNull(v2);
        return (v1.X * v2.X) + (v1.Y * v2.Y) + (v1.Z * v2.Z);
    }

    /// <summary>An interval box of zero size at <paramref name="vector"/>.</summary>
    /// <param name="vector">The centre.</param>
    /// <returns>A new <see cref="MInterval3"/> with Min = Max = the component on each axis.</returns>
    public static MInterval3 ToMInterval3(this MVector3 vector)
    {
        return ToMInterval3(vector, new MVector3(0, 0, 0));
    }

    /// <summary>An interval box centred at <paramref name="vector"/> whose size per axis is <paramref name="deviation"/>
    /// (each interval is centre ± deviation/2).</summary>
    /// <param name="vector">The centre.</param>
    /// <param name="deviation">Full extent of the box per axis.</param>
    /// <returns>A new <see cref="MInterval3"/>.</returns>
    public static MInterval3 ToMInterval3(this MVector3 vector, MVector3 deviation)
    {
        ArgumentNullException.ThrowIfNull(vector);
        ArgumentNullException.ThrowIfNull(deviation);
        return new MInterval3(
            new MInterval(vector.X - (deviation.X / 2), vector.X + (deviation.X / 2)),
            new MInterval(vector.Y - (deviation.Y / 2), vector.Y + (deviation.Y / 2)),
            new MInterval(vector.Z - (deviation.Z / 2), vector.Z + (deviation.Z / 2)));
    }

    /// <summary>An interval cube centred at <paramref name="vector"/> with edge length <paramref name="deviation"/>
    /// (each interval is centre ± deviation/2).</summary>
    /// <param name="vector">The centre.</param>
    /// <param name="deviation">Full extent on every axis.</param>
    /// <returns>A new <see cref="MInterval3"/>.</returns>
    public static MInterval3 ToMInterval3(this MVector3 vector, float deviation)
    {
        return ToMInterval3(vector, new MVector3(deviation, deviation, deviation));
    }

    /// <summary>Rotation of <paramref name="aAngle"/> <b>degrees</b> about <paramref name="aAxis"/> (Unity's
    /// <c>Quaternion.AngleAxis</c>).</summary>
    /// <param name="aAngle">Angle in degrees.</param>
    /// <param name="aAxis">Rotation axis; need not be normalised.</param>
    /// <returns>A unit quaternion; identity when the axis is zero.</returns>
    public static MQuaternion AngleAxis(double aAngle, MVector3 aAxis)
    {
        return MQuaternionExtensions.AngleAxis(aAngle, aAxis);
    }

    /// <summary>The shortest rotation that turns direction <paramref name="aFrom"/> into direction <paramref name="aTo"/>.</summary>
    /// <param name="aFrom">Start direction.</param>
    /// <param name="aTo">Target direction.</param>
    /// <returns>A unit quaternion; see <see cref="MQuaternionExtensions.FromToRotation"/> for the degenerate cases.</returns>
    public static MQuaternion FromToRotation(MVector3 aFrom, MVector3 aTo)
    {
        return MQuaternionExtensions.FromToRotation(aFrom, aTo);
    }

    internal static double Length(MVector3 v) => System.Math.Sqrt((v.X * v.X) + (v.Y * v.Y) + (v.Z * v.Z));
}
