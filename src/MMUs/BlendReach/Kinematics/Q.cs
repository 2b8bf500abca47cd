using MMIStandard;

namespace MMUs.BlendReach.Kinematics;

/// <summary>A double-precision unit quaternion (Hamilton product, the same convention as
/// <c>MQuaternionExtensions.Multiply</c>, so results agree with the intermediate skeleton's forward kinematics).</summary>
internal readonly record struct Q(double X, double Y, double Z, double W)
{
    public static readonly Q Identity = new(0, 0, 0, 1);

    public static Q operator *(Q a, Q b) => new(
        (a.W * b.X) + (a.X * b.W) + (a.Y * b.Z) - (a.Z * b.Y),
        (a.W * b.Y) - (a.X * b.Z) + (a.Y * b.W) + (a.Z * b.X),
        (a.W * b.Z) + (a.X * b.Y) - (a.Y * b.X) + (a.Z * b.W),
        (a.W * b.W) - (a.X * b.X) - (a.Y * b.Y) - (a.Z * b.Z));

    public static V3 operator *(Q q, V3 v)
    {
        // v' = v + 2w(u×v) + 2u×(u×v), the expanded form of q·v·q*.
        var u = new V3(q.X, q.Y, q.Z);
        var t = V3.Cross(u, v) * 2;
        return v + (t * q.W) + V3.Cross(u, t);
    }

    public Q Conjugate => new(-X, -Y, -Z, W);

    /// <summary>The inverse of a unit quaternion.</summary>
    public Q Inverse
    {
        get
        {
            var n = (X * X) + (Y * Y) + (Z * Z) + (W * W);
            return new Q(-X / n, -Y / n, -Z / n, W / n);
        }
    }

    public Q Normalized()
    {
        var n = Math.Sqrt((X * X) + (Y * Y) + (Z * Z) + (W * W));
        return n > 1e-15 ? new Q(X / n, Y / n, Z / n, W / n) : Identity;
    }

    public static double Dot(Q a, Q b) => (a.X * b.X) + (a.Y * b.Y) + (a.Z * b.Z) + (a.W * b.W);

    /// <summary>Rotation by <paramref name="radians"/> about <paramref name="axis"/> (any length).</summary>
    public static Q AxisAngle(V3 axis, double radians)
    {
        var a = axis.Normalized();
        var s = Math.Sin(radians / 2);
        return new Q(a.X * s, a.Y * s, a.Z * s, Math.Cos(radians / 2));
    }

    /// <summary>Angle in radians between two orientations, in [0, π].</summary>
    public static double Angle(Q a, Q b)
    {
        var d = Math.Min(1.0, Math.Abs(Dot(a.Normalized(), b.Normalized())));
        return 2 * Math.Acos(d);
    }

    /// <summary>The shortest rotation that turns direction <paramref name="from"/> into <paramref name="to"/>.</summary>
    public static Q FromTo(V3 from, V3 to)
    {
        var f = from.Normalized();
        var t = to.Normalized();
        var d = V3.Dot(f, t);
        if (d < -0.999999999)
        {
            var axis = V3.Cross(V3.UnitX, f);
            if (axis.LengthSquared < 1e-12)
            {
                axis = V3.Cross(V3.UnitY, f);
            }

            return AxisAngle(axis, Math.PI);
        }

        var c = V3.Cross(f, t);
        return new Q(c.X, c.Y, c.Z, 1 + d).Normalized();
    }

    /// <summary>The rotation that maps the orthonormal pair (<paramref name="a0"/>, <paramref name="b0"/>) onto
    /// (<paramref name="a1"/>, <paramref name="b1"/>): first align the a axes, then turn about a1 so the b axes agree.</summary>
    public static Q Align(V3 a0, V3 b0, V3 a1, V3 b1)
    {
        var q1 = FromTo(a0, a1);
        var b0r = q1 * b0;
        var axis = a1.Normalized();
        var p0 = (b0r - (axis * V3.Dot(b0r, axis))).Normalized();
        var p1 = (b1 - (axis * V3.Dot(b1, axis))).Normalized();
        var angle = Math.Atan2(V3.Dot(V3.Cross(p0, p1), axis), V3.Dot(p0, p1));
        return AxisAngle(axis, angle) * q1;
    }

    /// <summary>Spherical interpolation along the shorter arc.</summary>
    public static Q Slerp(Q a, Q b, double t)
    {
        var d = Dot(a, b);
        if (d < 0)
        {
            b = new Q(-b.X, -b.Y, -b.Z, -b.W);
            d = -d;
        }

        if (d > 0.9995)
        {
            return new Q(a.X + (t * (b.X - a.X)), a.Y + (t * (b.Y - a.Y)), a.Z + (t * (b.Z - a.Z)), a.W + (t * (b.W - a.W))).Normalized();
        }

        var theta = Math.Acos(d);
        var s = Math.Sin(theta);
        var wa = Math.Sin((1 - t) * theta) / s;
        var wb = Math.Sin(t * theta) / s;
        return new Q((wa * a.X) + (wb * b.X), (wa * a.Y) + (wb * b.Y), (wa * a.Z) + (wb * b.Z), (wa * a.W) + (wb * b.W));
    }

    public static Q From(MQuaternion q) => new(q.X, q.Y, q.Z, q.W);

    public MQuaternion ToM() => new(X, Y, Z, W);
}
