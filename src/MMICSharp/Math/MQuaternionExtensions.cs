using System.Diagnostics.CodeAnalysis;

namespace MMIStandard;

/// <summary>
/// Quaternion helpers MMUs call on <see cref="MQuaternion"/> (source-compatible with MOSIM's MMICSharp).
/// Conventions are Unity's, because the MMI world frame is Unity's (left-handed, Y up): the product is the Hamilton
/// product, <c>q·v</c> uses Unity's rotation formula, and Euler angles are in <b>degrees</b> with Unity's order
/// (a rotation about Z, then about X, then about Y, all about the fixed world axes).
/// Unless a method says "in place", it leaves its arguments unchanged and returns a new instance.
/// </summary>
public static class MQuaternionExtensions
{
    private const double DegToRad = System.Math.PI / 180.0;
    private const double RadToDeg = 180.0 / System.Math.PI;

    /// <summary>Below this squared norm a quaternion counts as zero and is treated as the identity rotation.</summary>
    private const double ZeroNormSquared = 1e-24;

    /// <summary>The identity rotation (0, 0, 0, 1) as a new instance.</summary>
    /// <returns>A new identity quaternion.</returns>
    public static MQuaternion Identity() => new(0, 0, 0, 1);

    /// <summary>Hamilton product <paramref name="left"/>·<paramref name="right"/>: the rotation that first applies
    /// <paramref name="right"/>, then <paramref name="left"/>.</summary>
    /// <param name="left">Left factor.</param>
    /// <param name="right">Right factor.</param>
    /// <returns>A new quaternion.</returns>
    public static MQuaternion Multiply(this MQuaternion left, MQuaternion right)
    {
        ArgumentNullException.ThrowIfNull(left);
        ArgumentNullException.ThrowIfNull(right);
        return new MQuaternion(
            (left.W * right.X) + (left.X * right.W) + (left.Y * right.Z) - (left.Z * right.Y),
            (left.W * right.Y) + (left.Y * right.W) + (left.Z * right.X) - (left.X * right.Z),
            (left.W * right.Z) + (left.Z * right.W) + (left.X * right.Y) - (left.Y * right.X),
            (left.W * right.W) - (left.X * right.X) - (left.Y * right.Y) - (left.Z * right.Z));
    }

    /// <summary>Rotates <paramref name="vector"/> by <paramref name="rotation"/> (Unity's <c>Quaternion * Vector3</c>).</summary>
    /// <param name="rotation">The rotation; expected to be a unit quaternion (the formula is Unity's rotation-matrix form).</param>
    /// <param name="vector">The vector to rotate.</param>
    /// <returns>A new, rotated vector.</returns>
    public static MVector3 Multiply(this MQuaternion rotation, MVector3 vector)
    {
        ArgumentNullException.ThrowIfNull(rotation);
        ArgumentNullException.ThrowIfNull(vector);
        double x2 = rotation.X * 2, y2 = rotation.Y * 2, z2 = rotation.Z * 2;
        double xx = rotation.X * x2, yy = rotation.Y * y2, zz = rotation.Z * z2;
        double xy = rotation.X * y2, xz = rotation.X * z2, yz = rotation.Y * z2;
        double wx = rotation.W * x2, wy = rotation.W * y2, wz = rotation.W * z2;
        return new MVector3(
            ((1 - (yy + zz)) * vector.X) + ((xy - wz) * vector.Y) + ((xz + wy) * vector.Z),
            ((xy + wz) * vector.X) + ((1 - (xx + zz)) * vector.Y) + ((yz - wx) * vector.Z),
            ((xz - wy) * vector.X) + ((yz + wx) * vector.Y) + ((1 - (xx + yy)) * vector.Z));
    }

    /// <summary>The inverse rotation: conjugate divided by the squared norm.</summary>
    /// <param name="quaternion">The quaternion.</param>
    /// <returns>A new quaternion; identity when <paramref name="quaternion"/> is zero or not finite.</returns>
    /// <remarks>Deviation from MOSIM: a zero quaternion gives identity instead of NaN components.</remarks>
    public static MQuaternion Inverse(MQuaternion quaternion)
    {
        ArgumentNullException.ThrowIfNull(quaternion);
        var normSquared = Dot(quaternion, quaternion);
        if (!IsUsable(normSquared))
        {
            return Identity();
        }

        return new MQuaternion(-quaternion.X / normSquared, -quaternion.Y / normSquared, -quaternion.Z / normSquared, quaternion.W / normSquared);
    }

    /// <summary>Angle between two rotations in <b>degrees</b> (0 to 180): <c>2·acos(min(|dot|, 1))</c> of the normalised inputs.</summary>
    /// <param name="rotation1">First rotation.</param>
    /// <param name="rotation2">Second rotation.</param>
    /// <returns>The angle in degrees.</returns>
    /// <remarks>Deviation from MOSIM: the inputs are normalised (copies) first, so non-unit quaternions give the
    /// angle of the rotations they represent; a zero quaternion counts as identity.</remarks>
    public static double Angle(MQuaternion rotation1, MQuaternion rotation2)
    {
        var a = Normalized(rotation1);
        var b = Normalized(rotation2);
        var dot = System.Math.Min(System.Math.Abs(Dot(a, b)), 1.0);
        return 2.0 * System.Math.Acos(dot) * RadToDeg;
    }

    /// <summary>Spherical linear interpolation from <paramref name="from"/> (t = 0) to <paramref name="to"/> (t = 1).</summary>
    /// <param name="from">Start rotation; not changed.</param>
    /// <param name="to">End rotation; not changed.</param>
    /// <param name="t">Interpolation parameter; not clamped.</param>
    /// <param name="useShortestPath">When true (the default) the shorter of the two arcs is taken, i.e. <paramref name="to"/>
    /// is negated when the dot product is negative.</param>
    /// <returns>A new unit quaternion.</returns>
    /// <remarks>Deviation from MOSIM: MOSIM normalises <paramref name="from"/> and <paramref name="to"/> in place, which
    /// silently changes the caller's objects; this works on normalised copies. Zero quaternions count as identity.</remarks>
    public static MQuaternion Slerp(this MQuaternion from, MQuaternion to, float t, bool useShortestPath = true)
    {
        var a = Normalized(from);
        var b = Normalized(to);
        var dot = Dot(a, b);
        if (useShortestPath && dot < 0)
        {
            b = new MQuaternion(-b.X, -b.Y, -b.Z, -b.W);
            dot = -dot;
        }

        double wa, wb;
        if (System.Math.Abs(dot) > 0.9999995)
        {
            // The arc is too short (or exactly antipodal) for sin(theta) to be a safe divisor; a normalised lerp is exact enough.
            wa = 1 - t;
            wb = t;
        }
        else
        {
            var theta = System.Math.Acos(System.Math.Clamp(dot, -1.0, 1.0));
            var sinTheta = System.Math.Sin(theta);
            wa = System.Math.Sin((1 - t) * theta) / sinTheta;
            wb = System.Math.Sin(t * theta) / sinTheta;
        }

        var result = new MQuaternion((wa * a.X) + (wb * b.X), (wa * a.Y) + (wb * b.Y), (wa * a.Z) + (wb * b.Z), (wa * a.W) + (wb * b.W));
        return IsUsable(Dot(result, result)) ? Normalized(result) : a;
    }

    /// <summary>Normalised linear interpolation between two rotations along the shorter arc.</summary>
    /// <param name="from">Start rotation; not changed.</param>
    /// <param name="to">End rotation; not changed.</param>
    /// <param name="t">Interpolation parameter; not clamped.</param>
    /// <returns>A new unit quaternion; cheaper than <see cref="Slerp"/> but not constant-speed.</returns>
    public static MQuaternion Lerp(this MQuaternion from, MQuaternion to, float t)
    {
        var a = Normalized(from);
        var b = Normalized(to);
        var sign = Dot(a, b) < 0 ? -1.0 : 1.0;
        var result = new MQuaternion(
            a.X + (((sign * b.X) - a.X) * t),
            a.Y + (((sign * b.Y) - a.Y) * t),
            a.Z + (((sign * b.Z) - a.Z) * t),
            a.W + (((sign * b.W) - a.W) * t));
        return IsUsable(Dot(result, result)) ? Normalized(result) : a;
    }

    /// <summary>Rotation from Euler angles in <b>degrees</b> with Unity's convention (<c>Quaternion.Euler</c>): a
    /// rotation of <c>euler.Z</c> about Z, then <c>euler.X</c> about X, then <c>euler.Y</c> about Y (world axes),
    /// i.e. <c>q = qY·qX·qZ</c>.</summary>
    /// <param name="euler">Angles in degrees (X = pitch, Y = yaw, Z = roll).</param>
    /// <returns>A new unit quaternion; identity when an angle is NaN or infinite.</returns>
    public static MQuaternion FromEuler(MVector3 euler)
    {
        ArgumentNullException.ThrowIfNull(euler);
        if (!double.IsFinite(euler.X) || !double.IsFinite(euler.Y) || !double.IsFinite(euler.Z))
        {
            return Identity();
        }

        var qx = AngleAxisUnit(euler.X, 1, 0, 0);
        var qy = AngleAxisUnit(euler.Y, 0, 1, 0);
        var qz = AngleAxisUnit(euler.Z, 0, 0, 1);
        return Multiply(Multiply(qy, qx), qz);
    }

    /// <summary>Euler angles in <b>degrees</b> of <paramref name="q"/>, the inverse of <see cref="FromEuler"/> (Unity's
    /// convention, Z then X then Y).</summary>
    /// <param name="q">The rotation; it is normalised (as a copy) first, a zero quaternion counts as identity.</param>
    /// <returns>A new vector with every angle in [0, 360), like Unity's <c>eulerAngles</c>. X (pitch) is taken in
    /// [−90, 90] before wrapping; at ±90° pitch (gimbal lock) the roll is 0 and the whole turn about Y is reported as yaw.</returns>
    /// <remarks>MOSIM wraps with C#'s <c>% 360</c>, which keeps negative angles negative; these are wrapped to [0, 360) as Unity does.</remarks>
    public static MVector3 ToEuler(MQuaternion q)
    {
        var n = Normalized(q);
        double x = n.X, y = n.Y, z = n.Z, w = n.W;

        // Entries of the rotation matrix M = Ry·Rx·Rz that isolate each angle: m12 = −sin(pitch),
        // (m02, m22) = cos(pitch)·(sin(yaw), cos(yaw)), (m10, m11) = cos(pitch)·(sin(roll), cos(roll)).
        var m12 = 2 * ((y * z) - (w * x));
        var m02 = 2 * ((x * z) + (w * y));
        var m22 = 1 - (2 * ((x * x) + (y * y)));
        var cosPitch = System.Math.Sqrt((m02 * m02) + (m22 * m22));

        // atan2 keeps full precision near ±90° where asin(−m12) would lose half of the digits.
        var pitch = System.Math.Atan2(-m12, cosPitch);
        double yaw, roll;
        if (cosPitch < 1e-9)
        {
            // Gimbal lock: yaw and roll turn about the same axis, so the whole turn is reported as yaw.
            roll = 0;
            yaw = System.Math.Atan2(-2 * ((x * z) - (w * y)), 1 - (2 * ((y * y) + (z * z))));
        }
        else
        {
            yaw = System.Math.Atan2(m02, m22);
            roll = System.Math.Atan2(2 * ((x * y) + (w * z)), 1 - (2 * ((x * x) + (z * z))));
        }

        return new MVector3(Wrap360(pitch * RadToDeg), Wrap360(yaw * RadToDeg), Wrap360(roll * RadToDeg));
    }

    /// <summary>Rotation of <paramref name="angle"/> <b>degrees</b> about <paramref name="axis"/> (Unity's <c>Quaternion.AngleAxis</c>).</summary>
    /// <param name="angle">Angle in degrees.</param>
    /// <param name="axis">Rotation axis; need not be normalised.</param>
    /// <returns>A new unit quaternion; identity when the axis is zero or a value is not finite.</returns>
    public static MQuaternion AngleAxis(double angle, MVector3 axis)
    {
        ArgumentNullException.ThrowIfNull(axis);
        var length = MVector3Extensions.Length(axis);
        if (!(length > MVector3Extensions.ZeroLength) || !double.IsFinite(length) || !double.IsFinite(angle))
        {
            return Identity();
        }

        return AngleAxisUnit(angle, axis.X / length, axis.Y / length, axis.Z / length);
    }

    /// <summary>The shortest rotation that turns direction <paramref name="from"/> into direction <paramref name="to"/>
    /// (Unity's <c>Quaternion.FromToRotation</c>).</summary>
    /// <param name="from">Start direction; need not be normalised.</param>
    /// <param name="to">Target direction; need not be normalised.</param>
    /// <returns>A new unit quaternion. Identity when either vector is zero or they point the same way; for opposite
    /// directions a 180° turn about an axis perpendicular to <paramref name="from"/>.</returns>
    public static MQuaternion FromToRotation(MVector3 from, MVector3 to)
    {
        var a = MVector3Extensions.Normalize(from);
        var b = MVector3Extensions.Normalize(to);
        if (MVector3Extensions.Length(a) == 0 || MVector3Extensions.Length(b) == 0)
        {
            return Identity();
        }

        var dot = MVector3Extensions.Dot(a, b);
        if (dot > 1 - 1e-12)
        {
            return Identity();
        }

        if (dot < -1 + 1e-12)
        {
            // Any axis perpendicular to "from" gives a valid half turn; pick the world axis least aligned with it.
            var helper = System.Math.Abs(a.X) < 0.9 ? new MVector3(1, 0, 0) : new MVector3(0, 1, 0);
            var axis = MVector3Extensions.Normalize(MVector3Extensions.Cross(a, helper));
            return new MQuaternion(axis.X, axis.Y, axis.Z, 0);
        }

        var cross = MVector3Extensions.Cross(a, b);
        return Normalized(new MQuaternion(cross.X, cross.Y, cross.Z, 1 + dot));
    }

    /// <summary>Dot product of the four components.</summary>
    /// <param name="a">First quaternion.</param>
    /// <param name="b">Second quaternion.</param>
    /// <returns>The 4D scalar product.</returns>
    public static double Dot(MQuaternion a, MQuaternion b)
    {
        ArgumentNullException.ThrowIfNull(a);
        ArgumentNullException.ThrowIfNull(b);
        return (a.X * b.X) + (a.Y * b.Y) + (a.Z * b.Z) + (a.W * b.W);
    }

    /// <summary>Norm of the quaternion (1 for a rotation).</summary>
    /// <param name="quaternion">The quaternion.</param>
    /// <returns>The 4D length as <see cref="float"/> (MOSIM's return type).</returns>
    public static float Length(this MQuaternion quaternion)
    {
        return (float)System.Math.Sqrt(Dot(quaternion, quaternion));
    }

    /// <summary>Multiplies every component by <paramref name="scale"/>, <b>in place</b>.</summary>
    /// <param name="quaternion">The quaternion to change.</param>
    /// <param name="scale">Scale factor.</param>
    public static void Scale(this MQuaternion quaternion, float scale)
    {
        ArgumentNullException.ThrowIfNull(quaternion);
        quaternion.X *= scale;
        quaternion.Y *= scale;
        quaternion.Z *= scale;
        quaternion.W *= scale;
    }

    /// <summary>Normalises <paramref name="quaternion"/> to unit length, <b>in place</b> (the caller asked for it).</summary>
    /// <param name="quaternion">The quaternion to change.</param>
    /// <remarks>Deviation from MOSIM: a zero or non-finite quaternion becomes the identity (0, 0, 0, 1) instead of NaN.</remarks>
    public static void Normalize(this MQuaternion quaternion)
    {
        var n = Normalized(quaternion);
        quaternion.X = n.X;
        quaternion.Y = n.Y;
        quaternion.Z = n.Z;
        quaternion.W = n.W;
    }

    /// <summary>A normalised copy of <paramref name="quaternion"/>.</summary>
    /// <param name="quaternion">The quaternion; not changed.</param>
    /// <returns>A new unit quaternion; identity when <paramref name="quaternion"/> is zero or not finite.</returns>
    public static MQuaternion Normalized(this MQuaternion quaternion)
    {
        ArgumentNullException.ThrowIfNull(quaternion);
        var normSquared = Dot(quaternion, quaternion);
        if (!IsUsable(normSquared))
        {
            return Identity();
        }

        var norm = System.Math.Sqrt(normSquared);
        return new MQuaternion(quaternion.X / norm, quaternion.Y / norm, quaternion.Z / norm, quaternion.W / norm);
    }

    /// <summary>Copies <paramref name="quaternion"/>.</summary>
    /// <param name="quaternion">The quaternion, or null.</param>
    /// <returns>A new quaternion with the same components, or null when <paramref name="quaternion"/> is null.</returns>
    [return: NotNullIfNotNull(nameof(quaternion))]
    public static MQuaternion? Clone(this MQuaternion? quaternion)
    {
        return quaternion == null ? null : new MQuaternion(quaternion.X, quaternion.Y, quaternion.Z, quaternion.W);
    }

    /// <summary>The components as a list in the order [X, Y, Z, W] (the order of <c>MTransformUpdate.Rotation</c>;
    /// note that PostureData stores W first).</summary>
    /// <param name="quat">The quaternion.</param>
    /// <returns>A new list of four values.</returns>
    public static List<double> GetValues(this MQuaternion quat)
    {
        ArgumentNullException.ThrowIfNull(quat);
        return [quat.X, quat.Y, quat.Z, quat.W];
    }

    /// <summary>Builds a quaternion from <paramref name="values"/> in the order [X, Y, Z, W].</summary>
    /// <param name="values">At least four values.</param>
    /// <returns>A new quaternion.</returns>
    /// <exception cref="ArgumentException">Fewer than four values.</exception>
    public static MQuaternion ToMQuaternion(this List<double> values)
    {
        ArgumentNullException.ThrowIfNull(values);
        if (values.Count < 4)
        {
            throw new ArgumentException($"A quaternion needs 4 values (X, Y, Z, W), got {values.Count}.", nameof(values));
        }

        return new MQuaternion(values[0], values[1], values[2], values[3]);
    }

    private static bool IsUsable(double normSquared) => normSquared > ZeroNormSquared && double.IsFinite(normSquared);

    private static MQuaternion AngleAxisUnit(double angleDegrees, double x, double y, double z)
    {
        var half = angleDegrees * DegToRad / 2;
        var s = System.Math.Sin(half);
        return new MQuaternion(x * s, y * s, z * s, System.Math.Cos(half));
    }

    private static double Wrap360(double degrees)
    {
        var wrapped = degrees % 360.0;
        if (wrapped < 0)
        {
            wrapped += 360.0;
        }

        // A tiny negative angle can round up to exactly 360 after the addition.
        return wrapped >= 360.0 ? 0.0 : wrapped;
    }
}
