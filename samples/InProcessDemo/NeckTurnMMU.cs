using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMIStandard;

namespace InProcessDemo;

/// <summary>
/// A minimal MMU: turns the head about the vertical axis by actuating only the neck joint (C4C5Joint), with a
/// minimum-jerk profile so it starts and stops smoothly, then raises <c>end</c>.
/// </summary>
[MMUDescription("MMI.NET", "1.0", "NeckTurn", "Pose/NeckTurn", "", "Turns the head.", "Turns the head about the vertical axis by rotating the neck joint.", VendorDomain = "mmi.net")]
public sealed class NeckTurnMMU : MMUBase
{
    private MInstruction? _instruction;
    private MQuaternion _startNeckRotation = MQuaternion.Identity;
    private double _angleDegrees;
    private double _durationSeconds;
    private double _elapsedSeconds;
    private bool _started;
    private bool _ended;

    /// <summary>Takes the turn angle and duration from the instruction and remembers where the neck starts.</summary>
    [MParameter("Angle", "float", "Yaw of the head turn in degrees; positive turns right. Default 45.", false)]
    [MParameter("Duration", "float", "Duration of the turn in seconds. Default 1.5.", false)]
    public override MBoolResponse AssignInstruction(MInstruction instruction, MSimulationState simulationState)
    {
        var properties = instruction.Properties ?? new Dictionary<string, string>(StringComparer.Ordinal);
        _angleDegrees = properties.GetValue(out double angle, "Angle") ? angle : 45;
        _durationSeconds = properties.GetValue(out double duration, "Duration") && duration > 0 ? duration : 1.5;

        SkeletonAccess.SetChannelData(simulationState.Current);
        _startNeckRotation = SkeletonAccess.GetLocalJointRotation(AvatarDescription.AvatarID, MJointType.C4C5Joint);
        _instruction = instruction;
        _elapsedSeconds = 0;
        _started = false;
        _ended = false;
        return new MBoolResponse(true);
    }

    /// <summary>Advances the turn by <paramref name="time"/> seconds.</summary>
    [MSimulationEvent("start", mmiConstants.MSimulationEvent_Start)]
    [MSimulationEvent("end", mmiConstants.MSimulationEvent_End)]
    public override MSimulationResult DoStep(double time, MSimulationState simulationState)
    {
        var result = base.DoStep(time, simulationState);
        if (_instruction == null || _ended)
        {
            return result;
        }

        if (!_started)
        {
            _started = true;
            result.Events!.Add(new MSimulationEvent(_instruction.Name, mmiConstants.MSimulationEvent_Start, _instruction.ID));
        }

        _elapsedSeconds += Math.Max(0, time);
        var progress = Math.Min(1, _elapsedSeconds / _durationSeconds);
        var yaw = _angleDegrees * MinimumJerk(progress);

        SkeletonAccess.SetChannelData(simulationState.Current);
        var turn = MQuaternionExtensions.FromEuler(new MVector3(0, yaw, 0));
        SkeletonAccess.SetLocalJointRotation(AvatarDescription.AvatarID, MJointType.C4C5Joint, _startNeckRotation.Multiply(turn));
        result.Posture = SkeletonAccess.RecomputeCurrentPostureValues(AvatarDescription.AvatarID);

        if (progress >= 1)
        {
            _ended = true;
            result.Events!.Add(new MSimulationEvent(_instruction.Name, mmiConstants.MSimulationEvent_End, _instruction.ID));
        }

        return result;
    }

    // Position profile of a minimum-jerk movement: zero velocity and acceleration at both ends.
    private static double MinimumJerk(double s) => s * s * s * (10 - (15 * s) + (6 * s * s));
}
