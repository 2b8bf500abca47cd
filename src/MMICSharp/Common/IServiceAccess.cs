using MMIStandard;

namespace MMICSharp.Common;

/// <summary>
/// The MMI services an MMU can call, found by name in the MMI register. Each property connects on first use and
/// keeps its connection.
/// </summary>
/// <remarks>
/// MOSIM's interface also exposes the concrete client classes (<c>IKServiceClient</c>, ...); MMUs use only the
/// service interfaces below, so only those are part of this contract.
/// </remarks>
public interface IServiceAccess
{
    /// <summary>Grasp pose service (MOSIM's name for <see cref="GraspPoseService"/>).</summary>
    MGraspPoseService.Iface GraspService { get; }

    /// <summary>The inverse kinematics service, registered as <c>ikService</c>.</summary>
    MInverseKinematicsService.Iface IKService { get; }

    /// <summary>The path planning service, registered as <c>pathPlanningService</c>.</summary>
    MPathPlanningService.Iface PathPlanningService { get; }

    /// <summary>The retargeting service, registered as <c>retargetingService</c>.</summary>
    MRetargetingService.Iface RetargetingService { get; }

    /// <summary>The MMI register itself.</summary>
    MMIRegisterService.Iface RegisterService { get; }

    /// <summary>The collision detection service, registered as <c>collisionDetectionService</c>.</summary>
    MCollisionDetectionService.Iface CollisionDetectionService { get; }

    /// <summary>The grasp pose service, registered as <c>graspPoseService</c>.</summary>
    MGraspPoseService.Iface GraspPoseService { get; }

    /// <summary>The posture blending service, registered as <c>postureBlendingService</c>.</summary>
    MPostureBlendingService.Iface PostureBlendingService { get; }

    /// <summary>The walk point estimation service, registered as <c>walkPointEstimationService</c>.</summary>
    MWalkPointEstimationService.Iface WalkPointEstimationService { get; }

    /// <summary>Calls the generic <c>Consume</c> method of the service at <paramref name="address"/>.</summary>
    Dictionary<string, string> Consume(MIPAddress address, Dictionary<string, string> parameters);
}
