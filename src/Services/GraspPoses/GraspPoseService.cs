using System.Collections.Concurrent;
using System.Globalization;
using MMICSharp.Common;
using MMIServices.Common;
using MMIStandard;

namespace MMIServices.GraspPoses;

/// <summary>
/// MOSIM's grasp pose service (<see cref="MGraspPoseService.Iface"/>, registered as <see cref="ServiceNames.GraspPose"/>):
/// wrist and fingertip targets for grasping a scene object with one hand, best first, computed by a
/// <see cref="GraspPlanner"/> from the object's collider.
/// </summary>
/// <remarks>
/// <para><b>Answer.</b> Groups of six <see cref="MGeometryConstraint"/>, one group per candidate grasp, best first
/// (<see cref="GraspCandidate.ToConstraints"/>): the wrist, then the thumb, index, middle, ring and little fingertips,
/// each with <c>ParentObjectID = ""</c> and a world <c>ParentToConstraint</c> whose ID is the joint's name
/// (<c>RightWrist</c>, <c>RightThumbTip</c>, …). The wrist's rotation is its intermediate-skeleton global rotation (the
/// wrist target reach and IK take); the tips have identity rotation. A caller that wants MOSIM's single pose takes the
/// first six. An empty list means no grasp was found (with <c>repositionHand = false</c>: no finger can touch the object
/// from where the hand is).</para>
/// <para><b>Arguments.</b> <c>handType</c> names the hand: <c>LeftWrist</c> or <c>RightWrist</c>, or any finger joint of
/// that hand (<see cref="HandSides.FromJointType"/>); other values are refused. <c>repositionHand</c> true moves the
/// hand to grasps on the object; false keeps the wrist where <c>posture</c> has it and only closes the fingers.
/// <c>posture</c> gives the avatar's current posture, which places the hand and orders the candidates. The object's
/// <c>Transform</c> is its world pose, as MOSIM's engines send it (also when <c>Transform.Parent</c> is set).</para>
/// <para><b>Avatars.</b> <see cref="Setup"/> with an avatar's description makes the service use its real proportions.
/// Without Setup an avatar is taken to be a standard adult of <see cref="DefaultAvatar.DefaultBodyHeight"/> m
/// (<see cref="DefaultAvatar.Create"/>), so its hand size and current wrist are approximate.</para>
/// <para><b>Refusals</b> (an <see cref="ArgumentException"/> with the reason): bad posture values (null, NaN, wrong
/// length, partial), a <c>handType</c> that names no hand, an object that is null, has no collider, or has a cone,
/// custom or zero-sized collider.</para>
/// <para>Thread-safe; concurrent calls are served in parallel.</para>
/// </remarks>
public sealed class GraspPoseService : ServiceBase, MGraspPoseService.Iface
{
    /// <summary>Property of <see cref="Dispose"/> naming the avatar whose Setup description is dropped.</summary>
    public const string AvatarIdProperty = "AvatarID";

    private readonly Lazy<GraspPlanner> _standardAdult = new(() => new GraspPlanner(DefaultAvatar.Create("standard-adult")));
    private readonly ConcurrentDictionary<string, GraspPlanner> _planners = new(StringComparer.Ordinal);

    /// <summary>Creates the service.</summary>
    /// <param name="serviceId">The service ID for <see cref="MMIServiceBase.Iface.GetDescription"/>; default null, a new GUID.</param>
    public GraspPoseService(string? serviceId = null)
        : base(ServiceNames.GraspPose, serviceId)
    {
    }

    /// <summary>Candidate grasps of one hand, best first, as groups of six constraints (see the class remarks).</summary>
    /// <param name="posture">The avatar's current posture.</param>
    /// <param name="handType"><c>LeftWrist</c>, <c>RightWrist</c>, or a finger joint of the hand.</param>
    /// <param name="sceneObject">The object to grasp; it needs a collider.</param>
    /// <param name="repositionHand">True: move the hand to grasps on the object. False: keep the wrist, close the fingers.</param>
    /// <returns>A new list of 6 × (number of candidates) constraints.</returns>
    /// <exception cref="ArgumentException">Bad input; the message says which.</exception>
    public List<MGeometryConstraint> GetGraspPoses(MAvatarPostureValues posture, MJointType handType, MSceneObject sceneObject, bool repositionHand)
    {
        var hand = HandSides.FromJointType(handType);
        Require.PostureValues(posture, nameof(posture));
        return [.. PlannerFor(posture.AvatarID).Plan(posture, hand, sceneObject, repositionHand).SelectMany(c => c.ToConstraints())];
    }

    /// <summary>The planner the service uses for an avatar: the one of its Setup description, else the standard adult's.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <returns>The planner (shared; thread-safe).</returns>
    public GraspPlanner PlannerFor(string avatarId) =>
        avatarId != null && _planners.TryGetValue(avatarId, out var planner) ? planner : _standardAdult.Value;

    /// <summary>Makes the service use the proportions of this avatar description for <c>avatar.AvatarID</c>.</summary>
    /// <param name="avatar">The avatar's description.</param>
    /// <param name="properties">Ignored; may be null.</param>
    /// <returns>Success, or a refusal (null or malformed description, no intermediate-skeleton hands) with the reason.</returns>
    public override MBoolResponse Setup(MAvatarDescription avatar, Dictionary<string, string> properties)
    {
        if (avatar == null || string.IsNullOrEmpty(avatar.AvatarID))
        {
            return Refusal("Setup needs an avatar description with an AvatarID.");
        }

        try
        {
            _planners[avatar.AvatarID] = new GraspPlanner(avatar);
            return new MBoolResponse(true);
        }
        catch (ArgumentException error)
        {
            return Refusal($"The description of avatar '{avatar.AvatarID}' cannot be used for grasping: {error.Message}");
        }
    }

    /// <summary>Drops the Setup description of the avatar named by <see cref="AvatarIdProperty"/>; without it, keeps everything.</summary>
    /// <param name="properties">Optional <c>{"AvatarID": id}</c>; may be null.</param>
    /// <returns>Success.</returns>
    public override MBoolResponse Dispose(Dictionary<string, string> properties)
    {
        if (properties != null && properties.TryGetValue(AvatarIdProperty, out var avatarId) && avatarId != null)
        {
            _planners.TryRemove(avatarId, out _);
        }

        return new MBoolResponse(true);
    }

    /// <inheritdoc/>
    protected override void AddStatus(Dictionary<string, string> status) =>
        status["AvatarsSetUp"] = _planners.Count.ToString(CultureInfo.InvariantCulture);

    /// <inheritdoc/>
    protected override void Reset() => _planners.Clear();
}
