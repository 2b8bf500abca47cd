using MMIServices.CollisionDetection.Colliders;
using MMIServices.CollisionDetection.Geometry;

namespace MMIServices.CollisionDetection.Floor;

/// <summary>One collider part of a scene object that reaches into the walking band, with its footprint.</summary>
/// <param name="ObjectId">The scene object's ID.</param>
/// <param name="ObjectName">The scene object's name (for messages).</param>
/// <param name="Part">The collider part in the world.</param>
/// <param name="Footprint">Its footprint in the band.</param>
public sealed record FloorObstacle(string ObjectId, string ObjectName, ColliderPart Part, Footprint Footprint)
{
    /// <summary>The part's solid.</summary>
    public ConvexShape Shape => Part.Shape;
}
