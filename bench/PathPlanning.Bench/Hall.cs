using MMICSharp.Common.Numerics;
using MMIStandard;

namespace PathPlanning.Bench;

/// <summary>One obstacle as the bench drew it: the raw numbers the checker uses, and the scene object the service gets.</summary>
internal sealed record Obstacle(string Kind, MSceneObject SceneObject)
{
    // Upright box (yaw only): centre, yaw, half extents.
    public Vector3D Center { get; init; }

    public double Yaw { get; init; }

    public Vector3D Half { get; init; }

    // Sphere and capsule: core segment and radius (a sphere has A == B).
    public Vector3D A { get; init; }

    public Vector3D B { get; init; }

    public double Radius { get; init; }
}

/// <summary>A 20 × 20 m hall: a floor slab, upright boxes of random size and yaw (some raised like table tops and
/// shelves, some hung above head height), spheres at random heights, and vertical, lying and tilted capsules.</summary>
internal static class Hall
{
    public const double Size = 20;

    public static List<Obstacle> Generate(int count, int seed)
    {
        var random = new Random(seed);
        double U(double lo, double hi) => lo + (random.NextDouble() * (hi - lo));
        var obstacles = new List<Obstacle>(count);
        for (var i = 0; i < count; i++)
        {
            var id = "o" + i;
            var x = U(0, Size);
            var z = U(0, Size);
            var roll = random.NextDouble();
            if (roll < 0.45)
            {
                var half = new Vector3D(U(0.1, 0.75), 0, U(0.1, 0.75));
                double bottom, height;
                var placement = random.NextDouble();
                if (placement < 0.75)
                {
                    (bottom, height) = (0, U(0.3, 2.0));
                }
                else if (placement < 0.9)
                {
                    (bottom, height) = (U(0.7, 1.2), U(0.03, 0.3));
                }
                else
                {
                    (bottom, height) = (U(1.9, 2.5), U(0.05, 0.5));
                }

                half = half with { Y = height / 2 };
                var centre = new Vector3D(x, bottom + (height / 2), z);
                var yaw = U(0, 360);
                var q = QuaternionD.FromCoordinateAxisDegrees(1, yaw);
                var so = Object(id, centre, q, new MCollider(id, MColliderType.Box) { BoxColliderProperties = new MBoxColliderProperties(new MVector3(half.X * 2, half.Y * 2, half.Z * 2)) });
                obstacles.Add(new Obstacle("box", so) { Center = centre, Yaw = yaw, Half = half });
            }
            else if (roll < 0.7)
            {
                var r = U(0.1, 0.6);
                var centre = new Vector3D(x, U(r, 2.6), z);
                var so = Object(id, centre, QuaternionD.Identity, new MCollider(id, MColliderType.Sphere) { SphereColliderProperties = new MSphereColliderProperties(r) });
                obstacles.Add(new Obstacle("sphere", so) { A = centre, B = centre, Radius = r });
            }
            else
            {
                var r = U(0.05, 0.35);
                var height = U(2 * r, 2.5);
                var orientation = random.NextDouble();
                Vector3D axis;
                double centreY;
                if (orientation < 0.5)
                {
                    axis = Vector3D.UnitY;
                    centreY = height / 2;
                }
                else if (orientation < 0.75)
                {
                    var a = U(0, Math.PI);
                    axis = new Vector3D(Math.Cos(a), 0, Math.Sin(a));
                    centreY = U(r, 2.2);
                }
                else
                {
                    axis = new Vector3D(U(-1, 1), U(-1, 1), U(-1, 1)).Normalized();
                    centreY = U(0, 2.2);
                }

                if (axis.LengthSquared < 0.5)
                {
                    axis = Vector3D.UnitY;
                }

                var centre = new Vector3D(x, centreY, z);
                var halfCore = Math.Max(0, (height / 2) - r);
                var collider = new MCollider(id, MColliderType.Capsule)
                {
                    CapsuleColliderProperties = new MCapsuleColliderProperties(r, height) { MainAxis = new MVector3(axis.X, axis.Y, axis.Z) },
                };
                var so = Object(id, centre, QuaternionD.Identity, collider);
                obstacles.Add(new Obstacle("capsule", so) { A = centre - (axis * halfCore), B = centre + (axis * halfCore), Radius = r });
            }
        }

        return obstacles;
    }

    /// <summary>The floor slab under the hall: a collider whose top is at y = 0, never an obstacle.</summary>
    public static MSceneObject Floor() =>
        Object("floor", new Vector3D(Size / 2, -0.05, Size / 2), QuaternionD.Identity, new MCollider("floor", MColliderType.Box) { BoxColliderProperties = new MBoxColliderProperties(new MVector3(Size + 2, 0.1, Size + 2)) });

    private static MSceneObject Object(string id, Vector3D position, QuaternionD rotation, MCollider collider) =>
        new(id, id, new MTransform(id, new MVector3(position.X, position.Y, position.Z), new MQuaternion(rotation.X, rotation.Y, rotation.Z, rotation.W)))
        {
            Collider = collider,
        };
}
