using System.Globalization;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Solving;
using MMIStandard;

namespace MMIServices.InverseKinematics.Constraints;

/// <summary>
/// Turns the wire's constraints into <see cref="IKGoal"/>s in world coordinates: <see cref="MConstraint"/> →
/// <see cref="MJointConstraint"/> → <see cref="MGeometryConstraint"/>, and the legacy <see cref="MIKProperty"/>.
/// </summary>
/// <remarks>
/// A geometry constraint's frame is the parent scene object's world transform (the world when ParentObjectID is empty)
/// times ParentToConstraint (identity where it is absent). It constrains the position when ParentToConstraint has a
/// position or a TranslationConstraint is given, the rotation when ParentToConstraint has a rotation or a
/// RotationConstraint is given. TranslationConstraint limits are offsets along the frame's axes in metres;
/// RotationConstraint limits are Unity Euler angles in degrees, as MOSIM's code reads them (the IDL comment says
/// radians, but MOSIM's co-simulation and MMICSharp's <c>MRotationConstraintExtensions</c> use degrees).
/// </remarks>
internal static class ConstraintTranslator
{
    public static List<IKGoal> FromConstraints(IReadOnlyList<MConstraint> constraints, MSceneAccess.Iface? scene)
    {
        if (constraints == null)
        {
            throw new IKException(IKErrorCode.MissingArgument, "The list of constraints is null.");
        }

        var goals = new List<IKGoal>(constraints.Count);
        for (var i = 0; i < constraints.Count; i++)
        {
            var constraint = constraints[i] ?? throw new IKException(IKErrorCode.MissingArgument, $"Constraint {i} is null.");
            var where = $"Constraint {i} ('{constraint.ID}')";
            var joint = constraint.JointConstraint
                ?? throw new IKException(IKErrorCode.InvalidConstraint, $"{where} has no JointConstraint; the IK solves joint geometry constraints only.");
            var geometry = joint.GeometryConstraint
                ?? throw new IKException(
                    IKErrorCode.InvalidConstraint,
                    $"{where} on {joint.JointType} has no GeometryConstraint; velocity and acceleration constraints are not solved by a posture IK.");
            goals.Add(FromGeometry(where, constraint.ID, joint.JointType, geometry, scene));
        }

        return goals;
    }

    public static List<IKGoal> FromIKProperties(IReadOnlyList<MIKProperty> properties)
    {
        if (properties == null)
        {
            throw new IKException(IKErrorCode.MissingArgument, "The list of IK properties is null.");
        }

        var goals = new List<IKGoal>(properties.Count);
        for (var i = 0; i < properties.Count; i++)
        {
            var property = properties[i] ?? throw new IKException(IKErrorCode.MissingArgument, $"IK property {i} is null.");
            var joint = property.Target switch
            {
                MEndeffectorType.LeftHand => MJointType.LeftWrist,
                MEndeffectorType.RightHand => MJointType.RightWrist,
                MEndeffectorType.LeftFoot => MJointType.LeftAnkle,
                MEndeffectorType.RightFoot => MJointType.RightAnkle,

                // In the skeletons of the legacy API the root was the pelvis (hips).
                MEndeffectorType.Root => MJointType.PelvisCentre,
                _ => throw new IKException(IKErrorCode.InvalidIKProperty, $"IK property {i} has unknown end effector {(int)property.Target}."),
            };
            var values = property.Values ?? throw new IKException(IKErrorCode.MissingArgument, $"IK property {i} ({property.Target}) has no Values.");
            if (values.Any(v => !double.IsFinite(v)))
            {
                throw new IKException(IKErrorCode.InvalidNumber, $"IK property {i} ({property.Target}) has a value that is not finite.");
            }

            var label = string.Create(CultureInfo.InvariantCulture, $"{property.Target}:{property.OperationType}");
            switch (property.OperationType)
            {
                case MIKOperationType.SetPosition when values.Count == 3:
                    goals.Add(IKGoal.Position(joint, new Vector3D(values[0], values[1], values[2]), property.Weight) with { Label = label });
                    break;
                case MIKOperationType.SetRotation when values.Count == 4:
                    goals.Add(IKGoal.Rotation(joint, new QuaternionD(values[0], values[1], values[2], values[3]), property.Weight) with { Label = label });
                    break;
                case MIKOperationType.SetPosition or MIKOperationType.SetRotation:
                    throw new IKException(
                        IKErrorCode.InvalidIKProperty,
                        $"IK property {i} ({property.Target}, {property.OperationType}) has {values.Count} values; SetPosition takes X, Y, Z and SetRotation X, Y, Z, W.");
                default:
                    throw new IKException(IKErrorCode.InvalidIKProperty, $"IK property {i} ({property.Target}) has unknown operation {(int)property.OperationType}.");
            }
        }

        return goals;
    }

    private static IKGoal FromGeometry(string where, string? id, MJointType joint, MGeometryConstraint geometry, MSceneAccess.Iface? scene)
    {
        var (parentPosition, parentRotation) = ParentFrame(where, geometry.ParentObjectID, scene);
        var local = geometry.ParentToConstraint;
        var localPosition = Vector3D.Zero;
        var localRotation = QuaternionD.Identity;
        if (local?.Position is { } p)
        {
            localPosition = Finite(where, "ParentToConstraint.Position", Vector3D.From(p));
        }

        if (local?.Rotation is { } r)
        {
            localRotation = Rotation(where, "ParentToConstraint.Rotation", QuaternionD.From(r));
        }

        IKTranslationRegion? translation = null;
        if (geometry.TranslationConstraint is { } tc)
        {
            var limits = Limits(where, "TranslationConstraint", tc.Limits);
            if (tc.Type is not (MTranslationConstraintType.BOX or MTranslationConstraintType.ELLIPSOID))
            {
                throw new IKException(IKErrorCode.InvalidConstraint, $"{where} has TranslationConstraint type {(int)tc.Type}; it must be BOX or ELLIPSOID.");
            }

            translation = new IKTranslationRegion(
                tc.Type == MTranslationConstraintType.BOX ? IKRegionShape.Box : IKRegionShape.Ellipsoid,
                limits.X.Min, limits.X.Max, limits.Y.Min, limits.Y.Max, limits.Z.Min, limits.Z.Max);
        }

        IKRotationRegion? rotation = null;
        if (geometry.RotationConstraint is { } rc)
        {
            var limits = Limits(where, "RotationConstraint", rc.Limits);
            rotation = new IKRotationRegion(limits.X.Min, limits.X.Max, limits.Y.Min, limits.Y.Max, limits.Z.Min, limits.Z.Max);
        }

        var weight = 1.0;
        if (geometry.__isset.WeightingFactor)
        {
            weight = geometry.WeightingFactor;
            if (!double.IsFinite(weight) || weight < 0 || weight > 1)
            {
                throw new IKException(
                    IKErrorCode.InvalidConstraint,
                    string.Create(CultureInfo.InvariantCulture, $"{where} has WeightingFactor {weight}; it must be in [0, 1] (1 = must, 0 = hint)."));
            }
        }

        var constrainsPosition = local?.Position != null || (translation != null && !AllFree(translation));
        var constrainsRotation = local?.Rotation != null || (rotation != null && !AllFree(rotation));
        if (!constrainsPosition && !constrainsRotation)
        {
            throw new IKException(IKErrorCode.InvalidConstraint, $"{where} on {joint} constrains neither position nor rotation (no ParentToConstraint, no bounded Translation/RotationConstraint).");
        }

        return new IKGoal(joint)
        {
            FramePosition = parentPosition + (parentRotation * localPosition),
            FrameRotation = (parentRotation * localRotation).Normalized(),
            ConstrainsPosition = constrainsPosition,
            ConstrainsRotation = constrainsRotation,
            TranslationRegion = translation,
            RotationRegion = rotation,
            Weight = weight,
            Label = id,
        };
    }

    private static (Vector3D Position, QuaternionD Rotation) ParentFrame(string where, string? parentId, MSceneAccess.Iface? scene)
    {
        if (string.IsNullOrEmpty(parentId))
        {
            return (Vector3D.Zero, QuaternionD.Identity);
        }

        if (scene == null)
        {
            throw new IKException(IKErrorCode.UnknownSceneObject, $"{where} is relative to scene object '{parentId}', but the IK was given no scene to look it up in.");
        }

        var transform = scene.GetTransformByID(parentId)
            ?? throw new IKException(IKErrorCode.UnknownSceneObject, $"{where} is relative to scene object '{parentId}', which the scene does not know.");
        MTransform world;
        try
        {
            world = transform.LocalToGlobal(scene);
        }
        catch (ArgumentException exception)
        {
            throw new IKException(IKErrorCode.UnknownSceneObject, $"{where}: the transform of scene object '{parentId}' cannot be resolved: {exception.Message}");
        }

        var position = world.Position == null ? Vector3D.Zero : Finite(where, $"the position of scene object '{parentId}'", Vector3D.From(world.Position));
        var rotation = world.Rotation == null ? QuaternionD.Identity : Rotation(where, $"the rotation of scene object '{parentId}'", QuaternionD.From(world.Rotation));
        return (position, rotation);
    }

    private static Vector3D Finite(string where, string what, Vector3D v)
    {
        if (!(double.IsFinite(v.X) && double.IsFinite(v.Y) && double.IsFinite(v.Z)))
        {
            throw new IKException(IKErrorCode.InvalidNumber, string.Create(CultureInfo.InvariantCulture, $"{where}: {what} is not finite ({v.X}, {v.Y}, {v.Z})."));
        }

        return v;
    }

    private static QuaternionD Rotation(string where, string what, QuaternionD q)
    {
        if (!(double.IsFinite(q.X) && double.IsFinite(q.Y) && double.IsFinite(q.Z) && double.IsFinite(q.W)))
        {
            throw new IKException(IKErrorCode.InvalidNumber, string.Create(CultureInfo.InvariantCulture, $"{where}: {what} is not finite ({q.X}, {q.Y}, {q.Z}, {q.W})."));
        }

        if (QuaternionD.Dot(q, q) < 1e-12)
        {
            throw new IKException(IKErrorCode.InvalidNumber, $"{where}: {what} is a zero quaternion, not a rotation.");
        }

        return q.Normalized();
    }

    private static MInterval3 Limits(string where, string what, MInterval3? limits)
    {
        if (limits == null || limits.X == null || limits.Y == null || limits.Z == null)
        {
            throw new IKException(IKErrorCode.InvalidConstraint, $"{where} has a {what} without limits on X, Y and Z.");
        }

        foreach (var (axis, interval) in new[] { ("X", limits.X), ("Y", limits.Y), ("Z", limits.Z) })
        {
            if (double.IsNaN(interval.Min) || double.IsNaN(interval.Max) || interval.Min > interval.Max)
            {
                throw new IKException(
                    IKErrorCode.InvalidConstraint,
                    string.Create(CultureInfo.InvariantCulture, $"{where} has {what} limits on {axis} of [{interval.Min}, {interval.Max}]; Min and Max must be numbers with Min ≤ Max."));
            }
        }

        return limits;
    }

    private static bool AllFree(IKTranslationRegion r) =>
        double.IsNegativeInfinity(r.MinX) && double.IsPositiveInfinity(r.MaxX)
        && double.IsNegativeInfinity(r.MinY) && double.IsPositiveInfinity(r.MaxY)
        && double.IsNegativeInfinity(r.MinZ) && double.IsPositiveInfinity(r.MaxZ);

    private static bool AllFree(IKRotationRegion r) => r.MaxX - r.MinX >= 360 && r.MaxY - r.MinY >= 360 && r.MaxZ - r.MinZ >= 360;
}
