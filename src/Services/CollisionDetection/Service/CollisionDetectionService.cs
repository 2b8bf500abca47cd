using Microsoft.Extensions.Logging;
using MMICSharp.Common;
using MMIServices.CollisionDetection.Colliders;
using MMIServices.CollisionDetection.ServiceSupport;
using MMIStandard;

namespace MMIServices.CollisionDetection.Service;

/// <summary>
/// MOSIM's <c>collisionDetectionService</c> (<see cref="MCollisionDetectionService.Iface"/>) in-process: whether two
/// colliders, each placed by its scene object's transform, collide, and the translation of A that separates them.
/// </summary>
/// <remarks>
/// <para>Colliders are read as <see cref="ColliderGeometry"/> describes (offsets, nested colliders, Unity's capsule
/// convention, bounding boxes for cylinders, cones and meshes). Box, sphere and capsule pairs are exact
/// (<see cref="Geometry.ShapeQueries"/>); shapes that only touch (overlap ≤ 1 nm) do not collide.</para>
/// <para><see cref="ComputePenetration"/> returns the vector by which <b>A</b> must move so that A and B no longer
/// overlap (it points away from B; move B by its negative instead to the same effect), the zero vector when they do
/// not collide. For one primitive each it is the exact minimal translation; for compound colliders see
/// <see cref="CompoundQueries"/>.</para>
/// <para>Bad input — a null collider or transform, NaN or infinite numbers, a zero rotation, missing type properties,
/// an unknown type, a tree deeper than 64 levels or larger than 200,000 colliders — is refused with a
/// <see cref="ColliderException"/> (an <see cref="ArgumentException"/>) whose message says what is wrong. The service
/// keeps no state and serves concurrent calls in parallel.</para>
/// </remarks>
public sealed class CollisionDetectionService : InProcessServiceBase, MCollisionDetectionService.Iface
{
    /// <summary>Creates the service.</summary>
    /// <param name="logger">Where refusals are logged (at Debug); none by default.</param>
    /// <param name="serviceId">The service ID for <see cref="InProcessServiceBase.GetDescription"/>; default
    /// <c>mmi.net:collisionDetectionService</c>.</param>
    /// <param name="addresses">Where a host serves it, for the description; none in-process.</param>
    public CollisionDetectionService(ILogger? logger = null, string? serviceId = null, IEnumerable<MIPAddress>? addresses = null)
        : base(ServiceNames.CollisionDetection, serviceId, addresses, logger)
    {
    }

    /// <summary>Whether A and B overlap by more than 1 nm.</summary>
    /// <param name="colliderA">Collider of A.</param>
    /// <param name="transformA">World pose of the scene object owning A.</param>
    /// <param name="colliderB">Collider of B.</param>
    /// <param name="transformB">World pose of the scene object owning B.</param>
    /// <returns>True when they collide.</returns>
    /// <exception cref="ColliderException">An argument cannot be turned into geometry.</exception>
    public bool CausesCollision(MCollider colliderA, MTransform transformA, MCollider colliderB, MTransform transformB)
    {
        var (a, b) = Parts(colliderA, transformA, colliderB, transformB);
        return CompoundQueries.Collide(a, b);
    }

    /// <summary>The translation of A (metres, world frame) that separates A from B; (0, 0, 0) when they do not collide.</summary>
    /// <param name="colliderA">Collider of A, the one that would be moved.</param>
    /// <param name="transformA">World pose of the scene object owning A.</param>
    /// <param name="colliderB">Collider of B.</param>
    /// <param name="transformB">World pose of the scene object owning B.</param>
    /// <returns>A new vector.</returns>
    /// <exception cref="ColliderException">An argument cannot be turned into geometry.</exception>
    public MVector3 ComputePenetration(MCollider colliderA, MTransform transformA, MCollider colliderB, MTransform transformB)
    {
        var (a, b) = Parts(colliderA, transformA, colliderB, transformB);
        var v = CompoundQueries.Penetration(a, b);
        return new MVector3(v.X, v.Y, v.Z);
    }

    /// <inheritdoc/>
    protected override IEnumerable<MParameter> DescribeParameters() => [];

    private (List<ColliderPart> A, List<ColliderPart> B) Parts(MCollider colliderA, MTransform transformA, MCollider colliderB, MTransform transformB)
    {
        try
        {
            return (ColliderGeometry.ToParts(colliderA, transformA), ColliderGeometry.ToParts(colliderB, transformB));
        }
        catch (ColliderException e)
        {
            Logger.LogDebug("Collision query refused ({Error}): {Message}", e.Error, e.Message);
            throw;
        }
    }
}
