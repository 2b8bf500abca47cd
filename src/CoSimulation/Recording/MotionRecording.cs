using MMIStandard;

namespace MMICoSimulation.Recording;

/// <summary>An event an MMU raised during a run, with where in the run it happened.</summary>
/// <param name="Frame">Frame number (1 = the first step; 0 = before any step).</param>
/// <param name="Time">Simulated time in seconds at the end of that frame.</param>
/// <param name="AvatarId">The avatar whose MMU raised it.</param>
/// <param name="InstructionId">The instruction it refers to (<c>MSimulationEvent.Reference</c>).</param>
/// <param name="MmuId">The MMU that raised it.</param>
/// <param name="Type">The event type, e.g. <c>start</c>, <c>end</c>.</param>
/// <param name="Name">The event's name as the MMU set it.</param>
public sealed record RecordedEvent(int Frame, double Time, string AvatarId, string InstructionId, string MmuId, string Type, string Name);

/// <summary>The motion of one avatar over a run: its skeleton, one posture per frame, and the events.</summary>
public sealed class MotionRecording
{
    /// <summary>Creates an empty recording.</summary>
    /// <param name="avatar">The avatar's description (its skeleton's zero posture defines the BVH hierarchy).</param>
    /// <param name="frameTime">Seconds per frame.</param>
    public MotionRecording(MAvatarDescription avatar, double frameTime)
    {
        Avatar = avatar ?? throw new ArgumentNullException(nameof(avatar));
        if (!(frameTime > 0))
        {
            throw new ArgumentOutOfRangeException(nameof(frameTime), frameTime, "The frame time must be positive.");
        }

        FrameTime = frameTime;
    }

    /// <summary>The avatar's description.</summary>
    public MAvatarDescription Avatar { get; }

    /// <summary>The avatar's ID.</summary>
    public string AvatarId => Avatar.AvatarID;

    /// <summary>Seconds per frame.</summary>
    public double FrameTime { get; }

    /// <summary>Postures in frame order: element 0 is the posture before the first step, element n the posture after step n.</summary>
    public List<MAvatarPostureValues> Frames { get; } = [];

    /// <summary>Events in the order they were raised.</summary>
    public List<RecordedEvent> Events { get; } = [];
}
