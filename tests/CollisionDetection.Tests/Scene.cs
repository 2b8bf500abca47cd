using MMICSharp.Common.Numerics;
using MMIStandard;

namespace CollisionDetection.Tests;

/// <summary>Builders for colliders and transforms as a scene would send them.</summary>
internal static class Scene
{
    public static MTransform At(double x, double y, double z, QuaternionD? rotation = null)
    {
        var q = rotation ?? QuaternionD.Identity;
        return new MTransform("t", new MVector3(x, y, z), new MQuaternion(q.X, q.Y, q.Z, q.W));
    }

    public static QuaternionD Yaw(double degrees) => QuaternionD.FromCoordinateAxisDegrees(1, degrees);

    public static QuaternionD AboutX(double degrees) => QuaternionD.FromCoordinateAxisDegrees(0, degrees);

    public static QuaternionD AboutZ(double degrees) => QuaternionD.FromCoordinateAxisDegrees(2, degrees);

    public static MCollider Box(double sx, double sy, double sz, string id = "box") =>
        new(id, MColliderType.Box) { BoxColliderProperties = new MBoxColliderProperties(new MVector3(sx, sy, sz)) };

    public static MCollider Sphere(double radius, string id = "sphere") =>
        new(id, MColliderType.Sphere) { SphereColliderProperties = new MSphereColliderProperties(radius) };

    public static MCollider Capsule(double radius, double height, MVector3? mainAxis = null, string id = "capsule")
    {
        var properties = new MCapsuleColliderProperties(radius, height);
        if (mainAxis is not null)
        {
            properties.MainAxis = mainAxis;
        }

        return new MCollider(id, MColliderType.Capsule) { CapsuleColliderProperties = properties };
    }

    public static MCollider WithOffset(this MCollider collider, double x, double y, double z, QuaternionD? rotation = null)
    {
        collider.PositionOffset = new MVector3(x, y, z);
        if (rotation is { } q)
        {
            collider.RotationOffset = new MQuaternion(q.X, q.Y, q.Z, q.W);
        }

        return collider;
    }

    public static MCollider Group(string id, params MCollider[] children) =>
        new(id, MColliderType.Custom) { Colliders = [.. children] };

    public static Vector3D V(MVector3 v) => new(v.X, v.Y, v.Z);
}
