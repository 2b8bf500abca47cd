using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Colliders;
using MMIServices.CollisionDetection.Geometry;
using MMIStandard;

namespace MMIServices.WalkPoints.Estimation;

/// <summary>The object to reach: its solids in the world, its position and the direction it faces.</summary>
public sealed class WalkTarget
{
    /// <summary>Creates a target.</summary>
    /// <param name="id">The scene object's ID.</param>
    /// <param name="parts">Its solids (at least one; a point is a sphere of radius 0).</param>
    /// <param name="center">Its position (metres, world).</param>
    /// <param name="forward">Its forward direction (its rotation applied to +Z).</param>
    public WalkTarget(string id, IEnumerable<ConvexShape> parts, Vector3D center, Vector3D forward)
    {
        ArgumentNullException.ThrowIfNull(parts);
        Id = id ?? "";
        Parts = parts.ToArray();
        if (Parts.Count == 0)
        {
            throw new ArgumentException("A walk target needs at least one solid.", nameof(parts));
        }

        Center = center;
        Forward = forward;
    }

    /// <summary>The scene object's ID.</summary>
    public string Id { get; }

    /// <summary>Its solids.</summary>
    public IReadOnlyList<ConvexShape> Parts { get; }

    /// <summary>Its position (metres, world).</summary>
    public Vector3D Center { get; }

    /// <summary>Its forward direction.</summary>
    public Vector3D Forward { get; }

    /// <summary>The target of a scene object: its collider's parts, or the point at its position when it has no collider.</summary>
    /// <param name="sceneObject">The scene object.</param>
    /// <returns>The target.</returns>
    /// <exception cref="ColliderException">Its transform or collider cannot be used.</exception>
    public static WalkTarget FromSceneObject(MSceneObject sceneObject)
    {
        ArgumentNullException.ThrowIfNull(sceneObject);
        var id = sceneObject.ID ?? "";
        var (position, rotation) = ColliderGeometry.ReadPose(sceneObject.Transform, id);
        var parts = sceneObject.Collider is null
            ? [ConvexShape.Sphere(position, 0)]
            : ColliderGeometry.ToParts(sceneObject.Collider, sceneObject.Transform).Select(p => p.Shape).ToList();
        return new WalkTarget(id, parts, position, rotation * Vector3D.UnitZ);
    }
}
