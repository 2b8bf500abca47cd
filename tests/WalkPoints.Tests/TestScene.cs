using Microsoft.Extensions.Logging;
using MMICSharp.Common.Numerics;
using MMIStandard;

namespace WalkPoints.Tests;

/// <summary>Scene objects, and independent checks of stand points against the raw numbers of the scene.</summary>
internal static class TestScene
{
    public static MSceneObject Box(string id, double x, double y, double z, double sx, double sy, double sz, double yawDegrees = 0)
    {
        var q = QuaternionD.FromCoordinateAxisDegrees(1, yawDegrees);
        return new MSceneObject(id, id, new MTransform(id, new MVector3(x, y, z), new MQuaternion(q.X, q.Y, q.Z, q.W)))
        {
            Collider = new MCollider(id, MColliderType.Box) { BoxColliderProperties = new MBoxColliderProperties(new MVector3(sx, sy, sz)) },
        };
    }

    public static MSceneObject Sphere(string id, double x, double y, double z, double radius) =>
        new(id, id, new MTransform(id, new MVector3(x, y, z), MQuaternion.Identity))
        {
            Collider = new MCollider(id, MColliderType.Sphere) { SphereColliderProperties = new MSphereColliderProperties(radius) },
        };

    /// <summary>A table whose top's upper face is at 0.75 m, with four legs.</summary>
    public static List<MSceneObject> Table(double x, double z, double width, double depth) =>
    [
        Box("top", x, 0.735, z, width, 0.03, depth),
        .. new[] { (-1, -1), (-1, 1), (1, -1), (1, 1) }.Select(s => Box($"leg{s.Item1}{s.Item2}", x + (s.Item1 * ((width / 2) - 0.03)), 0.36, z + (s.Item2 * ((depth / 2) - 0.03)), 0.05, 0.72, 0.05)),
    ];

    /// <summary>Floor distance from a point to an upright box's rectangle, in the box's frame.</summary>
    public static double FloorDistance(double px, double pz, MSceneObject box)
    {
        var t = box.Transform;
        var q = new QuaternionD(t.Rotation.X, t.Rotation.Y, t.Rotation.Z, t.Rotation.W);
        var local = q.Conjugate * new Vector3D(px - t.Position.X, 0, pz - t.Position.Z);
        var size = box.Collider.BoxColliderProperties.Size;
        var dx = Math.Max(0, Math.Abs(local.X) - (size.X / 2));
        var dz = Math.Max(0, Math.Abs(local.Z) - (size.Z / 2));
        return Math.Sqrt((dx * dx) + (dz * dz));
    }

    /// <summary>Whether a person of the given proportions standing at the walk point, turned as it says, reaches an
    /// axis-aligned box with one of their shoulders anywhere on the documented bend (from standing down to the squat
    /// height and forward): sampled along it, independent of the library.</summary>
    public static bool Reaches(MWalkPoint point, Vector3D boxCentre, Vector3D boxHalf, double shoulderHeight, double crouchHeight, double crouchForward, double halfWidth, double arm)
    {
        var t = point.PositionConstraint.ParentToConstraint;
        var q = new QuaternionD(t.Rotation.X, t.Rotation.Y, t.Rotation.Z, t.Rotation.W);
        var right = q * Vector3D.UnitX;
        var ahead = q * Vector3D.UnitZ;
        foreach (var side in new[] { 1.0, -1.0 })
        {
            for (var k = 0; k <= 400; k++)
            {
                var h = shoulderHeight + ((crouchHeight - shoulderHeight) * k / 400);
                var s = new Vector3D(t.Position.X, h, t.Position.Z) + (right * (side * halfWidth)) + (ahead * (crouchForward * k / 400));
                var d = new Vector3D(
                    Math.Max(0, Math.Abs(s.X - boxCentre.X) - boxHalf.X),
                    Math.Max(0, Math.Abs(s.Y - boxCentre.Y) - boxHalf.Y),
                    Math.Max(0, Math.Abs(s.Z - boxCentre.Z) - boxHalf.Z)).Length;
                if (d <= arm + 1e-6)
                {
                    return true;
                }
            }
        }

        return false;
    }

    public static Vector3D Forward(MWalkPoint point)
    {
        var r = point.PositionConstraint.ParentToConstraint.Rotation;
        return new QuaternionD(r.X, r.Y, r.Z, r.W) * Vector3D.UnitZ;
    }
}

/// <summary>Keeps what is logged.</summary>
internal sealed class ListLogger : ILogger
{
    public List<(LogLevel Level, string Message)> Entries { get; } = [];

    public IDisposable? BeginScope<TState>(TState state)
        where TState : notnull => null;

    public bool IsEnabled(LogLevel logLevel) => true;

    public void Log<TState>(LogLevel logLevel, EventId eventId, TState state, Exception? exception, Func<TState, Exception?, string> formatter)
    {
        lock (Entries)
        {
            Entries.Add((logLevel, formatter(state, exception)));
        }
    }
}
