using MMIStandard;

namespace MMICSharp.Common.Tools;

/// <summary>
/// Blends two postures of one avatar joint by joint: local rotations are slerped, translations lerped, both in the
/// avatar's own PostureData layout (read through the <see cref="IntermediateSkeleton"/>). A weight of 0 gives the
/// <c>from</c> posture, 1 the <c>to</c> posture; the weight is not clamped.
/// </summary>
/// <remarks>Both overloads leave the skeleton's avatar in the blended posture (as MOSIM does) and never change the two
/// input objects. A call with only four arguments is ambiguous between the overloads, as in MOSIM; pass the fifth.</remarks>
public static class Blending
{
    /// <summary>MOSIM's blend: every joint's local rotation is slerped from <paramref name="from"/> toward
    /// <paramref name="to"/> by <paramref name="weight"/>; translations other than the root's are taken from
    /// <paramref name="to"/>; the root translation is lerped when <paramref name="rootTransform"/> is set and otherwise
    /// taken from <paramref name="to"/>.</summary>
    /// <param name="skeleton">A skeleton that knows <c>from.AvatarID</c>.</param>
    /// <param name="from">Posture at weight 0.</param>
    /// <param name="to">Posture at weight 1 (read as belonging to <c>from.AvatarID</c>).</param>
    /// <param name="weight">Blend weight (0 = from, 1 = to).</param>
    /// <param name="rootTransform">Whether the root translation is blended too (default true).</param>
    /// <returns>New posture values of the blended posture for <c>from.AvatarID</c>.</returns>
    /// <exception cref="ArgumentException">A null argument, an unknown avatar or too short PostureData.</exception>
    public static MAvatarPostureValues PerformBlend(IntermediateSkeleton skeleton, MAvatarPostureValues from, MAvatarPostureValues to, float weight, bool rootTransform = true)
    {
        return Blend(skeleton, from, to, joint => (
            Rotation: weight,
            Translation: joint.Parent == null ? (rootTransform ? weight : 1f) : 1f));
    }

    /// <summary>Masked blend: per joint, the rotation is slerped by <c>weight × mask[joint].RotationWeight</c> and the
    /// translation lerped by <c>weight × mask[joint].PositionWeight</c> (joints missing from the mask, or all joints when
    /// the mask is null, use factor 1).</summary>
    /// <param name="skeleton">A skeleton that knows <c>from.AvatarID</c>.</param>
    /// <param name="from">Posture at weight 0.</param>
    /// <param name="to">Posture at weight 1 (read as belonging to <c>from.AvatarID</c>).</param>
    /// <param name="weight">Blend weight (0 = from, 1 = to).</param>
    /// <param name="blendingMask">Per-joint factors, e.g. from <see cref="BlendingMask"/>; default null (blend everything).</param>
    /// <returns>New posture values of the blended posture for <c>from.AvatarID</c>.</returns>
    /// <exception cref="ArgumentException">A null argument, an unknown avatar or too short PostureData.</exception>
    /// <remarks>Deviation from MOSIM: MOSIM ignores <see cref="BlendProperty.PositionWeight"/> here. Honouring it makes
    /// masks such as <see cref="BlendingMask.PositionsOnly"/> and <see cref="BlendingMask.RootTransformOnly"/> do what
    /// their names say; no MOSIM MMU calls this overload.</remarks>
    public static MAvatarPostureValues PerformBlend(IntermediateSkeleton skeleton, MAvatarPostureValues from, MAvatarPostureValues to, float weight, Dictionary<MJointType, BlendProperty>? blendingMask = null)
    {
        return Blend(skeleton, from, to, joint =>
        {
            if (blendingMask == null || !blendingMask.TryGetValue(joint.Type, out var property) || property == null)
            {
                return (weight, weight);
            }

            return (weight * property.RotationWeight, weight * property.PositionWeight);
        });
    }

    private static MAvatarPostureValues Blend(
        IntermediateSkeleton skeleton,
        MAvatarPostureValues from,
        MAvatarPostureValues to,
        Func<Joint, (float Rotation, float Translation)> weightOf)
    {
        if (skeleton == null)
        {
            throw new ArgumentException("The skeleton is null.", nameof(skeleton));
        }

        if (from == null || to == null)
        {
            throw new ArgumentException("Both postures are needed for a blend.", from == null ? nameof(from) : nameof(to));
        }

        var avatarId = from.AvatarID;
        skeleton.SetChannelData(new MAvatarPostureValues(avatarId, from.PostureData));
        var source = skeleton.GetJoints(avatarId).Select(j => (j.LocalRotation, j.LocalTranslation)).ToList();
        skeleton.SetChannelData(new MAvatarPostureValues(avatarId, to.PostureData));
        var joints = skeleton.GetJoints(avatarId);
        var blended = new List<(MQuaternion Rotation, MVector3 Translation)>(joints.Count);
        for (var i = 0; i < joints.Count; i++)
        {
            var joint = joints[i];
            var (rotationWeight, translationWeight) = weightOf(joint);
            var (fromRotation, fromTranslation) = source[i];

            // Exact endpoints keep the inputs bit for bit (slerp would renormalise them).
            var rotation = rotationWeight switch
            {
                0f => fromRotation,
                1f => joint.LocalRotation,
                _ => MQuaternionExtensions.Slerp(fromRotation, joint.LocalRotation, rotationWeight),
            };
            var translation = translationWeight switch
            {
                0f => fromTranslation,
                1f => joint.LocalTranslation,
                _ => fromTranslation.Lerp(joint.LocalTranslation, translationWeight),
            };

            blended.Add((rotation, translation));
        }

        skeleton.SetLocalJointStates(avatarId, blended);

        return skeleton.RecomputeCurrentPostureValues(avatarId);
    }
}
