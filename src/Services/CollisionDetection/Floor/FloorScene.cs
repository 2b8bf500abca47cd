using MMIServices.CollisionDetection.Colliders;
using MMIStandard;

namespace MMIServices.CollisionDetection.Floor;

/// <summary>One collider part of a scene object, whatever its height.</summary>
/// <param name="ObjectId">The scene object's ID.</param>
/// <param name="Part">The part in the world.</param>
public readonly record struct SceneSolid(string ObjectId, ColliderPart Part);

/// <summary>
/// The scene objects of a call sorted for walking: the collider parts that reach into the walking band (the
/// obstacles, with their footprints) and all collider parts (for line-of-sight tests at any height).
/// </summary>
/// <remarks>
/// The rule: a scene object is an obstacle where a part of its collider lies strictly between the band's bottom (the
/// floor clearance) and top (the person's height). A table top at 0.72–0.75 m is an obstacle; the floor slab, and a
/// lamp hanging at 2.5 m above a 1.75 m person, are not. Objects without a collider are never obstacles. Each
/// collider part is judged by itself, so a table's legs and top are separate obstacles.
/// </remarks>
public sealed class FloorScene
{
    private FloorScene(List<FloorObstacle> obstacles, List<SceneSolid> solids, int withoutCollider, FloorBand band)
    {
        Obstacles = obstacles;
        Solids = solids;
        ObjectsWithoutCollider = withoutCollider;
        Band = band;
    }

    /// <summary>The band the obstacles were selected for.</summary>
    public FloorBand Band { get; }

    /// <summary>The collider parts that reach into the band, with their footprints.</summary>
    public IReadOnlyList<FloorObstacle> Obstacles { get; }

    /// <summary>Every collider part of every included object, at any height.</summary>
    public IReadOnlyList<SceneSolid> Solids { get; }

    /// <summary>How many included scene objects had no collider.</summary>
    public int ObjectsWithoutCollider { get; }

    /// <summary>Sorts scene objects into obstacles of the band.</summary>
    /// <param name="sceneObjects">The scene objects; null counts as an empty scene.</param>
    /// <param name="band">The heights the person occupies.</param>
    /// <param name="include">Which objects to consider (e.g. all but the walk target); all when null.</param>
    /// <returns>The sorted scene.</returns>
    /// <exception cref="ArgumentException">An entry is null.</exception>
    /// <exception cref="ColliderException">An object's transform or collider cannot be used; the message names the
    /// object.</exception>
    public static FloorScene Build(IEnumerable<MSceneObject>? sceneObjects, FloorBand band, Func<MSceneObject, bool>? include = null)
    {
        var obstacles = new List<FloorObstacle>();
        var solids = new List<SceneSolid>();
        var withoutCollider = 0;
        var parts = new List<ColliderPart>();
        var index = -1;
        foreach (var sceneObject in sceneObjects ?? [])
        {
            index++;
            if (sceneObject is null)
            {
                throw new ArgumentException($"sceneObjects[{index}] is null.", nameof(sceneObjects));
            }

            if (include is not null && !include(sceneObject))
            {
                continue;
            }

            if (sceneObject.Collider is null)
            {
                withoutCollider++;
                continue;
            }

            var id = sceneObject.ID ?? "";
            parts.Clear();
            try
            {
                ColliderGeometry.AppendParts(sceneObject.Collider, sceneObject.Transform, parts);
            }
            catch (ColliderException e)
            {
                throw new ColliderException(e.Error, id, $"Scene object {ColliderGeometry.Name(id)} ({sceneObject.Name}) at sceneObjects[{index}]: {e.Message}", nameof(sceneObjects));
            }

            foreach (var part in parts)
            {
                solids.Add(new SceneSolid(id, part));
                if (Footprint.Of(part.Shape, band) is { } footprint)
                {
                    obstacles.Add(new FloorObstacle(id, sceneObject.Name ?? "", part, footprint));
                }
            }
        }

        return new FloorScene(obstacles, solids, withoutCollider, band);
    }
}
