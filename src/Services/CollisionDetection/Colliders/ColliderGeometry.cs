using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Geometry;
using MMIStandard;

namespace MMIServices.CollisionDetection.Colliders;

/// <summary>
/// Turns an <see cref="MCollider"/> of a scene object, placed by the object's <see cref="MTransform"/>, into world-space
/// <see cref="ConvexShape"/>s, and refuses colliders that cannot be (with a <see cref="ColliderException"/>).
/// </summary>
/// <remarks>
/// <para>The conventions are those of MOSIM's Unity target engine (<c>MMISceneObject</c>, <c>UnityColliderFactory</c>):</para>
/// <list type="bullet">
/// <item>The transform's <c>Position</c> and <c>Rotation</c> are world values (also when <c>Parent</c> is set, which is
/// therefore ignored). The rotation is normalised; a zero one is refused.</item>
/// <item>A collider's frame is the object's frame followed by its own <c>PositionOffset</c> (in the object's rotated
/// frame, metres, already scaled — Unity's collider <c>center</c> × scale) and <c>RotationOffset</c> (both optional:
/// zero and identity when absent). Nested <c>Colliders</c> are placed the same way relative to their parent
/// collider's frame, so a tree is a hierarchy of frames; they add to the parent's own shape.</item>
/// <item>Box: <c>Size</c> is the full edge length along the frame's X, Y, Z (a negative component, as a mirrored Unity
/// object gives, counts as its absolute value). Sphere: <c>Radius</c>. Capsule: Unity's convention — <c>Height</c> is
/// the total length including both caps, along <c>MainAxis</c> of the frame when given and local Y otherwise; a height
/// below twice the radius is a sphere.</item>
/// <item>Conservative approximations, flagged <see cref="ColliderPart.IsApproximation"/>: a cylinder and a cone
/// (<c>Radius</c>, <c>Height</c>, axis local Y, centred on the frame's origin) become their bounding box (2r × h × 2r); a
/// mesh becomes the bounding box of its vertices (given in the collider's frame) in that frame. Each contains the
/// real shape, so a reported collision may be a near miss but a missed collision cannot happen.</item>
/// <item><c>Custom</c> has no geometry of its own: it is accepted only as a group of nested colliders. Any other
/// unknown <c>Type</c> value is refused.</item>
/// </list>
/// Trees deeper than <see cref="MaxNestingDepth"/> or with more than <see cref="MaxColliders"/> colliders are refused,
/// so a cyclic or enormous tree costs bounded time and memory.
/// </remarks>
public static class ColliderGeometry
{
    /// <summary>The deepest nesting of <c>Colliders</c> accepted (the top collider is depth 0). Thrift's own decoder stops
    /// at the same depth.</summary>
    public const int MaxNestingDepth = 64;

    /// <summary>The most colliders (nodes of one tree, groups included) accepted.</summary>
    public const int MaxColliders = 200_000;

    /// <summary>The world-space parts of a collider.</summary>
    /// <param name="collider">The collider.</param>
    /// <param name="transform">The world pose of the scene object that owns it.</param>
    /// <returns>A new list with at least one part.</returns>
    /// <exception cref="ColliderException">The collider or transform is null, has non-finite numbers or cannot be
    /// turned into geometry (see <see cref="ColliderError"/>).</exception>
    public static List<ColliderPart> ToParts(MCollider collider, MTransform transform)
    {
        var parts = new List<ColliderPart>();
        AppendParts(collider, transform, parts);
        return parts;
    }

    /// <summary>Adds the world-space parts of a collider to <paramref name="parts"/>.</summary>
    /// <param name="collider">The collider.</param>
    /// <param name="transform">The world pose of the scene object that owns it.</param>
    /// <param name="parts">Where the parts are added.</param>
    /// <exception cref="ColliderException">See <see cref="ToParts"/>.</exception>
    public static void AppendParts(MCollider collider, MTransform transform, List<ColliderPart> parts)
    {
        ArgumentNullException.ThrowIfNull(parts);
        if (collider is null)
        {
            throw new ColliderException(ColliderError.MissingCollider, null, "The collider is null.", nameof(collider));
        }

        var (position, rotation) = ReadPose(transform, collider.ID);
        var stack = new Stack<(MCollider Node, Vector3D Position, QuaternionD Rotation, int Depth)>();
        stack.Push((collider, position, rotation, 0));
        var visited = 0;
        while (stack.Count > 0)
        {
            var (node, framePosition, frameRotation, depth) = stack.Pop();
            if (++visited > MaxColliders)
            {
                throw new ColliderException(ColliderError.TooManyColliders, collider.ID, $"Collider {Name(collider.ID)} has more than {MaxColliders} nested colliders.");
            }

            var offset = node.PositionOffset is null ? Vector3D.Zero : ReadVector(node.PositionOffset, node.ID, "PositionOffset");
            var rotationOffset = node.RotationOffset is null ? QuaternionD.Identity : ReadRotation(node.RotationOffset, node.ID, "RotationOffset");
            var nodePosition = framePosition + (frameRotation * offset);
            var nodeRotation = (frameRotation * rotationOffset).Normalized();
            AddOwnShape(node, nodePosition, nodeRotation, parts);

            if (node.Colliders is { Count: > 0 } children)
            {
                if (depth + 1 > MaxNestingDepth)
                {
                    throw new ColliderException(ColliderError.TooDeep, node.ID, $"Collider {Name(node.ID)} nests colliders deeper than {MaxNestingDepth} levels (or contains itself).");
                }

                for (var i = children.Count - 1; i >= 0; i--)
                {
                    var child = children[i] ?? throw new ColliderException(ColliderError.MissingCollider, node.ID, $"Collider {Name(node.ID)} has a null entry at Colliders[{i}].");
                    stack.Push((child, nodePosition, nodeRotation, depth + 1));
                }
            }
        }
    }

    /// <summary>Reads a world pose, refusing null parts, non-finite numbers and zero rotations.</summary>
    /// <param name="transform">The transform.</param>
    /// <param name="owner">The ID of the collider or object it belongs to, for the message.</param>
    /// <returns>The position (metres) and the normalised rotation.</returns>
    /// <exception cref="ColliderException">The transform cannot be used.</exception>
    public static (Vector3D Position, QuaternionD Rotation) ReadPose(MTransform transform, string? owner)
    {
        if (transform is null)
        {
            throw new ColliderException(ColliderError.MissingTransform, owner, $"The transform of {Name(owner)} is null.", nameof(transform));
        }

        if (transform.Position is null || transform.Rotation is null)
        {
            throw new ColliderException(ColliderError.MissingTransform, owner, $"The transform of {Name(owner)} has no {(transform.Position is null ? "Position" : "Rotation")}.", nameof(transform));
        }

        return (ReadVector(transform.Position, owner, "Transform.Position"), ReadRotation(transform.Rotation, owner, "Transform.Rotation"));
    }

    private static void AddOwnShape(MCollider node, Vector3D position, QuaternionD rotation, List<ColliderPart> parts)
    {
        var id = node.ID ?? "";
        switch (node.Type)
        {
            case MColliderType.Box:
            {
                var size = Require(node.BoxColliderProperties, node, "BoxColliderProperties").Size
                    ?? throw new ColliderException(ColliderError.MissingProperties, id, $"Box collider {Name(id)} has no Size.");
                var s = ReadVector(size, id, "BoxColliderProperties.Size");
                var half = new Vector3D(Math.Abs(s.X) / 2, Math.Abs(s.Y) / 2, Math.Abs(s.Z) / 2);
                parts.Add(new ColliderPart(ConvexShape.Box(position, rotation, half), id, node.Type, false));
                break;
            }

            case MColliderType.Sphere:
            {
                var radius = ReadSize(Require(node.SphereColliderProperties, node, "SphereColliderProperties").Radius, id, "Radius");
                parts.Add(new ColliderPart(ConvexShape.Sphere(position, radius), id, node.Type, false));
                break;
            }

            case MColliderType.Capsule:
            {
                var properties = Require(node.CapsuleColliderProperties, node, "CapsuleColliderProperties");
                var radius = ReadSize(properties.Radius, id, "Radius");
                var height = ReadSize(properties.Height, id, "Height");
                var axis = Vector3D.UnitY;
                if (properties.MainAxis is not null)
                {
                    axis = ReadVector(properties.MainAxis, id, "MainAxis");
                    if (axis.Length < 1e-9)
                    {
                        throw new ColliderException(ColliderError.InvalidMainAxis, id, $"Capsule collider {Name(id)} has a zero MainAxis.");
                    }

                    axis = axis.Normalized();
                }

                var halfCore = Math.Max(0, (height / 2) - radius);
                var worldAxis = rotation * axis * halfCore;
                parts.Add(new ColliderPart(ConvexShape.Capsule(position - worldAxis, position + worldAxis, radius), id, node.Type, false));
                break;
            }

            case MColliderType.Cylinder:
            {
                var properties = Require(node.CylinderColliderProperties, node, "CylinderColliderProperties");
                AddBoundingBox(properties.Radius, properties.Height, node, position, rotation, parts);
                break;
            }

            case MColliderType.Cone:
            {
                var properties = Require(node.ConeColliderProperties, node, "ConeColliderProperties");
                AddBoundingBox(properties.Radius, properties.Height, node, position, rotation, parts);
                break;
            }

            case MColliderType.Mesh:
                AddMeshBounds(Require(node.MeshColliderProperties, node, "MeshColliderProperties"), id, position, rotation, parts);
                break;

            case MColliderType.Custom:
                if (node.Colliders is not { Count: > 0 })
                {
                    throw new ColliderException(ColliderError.UnsupportedType, id, $"Custom collider {Name(id)} has no geometry: a Custom collider is accepted only as a group of nested Colliders.");
                }

                break;

            default:
                throw new ColliderException(ColliderError.UnsupportedType, id, $"Collider {Name(id)} has the unknown type {(int)node.Type}; known are Box, Sphere, Capsule, Cone, Cylinder, Mesh and Custom (a group).");
        }
    }

    private static void AddBoundingBox(double radiusValue, double heightValue, MCollider node, Vector3D position, QuaternionD rotation, List<ColliderPart> parts)
    {
        var id = node.ID ?? "";
        var radius = ReadSize(radiusValue, id, "Radius");
        var height = ReadSize(heightValue, id, "Height");
        parts.Add(new ColliderPart(ConvexShape.Box(position, rotation, new Vector3D(radius, height / 2, radius)), id, node.Type, true));
    }

    private static void AddMeshBounds(MMeshColliderProperties mesh, string id, Vector3D position, QuaternionD rotation, List<ColliderPart> parts)
    {
        if (mesh.Vertices is not { Count: > 0 } vertices)
        {
            throw new ColliderException(ColliderError.InvalidMesh, id, $"Mesh collider {Name(id)} has no vertices.");
        }

        var min = new Vector3D(double.PositiveInfinity, double.PositiveInfinity, double.PositiveInfinity);
        var max = new Vector3D(double.NegativeInfinity, double.NegativeInfinity, double.NegativeInfinity);
        for (var i = 0; i < vertices.Count; i++)
        {
            var v = vertices[i] is null
                ? throw new ColliderException(ColliderError.InvalidMesh, id, $"Mesh collider {Name(id)} has a null vertex at index {i}.")
                : ReadVector(vertices[i], id, "a mesh vertex");
            min = new Vector3D(Math.Min(min.X, v.X), Math.Min(min.Y, v.Y), Math.Min(min.Z, v.Z));
            max = new Vector3D(Math.Max(max.X, v.X), Math.Max(max.Y, v.Y), Math.Max(max.Z, v.Z));
        }

        if (mesh.Triangles is { } triangles)
        {
            if (triangles.Count % 3 != 0)
            {
                throw new ColliderException(ColliderError.InvalidMesh, id, $"Mesh collider {Name(id)} has {triangles.Count} triangle indices, which is not a multiple of 3.");
            }

            foreach (var index in triangles)
            {
                if (index < 0 || index >= vertices.Count)
                {
                    throw new ColliderException(ColliderError.InvalidMesh, id, $"Mesh collider {Name(id)} has the triangle index {index}, outside its {vertices.Count} vertices.");
                }
            }
        }

        var centre = (min + max) * 0.5;
        var half = (max - min) * 0.5;
        parts.Add(new ColliderPart(ConvexShape.Box(position + (rotation * centre), rotation, half), id, MColliderType.Mesh, true));
    }

    private static T Require<T>(T? properties, MCollider node, string field)
        where T : class =>
        properties ?? throw new ColliderException(ColliderError.MissingProperties, node.ID, $"{node.Type} collider {Name(node.ID)} has no {field}.");

    private static Vector3D ReadVector(MVector3 vector, string? owner, string field)
    {
        var v = new Vector3D(vector.X, vector.Y, vector.Z);
        if (!double.IsFinite(v.X) || !double.IsFinite(v.Y) || !double.IsFinite(v.Z))
        {
            throw new ColliderException(ColliderError.NonFiniteValue, owner, $"{field} of {Name(owner)} is not finite: {Invariant.Vector(v)}.");
        }

        return v;
    }

    private static QuaternionD ReadRotation(MQuaternion rotation, string? owner, string field)
    {
        var q = new QuaternionD(rotation.X, rotation.Y, rotation.Z, rotation.W);
        var norm = Math.Sqrt(QuaternionD.Dot(q, q));
        if (!double.IsFinite(norm))
        {
            throw new ColliderException(ColliderError.NonFiniteValue, owner, $"{field} of {Name(owner)} is not finite: ({Invariant.Number(q.X)}, {Invariant.Number(q.Y)}, {Invariant.Number(q.Z)}, {Invariant.Number(q.W)}).");
        }

        if (norm < 1e-9)
        {
            throw new ColliderException(ColliderError.InvalidRotation, owner, $"{field} of {Name(owner)} is a zero quaternion, which is no rotation.");
        }

        return q.Normalized();
    }

    private static double ReadSize(double value, string owner, string field)
    {
        if (!double.IsFinite(value))
        {
            throw new ColliderException(ColliderError.NonFiniteValue, owner, $"{field} of {Name(owner)} is not finite: {Invariant.Number(value)}.");
        }

        if (value < 0)
        {
            throw new ColliderException(ColliderError.InvalidSize, owner, $"{field} of {Name(owner)} is negative: {Invariant.Number(value)} m.");
        }

        return value;
    }

    internal static string Name(string? id) => string.IsNullOrEmpty(id) ? "(without ID)" : $"'{id}'";
}
