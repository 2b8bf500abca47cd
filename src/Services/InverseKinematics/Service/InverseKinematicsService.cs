using System.Globalization;
using MMICSharp.Common;
using MMIServices.InverseKinematics.Solving;
using MMIStandard;

namespace MMIServices.InverseKinematics.Service;

/// <summary>
/// MOSIM's inverse-kinematics service (<c>ikService</c>, <see cref="MInverseKinematicsService.Iface"/>) in process: the
/// handler a Thrift host serves, and what MMUs, the co-simulator and tests call directly. Every method is thread-safe
/// and concurrent calls run in parallel (no lock is held while solving).
/// </summary>
/// <remarks>
/// <para>Per-avatar state (the skeleton from <see cref="Setup"/>) lives in an <see cref="IKAvatarRegistry"/>, by default
/// the process-wide <see cref="IKAvatarRegistry.Shared"/>, so it survives connections and service instances. A call for
/// an avatar never set up is answered with MOSIM's default skeleton (<see cref="IKSolver.MosimDefault"/>).</para>
/// <para>Errors: bad input (null arguments, NaN, wrong posture length, unknown joints, unknown properties, unknown scene
/// objects) throws <see cref="IKException"/> with a message saying what is wrong; a Thrift host turns it into a
/// <c>TApplicationException</c>. An unreachable target is no error: the result holds the closest pose,
/// <c>Success = false</c> and the distance in <c>Error</c>.</para>
/// </remarks>
public sealed class InverseKinematicsService : MInverseKinematicsService.Iface
{
    private readonly string _serviceId;
    private readonly List<MIPAddress> _addresses;
    private long _calls;

    /// <summary>Creates the service.</summary>
    /// <param name="avatars">Per-avatar state; null = <see cref="IKAvatarRegistry.Shared"/>.</param>
    /// <param name="scene">Resolves constraints relative to scene objects (<c>ParentObjectID</c>); null = none, and such
    /// constraints are refused.</param>
    /// <param name="serviceId">The ID <see cref="GetDescription"/> reports; null = a new GUID.</param>
    /// <param name="addresses">The addresses <see cref="GetDescription"/> reports (the host's); null = none.</param>
    public InverseKinematicsService(IKAvatarRegistry? avatars = null, MSceneAccess.Iface? scene = null, string? serviceId = null, IEnumerable<MIPAddress>? addresses = null)
    {
        Avatars = avatars ?? IKAvatarRegistry.Shared;
        Scene = scene;
        _serviceId = serviceId ?? Guid.NewGuid().ToString();
        _addresses = addresses?.ToList() ?? [];
    }

    /// <summary>The per-avatar state this instance uses.</summary>
    public IKAvatarRegistry Avatars { get; }

    /// <summary>The scene constraints with a ParentObjectID are resolved in, or null.</summary>
    public MSceneAccess.Iface? Scene { get; }

    /// <inheritdoc/>
    /// <remarks><c>Running = True</c>, the number of avatars set up and of IK calls answered by this instance.</remarks>
    public Dictionary<string, string> GetStatus() => new(StringComparer.Ordinal)
    {
        ["Running"] = "True",
        ["Avatars"] = Avatars.Count.ToString(CultureInfo.InvariantCulture),
        ["Calls"] = Interlocked.Read(ref _calls).ToString(CultureInfo.InvariantCulture),
    };

    /// <inheritdoc/>
    /// <remarks>Name <c>ikService</c> (<see cref="ServiceNames.InverseKinematics"/>), language C#.</remarks>
    public MServiceDescription GetDescription() => new(ServiceNames.InverseKinematics, _serviceId, "C#", [.. _addresses]);

    /// <inheritdoc/>
    /// <remarks>Stores the avatar's skeleton by avatar ID for every later call, from any connection or instance sharing
    /// the registry; a second Setup replaces the first. <paramref name="properties"/> may be null or empty (as MOSIM
    /// sends it); its keys (<see cref="IKOptions.Keys"/>) become that avatar's defaults.</remarks>
    /// <exception cref="IKException">The description is null or malformed, or a property is unknown.</exception>
    public MBoolResponse Setup(MAvatarDescription avatar, Dictionary<string, string> properties)
    {
        var options = IKOptions.Default.With(properties);
        Avatars.Setup(avatar, options);
        return new MBoolResponse(true);
    }

    /// <inheritdoc/>
    /// <remarks>Solves every joint constraint at once on the avatar's skeleton (the one from Setup, else MOSIM's
    /// default). The result's posture is a full copy of the input in which only the joints the IK moved differ;
    /// <c>Error</c> has one value per constraint: metres when it constrains a position, else radians.</remarks>
    /// <exception cref="IKException">The input is invalid.</exception>
    public MIKServiceResult CalculateIKPosture(MAvatarPostureValues postureValues, List<MConstraint> constraints, Dictionary<string, string> properties)
    {
        var (solver, defaults) = Resolve(postureValues);
        var options = defaults.With(properties);
        var result = solver.Solve(postureValues, constraints, Scene, options);
        Interlocked.Increment(ref _calls);
        return result.ToServiceResult();
    }

    /// <inheritdoc/>
    /// <remarks>The legacy API on the same solver: each <see cref="MIKProperty"/> sets the position (X, Y, Z) or rotation
    /// (X, Y, Z, W) of a hand (wrist), foot (ankle) or the root (pelvis) with its weight.</remarks>
    /// <exception cref="IKException">The input is invalid.</exception>
    public MAvatarPostureValues ComputeIK(MAvatarPostureValues postureValues, List<MIKProperty> properties)
    {
        var (solver, defaults) = Resolve(postureValues);
        var result = solver.Solve(postureValues, properties, defaults);
        Interlocked.Increment(ref _calls);
        return result.Posture;
    }

    /// <inheritdoc/>
    /// <remarks>Nothing to consume; returns an empty map. Unknown keys are refused like everywhere else.</remarks>
    public Dictionary<string, string> Consume(Dictionary<string, string> properties)
    {
        CheckNoProperties(properties, nameof(Consume));
        return [];
    }

    /// <inheritdoc/>
    /// <remarks>Keeps the shared per-avatar state, which other connections still use, unless <c>AvatarID</c> names an
    /// avatar to forget.</remarks>
    public MBoolResponse Dispose(Dictionary<string, string> properties)
    {
        if (properties != null && properties.TryGetValue("AvatarID", out var avatarId))
        {
            CheckNoProperties(properties.Where(p => !string.Equals(p.Key, "AvatarID", StringComparison.Ordinal)).ToDictionary(StringComparer.Ordinal), nameof(Dispose));
            Avatars.Forget(avatarId);
            return new MBoolResponse(true);
        }

        CheckNoProperties(properties, nameof(Dispose));
        return new MBoolResponse(true);
    }

    /// <inheritdoc/>
    /// <remarks>Forgets every avatar set up; later calls use MOSIM's default skeleton until Setup is called again.</remarks>
    public MBoolResponse Restart(Dictionary<string, string> properties)
    {
        CheckNoProperties(properties, nameof(Restart));
        Avatars.Clear();
        return new MBoolResponse(true);
    }

    private (IKSolver Solver, IKOptions Options) Resolve(MAvatarPostureValues posture)
    {
        if (posture == null)
        {
            throw new IKException(IKErrorCode.MissingArgument, "The posture values are null.");
        }

        if (posture.AvatarID == null)
        {
            throw new IKException(IKErrorCode.MissingArgument, "The posture values have no AvatarID.");
        }

        return Avatars.Resolve(posture.AvatarID);
    }

    private static void CheckNoProperties(Dictionary<string, string>? properties, string method)
    {
        if (properties is { Count: > 0 })
        {
            throw new IKException(IKErrorCode.UnknownProperty, $"{method} takes no properties here, got '{string.Join("', '", properties.Keys)}'.");
        }
    }
}
