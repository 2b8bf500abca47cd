namespace MMIStandard;

/// <summary>Reads the points of an <see cref="MPathConstraint"/> (positions in metres, in the frame the points are given in).</summary>
public static class MPathConstraintExtensions
{
    /// <summary>One transform per polygon point: its <c>ParentToConstraint</c> pose when present; otherwise the centre
    /// of its translation constraint and the rotation of its rotation constraint (identity when it has none).</summary>
    /// <param name="constraint">The path constraint.</param>
    /// <returns>A new list (empty when the path has no points); each transform is a copy carrying the point's
    /// ParentToConstraint ID, or its ParentObjectID when it has no ParentToConstraint.</returns>
    /// <remarks>Deviation from MOSIM: without a ParentToConstraint, MOSIM uses <c>FromEuler</c> of the translation
    /// centre (a position) as the rotation. The rotation constraint is the meaningful source, so it is used instead.</remarks>
    public static List<MTransform> GetMTransformList(this MPathConstraint constraint)
    {
        ArgumentNullException.ThrowIfNull(constraint);
        var result = new List<MTransform>();
        foreach (var point in constraint.PolygonPoints ?? [])
        {
            if (point == null)
            {
                continue;
            }

            var pose = point.ParentToConstraint;
            if (pose != null)
            {
                result.Add(new MTransform(pose.ID, (pose.Position ?? new MVector3(0, 0, 0)).Clone(), (pose.Rotation ?? MQuaternionExtensions.Identity()).Clone()));
                continue;
            }

            var position = point.TranslationConstraint?.GetVector3() ?? new MVector3(0, 0, 0);
            var rotation = point.RotationConstraint?.GetQuaternion() ?? MQuaternionExtensions.Identity();
            result.Add(new MTransform(point.ParentObjectID, position, rotation));
        }

        return result;
    }

    /// <summary>The positions of <see cref="GetMTransformList"/>.</summary>
    /// <param name="constraint">The path constraint.</param>
    /// <returns>A new list of positions (metres).</returns>
    public static List<MVector3> GetMVector3List(this MPathConstraint constraint) =>
        GetMTransformList(constraint).Select(t => t.Position!).ToList();

    /// <summary>The rotations of <see cref="GetMTransformList"/>.</summary>
    /// <param name="constraint">The path constraint.</param>
    /// <returns>A new list of rotations.</returns>
    public static List<MQuaternion> GetMQuaternionList(this MPathConstraint constraint) =>
        GetMTransformList(constraint).Select(t => t.Rotation!).ToList();
}
