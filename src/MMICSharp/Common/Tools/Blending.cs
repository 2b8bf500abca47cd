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

    /// <summary>Blend with one weight factor per joint, for callers whose masks are plain numbers (such as the
    /// <c>map&lt;MJointType, double&gt;</c> of <see cref="MPostureBlendingService"/> and <see cref="MBlendingService"/>):
    /// per joint, the rotation is slerped and the translation (the root's included) lerped by
    /// <c>weight × jointWeights[joint]</c>. Joints missing from the map, or all joints when it is null, use factor 1.</summary>
    /// <param name="skeleton">A skeleton that knows <c>from.AvatarID</c>.</param>
    /// <param name="from">Posture at weight 0.</param>
    /// <param name="to">Posture at weight 1 (read as belonging to <c>from.AvatarID</c>).</param>
    /// <param name="weight">Blend weight (0 = from, 1 = to); not clamped, so values outside [0, 1] extrapolate.</param>
    /// <param name="jointWeights">Per-joint factors (1 = follow the blend fully, 0 = keep <paramref name="from"/>); null
    /// blends every joint.</param>
    /// <returns>New posture values of the blended posture for <c>from.AvatarID</c>.</returns>
    /// <exception cref="ArgumentException">A null argument, an unknown avatar, too short PostureData, or a weight or
    /// factor that is NaN or infinite.</exception>
    /// <remarks>The effective weight <c>weight × factor</c> is computed in double precision and then rounded once to
    /// single precision, the precision <see cref="MQuaternionExtensions.Slerp"/> and <see cref="MVector3Extensions.Lerp"/>
    /// take. So for weights and factors that are exact in single precision the result is bit for bit the one of the
    /// <see cref="BlendProperty"/> overload with <c>new BlendProperty(factor, factor)</c> per joint; effective weights of
    /// exactly 0 and 1 keep the input values bit for bit.</remarks>
    public static MAvatarPostureValues PerformBlend(IntermediateSkeleton skeleton, MAvatarPostureValues from, MAvatarPostureValues to, double weight, IReadOnlyDictionary<MJointType, double>? jointWeights)
    {
        if (!double.IsFinite(weight) || System.Math.Abs(weight) > float.MaxValue)
        {
            throw new ArgumentException($"The blend weight must be a finite number; got {weight}.", nameof(weight));
        }

        if (jointWeights != null)
        {
            foreach (var (joint, factor) in jointWeights)
            {
                if (!double.IsFinite(factor) || System.Math.Abs(weight * factor) > float.MaxValue)
                {
                    throw new ArgumentException($"The weight of joint {joint} must be a finite number; got {factor}.", nameof(jointWeights));
                }
            }
        }

        return Blend(skeleton, from, to, joint =>
        {
            var factor = jointWeights != null && jointWeights.TryGetValue(joint.Type, out var value) ? value : 1.0;
            var effective = (float)(weight * factor);
            return (effective, effective);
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
