using MMIStandard;

namespace MMICSharp.Common;

/// <summary>
/// Base class of a Motion Model Unit: every member of the MMI contract with a working default, so an MMU
/// overrides only what it needs (usually <see cref="Initialize"/>, <see cref="AssignInstruction"/> and
/// <see cref="DoStep"/>).
/// </summary>
/// <remarks>
/// <para><b>Error contract.</b> An MMU may throw from any method; the adapter never lets that take down the
/// adapter or the connection. A throwing <c>Initialize</c>, <c>AssignInstruction</c>, <c>CheckPrerequisites</c>,
/// <c>Abort</c>, <c>Dispose</c> or <c>RestoreCheckpoint</c> is answered with a failed <see cref="MBoolResponse"/>
/// whose <c>LogData</c> holds the exception message and the top of its stack. A throwing <c>DoStep</c> is
/// answered with a result that carries the input posture (<c>simulationState.Current</c>) unchanged, an
/// <c>exception</c> event (<see cref="mmiConstants.MSimulationEvent_Exception"/>) referencing the current
/// instruction, and the message in <c>LogData</c>. Return failures as values where you can: they are cheaper and
/// say more than an exception.</para>
/// <para><b>Threading.</b> The adapter calls one MMU instance from one call at a time; instances of the same MMU
/// for other avatars run in parallel, so keep state in instance fields, not static ones.</para>
/// <para>Units throughout the MMI: metres, seconds, and quaternions for rotations (Unity's left-handed, Y-up frame).</para>
/// </remarks>
public class MMUBase : IMotionModelUnitDev
{
    /// <summary>
    /// The avatar this MMU animates, stored by <see cref="Initialize"/>; null before initialisation.
    /// </summary>
    protected MAvatarDescription AvatarDescription = null!;

    /// <summary>The motion type the MMU implements, e.g. <c>Pose/Reach</c> (used to route instructions).</summary>
    public string MotionType { get; set; } = string.Empty;

    /// <inheritdoc/>
    public string Name { get; set; } = string.Empty;

    /// <inheritdoc/>
    public string ID { get; set; } = string.Empty;

    /// <inheritdoc/>
    /// <remarks>Defaults to an empty in-process <see cref="MMIScene"/>; the adapter replaces it with the session's scene.</remarks>
    public MSceneAccess.Iface SceneAccess { get; set; } = new MMIScene();

    /// <inheritdoc/>
    /// <remarks>
    /// The adapter injects a fresh <see cref="IntermediateSkeleton"/> before <see cref="Initialize"/>. When the MMU
    /// runs in-process without an adapter and none was set, <see cref="Initialize"/> creates one for the avatar.
    /// </remarks>
    public MSkeletonAccess.Iface SkeletonAccess { get; set; } = null!;

    /// <inheritdoc/>
    /// <remarks>Until the adapter connects one, every service lookup fails with a clear <see cref="InvalidOperationException"/>.</remarks>
    public IServiceAccess ServiceAccess { get; set; } = ServiceAccessUnavailable.Instance;

    /// <inheritdoc/>
    public AdapterEndpoint? AdapterEndpoint { get; set; }

    /// <summary>
    /// Prepares the MMU for an avatar: stores <paramref name="avatarDescription"/> in <see cref="AvatarDescription"/>
    /// and, if no skeleton access was injected, creates an <see cref="IntermediateSkeleton"/> for it.
    /// </summary>
    /// <param name="avatarDescription">The avatar's skeleton (zero posture) and properties.</param>
    /// <param name="properties">Initialisation parameters (strings); may be empty.</param>
    /// <returns>Success, or a failure with the reason in <c>LogData</c>.</returns>
    public virtual MBoolResponse Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties)
    {
        if (avatarDescription == null)
        {
            return Failure("Initialize needs an avatar description; got none.");
        }

        AvatarDescription = avatarDescription;
        if (SkeletonAccess == null)
        {
            var skeleton = new IntermediateSkeleton();
            skeleton.InitializeAnthropometry(avatarDescription);
            SkeletonAccess = skeleton;
        }

        return new MBoolResponse(true);
    }

    /// <summary>Starts an instruction. The default accepts every instruction.</summary>
    /// <param name="instruction">The instruction: ID, motion type, string properties and constraints.</param>
    /// <param name="simulationState">The avatar's posture when the instruction is assigned.</param>
    public virtual MBoolResponse AssignInstruction(MInstruction instruction, MSimulationState simulationState)
    {
        return new MBoolResponse(true);
    }

    /// <summary>
    /// Computes one frame. The default leaves the posture as it came in: the result carries
    /// <c>simulationState.Current</c> and copies of the constraints, scene manipulations and events accumulated so far
    /// (copies, so what a subclass adds to the result never changes the caller's state).
    /// </summary>
    /// <param name="time">The time step to advance, in seconds (the interval since the last call, not an absolute time).</param>
    /// <param name="simulationState">Initial posture of the frame, current posture after higher-priority MMUs, and what they produced.</param>
    public virtual MSimulationResult DoStep(double time, MSimulationState simulationState)
    {
        return new MSimulationResult
        {
            Posture = simulationState?.Current ?? new MAvatarPostureValues(AvatarDescription?.AvatarID ?? string.Empty, new List<double>()),
            Constraints = new List<MConstraint>(simulationState?.Constraints ?? []),
            SceneManipulations = new List<MSceneManipulation>(simulationState?.SceneManipulations ?? []),
            Events = new List<MSimulationEvent>(simulationState?.Events ?? []),
        };
    }

    /// <summary>Tells whether the instruction can start now. The default says yes.</summary>
    public virtual MBoolResponse CheckPrerequisites(MInstruction instruction)
    {
        return new MBoolResponse(true);
    }

    /// <summary>Stops the running instruction. The default does nothing and reports success.</summary>
    /// <param name="instructionID">The instruction to abort; null for whatever runs.</param>
    // MOSIM's MMUBase declares this default, and MMU sources call Abort() without an argument.
#pragma warning disable MA0061
    public virtual MBoolResponse Abort(string? instructionID = null)
#pragma warning restore MA0061
    {
        return new MBoolResponse(true);
    }

    /// <summary>Releases what the MMU holds. The default has nothing to release.</summary>
    public virtual MBoolResponse Dispose(Dictionary<string, string> parameters)
    {
        return new MBoolResponse(true);
    }

    /// <summary>Captures the MMU's state so <see cref="RestoreCheckpoint"/> can resume from it. The default state is empty.</summary>
    public virtual byte[] CreateCheckpoint()
    {
        return Array.Empty<byte>();
    }

    /// <summary>Restores a state captured by <see cref="CreateCheckpoint"/>. The default accepts any data.</summary>
    public virtual MBoolResponse RestoreCheckpoint(byte[] data)
    {
        return new MBoolResponse(true);
    }

    /// <summary>The constraints that must hold at the start of the instruction. The default has none.</summary>
    public virtual List<MConstraint> GetBoundaryConstraints(MInstruction instruction)
    {
        return new List<MConstraint>();
    }

    /// <summary>The boundary constraints for a given simulation state (an overload MOSIM adds beyond the IDL). The default has none.</summary>
    public virtual List<MConstraint> GetBoundaryConstraints(MInstruction instruction, MSimulationState simulationState)
    {
        return new List<MConstraint>();
    }

    /// <summary>
    /// Runs a named, MMU-specific function (configuration calls such as <c>Setup</c> or <c>Consume</c>).
    /// The default knows no function and returns an empty map.
    /// </summary>
    public virtual Dictionary<string, string> ExecuteFunction(string name, Dictionary<string, string> parameters)
    {
        return new Dictionary<string, string>(StringComparer.Ordinal);
    }

    /// <summary>A failed response carrying <paramref name="messages"/> in its log.</summary>
    protected static MBoolResponse Failure(params string[] messages)
    {
        return new MBoolResponse(false) { LogData = new List<string>(messages) };
    }
}
