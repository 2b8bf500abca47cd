using MMIStandard;

namespace MMUs.BlendReach.Kinematics;

/// <summary>A double-precision vector value type; the MMI structs are mutable heap objects, too slow for the
/// thousands of forward-kinematics passes table building and blending need.</summary>
internal readonly record struct V3(double X, double Y, double Z)
{
    public static readonly V3 Zero = new(0, 0, 0);
    public static readonly V3 UnitX = new(1, 0, 0);
    public static readonly V3 UnitY = new(0, 1, 0);
    public static readonly V3 UnitZ = new(0, 0, 1);

    public static V3 operator +(V3 a, V3 b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
    public static V3 operator -(V3 a, V3 b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
    public static V3 operator -(V3 a) => new(-a.X, -a.Y, -a.Z);
    public static V3 operator *(V3 a, double s) => new(a.X * s, a.Y * s, a.Z * s);
    public static V3 operator *(double s, V3 a) => new(a.X * s, a.Y * s, a.Z * s);
    public static V3 operator /(V3 a, double s) => new(a.X / s, a.Y / s, a.Z / s);

    public double Length => Math.Sqrt((X * X) + (Y * Y) + (Z * Z));
    public double LengthSquared => (X * X) + (Y * Y) + (Z * Z);

    public V3 Normalized()
    {
        var l = Length;
        return l > 1e-15 ? this / l : Zero;
    }

    public static double Dot(V3 a, V3 b) => (a.X * b.X) + (a.Y * b.Y) + (a.Z * b.Z);

    public static V3 Cross(V3 a, V3 b) => new((a.Y * b.Z) - (a.Z * b.Y), (a.Z * b.X) - (a.X * b.Z), (a.X * b.Y) - (a.Y * b.X));

    public static double Distance(V3 a, V3 b) => (a - b).Length;

    public static V3 Lerp(V3 a, V3 b, double t) => a + ((b - a) * t);

    public static V3 From(MVector3 v) => new(v.X, v.Y, v.Z);

    public MVector3 ToM() => new(X, Y, Z);

    public double this[int axis] => axis switch { 0 => X, 1 => Y, _ => Z };
}
