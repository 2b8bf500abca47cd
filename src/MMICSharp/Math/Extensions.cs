namespace MMIStandard;

/// <summary>Copy helpers for MMI structs (MOSIM's <c>MMIStandard.Extensions</c>). Generated structs are mutable
/// reference types, so MMUs clone before they change a value they do not own.</summary>
/// <remarks>Deviation from MOSIM: the clones are complete. MOSIM's <c>Clone(MJoint)</c> drops the Channels and
/// <c>Clone(MSceneObject)</c> drops PhysicsProperties, Attachments and Constraints, which silently loses data.
/// Here nested structs and lists that carry geometry are copied; PhysicsProperties is shared, and Attachments and
/// Constraints become new lists of the same elements.</remarks>
public static class Extensions
{
    /// <summary>Deep copy of a transform (ID, position, rotation, parent).</summary>
    /// <param name="transform">The transform.</param>
    /// <returns>A new transform.</returns>
    public static MTransform Clone(this MTransform transform)
    {
        ArgumentNullException.ThrowIfNull(transform);
        var copy = new MTransform(transform.ID, transform.Position.Clone(), transform.Rotation.Clone());
        if (transform.Parent != null)
        {
            copy.Parent = transform.Parent;
        }

        return copy;
    }

    /// <summary>Deep copy of a joint (ID, type, offsets, channels, parent).</summary>
    /// <param name="joint">The joint.</param>
    /// <returns>A new joint.</returns>
    public static MJoint Clone(this MJoint joint)
    {
        ArgumentNullException.ThrowIfNull(joint);
        var copy = new MJoint(joint.ID, joint.Type, joint.Position.Clone(), joint.Rotation.Clone());
        if (joint.Channels != null)
        {
            copy.Channels = new List<MChannel>(joint.Channels);
        }

        if (joint.Parent != null)
        {
            copy.Parent = joint.Parent;
        }

        return copy;
    }

    /// <summary>Copy of a scene object: transform, collider and mesh are deep-copied, properties copied, the
    /// other members copied as new lists of the same elements.</summary>
    /// <param name="sceneObject">The scene object.</param>
    /// <returns>A new scene object.</returns>
    public static MSceneObject Clone(this MSceneObject sceneObject)
    {
        ArgumentNullException.ThrowIfNull(sceneObject);
        var copy = new MSceneObject(sceneObject.ID, sceneObject.Name, sceneObject.Transform?.Clone());
        if (sceneObject.Collider != null)
        {
            copy.Collider = sceneObject.Collider.Clone();
        }

        if (sceneObject.Mesh != null)
        {
            copy.Mesh = sceneObject.Mesh.Clone();
        }

        if (sceneObject.Properties != null)
        {
            copy.Properties = sceneObject.Properties.Clone();
        }

        if (sceneObject.PhysicsProperties != null)
        {
            copy.PhysicsProperties = sceneObject.PhysicsProperties;
        }

        if (sceneObject.Attachments != null)
        {
            copy.Attachments = new List<MAttachment>(sceneObject.Attachments);
        }

        if (sceneObject.Constraints != null)
        {
            copy.Constraints = new List<MConstraint>(sceneObject.Constraints);
        }

        return copy;
    }

    /// <summary>Copy of a collider: offsets, child colliders and properties are copied; the shape property structs are shared.</summary>
    /// <param name="collider">The collider.</param>
    /// <returns>A new collider.</returns>
    public static MCollider Clone(this MCollider collider)
    {
        ArgumentNullException.ThrowIfNull(collider);
        var copy = new MCollider(collider.ID, collider.Type);
        if (collider.BoxColliderProperties != null) { copy.BoxColliderProperties = collider.BoxColliderProperties; }
        if (collider.SphereColliderProperties != null) { copy.SphereColliderProperties = collider.SphereColliderProperties; }
        if (collider.CapsuleColliderProperties != null) { copy.CapsuleColliderProperties = collider.CapsuleColliderProperties; }
        if (collider.ConeColliderProperties != null) { copy.ConeColliderProperties = collider.ConeColliderProperties; }
        if (collider.CylinderColliderProperties != null) { copy.CylinderColliderProperties = collider.CylinderColliderProperties; }
        if (collider.MeshColliderProperties != null) { copy.MeshColliderProperties = collider.MeshColliderProperties; }
        if (collider.PositionOffset != null) { copy.PositionOffset = collider.PositionOffset.Clone(); }
        if (collider.RotationOffset != null) { copy.RotationOffset = collider.RotationOffset.Clone(); }
        if (collider.Colliders != null) { copy.Colliders = collider.Colliders.Select(c => c.Clone()).ToList(); }
        if (collider.Properties != null) { copy.Properties = collider.Properties.Clone(); }
        return copy;
    }

    /// <summary>Deep copy of a mesh (vertices, triangles, UV coordinates, properties).</summary>
    /// <param name="mesh">The mesh.</param>
    /// <returns>A new mesh.</returns>
    public static MMesh Clone(this MMesh mesh)
    {
        ArgumentNullException.ThrowIfNull(mesh);
        var copy = new MMesh(mesh.ID, mesh.Vertices?.Select(v => v.Clone()).ToList(), mesh.Triangles == null ? null : new List<int>(mesh.Triangles));
        if (mesh.UVCoordinates != null)
        {
            copy.UVCoordinates = mesh.UVCoordinates.Select(uv => new MVector2(uv.X, uv.Y)).ToList();
        }

        if (mesh.Properties != null)
        {
            copy.Properties = mesh.Properties.Clone();
        }

        return copy;
    }

    /// <summary>Copy of a string dictionary.</summary>
    /// <param name="dictionary">The dictionary.</param>
    /// <returns>A new dictionary with the same entries.</returns>
    public static Dictionary<string, string> Clone(this Dictionary<string, string> dictionary)
    {
        ArgumentNullException.ThrowIfNull(dictionary);
        return new Dictionary<string, string>(dictionary, StringComparer.Ordinal);
    }

    /// <summary>Swaps keys and values of a joint-name map (e.g. target-engine bone name → joint type).</summary>
    /// <param name="dictionary">The map to invert.</param>
    /// <returns>A new map from joint type to name; when several names map to one type, the first one wins.</returns>
    public static Dictionary<MJointType, string> Invert(this Dictionary<string, MJointType> dictionary)
    {
        ArgumentNullException.ThrowIfNull(dictionary);
        var result = new Dictionary<MJointType, string>();
        foreach (var pair in dictionary)
        {
            result.TryAdd(pair.Value, pair.Key);
        }

        return result;
    }

    /// <summary>MOSIM's scene "hash": the object hash code of the update (identity, not content).</summary>
    /// <param name="sceneUpdate">The scene update.</param>
    /// <returns>The hash code.</returns>
    public static int GetSceneHash(this MSceneUpdate sceneUpdate)
    {
        ArgumentNullException.ThrowIfNull(sceneUpdate);
        return System.Runtime.CompilerServices.RuntimeHelpers.GetHashCode(sceneUpdate);
    }
}
