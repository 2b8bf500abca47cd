namespace MMICSharp.Common;

/// <summary>The names under which MOSIM's services register (<c>MServiceDescription.Name</c>).</summary>
public static class ServiceNames
{
    /// <summary><c>ikService</c>.</summary>
    public const string InverseKinematics = "ikService";

    /// <summary><c>pathPlanningService</c>.</summary>
    public const string PathPlanning = "pathPlanningService";

    /// <summary><c>retargetingService</c>.</summary>
    public const string Retargeting = "retargetingService";

    /// <summary><c>collisionDetectionService</c>.</summary>
    public const string CollisionDetection = "collisionDetectionService";

    /// <summary><c>graspPoseService</c>.</summary>
    public const string GraspPose = "graspPoseService";

    /// <summary><c>walkPointEstimationService</c>.</summary>
    public const string WalkPointEstimation = "walkPointEstimationService";

    /// <summary><c>postureBlendingService</c>.</summary>
    public const string PostureBlending = "postureBlendingService";
}
