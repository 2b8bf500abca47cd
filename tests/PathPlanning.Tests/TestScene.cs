using Microsoft.Extensions.Logging;
using MMICSharp.Common.Numerics;
using MMIStandard;

namespace PathPlanning.Tests;

/// <summary>Scene objects as a target engine sends them, and an independent clearance check against the real shapes.</summary>
internal static class TestScene
{
    public static MVector XZ(double x, double z) => new() { Values = [x, z] };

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

    /// <summary>A table: a top 0.03 m thick whose upper face is at 0.75 m, and four legs.</summary>
    public static IEnumerable<MSceneObject> Table(string id, double x, double z, double width, double depth)
    {
        yield return Box(id + "-top", x, 0.735, z, width, 0.03, depth);
        foreach (var (sx, sz) in new[] { (-1, -1), (-1, 1), (1, -1), (1, 1) })
        {
            yield return Box($"{id}-leg{sx}{sz}", x + (sx * ((width / 2) - 0.03)), 0.36, z + (sz * ((depth / 2) - 0.03)), 0.05, 0.72, 0.05);
        }
    }

    /// <summary>The distance on the floor plane from a point to an upright (yaw-only) box's rectangle, computed in the
    /// box's own frame: independent of the library's footprints.</summary>
    public static double DistanceToUprightBox(double px, double pz, MSceneObject box)
    {
        var t = box.Transform;
        var q = new QuaternionD(t.Rotation.X, t.Rotation.Y, t.Rotation.Z, t.Rotation.W);
        var local = q.Conjugate * new Vector3D(px - t.Position.X, 0, pz - t.Position.Z);
        var size = box.Collider.BoxColliderProperties.Size;
        var dx = Math.Max(0, Math.Abs(local.X) - (Math.Abs(size.X) / 2));
        var dz = Math.Max(0, Math.Abs(local.Z) - (Math.Abs(size.Z) / 2));
        return Math.Sqrt((dx * dx) + (dz * dz));
    }

    /// <summary>Points every 1 cm along the path.</summary>
    public static IEnumerable<(double X, double Z)> Sample(IReadOnlyList<(double X, double Z)> corners)
    {
        for (var i = 1; i < corners.Count; i++)
        {
            var (ax, az) = corners[i - 1];
            var (bx, bz) = corners[i];
            var n = Math.Max(1, (int)Math.Ceiling(Math.Sqrt(((bx - ax) * (bx - ax)) + ((bz - az) * (bz - az))) / 0.01));
            for (var k = 0; k <= n; k++)
            {
                yield return (ax + ((bx - ax) * k / n), az + ((bz - az) * k / n));
            }
        }
    }

    /// <summary>The corners as MOSIM's locomotion MMU reads them: ParentToConstraint X/Z when point 0 has one, the
    /// TranslationConstraint interval centres otherwise.</summary>
    public static List<(double X, double Z)> ReadLikeMosim(MPathConstraint path)
    {
        var points = path.PolygonPoints;
        if (points.Count == 0)
        {
            return [];
        }

        return points[0].ParentToConstraint is not null
            ? points.Select(p => (p.ParentToConstraint.Position.X, p.ParentToConstraint.Position.Z)).ToList()
            : points.Select(p => ((p.TranslationConstraint.Limits.X.Min + p.TranslationConstraint.Limits.X.Max) / 2, (p.TranslationConstraint.Limits.Z.Min + p.TranslationConstraint.Limits.Z.Max) / 2)).ToList();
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
