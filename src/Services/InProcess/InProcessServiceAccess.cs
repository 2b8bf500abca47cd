using MMICSharp.Common;
using MMIServices.CollisionDetection.Service;
using MMIServices.GraspPoses;
using MMIServices.InverseKinematics.Service;
using MMIServices.PathPlanning.Service;
using MMIServices.PostureBlending;
using MMIServices.WalkPoints.Service;
using Microsoft.Extensions.Logging;
using MMIStandard;

namespace MMIServices.InProcess;

/// <summary>
/// An MMU's <see cref="IServiceAccess"/> whose services are the service libraries in this process, with no register
/// and no sockets: what tests and in-process hosts give an MMU written against MOSIM's <c>ServiceAccess</c>. The answers
/// are the very ones the service processes give, because they run the same code.
/// </summary>
/// <remarks>
/// Each service is created on first use and kept; all are thread-safe. The inverse kinematics service shares its
/// per-avatar set-up (<see cref="IKAvatarRegistry.Shared"/>) with every other instance in the process, as MOSIM's MMUs
/// expect of the one IK service they all talk to. Services MMI.NET does not offer (retargeting) and the register are
/// refused with an exception that says so.
/// </remarks>
public sealed class InProcessServiceAccess : IServiceAccess
{
    private readonly Lazy<InverseKinematicsService> _ik;
    private readonly Lazy<PathPlanningService> _pathPlanning;
    private readonly Lazy<CollisionDetectionService> _collision;
    private readonly Lazy<WalkPointEstimationService> _walkPoints;
    private readonly Lazy<GraspPoseService> _grasp;
    private readonly Lazy<PostureBlendingService> _blending;

    /// <summary>Creates the access.</summary>
    /// <param name="scene">The scene constraints relative to scene objects are resolved in (the MMU's <c>SceneAccess</c>); none when null.</param>
    /// <param name="loggers">Where the services log (e.g. why no path was found); nowhere when null.</param>
    public InProcessServiceAccess(MSceneAccess.Iface? scene = null, ILoggerFactory? loggers = null)
    {
        _ik = new(() => new InverseKinematicsService(scene: scene));
        _pathPlanning = new(() => new PathPlanningService(loggers?.CreateLogger(nameof(PathPlanningService))));
        _collision = new(() => new CollisionDetectionService(loggers?.CreateLogger(nameof(CollisionDetectionService))));
        _walkPoints = new(() => new WalkPointEstimationService(loggers?.CreateLogger(nameof(WalkPointEstimationService))));
        _grasp = new(() => new GraspPoseService());
        _blending = new(() => new PostureBlendingService());
    }

    /// <inheritdoc/>
    public MGraspPoseService.Iface GraspService => _grasp.Value;

    /// <inheritdoc/>
    public MInverseKinematicsService.Iface IKService => _ik.Value;

    /// <inheritdoc/>
    public MPathPlanningService.Iface PathPlanningService => _pathPlanning.Value;

    /// <summary>Refused: MMI.NET has no retargeting service.</summary>
    /// <exception cref="InvalidOperationException">Always.</exception>
    public MRetargetingService.Iface RetargetingService =>
        throw new InvalidOperationException($"{ServiceNames.Retargeting} is not one of the in-process services (inverse kinematics, path planning, collision detection, walk points, grasp poses, posture blending).");

    /// <summary>Refused: in-process services have no register.</summary>
    /// <exception cref="InvalidOperationException">Always.</exception>
    public MMIRegisterService.Iface RegisterService =>
        throw new InvalidOperationException("In-process services have no MMI register; the MMU runs without one.");

    /// <inheritdoc/>
    public MCollisionDetectionService.Iface CollisionDetectionService => _collision.Value;

    /// <inheritdoc/>
    public MGraspPoseService.Iface GraspPoseService => _grasp.Value;

    /// <inheritdoc/>
    public MPostureBlendingService.Iface PostureBlendingService => _blending.Value;

    /// <inheritdoc/>
    public MWalkPointEstimationService.Iface WalkPointEstimationService => _walkPoints.Value;

    /// <summary>Refused: there is no service at an address in-process.</summary>
    /// <exception cref="InvalidOperationException">Always.</exception>
    public Dictionary<string, string> Consume(MIPAddress address, Dictionary<string, string> parameters) =>
        throw new InvalidOperationException("In-process services are not reached by address; call the service properties instead.");
}
