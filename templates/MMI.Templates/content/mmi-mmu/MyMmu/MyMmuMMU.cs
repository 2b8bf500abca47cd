using System.Globalization;
using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMIStandard;

namespace MyMmu;

/// <summary>
/// The MyMmu Motion Model Unit. The example body turns the head: it rotates only the neck joint (C4C5Joint) of the
/// intermediate skeleton about its vertical axis to the angle the instruction asks for, at a constant angular
/// speed, raising <c>start</c> in the first step and <c>end</c> when the angle is reached.
/// Replace the example with your own motion; the comments say where each part of it goes.
/// </summary>
/// <remarks>
/// The attributes below are all the MMU's metadata: at build, MMI.Build writes description.json from them (the MMU's
/// stable ID is <c>VendorDomain:Name/Version</c>, here MMU_VENDOR_DOMAIN:MyMmu/1.0). Change Version when the
/// behaviour changes, so co-simulators can tell the two apart.
/// </remarks>
[MMUDescription(
    "MMU_AUTHOR",
    "1.0",
    "MyMmu",
    "MMU_MOTION_TYPE",
    "",
    "Turns the head to a given angle.",
    "Example MMU from the mmi-mmu template: rotates the neck joint (C4C5Joint) about its vertical axis to the angle given by the Angle parameter at AngularVelocity degrees per second. Only the neck is actuated.",
    VendorDomain = "MMU_VENDOR_DOMAIN")]
public sealed class MyMmuMMU : MMUBase
{
    /// <summary>Instruction property: the neck's target angle in degrees (positive turns the head to the right).</summary>
    public const string AngleParameter = "Angle";

    /// <summary>Instruction property: the angular speed in degrees per second.</summary>
    public const string AngularVelocityParameter = "AngularVelocity";

    /// <summary>The angle when the instruction gives none.</summary>
    public const double DefaultAngle = 30;

    /// <summary>The speed when the instruction gives none.</summary>
    public const double DefaultAngularVelocity = 90;

    /// <summary>The joint the example actuates.</summary>
    public const MJointType NeckJoint = MJointType.C4C5Joint;

    private const string CheckpointMagic = "MyMmu";
    private const byte CheckpointVersion = 1;

    private static readonly MVector3 VerticalAxis = new(0, 1, 0);

    private Run? _run;

    /// <summary>Creates the MMU; it does nothing until <see cref="Initialize"/>.</summary>
    public MyMmuMMU()
    {
        Name = "MyMmu";
        MotionType = "MMU_MOTION_TYPE";
    }

    /// <summary>Prepares the MMU for an avatar.</summary>
    /// <param name="avatarDescription">The avatar's skeleton; it must have a neck joint.</param>
    /// <param name="properties">Initialisation properties (persistent settings); the example has none.</param>
    public override MBoolResponse Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties)
    {
        _run = null;
        var response = base.Initialize(avatarDescription, properties);
        if (!response.Successful)
        {
            return response;
        }

        if (avatarDescription.ZeroPosture?.Joints?.Any(j => j.Type == NeckJoint) != true)
        {
            return Failure($"MyMmu needs an avatar with a {NeckJoint}.");
        }

        // The adapter injects a fresh skeleton service that does not know the avatar yet.
        SkeletonAccess.InitializeAnthropometry(avatarDescription);

        // Vendor logic: read persistent settings from properties, load data files that ship in the package
        // (next to the MMU assembly), build look-up tables. Return Failure(...) rather than throwing.
        return new MBoolResponse(true);
    }

    /// <summary>Tells whether the instruction can run now: the MMU is initialised and the parameters are valid.</summary>
    /// <param name="instruction">The instruction to check.</param>
    public override MBoolResponse CheckPrerequisites(MInstruction instruction)
    {
        // Vendor logic: check what must hold before the motion can start (an object in reach, a free path, ...).
        // The co-simulator calls this before AssignInstruction; LogData explains a refusal.
        if (AvatarDescription == null)
        {
            return Failure("MyMmu is not initialised: call Initialize first.");
        }

        return TryReadParameters(instruction, out _, out _, out var error) ? new MBoolResponse(true) : Failure(error!);
    }

    /// <summary>Starts turning the neck from where it is in <paramref name="simulationState"/>. Replaces a running instruction.</summary>
    /// <param name="instruction">The instruction; its properties hold the parameters below.</param>
    /// <param name="simulationState">The posture when the instruction is assigned.</param>
    [MParameter(AngleParameter, "float", "Target angle of the neck about its vertical axis in degrees; positive turns the head to the right. Default 30.", false)]
    [MParameter(AngularVelocityParameter, "float", "Angular speed in degrees per second, > 0. Default 90.", false)]
    public override MBoolResponse AssignInstruction(MInstruction instruction, MSimulationState simulationState)
    {
        if (AvatarDescription == null)
        {
            return Failure("MyMmu is not initialised: call Initialize first.");
        }

        if (simulationState?.Current?.PostureData == null)
        {
            return Failure("AssignInstruction needs a simulation state with a current posture.");
        }

        if (!TryReadParameters(instruction, out var angle, out var velocity, out var error))
        {
            return Failure(error!);
        }

        // Vendor logic: plan the motion from the instruction and the current posture. Scene objects the instruction
        // names are in SceneAccess (GetSceneObjectByName, GetSceneObjectByID). Keep the plan in instance fields (the
        // adapter runs one instance per avatar) and do the per-frame work in DoStep.
        var start = ReadNeck(simulationState.Current);
        var target = MQuaternionExtensions.AngleAxis(angle, VerticalAxis);
        _run = new Run(instruction.ID ?? string.Empty, instruction.Name ?? string.Empty, start, target, velocity);
        return new MBoolResponse(true);
    }

    /// <summary>Advances the turn by <paramref name="time"/> seconds and returns the new posture.</summary>
    /// <param name="time">The time step in seconds (the interval since the last step).</param>
    /// <param name="simulationState">The posture to work on (<c>Current</c>) and what higher-priority MMUs produced.</param>
    [MSimulationEvent("start", mmiConstants.MSimulationEvent_Start)]
    [MSimulationEvent("end", mmiConstants.MSimulationEvent_End)]
    [MSimulationEvent("abort", mmiConstants.MSimulationEvent_Abort)]
    public override MSimulationResult DoStep(double time, MSimulationState simulationState)
    {
        // The base result passes the incoming posture and copies of the constraints, scene manipulations and events
        // through; add this step's events to it.
        var result = base.DoStep(time, simulationState);
        result.Events ??= [];
        var run = _run;
        if (run == null)
        {
            return result;
        }

        if (run.AbortPending)
        {
            result.Events.Add(Event(run, mmiConstants.MSimulationEvent_Abort));
            _run = null;
            return result;
        }

        if (!run.Started)
        {
            run.Started = true;
            result.Events.Add(Event(run, mmiConstants.MSimulationEvent_Start));
        }

        // Vendor logic: compute this frame's posture. An exception here does not stop the simulation: the adapter
        // answers with the input posture and an "exception" event, so fail loudly rather than return a wrong pose.
        run.Elapsed += double.IsFinite(time) && time > 0 ? time : 0;
        var duration = run.Duration;
        var done = run.Elapsed >= duration - 1e-9;
        var progress = done || duration <= 0 ? 1 : run.Elapsed / duration;
        var neck = done ? run.Target : run.Start.Slerp(run.Target, (float)progress);
        result.Posture = WriteNeck(simulationState.Current, neck);

        if (done)
        {
            result.Events.Add(Event(run, mmiConstants.MSimulationEvent_End));
            _run = null;
        }

        return result;
    }

    /// <summary>What must hold at the start and the end of the instruction, for planners that chain MMUs.</summary>
    /// <param name="instruction">The instruction.</param>
    public override List<MConstraint> GetBoundaryConstraints(MInstruction instruction)
    {
        // Vendor logic: return MConstraints (e.g. a joint constraint on the end pose of the actuated joints, with
        // Properties Boundary=start/end) so a co-simulator can prepare the avatar. The example needs none: it starts
        // from any neck pose.
        return [];
    }

    /// <summary>Stops the running instruction; the next <see cref="DoStep"/> raises <c>abort</c>.</summary>
    /// <param name="instructionID">The instruction to abort, or null for whatever runs.</param>
    public override MBoolResponse Abort(string? instructionID = null)
    {
        // Vendor logic: stop gracefully (finish a step, release a grasp) and say so with an event.
        if (_run != null && (string.IsNullOrEmpty(instructionID) || instructionID == _run.InstructionId))
        {
            _run.AbortPending = true;
        }

        return new MBoolResponse(true);
    }

    /// <summary>Captures the running instruction and its progress, so <see cref="RestoreCheckpoint"/> continues exactly there.</summary>
    public override byte[] CreateCheckpoint()
    {
        // Vendor logic: write every field DoStep depends on, with a version number so old checkpoints can be refused.
        using var stream = new MemoryStream();
        using (var writer = new BinaryWriter(stream))
        {
            writer.Write(CheckpointMagic);
            writer.Write(CheckpointVersion);
            var run = _run;
            writer.Write(run != null);
            if (run != null)
            {
                writer.Write(run.InstructionId);
                writer.Write(run.InstructionName);
                foreach (var q in new[] { run.Start, run.Target })
                {
                    writer.Write(q.X);
                    writer.Write(q.Y);
                    writer.Write(q.Z);
                    writer.Write(q.W);
                }

                writer.Write(run.AngularVelocity);
                writer.Write(run.Elapsed);
                writer.Write(run.Started);
                writer.Write(run.AbortPending);
            }
        }

        return stream.ToArray();
    }

    /// <summary>Restores a state made by <see cref="CreateCheckpoint"/>; refuses anything else and then changes nothing.</summary>
    /// <param name="data">The checkpoint.</param>
    public override MBoolResponse RestoreCheckpoint(byte[] data)
    {
        try
        {
            using var reader = new BinaryReader(new MemoryStream(data ?? [], writable: false));
            if (reader.ReadString() != CheckpointMagic || reader.ReadByte() != CheckpointVersion)
            {
                return Failure("The data is not a checkpoint of this version of MyMmu.");
            }

            Run? run = null;
            if (reader.ReadBoolean())
            {
                var id = reader.ReadString();
                var name = reader.ReadString();
                var start = new MQuaternion(reader.ReadDouble(), reader.ReadDouble(), reader.ReadDouble(), reader.ReadDouble());
                var target = new MQuaternion(reader.ReadDouble(), reader.ReadDouble(), reader.ReadDouble(), reader.ReadDouble());
                run = new Run(id, name, start, target, reader.ReadDouble())
                {
                    Elapsed = reader.ReadDouble(),
                    Started = reader.ReadBoolean(),
                    AbortPending = reader.ReadBoolean(),
                };
            }

            _run = run;
            return new MBoolResponse(true);
        }
        catch (Exception e) when (e is EndOfStreamException or IOException)
        {
            return Failure("The MyMmu checkpoint is truncated or corrupt: " + e.Message);
        }
    }

    private static bool TryReadParameters(MInstruction? instruction, out double angle, out double velocity, out string? error)
    {
        var properties = instruction?.Properties ?? [];
        angle = DefaultAngle;
        velocity = DefaultAngularVelocity;
        error = null;
        if (properties.ContainsKey(AngleParameter) && (!properties.GetValue(out angle, AngleParameter) || !double.IsFinite(angle)))
        {
            error = $"{AngleParameter}=\"{properties[AngleParameter]}\" must be a number of degrees (invariant culture, e.g. 45.5).";
            return false;
        }

        if (properties.ContainsKey(AngularVelocityParameter) && (!properties.GetValue(out velocity, AngularVelocityParameter) || !double.IsFinite(velocity) || velocity <= 0))
        {
            error = string.Create(CultureInfo.InvariantCulture, $"{AngularVelocityParameter}=\"{properties[AngularVelocityParameter]}\" must be a number of degrees per second > 0.");
            return false;
        }

        return true;
    }

    // The host may label postures with another avatar ID than the description's (MOSIM's adapter uses "0"); the
    // skeleton knows the avatar only by the ID it was initialised with.
    private MQuaternion ReadNeck(MAvatarPostureValues posture)
    {
        var avatarId = AvatarDescription.AvatarID;
        SkeletonAccess.SetChannelData(new MAvatarPostureValues(avatarId, posture.PostureData));
        return SkeletonAccess.GetLocalJointRotation(avatarId, NeckJoint);
    }

    private MAvatarPostureValues WriteNeck(MAvatarPostureValues posture, MQuaternion neck)
    {
        var avatarId = AvatarDescription.AvatarID;
        SkeletonAccess.SetChannelData(new MAvatarPostureValues(avatarId, posture.PostureData));
        SkeletonAccess.SetLocalJointRotation(avatarId, NeckJoint, neck);
        var values = SkeletonAccess.RecomputeCurrentPostureValues(avatarId);
        return new MAvatarPostureValues(posture.AvatarID, values.PostureData);
    }

    private static MSimulationEvent Event(Run run, string type) => new(run.InstructionName, type, run.InstructionId);

    /// <summary>The instruction in progress.</summary>
    private sealed class Run(string instructionId, string instructionName, MQuaternion start, MQuaternion target, double angularVelocity)
    {
        public string InstructionId { get; } = instructionId;

        public string InstructionName { get; } = instructionName;

        public MQuaternion Start { get; } = start;

        public MQuaternion Target { get; } = target;

        public double AngularVelocity { get; } = angularVelocity;

        /// <summary>Seconds the turn takes: the angle between start and target at the requested speed.</summary>
        public double Duration => MQuaternionExtensions.Angle(Start, Target) / AngularVelocity;

        public double Elapsed { get; set; }

        public bool Started { get; set; }

        public bool AbortPending { get; set; }
    }
}
