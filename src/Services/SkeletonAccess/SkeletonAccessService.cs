using System.Collections.Concurrent;
using MMICSharp.Common;
using MMIServices.Common;
using MMIStandard;

namespace MMIServices.SkeletonAccess;

/// <summary>
/// MOSIM's remote skeleton service (<see cref="MSkeletonAccess.Iface"/>, name <see cref="IntermediateSkeleton.ServiceName"/>)
/// served from the very <see cref="IntermediateSkeleton"/> C# MMUs use in-process, so an MMU in another language gets
/// the same forward kinematics, PostureData layout and answers. Each avatar ID has its own skeleton: calls for different
/// avatars run in parallel, calls for one avatar are serialised by its skeleton.
/// </summary>
/// <remarks>
/// <para>The state is per avatar ID, as in MOSIM: <see cref="InitializeAnthropometry"/> creates (or replaces) an avatar,
/// <see cref="SetChannelData"/> and the setters change it, and the getters read it. Several callers that drive one avatar
/// share its state, exactly as MMUs sharing one in-process skeleton do; the service does not isolate them.</para>
/// <para>Refusals (an <see cref="ArgumentException"/> with the reason): a null or empty avatar ID, an avatar that was
/// never initialised, an unknown joint, null arguments, a description whose joints have non-finite offsets, PostureData
/// with NaN or infinite values, positions with non-finite components, and rotations that are non-finite or (nearly)
/// zero. The last three are refused here but accepted by <see cref="IntermediateSkeleton"/>, whose results would then
/// be NaN.</para>
/// <para>Beyond <see cref="IntermediateSkeleton"/>: <see cref="MMIServiceBase.Iface.Dispose"/> with
/// <c>{"AvatarID": id}</c> removes that avatar (a long-running service would otherwise keep every avatar it ever saw),
/// <see cref="MMIServiceBase.Iface.Restart"/> removes all avatars and answers success (the in-process skeleton answers
/// failure), and <see cref="MMIServiceBase.Iface.GetStatus"/> reports the number of avatars.</para>
/// </remarks>
public sealed class SkeletonAccessService : ServiceBase, MSkeletonAccess.Iface
{
    /// <summary>Property of <see cref="MMIServiceBase.Iface.Dispose"/> naming the avatar to remove.</summary>
    public const string AvatarIdProperty = "AvatarID";

    private readonly ConcurrentDictionary<string, IntermediateSkeleton> _avatars = new(StringComparer.Ordinal);
    private readonly bool _roundTranslationsToSingle;

    /// <summary>Creates the service with no avatars.</summary>
    /// <param name="serviceId">The service ID for <see cref="MMIServiceBase.Iface.GetDescription"/>; default null, a new GUID.</param>
    /// <param name="roundTranslationsToSingle">Passed to every avatar's <see cref="IntermediateSkeleton.RoundTranslationsToSingle"/>:
    /// true reproduces MOSIM's float-rounded translations bit for bit; default false (full double precision).</param>
    public SkeletonAccessService(string? serviceId = null, bool roundTranslationsToSingle = false)
        : base(IntermediateSkeleton.ServiceName, serviceId)
    {
        _roundTranslationsToSingle = roundTranslationsToSingle;
    }

    /// <summary>The IDs of the avatars the service knows, in no particular order.</summary>
    public IReadOnlyCollection<string> AvatarIds => [.. _avatars.Keys];

    /// <summary>Creates or replaces the avatar <c>description.AvatarID</c> from its zero posture
    /// (<see cref="IntermediateSkeleton.InitializeAnthropometry"/>). Callers still working on the replaced avatar finish
    /// on the old state; the next call sees the new one.</summary>
    /// <param name="description">The avatar description.</param>
    /// <exception cref="ArgumentException">The description is null, has no avatar ID or joints, is malformed, or has
    /// non-finite joint offsets.</exception>
    public void InitializeAnthropometry(MAvatarDescription description)
    {
        if (description == null)
        {
            throw new ArgumentException("The avatar description is null.", nameof(description));
        }

        if (string.IsNullOrEmpty(description.AvatarID))
        {
            throw new ArgumentException("The avatar description has no AvatarID.", nameof(description));
        }

        foreach (var joint in description.ZeroPosture?.Joints ?? [])
        {
            if (joint?.Position != null)
            {
                Require.FiniteVector(joint.Position, $"The offset of joint '{joint.ID}'");
            }

            if (joint?.Rotation != null)
            {
                Require.Rotation(joint.Rotation, $"The offset rotation of joint '{joint.ID}'");
            }
        }

        var skeleton = new IntermediateSkeleton { RoundTranslationsToSingle = _roundTranslationsToSingle };
        skeleton.InitializeAnthropometry(description);
        _avatars[description.AvatarID] = skeleton;
    }

    /// <inheritdoc cref="IntermediateSkeleton.GetAvatarDescription"/>
    public MAvatarDescription GetAvatarDescription(string avatarID) => Skeleton(avatarID).GetAvatarDescription(avatarID);

    /// <inheritdoc cref="IntermediateSkeleton.SetAnimatedJoints"/>
    public void SetAnimatedJoints(string avatarID, List<MJointType> joints) => Skeleton(avatarID).SetAnimatedJoints(avatarID, joints);

    /// <summary>Applies PostureData to the avatar <c>values.AvatarID</c> (<see cref="IntermediateSkeleton.SetChannelData"/>).</summary>
    /// <param name="values">The posture values; every value must be finite.</param>
    /// <exception cref="ArgumentException">Null values, an unknown avatar, a NaN or infinite value, or too few values.</exception>
    public void SetChannelData(MAvatarPostureValues values)
    {
        Require.PostureValues(values, nameof(values));
        Skeleton(values.AvatarID).SetChannelData(values);
    }

    /// <inheritdoc cref="IntermediateSkeleton.GetCurrentGlobalPosture"/>
    public MAvatarPosture GetCurrentGlobalPosture(string avatarID) => Skeleton(avatarID).GetCurrentGlobalPosture(avatarID);

    /// <inheritdoc cref="IntermediateSkeleton.GetCurrentLocalPosture"/>
    public MAvatarPosture GetCurrentLocalPosture(string avatarID) => Skeleton(avatarID).GetCurrentLocalPosture(avatarID);

    /// <inheritdoc cref="IntermediateSkeleton.GetCurrentPostureValues"/>
    public MAvatarPostureValues GetCurrentPostureValues(string avatarID) => Skeleton(avatarID).GetCurrentPostureValues(avatarID);

    /// <inheritdoc cref="IntermediateSkeleton.GetCurrentPostureValuesPartial"/>
    public MAvatarPostureValues GetCurrentPostureValuesPartial(string avatarID, List<MJointType> joints) =>
        Skeleton(avatarID).GetCurrentPostureValuesPartial(avatarID, joints);

    /// <inheritdoc cref="IntermediateSkeleton.GetCurrentJointPositions"/>
    public List<MVector3> GetCurrentJointPositions(string avatarID) => Skeleton(avatarID).GetCurrentJointPositions(avatarID);

    /// <inheritdoc cref="IntermediateSkeleton.GetRootPosition"/>
    public MVector3 GetRootPosition(string avatarID) => Skeleton(avatarID).GetRootPosition(avatarID);

    /// <inheritdoc cref="IntermediateSkeleton.GetRootRotation"/>
    public MQuaternion GetRootRotation(string avatarID) => Skeleton(avatarID).GetRootRotation(avatarID);

    /// <inheritdoc cref="IntermediateSkeleton.GetGlobalJointPosition"/>
    public MVector3 GetGlobalJointPosition(string avatarId, MJointType joint) => Skeleton(avatarId).GetGlobalJointPosition(avatarId, joint);

    /// <inheritdoc cref="IntermediateSkeleton.GetGlobalJointRotation"/>
    public MQuaternion GetGlobalJointRotation(string avatarId, MJointType joint) => Skeleton(avatarId).GetGlobalJointRotation(avatarId, joint);

    /// <inheritdoc cref="IntermediateSkeleton.GetLocalJointPosition"/>
    public MVector3 GetLocalJointPosition(string avatarId, MJointType joint) => Skeleton(avatarId).GetLocalJointPosition(avatarId, joint);

    /// <inheritdoc cref="IntermediateSkeleton.GetLocalJointRotation"/>
    public MQuaternion GetLocalJointRotation(string avatarId, MJointType joint) => Skeleton(avatarId).GetLocalJointRotation(avatarId, joint);

    /// <inheritdoc cref="IntermediateSkeleton.SetRootPosition"/>
    public void SetRootPosition(string avatarId, MVector3 position) =>
        Skeleton(avatarId).SetRootPosition(avatarId, Require.FiniteVector(position, nameof(position)));

    /// <inheritdoc cref="IntermediateSkeleton.SetRootRotation"/>
    public void SetRootRotation(string avatarId, MQuaternion rotation) =>
        Skeleton(avatarId).SetRootRotation(avatarId, Require.Rotation(rotation, nameof(rotation)));

    /// <inheritdoc cref="IntermediateSkeleton.SetGlobalJointPosition"/>
    public void SetGlobalJointPosition(string avatarId, MJointType joint, MVector3 position) =>
        Skeleton(avatarId).SetGlobalJointPosition(avatarId, joint, Require.FiniteVector(position, nameof(position)));

    /// <inheritdoc cref="IntermediateSkeleton.SetGlobalJointRotation"/>
    public void SetGlobalJointRotation(string avatarId, MJointType joint, MQuaternion rotation) =>
        Skeleton(avatarId).SetGlobalJointRotation(avatarId, joint, Require.Rotation(rotation, nameof(rotation)));

    /// <inheritdoc cref="IntermediateSkeleton.SetLocalJointPosition"/>
    public void SetLocalJointPosition(string avatarId, MJointType joint, MVector3 position) =>
        Skeleton(avatarId).SetLocalJointPosition(avatarId, joint, Require.FiniteVector(position, nameof(position)));

    /// <inheritdoc cref="IntermediateSkeleton.SetLocalJointRotation"/>
    public void SetLocalJointRotation(string avatarId, MJointType joint, MQuaternion rotation) =>
        Skeleton(avatarId).SetLocalJointRotation(avatarId, joint, Require.Rotation(rotation, nameof(rotation)));

    /// <inheritdoc cref="IntermediateSkeleton.RecomputeCurrentPostureValues"/>
    public MAvatarPostureValues RecomputeCurrentPostureValues(string avatarId) => Skeleton(avatarId).RecomputeCurrentPostureValues(avatarId);

    /// <summary>Removes the avatar named by the <see cref="AvatarIdProperty"/> property; without it, keeps every avatar.</summary>
    /// <param name="properties">Optional <c>{"AvatarID": id}</c>; may be null.</param>
    /// <returns>Success; a refusal when the named avatar is not known.</returns>
    public override MBoolResponse Dispose(Dictionary<string, string> properties)
    {
        if (properties == null || !properties.TryGetValue(AvatarIdProperty, out var avatarId))
        {
            return new MBoolResponse(true);
        }

        return avatarId != null && _avatars.TryRemove(avatarId, out _)
            ? new MBoolResponse(true)
            : Refusal($"No avatar '{avatarId}' is known, so none was removed.");
    }

    /// <inheritdoc/>
    protected override void AddStatus(Dictionary<string, string> status) =>
        status["Avatars"] = _avatars.Count.ToString(System.Globalization.CultureInfo.InvariantCulture);

    /// <inheritdoc/>
    protected override void Reset() => _avatars.Clear();

    private IntermediateSkeleton Skeleton(string avatarId)
    {
        if (string.IsNullOrEmpty(avatarId))
        {
            throw new ArgumentException("The avatar ID is null or empty.", nameof(avatarId));
        }

        return _avatars.TryGetValue(avatarId, out var skeleton)
            ? skeleton
            : throw new ArgumentException($"No avatar '{avatarId}' is known; call InitializeAnthropometry with its description first.", nameof(avatarId));
    }
}
