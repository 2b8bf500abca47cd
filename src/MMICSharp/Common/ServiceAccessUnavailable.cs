using MMIStandard;

namespace MMICSharp.Common;

/// <summary>
/// The service access of an MMU that runs without an MMI register (in-process, in tests): every lookup fails
/// with a message that says so, instead of a <see cref="NullReferenceException"/>.
/// </summary>
public sealed class ServiceAccessUnavailable : IServiceAccess
{
    /// <summary>The one instance.</summary>
    public static readonly ServiceAccessUnavailable Instance = new();

    private ServiceAccessUnavailable()
    {
    }

    /// <inheritdoc/>
    public MGraspPoseService.Iface GraspService => throw Unavailable("graspPoseService");

    /// <inheritdoc/>
    public MInverseKinematicsService.Iface IKService => throw Unavailable(ServiceNames.InverseKinematics);

    /// <inheritdoc/>
    public MPathPlanningService.Iface PathPlanningService => throw Unavailable(ServiceNames.PathPlanning);

    /// <inheritdoc/>
    public MRetargetingService.Iface RetargetingService => throw Unavailable(ServiceNames.Retargeting);

    /// <inheritdoc/>
    public MMIRegisterService.Iface RegisterService => throw Unavailable("the MMI register");

    /// <inheritdoc/>
    public MCollisionDetectionService.Iface CollisionDetectionService => throw Unavailable(ServiceNames.CollisionDetection);

    /// <inheritdoc/>
    public MGraspPoseService.Iface GraspPoseService => throw Unavailable(ServiceNames.GraspPose);

    /// <inheritdoc/>
    public MPostureBlendingService.Iface PostureBlendingService => throw Unavailable(ServiceNames.PostureBlending);

    /// <inheritdoc/>
    public MWalkPointEstimationService.Iface WalkPointEstimationService => throw Unavailable(ServiceNames.WalkPointEstimation);

    /// <inheritdoc/>
    public Dictionary<string, string> Consume(MIPAddress address, Dictionary<string, string> parameters)
    {
        throw Unavailable("Consume");
    }

    private static InvalidOperationException Unavailable(string service)
    {
        return new InvalidOperationException(
            $"No MMI register is connected to this MMU, so {service} cannot be reached. Services are available when the MMU runs in an adapter started with a register address.");
    }
}
