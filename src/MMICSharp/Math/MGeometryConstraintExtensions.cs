namespace MMIStandard;

/// <summary>Resolves an <see cref="MGeometryConstraint"/> into world coordinates (metres, Unity frame).</summary>
public static class MGeometryConstraintExtensions
{
    /// <summary>World position of the constraint: the parent object's world transform applied to
    /// <c>ParentToConstraint.Position</c>.</summary>
    /// <param name="constraint">The constraint.</param>
    /// <param name="sceneAccess">The scene that resolves <see cref="MGeometryConstraint.ParentObjectID"/> (and its parents).</param>
    /// <returns>A new vector; without a (known) parent object, a copy of <c>ParentToConstraint.Position</c>, or null when
    /// the constraint has no ParentToConstraint. With a parent but no ParentToConstraint, the parent's origin.</returns>
    public static MVector3? GetGlobalPosition(this MGeometryConstraint constraint, MSceneAccess.Iface sceneAccess)
    {
        ArgumentNullException.ThrowIfNull(constraint);
        var local = constraint.ParentToConstraint?.Position;
        var parent = ResolveParent(constraint, sceneAccess);
        if (parent == null)
        {
            return local.Clone();
        }

        return parent.TransformPoint(local ?? new MVector3(0, 0, 0));
    }

    /// <summary>World rotation of the constraint: the parent object's world rotation times <c>ParentToConstraint.Rotation</c>.</summary>
    /// <param name="constraint">The constraint.</param>
    /// <param name="sceneAccess">The scene that resolves <see cref="MGeometryConstraint.ParentObjectID"/> (and its parents).</param>
    /// <returns>A new quaternion; without a (known) parent object, a copy of <c>ParentToConstraint.Rotation</c>, or null
    /// when the constraint has no ParentToConstraint. With a parent but no ParentToConstraint, the parent's rotation.</returns>
    public static MQuaternion? GetGlobalRotation(this MGeometryConstraint constraint, MSceneAccess.Iface sceneAccess)
    {
        ArgumentNullException.ThrowIfNull(constraint);
        var local = constraint.ParentToConstraint?.Rotation;
        var parent = ResolveParent(constraint, sceneAccess);
        if (parent == null)
        {
            return local.Clone();
        }

        return parent.TransformRotation(local ?? MQuaternionExtensions.Identity());
    }

    private static MTransform? ResolveParent(MGeometryConstraint constraint, MSceneAccess.Iface? sceneAccess)
    {
        if (sceneAccess == null || string.IsNullOrEmpty(constraint.ParentObjectID))
        {
            return null;
        }

        var parent = sceneAccess.GetTransformByID(constraint.ParentObjectID);
        return parent?.LocalToGlobal(sceneAccess);
    }
}
