using MMICSharp.Common.Numerics;

namespace MMICSharp.Skeleton.Bvh;

// The BVH-specific bits of the conversion's math; the general value-type vector and quaternion are in Common.Numerics.
internal static class BvhMath
{
    public static Vector3D ToVector3D(this BvhVector v) => new(v.X, v.Y, v.Z);

    public static BvhVector ToBvh(this Vector3D v) => new(v.X, v.Y, v.Z);

    /// <summary>Angles in degrees (a, b, c) such that this rotation = R_z(a)·R_x(b)·R_y(c), BVH's usual ZXY order.</summary>
    public static (double Z, double X, double Y) ToEulerZxy(this QuaternionD rotation)
    {
        var q = rotation.Normalized();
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
