using MMIServices.CollisionDetection.Geometry;
using MMIStandard;

namespace MMIServices.CollisionDetection.Colliders;

/// <summary>One primitive of an <see cref="MCollider"/> tree, placed in the world.</summary>
/// <param name="Shape">The primitive in the MMI world frame.</param>
/// <param name="ColliderId">The <c>ID</c> of the collider it comes from (empty when the collider has none).</param>
/// <param name="SourceType">The collider type it was made from.</param>
/// <param name="IsApproximation">True when <paramref name="Shape"/> is a bounding box that contains the real collider
/// (cylinder, cone and mesh colliders), false when it is the collider itself.</param>
public readonly record struct ColliderPart(ConvexShape Shape, string ColliderId, MColliderType SourceType, bool IsApproximation);
