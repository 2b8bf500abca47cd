using MMICSharp.Common.Numerics;

namespace MMIServices.InverseKinematics.Solving;

/// <summary>Rotation helpers the solver needs beyond <see cref="QuaternionD"/>; angles in radians.</summary>
internal static class RotationMath
{
    /// <summary>The rotation vector (axis × angle, angle in [0, π]) of a unit quaternion.</summary>
    public static Vector3D ToRotationVector(QuaternionD q)
    {
        if (q.W < 0)
        {
            q = new QuaternionD(-q.X, -q.Y, -q.Z, -q.W);
        }

        var v = new Vector3D(q.X, q.Y, q.Z);
        var s = v.Length;
        if (s < 1e-15)
        {
            // sin(θ/2) ≈ θ/2 for tiny angles, so the vector part times 2 is already axis × angle.
            return v * 2;
        }

        var angle = 2 * Math.Atan2(s, q.W);
        return v * (angle / s);
    }

    /// <summary>The rotation of a rotation vector (axis × angle).</summary>
    public static QuaternionD FromRotationVector(Vector3D v)
    {
        var angle = v.Length;
        if (angle < 1e-15)
        {
            return new QuaternionD(v.X / 2, v.Y / 2, v.Z / 2, 1).Normalized();
        }

        var s = Math.Sin(angle / 2) / angle;
        return new QuaternionD(v.X * s, v.Y * s, v.Z * s, Math.Cos(angle / 2));
    }

    /// <summary>Splits <paramref name="q"/> into <c>twist · swing</c>: <paramref name="twist"/> turns about the unit
    /// <paramref name="axis"/>, <paramref name="swing"/> about an axis perpendicular to it. (The twist of <c>q</c> is the
    /// same for <c>twist·swing</c> and <c>swing·twist</c>; only the swing differs.)</summary>
    /// <returns>The twist angle in radians, in (−π, π].</returns>
    public static double TwistSwing(QuaternionD q, Vector3D axis, out QuaternionD twist, out QuaternionD swing)
    {
        var along = Vector3D.Dot(new Vector3D(q.X, q.Y, q.Z), axis);
        var t = new QuaternionD(axis.X * along, axis.Y * along, axis.Z * along, q.W);
        var n = Math.Sqrt((along * along) + (q.W * q.W));
        if (n < 1e-12)
        {
            // A half turn about a perpendicular axis: the twist is undefined; call it none.
            twist = QuaternionD.Identity;
            swing = q;
            return 0;
        }

        twist = new QuaternionD(t.X / n, t.Y / n, t.Z / n, t.W / n);
        swing = twist.Conjugate * q;
        return WrapPi(2 * Math.Atan2(along / n, q.W / n));
    }

    /// <summary>The signed angle that turns <paramref name="from"/> into <paramref name="to"/> about <paramref name="axis"/>
    /// (the components perpendicular to the axis are compared).</summary>
    public static double SignedAngle(Vector3D from, Vector3D to, Vector3D axis)
    {
        var f = from - (axis * Vector3D.Dot(from, axis));
        var t = to - (axis * Vector3D.Dot(to, axis));
        return Math.Atan2(Vector3D.Dot(Vector3D.Cross(f, t), axis), Vector3D.Dot(f, t));
    }

    /// <summary>An angle wrapped to (−π, π].</summary>
    public static double WrapPi(double angle)
    {
        angle = Math.IEEERemainder(angle, 2 * Math.PI);
        return angle <= -Math.PI ? angle + (2 * Math.PI) : angle;
    }

    /// <summary>Any unit vector perpendicular to <paramref name="v"/> (which must not be zero).</summary>
    public static Vector3D AnyPerpendicular(Vector3D v)
    {
        var c = Vector3D.Cross(v, Math.Abs(v.X) < 0.9 ? Vector3D.UnitX : Vector3D.UnitY);
        return c.Normalized();
    }

    /// <summary>The part of <paramref name="v"/> perpendicular to the unit <paramref name="axis"/>.</summary>
    public static Vector3D Perpendicular(Vector3D v, Vector3D axis) => v - (axis * Vector3D.Dot(v, axis));

    /// <summary>The angle between two rotations in radians, [0, π].</summary>
    public static double Angle(QuaternionD a, QuaternionD b) => QuaternionD.AngleRadians(a, b);

    /// <summary>Degrees to radians.</summary>
    public static double Rad(double degrees) => degrees * Math.PI / 180;
}
