namespace MMIStandard;

/// <summary>
/// Helpers that apply an <see cref="MTransform"/> (position in metres, rotation as a quaternion, Unity frame) to
/// points and rotations. A missing position counts as zero and a missing rotation as identity. Arguments are not changed.
/// </summary>
public static class MTransformExtensions
{
    /// <summary>Maps a point from the transform's local frame to its parent frame: <c>rot·p + pos</c>.</summary>
    /// <param name="transform">The transform.</param>
    /// <param name="localPosition">Point in the local frame (metres).</param>
    /// <returns>A new point in the parent frame.</returns>
    public static MVector3 TransformPoint(this MTransform transform, MVector3 localPosition)
    {
        ArgumentNullException.ThrowIfNull(transform);
        return RotationOf(transform).Multiply(localPosition).Add(PositionOf(transform));
    }

    /// <summary>Maps a point from the parent frame into the transform's local frame: <c>inv(rot)·(p − pos)</c>.</summary>
    /// <param name="transform">The transform.</param>
    /// <param name="globalPosition">Point in the parent frame (metres).</param>
    /// <returns>A new point in the local frame.</returns>
    public static MVector3 InverseTransformPoint(this MTransform transform, MVector3 globalPosition)
    {
        ArgumentNullException.ThrowIfNull(transform);
        return MQuaternionExtensions.Inverse(RotationOf(transform)).Multiply(globalPosition.Subtract(PositionOf(transform)));
    }

    /// <summary>Maps a rotation from the local frame to the parent frame: <c>rot·q</c>.</summary>
    /// <param name="transform">The transform.</param>
    /// <param name="localRotation">Rotation relative to the transform.</param>
    /// <returns>A new rotation in the parent frame.</returns>
    public static MQuaternion TransformRotation(this MTransform transform, MQuaternion localRotation)
    {
        ArgumentNullException.ThrowIfNull(transform);
        return RotationOf(transform).Multiply(localRotation);
    }

    /// <summary>Maps a rotation from the parent frame into the local frame: <c>inv(rot)·q</c>.</summary>
    /// <param name="transform">The transform.</param>
    /// <param name="globalRotation">Rotation in the parent frame.</param>
    /// <returns>A new rotation relative to the transform.</returns>
    public static MQuaternion InverseTransformRotation(this MTransform transform, MQuaternion globalRotation)
    {
        ArgumentNullException.ThrowIfNull(transform);
        return MQuaternionExtensions.Inverse(RotationOf(transform)).Multiply(globalRotation);
    }

    /// <summary>MOSIM's transform product: rotation = <c>transform.Rotation·other.Rotation</c>, position =
    /// <c>other.Rotation·transform.Position + other.Position</c>.</summary>
    /// <param name="transform">The transform whose ID is kept.</param>
    /// <param name="other">The transform it is expressed in (acts as the parent for the position).</param>
    /// <returns>A new transform with <paramref name="transform"/>'s ID and no Parent.</returns>
    /// <remarks>Kept exactly as MOSIM defines it, because DefaultLocomotion depends on it. Note that the rotation order
    /// is not the parent-child order used for the position; use <see cref="LocalToGlobal"/> for a true parent chain.</remarks>
    public static MTransform Multiply(this MTransform transform, MTransform other)
    {
        ArgumentNullException.ThrowIfNull(transform);
        ArgumentNullException.ThrowIfNull(other);
        var otherRotation = RotationOf(other);
        return new MTransform(
            transform.ID,
            otherRotation.Multiply(PositionOf(transform)).Add(PositionOf(other)),
            RotationOf(transform).Multiply(otherRotation));
    }

    /// <summary>Resolves <paramref name="t"/>, which is given relative to its <see cref="MTransform.Parent"/>, into the
    /// world frame by following the parent IDs through <paramref name="sceneAccess"/>.</summary>
    /// <param name="t">A transform whose Parent (if any) is the ID of another transform in the scene.</param>
    /// <param name="sceneAccess">The scene that resolves parent IDs with <c>GetTransformByID</c>.</param>
    /// <returns>A new transform in world coordinates with <paramref name="t"/>'s ID and no Parent. A parent the scene
    /// does not know ends the chain (it counts as the world).</returns>
    /// <exception cref="ArgumentException">The parent chain contains a cycle.</exception>
    public static MTransform LocalToGlobal(this MTransform t, MSceneAccess.Iface sceneAccess)
    {
        ArgumentNullException.ThrowIfNull(t);
        ArgumentNullException.ThrowIfNull(sceneAccess);
        var position = PositionOf(t);
        var rotation = RotationOf(t);
        var visited = new HashSet<string>(StringComparer.Ordinal) { t.ID };
        var parentId = t.Parent;
        while (!string.IsNullOrEmpty(parentId))
        {
            if (!visited.Add(parentId))
            {
                throw new ArgumentException($"The parent chain of transform '{t.ID}' loops at '{parentId}'.", nameof(t));
            }

            var parent = sceneAccess.GetTransformByID(parentId);
            if (parent == null)
            {
                break;
            }

            var parentRotation = RotationOf(parent);
            position = parentRotation.Multiply(position).Add(PositionOf(parent));
            rotation = parentRotation.Multiply(rotation);
            parentId = parent.Parent;
        }

        return new MTransform(t.ID, position, rotation);
    }

    internal static MVector3 PositionOf(MTransform transform) => transform.Position ?? new MVector3(0, 0, 0);

    internal static MQuaternion RotationOf(MTransform transform) => transform.Rotation ?? MQuaternionExtensions.Identity();
}
