namespace MMICSharp.Common.Numerics;

/// <summary>
/// An immutable double-precision quaternion value type for rotations in hot loops, where the IDL's
/// <see cref="global::MMIStandard.MQuaternion"/> is a mutable heap object and <c>MQuaternionExtensions</c> allocates on
/// every call. Conventions are those of <c>MQuaternionExtensions</c> (Unity's; left-handed, Y up): <c>a * b</c> is the
/// Hamilton product (first <c>b</c>, then <c>a</c>) and <c>q * v</c> rotates <c>v</c> by <c>q</c>. Results agree with
/// <c>MQuaternionExtensions</c> to rounding, not bit for bit, because the formulas are arranged differently. Angles are
/// in <b>radians</b> unless a member's name says degrees.
/// </summary>
/// <param name="X">Vector part, X.</param>
/// <param name="Y">Vector part, Y.</param>
/// <param name="Z">Vector part, Z.</param>
/// <param name="W">Scalar part.</param>
[System.Runtime.InteropServices.StructLayout(System.Runtime.InteropServices.LayoutKind.Auto)]
public readonly record struct QuaternionD(double X, double Y, double Z, double W)
{
    /// <summary>Below this norm <see cref="Normalized"/> treats a quaternion as zero: its direction would be rounding
    /// noise, not a rotation.</summary>
    public const double ZeroNorm = 1e-15;

    // Below this dot product the two directions given to FromTo count as opposite: (1 + d) is then too small to build a
    // well-conditioned half-way quaternion from, so a half turn about a perpendicular axis is used instead.
    private const double OppositeDot = -0.999999999;

    // Above this dot product Slerp's sin(theta) divisor loses too many digits; a normalised lerp is accurate enough there.
    private const double SlerpLinearDot = 0.9995;

    /// <summary>The identity rotation (0, 0, 0, 1).</summary>
    public static readonly QuaternionD Identity = new(0, 0, 0, 1);

    /// <summary>The Hamilton product: the rotation that first applies <paramref name="b"/>, then <paramref name="a"/>
    /// (the same product as <c>MQuaternionExtensions.Multiply(MQuaternion, MQuaternion)</c>).</summary>
    /// <param name="a">Left factor (applied second).</param>
    /// <param name="b">Right factor (applied first).</param>
    /// <returns><c>a·b</c>; not renormalised.</returns>
    public static QuaternionD operator *(QuaternionD a, QuaternionD b) => new(
        (a.W * b.X) + (a.X * b.W) + (a.Y * b.Z) - (a.Z * b.Y),
        (a.W * b.Y) - (a.X * b.Z) + (a.Y * b.W) + (a.Z * b.X),
        (a.W * b.Z) + (a.X * b.Y) - (a.Y * b.X) + (a.Z * b.W),
        (a.W * b.W) - (a.X * b.X) - (a.Y * b.Y) - (a.Z * b.Z));

    /// <summary>Rotates a vector (Unity's <c>Quaternion * Vector3</c>, the same rotation as
    /// <c>MQuaternionExtensions.Multiply(MQuaternion, MVector3)</c>).</summary>
    /// <param name="q">The rotation; expected to be a unit quaternion.</param>
    /// <param name="v">The vector.</param>
    /// <returns>The rotated vector.</returns>
    public static Vector3D operator *(QuaternionD q, Vector3D v)
    {
        // v' = v + 2w(u×v) + 2u×(u×v), the expanded form of q·v·q* (cheaper than building the rotation matrix).
        var u = new Vector3D(q.X, q.Y, q.Z);
        var t = Vector3D.Cross(u, v) * 2;
        return v + (t * q.W) + Vector3D.Cross(u, t);
    }

    /// <summary>The conjugate (−X, −Y, −Z, W): the inverse rotation of a unit quaternion, without a division.</summary>
    public QuaternionD Conjugate => new(-X, -Y, -Z, W);

    /// <summary>The inverse: the conjugate divided by the squared norm, so it also inverts non-unit quaternions.</summary>
    /// <remarks>Unlike <c>MQuaternionExtensions.Inverse</c>, a zero quaternion gives NaN components rather than the
    /// identity; callers here only invert rotations.</remarks>
    public QuaternionD Inverse
    {
        get
        {
            var n = (X * X) + (Y * Y) + (Z * Z) + (W * W);
            return new QuaternionD(-X / n, -Y / n, -Z / n, W / n);
        }
    }

    /// <summary>The unit quaternion representing the same rotation.</summary>
    /// <returns>This quaternion divided by its norm; <see cref="Identity"/> when the norm is at most
    /// <see cref="ZeroNorm"/> (or NaN).</returns>
    public QuaternionD Normalized()
    {
        var n = Math.Sqrt((X * X) + (Y * Y) + (Z * Z) + (W * W));
        return n > ZeroNorm ? new QuaternionD(X / n, Y / n, Z / n, W / n) : Identity;
    }

    /// <summary>The same physical rotation expressed in axes mirrored through the YZ plane (conjugation by the X
    /// reflection): (X, −Y, −Z, W). Pairs with <see cref="Vector3D.MirrorX"/>: <c>q.MirrorX() * v.MirrorX()</c> equals
    /// <c>(q * v).MirrorX()</c>.</summary>
    /// <returns>The mirrored rotation.</returns>
    public QuaternionD MirrorX() => new(X, -Y, -Z, W);

    /// <summary>Dot product of the four components.</summary>
    /// <param name="a">First quaternion.</param>
    /// <param name="b">Second quaternion.</param>
    /// <returns>The dot product; for unit quaternions the cosine of half the angle between them (up to sign).</returns>
    public static double Dot(QuaternionD a, QuaternionD b) => (a.X * b.X) + (a.Y * b.Y) + (a.Z * b.Z) + (a.W * b.W);

    /// <summary>Rotation of <paramref name="radians"/> about <paramref name="axis"/>, with the sense of Unity's
    /// <c>Quaternion.AngleAxis</c> and <c>MQuaternionExtensions.AngleAxis</c> (both of which take <b>degrees</b>).</summary>
    /// <param name="axis">Rotation axis; any length (it is normalised). A zero axis gives a pure-W quaternion
    /// (0, 0, 0, cos(radians/2)), not a unit one.</param>
    /// <param name="radians">Angle in <b>radians</b>.</param>
    /// <returns>The rotation.</returns>
    public static QuaternionD FromAxisAngleRadians(Vector3D axis, double radians)
    {
        var a = axis.Normalized();
        var s = Math.Sin(radians / 2);
        return new QuaternionD(a.X * s, a.Y * s, a.Z * s, Math.Cos(radians / 2));
    }

    /// <summary>Rotation of <paramref name="degrees"/> about one of the coordinate axes (the rotation a BVH
    /// <c>Xrotation</c>/<c>Yrotation</c>/<c>Zrotation</c> channel describes).</summary>
    /// <param name="axis">0 for X, 1 for Y, 2 for Z.</param>
    /// <param name="degrees">Angle in <b>degrees</b>.</param>
    /// <returns>The unit rotation; the two components off the axis are exactly +0.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="axis"/> is not 0, 1 or 2.</exception>
    public static QuaternionD FromCoordinateAxisDegrees(int axis, double degrees)
    {
        // degrees·π/360 is the half angle in radians in one rounding step (÷180 then ÷2 would round twice).
        var half = degrees * Math.PI / 360.0;
        var s = Math.Sin(half);
        var c = Math.Cos(half);
        return axis switch
        {
            0 => new QuaternionD(s, 0, 0, c),
            1 => new QuaternionD(0, s, 0, c),
            2 => new QuaternionD(0, 0, s, c),
            _ => throw new ArgumentOutOfRangeException(nameof(axis), axis, "The axis must be 0 (X), 1 (Y) or 2 (Z)."),
        };
    }

    /// <summary>The angle between two orientations in <b>radians</b>, in [0, π]: <c>2·acos(min(|dot|, 1))</c> of the
    /// normalised inputs (<c>MQuaternionExtensions.Angle</c> is the same in degrees).</summary>
    /// <param name="a">First orientation; any norm.</param>
    /// <param name="b">Second orientation; any norm.</param>
    /// <returns>The angle in radians.</returns>
    public static double AngleRadians(QuaternionD a, QuaternionD b)
    {
        var d = Math.Min(1.0, Math.Abs(Dot(a.Normalized(), b.Normalized())));
        return 2 * Math.Acos(d);
    }

    /// <summary>The shortest rotation that turns direction <paramref name="from"/> into direction <paramref name="to"/>
    /// (Unity's <c>Quaternion.FromToRotation</c>).</summary>
    /// <param name="from">Start direction; any length.</param>
    /// <param name="to">Target direction; any length.</param>
    /// <returns>A unit rotation. For (nearly) opposite directions, a half turn about an axis perpendicular to
    /// <paramref name="from"/> (X × from, or Y × from when from is along X).</returns>
    public static QuaternionD FromTo(Vector3D from, Vector3D to)
    {
        var f = from.Normalized();
        var t = to.Normalized();
        var d = Vector3D.Dot(f, t);
        if (d < OppositeDot)
        {
            var axis = Vector3D.Cross(Vector3D.UnitX, f);
            if (axis.LengthSquared < 1e-12)
            {
                axis = Vector3D.Cross(Vector3D.UnitY, f);
            }

            return FromAxisAngleRadians(axis, Math.PI);
        }

        // (f×t, 1 + f·t) = 2cos(θ/2)·(sin(θ/2)·n, cos(θ/2)): the wanted half-angle quaternion up to scale, without trig.
        var c = Vector3D.Cross(f, t);
        return new QuaternionD(c.X, c.Y, c.Z, 1 + d).Normalized();
    }

    /// <summary>The rotation that maps the orthonormal pair (<paramref name="a0"/>, <paramref name="b0"/>) onto
    /// (<paramref name="a1"/>, <paramref name="b1"/>): first align the a axes exactly, then turn about a1 so the b axes
    /// agree as well as they can.</summary>
    /// <param name="a0">Primary axis before.</param>
    /// <param name="b0">Secondary axis before.</param>
    /// <param name="a1">Primary axis after.</param>
    /// <param name="b1">Secondary axis after.</param>
    /// <returns>The rotation.</returns>
    public static QuaternionD Align(Vector3D a0, Vector3D b0, Vector3D a1, Vector3D b1)
    {
        var q1 = FromTo(a0, a1);
        var b0r = q1 * b0;
        var axis = a1.Normalized();
        var p0 = (b0r - (axis * Vector3D.Dot(b0r, axis))).Normalized();
        var p1 = (b1 - (axis * Vector3D.Dot(b1, axis))).Normalized();
        var angle = Math.Atan2(Vector3D.Dot(Vector3D.Cross(p0, p1), axis), Vector3D.Dot(p0, p1));
        return FromAxisAngleRadians(axis, angle) * q1;
    }

    /// <summary>Spherical linear interpolation along the shorter arc.</summary>
    /// <param name="a">Rotation at t = 0; expected to be a unit quaternion.</param>
    /// <param name="b">Rotation at t = 1; expected to be a unit quaternion (negated when that gives the shorter arc).</param>
    /// <param name="t">Interpolation parameter; not clamped.</param>
    /// <returns>The interpolated rotation. When the inputs are within about 3.6° of each other it is a normalised lerp,
    /// which is accurate there and avoids dividing by a tiny sine.</returns>
    public static QuaternionD Slerp(QuaternionD a, QuaternionD b, double t)
    {
        var d = Dot(a, b);
        if (d < 0)
        {
            b = new QuaternionD(-b.X, -b.Y, -b.Z, -b.W);
            d = -d;
        }

        if (d > SlerpLinearDot)
        {
            return new QuaternionD(a.X + (t * (b.X - a.X)), a.Y + (t * (b.Y - a.Y)), a.Z + (t * (b.Z - a.Z)), a.W + (t * (b.W - a.W))).Normalized();
        }

        var theta = Math.Acos(d);
        var s = Math.Sin(theta);
        var wa = Math.Sin((1 - t) * theta) / s;
        var wb = Math.Sin(t * theta) / s;
        return new QuaternionD((wa * a.X) + (wb * b.X), (wa * a.Y) + (wb * b.Y), (wa * a.Z) + (wb * b.Z), (wa * a.W) + (wb * b.W));
    }

    /// <summary>Copies an IDL quaternion.</summary>
    /// <param name="quaternion">The quaternion.</param>
    /// <returns>A quaternion with the same components (not normalised).</returns>
    /// <exception cref="ArgumentNullException"><paramref name="quaternion"/> is null.</exception>
    public static QuaternionD From(global::MMIStandard.MQuaternion quaternion)
    {
        ArgumentNullException.ThrowIfNull(quaternion);
        return new(quaternion.X, quaternion.Y, quaternion.Z, quaternion.W);
    }

    /// <summary>Copies this quaternion into a new IDL quaternion.</summary>
    /// <returns>A new <see cref="global::MMIStandard.MQuaternion"/> with the same components.</returns>
    public global::MMIStandard.MQuaternion ToMQuaternion() => new(X, Y, Z, W);

    /// <summary>The components, e.g. <c>(X 0, Y 0.7071, Z 0, W 0.7071)</c>, invariant culture.</summary>
    /// <returns>The text.</returns>
    /// <remarks>
    /// Written out because the record's generated one would print every property, and <see cref="Conjugate"/> and
    /// <see cref="Inverse"/> are quaternions themselves: printing one recursed until the stack overflowed.
    /// </remarks>
    public override string ToString() => string.Create(System.Globalization.CultureInfo.InvariantCulture, $"(X {X}, Y {Y}, Z {Z}, W {W})");
}
