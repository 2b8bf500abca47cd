using System.Collections.Concurrent;
using Microsoft.Extensions.Logging;
using MMICSharp.Common;
using MMIServices.CollisionDetection.Colliders;
using MMIServices.CollisionDetection.Floor;
using MMIServices.CollisionDetection.ServiceSupport;
using MMIServices.WalkPoints.Estimation;
using MMIStandard;

namespace MMIServices.WalkPoints.Service;

/// <summary>
/// MOSIM's <c>walkPointEstimationService</c> (<see cref="MWalkPointEstimationService.Iface"/>) in-process: places around
/// a target object where a person can stand and reach it with a hand, best first.
/// </summary>
/// <remarks>
/// <para><b>Call.</b> <c>target</c> is the object to reach (its collider, or its position when it has none);
/// <c>sceneObjects</c> the scene (the target may be among them; it is recognised by ID); <c>amount</c> the most points
/// wanted (≥ 1); the properties are those of <see cref="WalkPointProperties"/>. The person's proportions come from an
/// avatar given to <see cref="Setup"/> and named by <c>avatarID</c>, or from <c>avatarHeight</c> with the intermediate
/// skeleton's default proportions (1.75 m when neither is given); <c>armReach</c> overrides the arm.</para>
/// <para><b>Answer.</b> One <see cref="MWalkPoint"/> per stand point, best first: <c>PositionConstraint</c> has
/// ParentObjectID "" and ParentToConstraint at (x, 0, z) with a rotation about Y that turns the avatar's forward (+Z)
/// towards the target; <c>Suitability</c> in [0, 1] as <see cref="WalkPointEstimator"/> describes. Stand points keep
/// the avatar's radius from every collider in the walking band (the path planner's rule), so each is a valid walk goal.
/// When there is none, the answer is empty and the reason is logged at Warning (and returned by <see cref="Estimate"/>).</para>
/// <para><b>Refused</b> with an <see cref="ArgumentException"/> saying what is wrong: a null target, an amount below 1, a
/// malformed property, an unknown <c>avatarID</c>, a null entry in the scene list, or a target or scene object whose
/// transform or collider cannot be used. A null scene list is an empty scene.</para>
/// <para><see cref="Setup"/> keeps the proportions of each avatar it is given (by AvatarID, at most
/// <see cref="MaxAvatars"/>); everything else is per call. Thread-safe; concurrent calls run in parallel.</para>
/// </remarks>
public sealed class WalkPointEstimationService : InProcessServiceBase, MWalkPointEstimationService.Iface
{
    /// <summary>The most avatars <see cref="Setup"/> keeps; a further new one is refused.</summary>
    public const int MaxAvatars = 10_000;

    private readonly ConcurrentDictionary<string, AvatarReach> _avatars = new(StringComparer.Ordinal);

    /// <summary>Creates the service.</summary>
    /// <param name="logger">Where failures to find walk points are logged (Warning); none by default.</param>
    /// <param name="serviceId">The service ID for <see cref="InProcessServiceBase.GetDescription"/>; default
    /// <c>mmi.net:walkPointEstimationService</c>.</param>
    /// <param name="addresses">Where a host serves it, for the description; none in-process.</param>
    public WalkPointEstimationService(ILogger? logger = null, string? serviceId = null, IEnumerable<MIPAddress>? addresses = null)
        : base(ServiceNames.WalkPointEstimation, serviceId, addresses, logger)
    {
    }

    /// <summary>Measures and keeps the avatar's proportions, for calls that name it with <c>avatarID</c>.</summary>
    /// <param name="avatar">The avatar description.</param>
    /// <param name="properties">Ignored.</param>
    /// <returns>Success, or failure with the reason in <c>LogData</c> (an unmeasurable description, too many avatars).</returns>
    public override MBoolResponse Setup(MAvatarDescription avatar, Dictionary<string, string> properties)
    {
        try
        {
            ArgumentNullException.ThrowIfNull(avatar);
            var reach = AvatarReach.FromDescription(avatar);
            if (_avatars.Count >= MaxAvatars && !_avatars.ContainsKey(avatar.AvatarID ?? ""))
            {
                return new MBoolResponse(false) { LogData = [$"More than {MaxAvatars} avatars were set up; '{avatar.AvatarID}' is refused."] };
            }

            _avatars[avatar.AvatarID ?? ""] = reach;
            return new MBoolResponse(true);
        }
        catch (ArgumentException e)
        {
            Logger.LogWarning("Setup refused: {Message}", e.Message);
            return new MBoolResponse(false) { LogData = [e.Message] };
        }
    }

    /// <summary>Stand points around <paramref name="target"/>, best first.</summary>
    /// <param name="sceneObjects">The scene; null is an empty scene.</param>
    /// <param name="target">The object to reach.</param>
    /// <param name="amount">The most points wanted (≥ 1).</param>
    /// <param name="properties">See <see cref="WalkPointProperties"/>; null gives the defaults.</param>
    /// <returns>The walk points; empty when there are none.</returns>
    /// <exception cref="ArgumentException">The input is refused (see the class remarks).</exception>
    public List<MWalkPoint> EstimateWalkPoints(List<MSceneObject> sceneObjects, MSceneObject target, int amount, Dictionary<string, string> properties) =>
        Estimate(sceneObjects, target, amount, properties).Points.Select(ToWalkPoint).ToList();

    /// <summary>Estimates like <see cref="EstimateWalkPoints"/> and returns the whole outcome with the scores, or the
    /// reason there are no points.</summary>
    /// <param name="sceneObjects">The scene; null is an empty scene.</param>
    /// <param name="target">The object to reach.</param>
    /// <param name="amount">The most points wanted (≥ 1).</param>
    /// <param name="properties">See <see cref="WalkPointProperties"/>; null gives the defaults.</param>
    /// <returns>The outcome.</returns>
    /// <exception cref="ArgumentException">The input is refused (see the class remarks).</exception>
    public WalkPointResult Estimate(IEnumerable<MSceneObject>? sceneObjects, MSceneObject target, int amount, IReadOnlyDictionary<string, string>? properties)
    {
        ArgumentNullException.ThrowIfNull(target);
        if (amount < 1)
        {
            throw new ArgumentOutOfRangeException(nameof(amount), amount, "At least one walk point must be asked for.");
        }

        var options = WalkPointOptions.FromProperties(properties, id => _avatars.TryGetValue(id, out var reach) ? reach : null);
        WalkTarget walkTarget;
        try
        {
            walkTarget = WalkTarget.FromSceneObject(target);
        }
        catch (ColliderException e)
        {
            throw new ColliderException(e.Error, target.ID, $"The target {(string.IsNullOrEmpty(target.ID) ? "(without ID)" : $"'{target.ID}'")}: {e.Message}", nameof(target));
        }

        var scene = FloorScene.Build(sceneObjects, options.Band, o => !string.Equals(o.ID, target.ID, StringComparison.Ordinal));
        var result = WalkPointEstimator.Estimate(walkTarget, scene, amount, options);
        if (result.Points.Count == 0)
        {
            Logger.LogWarning("No walk points for target {Target}: {Reason}", target.ID, result.Reason);
        }

        return result;
    }

    /// <summary>The wire form of a stand point (see the class remarks).</summary>
    /// <param name="point">The stand point.</param>
    /// <returns>A new walk point.</returns>
    public static MWalkPoint ToWalkPoint(WalkPointCandidate point)
    {
        ArgumentNullException.ThrowIfNull(point);
        var q = point.Rotation();
        return new MWalkPoint(
            new MGeometryConstraint("")
            {
                ParentToConstraint = new MTransform("", new MVector3(point.Position.X, 0, point.Position.Z), new MQuaternion(q.X, q.Y, q.Z, q.W)),
            },
            point.Suitability);
    }

    /// <inheritdoc/>
    protected override IEnumerable<MParameter> DescribeParameters() =>
    [
        new(WalkPointProperties.AvatarId, "string", "An avatar given to Setup whose proportions to use.", false),
        new(WalkPointProperties.AvatarHeight, "float", "Body height in metres, with the intermediate skeleton's default proportions, when no avatarID is given. Default 1.75.", false),
        new(WalkPointProperties.ArmReach, "float", "Shoulder-to-grip reach in metres; default from the proportions (0.356 x height).", false),
        new(WalkPointProperties.Radius, "float", "Avatar radius in metres: stand points keep this distance from every collider. Default 0.3.", false),
        new(WalkPointProperties.FloorClearance, "float", "Colliders entirely below this height (metres) do not block. Default 0.05.", false),
        new(WalkPointProperties.SampleSpacing, "float", "Spacing of the candidate grid in metres. Default 0.05.", false),
        new(WalkPointProperties.MinSeparation, "float", "Least distance between two returned points in metres. Default 0.25.", false),
        new(WalkPointProperties.LineOfReach, "bool", "Whether the reach must not pass through other colliders. Default true.", false),
    ];
}
