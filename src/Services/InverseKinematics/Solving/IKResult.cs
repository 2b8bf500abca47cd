using MMIStandard;

namespace MMIServices.InverseKinematics.Solving;

/// <summary>How well one goal (constraint) was met.</summary>
/// <param name="Label">The goal's label (the MConstraint ID on the service path), or null.</param>
/// <param name="Joint">The constrained joint as given.</param>
/// <param name="ConstrainsPosition">Whether the goal constrains the position.</param>
/// <param name="ConstrainsRotation">Whether the goal constrains the rotation.</param>
/// <param name="PositionError">Distance of the joint from its target or region (metres); 0 when inside or when the
/// position is not constrained.</param>
/// <param name="RotationError">Angle between the joint's rotation and its target or region (radians); 0 when inside or
/// when the rotation is not constrained.</param>
/// <param name="Met">Whether both errors are within the tolerances of <see cref="IKOptions"/>.</param>
public sealed record IKGoalResult(
    string? Label,
    MJointType Joint,
    bool ConstrainsPosition,
    bool ConstrainsRotation,
    double PositionError,
    double RotationError,
    bool Met)
{
    /// <summary>The one value <c>MIKServiceResult.Error</c> carries for this goal: the position error in metres when the
    /// goal constrains the position, otherwise the rotation error in radians.</summary>
    public double ReportedError => ConstrainsPosition ? PositionError : RotationError;
}

/// <summary>The outcome of a solve: the new posture and, per goal in the order given, how well it was met.</summary>
public sealed class IKResult
{
    internal IKResult(MAvatarPostureValues posture, IReadOnlyList<IKGoalResult> goals)
    {
        Posture = posture;
        Goals = goals;
        Success = goals.All(g => g.Met);
    }

    /// <summary>The solved posture: a full copy of the input in which only the joints the solver moved differ.</summary>
    public MAvatarPostureValues Posture { get; }

    /// <summary>Whether every goal is met within the tolerances.</summary>
    public bool Success { get; }

    /// <summary>One entry per goal, in the order given.</summary>
    public IReadOnlyList<IKGoalResult> Goals { get; }

    /// <summary>The wire form: posture, success and one error per goal (<see cref="IKGoalResult.ReportedError"/>).</summary>
    /// <returns>A new <see cref="MIKServiceResult"/>.</returns>
    public MIKServiceResult ToServiceResult() => new(Posture, Success, Goals.Select(g => g.ReportedError).ToList());
}
