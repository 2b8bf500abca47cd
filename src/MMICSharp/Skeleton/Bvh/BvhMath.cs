using MMIStandard;

namespace MMICSharp.Skeleton.Bvh;

// Value-type double math for the conversion; the MMI structs are mutable heap objects and MQuaternionExtensions
// allocates on every call, which is needlessly slow for whole clips.
internal readonly record struct Vec(double X, double Y, double Z)
{
    public static readonly Vec Zero = new(0, 0, 0);

    public static Vec operator +(Vec a, Vec b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);

    public static Vec operator -(Vec a, Vec b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);

    public static Vec operator *(Vec a, double s) => new(a.X * s, a.Y * s, a.Z * s);

    public static Vec From(MVector3? v) => v is null ? Zero : new(v.X, v.Y, v.Z);

    public static Vec From(BvhVector v) => new(v.X, v.Y, v.Z);

    public BvhVector ToBvh() => new(X, Y, Z);

    // Reflection through the YZ plane: the change between Unity's left-handed and BVH's right-handed axes.
    public Vec MirrorX() => new(-X, Y, Z);
}

internal readonly record struct Quat(double X, double Y, double Z, double W)
{
    public static readonly Quat Identity = new(0, 0, 0, 1);

    public static Quat operator *(Quat a, Quat b) => new(
        (a.W * b.X) + (a.X * b.W) + (a.Y * b.Z) - (a.Z * b.Y),
        (a.W * b.Y) - (a.X * b.Z) + (a.Y * b.W) + (a.Z * b.X),
        (a.W * b.Z) + (a.X * b.Y) - (a.Y * b.X) + (a.Z * b.W),
        (a.W * b.W) - (a.X * b.X) - (a.Y * b.Y) - (a.Z * b.Z));

    public static Vec operator *(Quat q, Vec v)
    {
        var ux = q.X;
        var uy = q.Y;
        var uz = q.Z;
        var tx = 2 * ((uy * v.Z) - (uz * v.Y));
        var ty = 2 * ((uz * v.X) - (ux * v.Z));
        var tz = 2 * ((ux * v.Y) - (uy * v.X));
        return new Vec(
            v.X + (q.W * tx) + ((uy * tz) - (uz * ty)),
            v.Y + (q.W * ty) + ((uz * tx) - (ux * tz)),
            v.Z + (q.W * tz) + ((ux * ty) - (uy * tx)));
    }

    public Quat Inverse
    {
        get
        {
            var n = (X * X) + (Y * Y) + (Z * Z) + (W * W);
            return new Quat(-X / n, -Y / n, -Z / n, W / n);
        }
    }

    public Quat Normalized()
    {
        var n = Math.Sqrt((X * X) + (Y * Y) + (Z * Z) + (W * W));
        return n > 0 ? new Quat(X / n, Y / n, Z / n, W / n) : Identity;
    }

    // Conjugation by the X reflection: the same physical rotation seen in mirrored axes.
    public Quat MirrorX() => new(X, -Y, -Z, W);

    public static Quat From(MQuaternion? q) => q is null ? Identity : new(q.X, q.Y, q.Z, q.W);

    public static Quat Axis(int axis, double degrees)
    {
        var half = degrees * Math.PI / 360.0;
        var s = Math.Sin(half);
        var c = Math.Cos(half);
        return axis switch
        {
            0 => new Quat(s, 0, 0, c),
            1 => new Quat(0, s, 0, c),
            _ => new Quat(0, 0, s, c),
        };
    }

    /// <summary>Angles in degrees (a, b, c) such that this rotation = R_z(a)·R_x(b)·R_y(c), BVH's usual ZXY order.</summary>
    public (double Z, double X, double Y) ToEulerZxy()
    {
        var q = Normalized();
        double x = q.X, y = q.Y, z = q.Z, w = q.W;
        var r01 = 2 * ((x * y) - (w * z));
        var r11 = 1 - (2 * ((x * x) + (z * z)));
        var r21 = 2 * ((y * z) + (w * x));
        var r20 = 2 * ((x * z) - (w * y));
        var r22 = 1 - (2 * ((x * x) + (y * y)));
        var r00 = 1 - (2 * ((y * y) + (z * z)));
        var r10 = 2 * ((x * y) + (w * z));
        var cx = Math.Sqrt((r01 * r01) + (r11 * r11));
        var ax = Math.Atan2(r21, cx);
        double az, ay;
        if (cx > 1e-9)
        {
            az = Math.Atan2(-r01, r11);
            ay = Math.Atan2(-r20, r22);
        }
        else
        {
            // Gimbal lock: only the sum of the Z and Y turns is defined; put it all on Z.
            ay = 0;
            az = Math.Atan2(r10, r00);
        }

        const double toDeg = 180.0 / Math.PI;
        return (az * toDeg, ax * toDeg, ay * toDeg);
    }
}
