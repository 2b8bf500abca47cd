using MMIStandard;

namespace MMICSharp.Common.Tools;

/// <summary>
/// Maintains a list of <see cref="MConstraint"/>s for an MMU, in particular at most one end-effector (joint)
/// constraint per <see cref="MJointType"/>. The list it edits is the caller's own list (see <see cref="SetConstraints"/>),
/// so MMUs can point it at <c>MSimulationState.Constraints</c> and edit that in place.
/// </summary>
/// <remarks>
/// Behaves like MOSIM's <c>ConstraintManager</c> with one deliberate fix: MOSIM's <see cref="Combine"/> appended
/// non-joint constraints to the list being iterated (its argument), which changes that list while enumerating it
/// and never reaches the managed list. Here they are added to the managed list.
/// </remarks>
public class ConstraintManager
{
    private List<MConstraint> _constraints = new();

    /// <summary>Creates a manager that edits its own empty list until <see cref="SetConstraints"/> is called.</summary>
    /// <param name="sceneAccess">Scene access for subclasses that resolve constraint parents; may be null before the MMU is initialised.</param>
    public ConstraintManager(MSceneAccess.Iface? sceneAccess)
    {
        SceneAccess = sceneAccess;
    }

    /// <summary>The scene access given to the constructor.</summary>
    protected MSceneAccess.Iface? SceneAccess { get; }

    /// <summary>The list currently managed (the one last passed to <see cref="SetConstraints"/>).</summary>
    protected List<MConstraint> Constraints => _constraints;

    /// <summary>
    /// Makes the manager edit <paramref name="constraints"/> itself (not a copy): every later change is visible in the
    /// caller's list. A null list is replaced by a new one, which is written back through the reference.
    /// </summary>
    /// <param name="constraints">The list to manage, typically <c>simulationState.Constraints</c>.</param>
    public virtual void SetConstraints(ref List<MConstraint> constraints)
    {
        // The ref lets a null field such as MSimulationState.Constraints be initialised in the caller's variable.
        constraints ??= new List<MConstraint>();
        _constraints = constraints;
    }

    /// <summary>
    /// Replaces every constraint on joint <paramref name="type"/> by one geometry constraint at the given pose.
    /// </summary>
    /// <param name="type">The joint (end effector).</param>
    /// <param name="position">Target position, relative to <paramref name="parentID"/> (global when empty).</param>
    /// <param name="rotation">Target rotation, relative likewise.</param>
    /// <param name="id">Id of the new <see cref="MConstraint"/>; a new GUID when null.</param>
    /// <param name="parentID">Scene object the pose is relative to; empty for world coordinates.</param>
    public virtual void SetEndeffectorConstraint(MJointType type, MVector3 position, MQuaternion rotation, string? id = null, string? parentID = "")
    {
        ArgumentNullException.ThrowIfNull(position);
        ArgumentNullException.ThrowIfNull(rotation);
        var jointConstraint = new MJointConstraint(type)
        {
            // ParentObjectID is a required Thrift field, so null would fail when the constraint is sent.
            GeometryConstraint = new MGeometryConstraint(parentID ?? string.Empty)
            {
                ParentToConstraint = new MTransform(Guid.NewGuid().ToString(), position, rotation),
            },
        };

        // Not routed through the virtual overload, so overriding one overload does not change the other.
        ReplaceJointConstraint(jointConstraint, id);
    }

    /// <summary>Replaces every constraint on <paramref name="newConstraint"/>'s joint type by <paramref name="newConstraint"/>.</summary>
    /// <param name="newConstraint">The joint constraint to keep (stored as given, not copied).</param>
    /// <param name="id">Id of the wrapping <see cref="MConstraint"/>; a new GUID when null.</param>
    public virtual void SetEndeffectorConstraint(MJointConstraint newConstraint, string? id = null)
    {
        ArgumentNullException.ThrowIfNull(newConstraint);
        ReplaceJointConstraint(newConstraint, id);
    }

    /// <summary>The managed constraints that carry a joint constraint.</summary>
    /// <returns>A new list holding the same constraint objects.</returns>
    public virtual List<MConstraint> GetJointConstraints() =>
        _constraints.Where(c => c.JointConstraint is not null).ToList();

    /// <summary>
    /// Merges <paramref name="constraints"/> into the managed list: joint constraints go through
    /// <see cref="SetEndeffectorConstraint(MJointConstraint, string)"/> (so they replace the same joint's constraint and keep
    /// their id); any other constraint replaces a managed one with the same id or is appended.
    /// </summary>
    /// <param name="constraints">The constraints to merge; not modified.</param>
    /// <remarks>
    /// Fixes MOSIM, which added non-joint constraints to <paramref name="constraints"/> itself. The argument is
    /// enumerated from a snapshot, so passing the managed list itself is safe.
    /// </remarks>
    public virtual void Combine(List<MConstraint> constraints)
    {
        ArgumentNullException.ThrowIfNull(constraints);
        foreach (var constraint in constraints.ToList())
        {
            if (constraint.JointConstraint is not null)
            {
                SetEndeffectorConstraint(constraint.JointConstraint, constraint.ID);
                continue;
            }

            // Replacing by id keeps Combine idempotent; appending blindly would duplicate ids on every frame.
            var index = _constraints.FindIndex(c => string.Equals(c.ID, constraint.ID, StringComparison.Ordinal));
            if (index >= 0)
            {
                _constraints[index] = constraint;
            }
            else
            {
                _constraints.Add(constraint);
            }
        }
    }

    /// <summary>Removes every managed constraint on joint <paramref name="type"/>.</summary>
    /// <param name="type">The joint.</param>
    public virtual void RemoveEndeffectorConstraints(MJointType type) =>
        _constraints.RemoveAll(c => c.JointConstraint is not null && c.JointConstraint.JointType == type);

    /// <summary>The joint constraint on <paramref name="type"/>.</summary>
    /// <param name="type">The joint.</param>
    /// <returns>The first one in the list, or null.</returns>
    public virtual MJointConstraint? GetEndeffectorConstraint(MJointType type) =>
        _constraints.FirstOrDefault(c => c.JointConstraint is not null && c.JointConstraint.JointType == type)?.JointConstraint;

    /// <summary>The joint constraint of the managed constraint with id <paramref name="id"/>.</summary>
    /// <param name="id">The <see cref="MConstraint.ID"/>.</param>
    /// <returns>Its joint constraint, or null when there is no such constraint or it is not a joint constraint.</returns>
    public virtual MJointConstraint? GetEndeffectorConstraint(string id) =>
        _constraints.FirstOrDefault(c => string.Equals(c.ID, id, StringComparison.Ordinal) && c.JointConstraint is not null)?.JointConstraint;

    /// <summary>Whether a joint constraint on <paramref name="type"/> is managed.</summary>
    /// <param name="type">The joint.</param>
    /// <returns>True when one exists.</returns>
    public virtual bool HasEndeffectorConstraint(MJointType type) => GetEndeffectorConstraint(type) is not null;

    /// <summary>Whether any managed constraint (of any kind) has id <paramref name="id"/>.</summary>
    /// <param name="id">The <see cref="MConstraint.ID"/>.</param>
    /// <returns>True when one exists.</returns>
    public virtual bool HasConstraint(string id) => _constraints.Exists(c => string.Equals(c.ID, id, StringComparison.Ordinal));

    /// <summary>Removes every managed constraint; the caller's aliased list is emptied in place.</summary>
    public virtual void Clear() => _constraints.Clear();

    private void ReplaceJointConstraint(MJointConstraint jointConstraint, string? id)
    {
        _constraints.RemoveAll(c => c.JointConstraint is not null && c.JointConstraint.JointType == jointConstraint.JointType);
        _constraints.Add(new MConstraint(id ?? Guid.NewGuid().ToString())
        {
            JointConstraint = jointConstraint,
        });
    }
}
