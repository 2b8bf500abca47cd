using System.Globalization;
using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMIStandard;

namespace MMUs.NodAndShake;

/// <summary>
/// The paper's nod-and-shake MMU (§4.1): answers yes or no non-verbally by turning only the neck (C4C5Joint).
/// <c>Response</c> "1" nods, anything else shakes; the persistent <c>inverseLogic</c> setting (the Bulgarian
/// convention) swaps the two.
/// </summary>
/// <remarks>
/// <para><b>Motion.</b> Key points in degrees: nod 0, +10, −30, 0 about the avatar's lateral axis (positive = head
/// up); shake 0, then −45, +45, 0 per shake about the vertical axis (positive = head turns to the avatar's right, so
/// a shake starts to the left). The axes are those of the avatar's zero posture, expressed in the frame the neck's
/// local rotation acts in, so they follow the torso. Between key points the angle changes linearly at
/// <c>AngularVelocity</c>. A neck that is not straight when the instruction is assigned is first turned to the
/// straight start pose along the shorter arc at the same speed, which lengthens the motion by that angle divided by
/// the speed. The head ends straight.</para>
/// <para><b>Output.</b> Only the neck's four rotation values change; every other value of the incoming posture is
/// copied bit for bit.</para>
/// <para><b>Events</b> (Name = instruction name, Reference = instruction ID), each at most once per instruction:
/// <c>start</c> in the first <see cref="DoStep"/>, <c>ready</c> when the head is in the start pose (in the first
/// step for a straight neck), <c>end</c> in the step that completes the motion, <c>abort</c> in the first step after
/// <see cref="Abort"/>. After <c>end</c> or <c>abort</c> the MMU passes postures through unchanged.</para>
/// </remarks>
[MMUDescription(
    "MMI.NET contributors",
    "1.0",
    "NodAndShake",
    "Pose/NodAndShake",
    "Head",
    "Nods (yes) or shakes (no) the head by rotating only the neck.",
    "Answers a yes/no question non-verbally, after the MMI paper's section 4.1: Response=1 nods (up 10, down 30 degrees), any other value shakes the head (45 degrees to each side, Shakes times). The persistent inverseLogic setting swaps nod and shake. A neck that is not straight is first turned to the start pose, so the motion takes longer. Only the C4C5 neck joint is actuated.",
    VendorDomain = "mmi.net")]
public sealed class NodAndShakeMMU : MMUBase
{
    /// <summary>Instruction property: "1" answers yes, any other value no.</summary>
    public const string ResponseParameter = "Response";

    /// <summary>Instruction property: angular speed of the head in degrees per second.</summary>
    public const string AngularVelocityParameter = "AngularVelocity";

    /// <summary>Instruction property: how many times the head is shaken.</summary>
    public const string ShakesParameter = "Shakes";

    /// <summary>Persistent setting (Initialize properties, <c>Setup</c>/<c>Consume</c>): swaps nod and shake.</summary>
    public const string InverseLogicParameter = "inverseLogic";

    /// <summary>Name of the configuration function that sets <see cref="InverseLogicParameter"/>.</summary>
    public const string SetupFunction = "Setup";

    /// <summary>Name of the generic configuration function (the same as <see cref="SetupFunction"/> here).</summary>
    public const string ConsumeFunction = "Consume";

    /// <summary>The answer when <see cref="ResponseParameter"/> is absent: false (no), like every value other than "1".</summary>
    public const bool DefaultResponse = false;

    /// <summary>Default angular speed in degrees per second: a nod takes 0.67 s, two shakes 3 s.</summary>
    public const double DefaultAngularVelocity = 120;

    /// <summary>Default number of shakes (the paper's two).</summary>
    public const int DefaultShakes = 2;

    /// <summary>Largest accepted number of shakes.</summary>
    public const int MaxShakes = 100;

    /// <summary>Head up at the top of the nod, in degrees.</summary>
    public const double NodUp = 10;

    /// <summary>Head down at the bottom of the nod, in degrees (negative = down).</summary>
    public const double NodDown = -30;

    /// <summary>Turn to each side during a shake, in degrees.</summary>
    public const double ShakeAmplitude = 45;

    /// <summary>The joint this MMU actuates.</summary>
    public const MJointType NeckJoint = MJointType.C4C5Joint;

    // Accumulated time steps rarely add up exactly (0.1 ten times is 0.9999999999999999); within this the motion
    // counts as complete, so the end frame is the one the analytic duration says.
    private const double TimeTolerance = 1e-9;

    private const string CheckpointMagic = "MMI.NET/NodAndShake";
    private const byte CheckpointVersion = 1;

    private NeckChannels? _neck;
    private MVector3 _lateralAxis = new(0, 0, 1);
    private MVector3 _verticalAxis = new(0, 1, 0);
    private Run? _run;

    /// <summary>Creates the MMU; it does nothing until <see cref="Initialize"/>.</summary>
    public NodAndShakeMMU()
    {
        Name = "NodAndShake";
        MotionType = "Pose/NodAndShake";
    }

    /// <summary>The persistent setting that swaps nod and shake (false: "1" nods).</summary>
    public bool InverseLogic { get; private set; }

    /// <summary>
    /// Prepares the MMU for an avatar: finds the neck in the posture layout, derives the nod and shake axes from the
    /// zero posture and reads <c>inverseLogic</c> from <paramref name="properties"/> (kept as it was when absent).
    /// </summary>
    /// <param name="avatarDescription">The avatar; it must have a C4C5Joint with rotation channels.</param>
    /// <param name="properties">Optional <c>inverseLogic</c> ("true"/"false"/"1"/"0").</param>
    [MParameter(InverseLogicParameter, "bool", "Persistent: swaps nod and shake (the Bulgarian convention). Default false. Set in the Initialize properties or later with ExecuteFunction Setup/Consume; kept in checkpoints.", false)]
    public override MBoolResponse Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties)
    {
        // A failed Initialize must not leave the previous avatar's layout behind for the new description.
        _neck = null;
        _run = null;
        var response = base.Initialize(avatarDescription, properties);
        if (!response.Successful)
        {
            return response;
        }

        var neck = NeckChannels.Find(avatarDescription, NeckJoint, out var problem);
        if (neck == null)
        {
            return Failure("NodAndShake cannot animate this avatar: " + problem);
        }

        if (!TryReadInverseLogic(properties, out var inverse, out var error))
        {
            return Failure(error!);
        }

        // The injected skeleton may be a fresh service that knows no avatar yet; (re)initialising it is what MOSIM MMUs do.
        SkeletonAccess.InitializeAnthropometry(avatarDescription);
        (_lateralAxis, _verticalAxis) = NeckAxes(avatarDescription);
        _neck = neck;
        InverseLogic = inverse ?? InverseLogic;
        return new MBoolResponse(true);
    }

    /// <summary>
    /// Tells whether <paramref name="instruction"/> can run: the MMU must be initialised and the optional numbers
    /// valid. A missing or unusual <c>Response</c> is accepted (it means no) but reported in <c>LogData</c>, which
    /// also says which gesture will be made.
    /// </summary>
    /// <param name="instruction">The instruction to check.</param>
    public override MBoolResponse CheckPrerequisites(MInstruction instruction)
    {
        if (_neck == null)
        {
            return Failure("NodAndShake is not initialised: call Initialize first.");
        }

        if (instruction == null)
        {
            return Failure("No instruction given.");
        }

        if (!TryReadParameters(instruction, out var parameters, out var error))
        {
            return Failure(error!);
        }

        var log = new List<string>();
        var properties = instruction.Properties;
        if (properties == null || !properties.TryGetValue(ResponseParameter, out var raw))
        {
            log.Add($"warning: no {ResponseParameter} given; the default {(DefaultResponse ? "1" : "0")} (no) is used.");
        }
        else if (!string.Equals(raw, "0", StringComparison.Ordinal) && !string.Equals(raw, "1", StringComparison.Ordinal))
        {
            log.Add($"warning: {ResponseParameter}=\"{raw}\" is neither \"0\" nor \"1\"; it counts as no.");
        }

        var nod = parameters.Response != InverseLogic;
        var gestureSeconds = GestureAngle(nod, parameters.Shakes) / parameters.AngularVelocity;
        log.Add(string.Create(CultureInfo.InvariantCulture,
            $"{(nod ? "nod" : "shake")} ({(parameters.Response ? "yes" : "no")}, inverseLogic={InverseLogic}): {gestureSeconds:0.###} s at {parameters.AngularVelocity:0.###} deg/s, plus the turn to the start pose if the neck is not straight."));
        return new MBoolResponse(true) { LogData = log };
    }

    /// <summary>
    /// Starts a nod or shake from the posture in <paramref name="simulationState"/> (its neck decides the transition).
    /// Replaces a running instruction.
    /// </summary>
    /// <param name="instruction">The instruction; its properties hold the parameters below.</param>
    /// <param name="simulationState">The posture when the instruction is assigned.</param>
    [MParameter(ResponseParameter, "bool", "1 = yes (nod), any other value = no (shake); inverseLogic swaps the two. Default 0 (no) when absent.", false)]
    [MParameter(AngularVelocityParameter, "float", "Angular speed of the head in degrees per second, > 0. Default 120.", false)]
    [MParameter(ShakesParameter, "int", "Number of shakes (each 0, -45, +45, 0 degrees), 1 to 100. Default 2.", false)]
    public override MBoolResponse AssignInstruction(MInstruction instruction, MSimulationState simulationState)
    {
        if (_neck == null)
        {
            return Failure("NodAndShake is not initialised: call Initialize first.");
        }

        if (instruction == null || simulationState?.Current?.PostureData == null)
        {
            return Failure("AssignInstruction needs an instruction and a simulation state with a current posture.");
        }

        if (simulationState.Current.PostureData.Count < _neck.ValueCount)
        {
            return Failure($"The current posture has {simulationState.Current.PostureData.Count} values; this avatar needs {_neck.ValueCount}.");
        }

        if (!TryReadParameters(instruction, out var parameters, out var error))
        {
            return Failure(error!);
        }

        // Under the description's avatar ID: a host may label postures differently (MOSIM's adapter uses "0" for
        // session IDs it cannot split), and the skeleton knows the avatar only by the ID it was initialised with.
        var avatarId = AvatarDescription.AvatarID;
        SkeletonAccess.SetChannelData(new MAvatarPostureValues(avatarId, simulationState.Current.PostureData));
        var initial = SkeletonAccess.GetLocalJointRotation(avatarId, NeckJoint);
        var nod = parameters.Response != InverseLogic;
        _run = new Run(instruction.ID ?? string.Empty, instruction.Name ?? string.Empty, nod, parameters.AngularVelocity, parameters.Shakes, initial);
        _run.Gesture = Plan(_run);
        return new MBoolResponse(true);
    }

    /// <summary>
    /// Advances the motion by <paramref name="time"/> seconds (the interval since the last step; negative or
    /// non-finite intervals count as 0). A step that reaches past the end of the motion ends it in the final pose.
    /// </summary>
    /// <param name="time">The time step in seconds.</param>
    /// <param name="simulationState">The posture to work on (<c>Current</c>).</param>
    [MSimulationEvent("start", mmiConstants.MSimulationEvent_Start)]
    [MSimulationEvent("ready", mmiConstants.MSimulationEvent_Ready)]
    [MSimulationEvent("end", mmiConstants.MSimulationEvent_End)]
    [MSimulationEvent("abort", mmiConstants.MSimulationEvent_Abort)]
    public override MSimulationResult DoStep(double time, MSimulationState simulationState)
    {
        ArgumentNullException.ThrowIfNull(simulationState);
        var current = simulationState.Current ?? throw new ArgumentException("The simulation state has no current posture.", nameof(simulationState));
        var values = new List<double>(current.PostureData ?? []);
        var result = new MSimulationResult(new MAvatarPostureValues(current.AvatarID, values))
        {
            Events = [.. simulationState.Events ?? []],
            Constraints = simulationState.Constraints ?? [],
            SceneManipulations = simulationState.SceneManipulations ?? [],
        };
        if (current.PartialJointList != null)
        {
            result.Posture.PartialJointList = current.PartialJointList;
        }

        var run = _run;
        if (run == null || _neck == null)
        {
            return result;
        }

        if (run.AbortPending)
        {
            result.Events.Add(Event(run, mmiConstants.MSimulationEvent_Abort));
            _run = null;
            return result;
        }

        if (values.Count < _neck.ValueCount)
        {
            throw new ArgumentException($"The current posture has {values.Count} values; this avatar needs {_neck.ValueCount}.", nameof(simulationState));
        }

        if (!double.IsFinite(time) || time < 0)
        {
            result.LogData = [string.Create(CultureInfo.InvariantCulture, $"NodAndShake ignored the time step {time}: it must be a finite number >= 0.")];
            time = 0;
        }

        var gesture = run.Gesture!;
        if (!run.Started)
        {
            run.Started = true;
            result.Events.Add(Event(run, mmiConstants.MSimulationEvent_Start));
        }

        run.Elapsed = Math.Min(run.Elapsed + time, gesture.Duration);
        if (run.Elapsed >= gesture.Duration - TimeTolerance)
        {
            run.Elapsed = gesture.Duration;
        }

        if (!run.Ready && run.Elapsed >= gesture.TransitionDuration - TimeTolerance)
        {
            run.Ready = true;
            result.Events.Add(Event(run, mmiConstants.MSimulationEvent_Ready));
        }

        _neck.Write(values, gesture.Evaluate(run.Elapsed));

        if (run.Elapsed >= gesture.Duration)
        {
            result.Events.Add(Event(run, mmiConstants.MSimulationEvent_End));
            _run = null;
        }

        return result;
    }

    /// <summary>
    /// Stops the running instruction; the next <see cref="DoStep"/> raises <c>abort</c> and leaves the posture as it
    /// comes. Fails for an ID that is not the running instruction's; succeeds (with a note) when nothing runs.
    /// </summary>
    /// <param name="instructionID">The instruction to abort, or null/empty for whatever runs.</param>
    public override MBoolResponse Abort(string? instructionID = null)
    {
        if (_run == null || _run.AbortPending)
        {
            return new MBoolResponse(true) { LogData = ["NodAndShake runs no instruction; nothing to abort."] };
        }

        if (!string.IsNullOrEmpty(instructionID) && !string.Equals(instructionID, _run.InstructionId, StringComparison.Ordinal))
        {
            return Failure($"NodAndShake runs instruction \"{_run.InstructionId}\", not \"{instructionID}\"; nothing was aborted.");
        }

        _run.AbortPending = true;
        return new MBoolResponse(true);
    }

    /// <summary>Forgets the running instruction. The persistent setting stays.</summary>
    /// <param name="parameters">Ignored.</param>
    public override MBoolResponse Dispose(Dictionary<string, string> parameters)
    {
        _run = null;
        return new MBoolResponse(true);
    }

    /// <summary>
    /// The configuration calls <c>Setup</c> and <c>Consume</c> (names compared ignoring case): both take an optional
    /// <c>inverseLogic</c> ("true"/"false"/"1"/"0") and answer the setting now in force. A running instruction keeps
    /// the gesture it was planned with.
    /// </summary>
    /// <param name="name"><c>Setup</c> or <c>Consume</c>.</param>
    /// <param name="parameters">Optional <c>inverseLogic</c>; other keys are ignored.</param>
    /// <returns><c>Successful</c> = "true" and <c>inverseLogic</c> = "true"/"false"; or <c>Successful</c> = "false" and
    /// <c>Error</c> for an unknown function or an unreadable value (the setting is then unchanged).</returns>
    public override Dictionary<string, string> ExecuteFunction(string name, Dictionary<string, string> parameters)
    {
        if (!string.Equals(name, SetupFunction, StringComparison.OrdinalIgnoreCase) && !string.Equals(name, ConsumeFunction, StringComparison.OrdinalIgnoreCase))
        {
            return new Dictionary<string, string>(StringComparer.Ordinal)
            {
                ["Successful"] = "false",
                ["Error"] = $"NodAndShake has no function \"{name}\"; it knows {SetupFunction} and {ConsumeFunction}.",
            };
        }

        if (!TryReadInverseLogic(parameters, out var inverse, out var error))
        {
            return new Dictionary<string, string>(StringComparer.Ordinal) { ["Successful"] = "false", ["Error"] = error! };
        }

        InverseLogic = inverse ?? InverseLogic;
        return new Dictionary<string, string>(StringComparer.Ordinal)
        {
            ["Successful"] = "true",
            [InverseLogicParameter] = InverseLogic ? "true" : "false",
        };
    }

    /// <summary>
    /// The MMU's state: the persistent <c>inverseLogic</c> and, if an instruction runs, its plan inputs and progress,
    /// so <see cref="RestoreCheckpoint"/> continues with exactly the same steps.
    /// </summary>
    public override byte[] CreateCheckpoint()
    {
        using var stream = new MemoryStream();
        using (var writer = new BinaryWriter(stream))
        {
            writer.Write(CheckpointMagic);
            writer.Write(CheckpointVersion);
            writer.Write(InverseLogic);
            var run = _run;
            writer.Write(run != null);
            if (run != null)
            {
                writer.Write(run.InstructionId);
                writer.Write(run.InstructionName);
                writer.Write(run.Nod);
                writer.Write(run.AngularVelocity);
                writer.Write(run.Shakes);
                writer.Write(run.Initial.X);
                writer.Write(run.Initial.Y);
                writer.Write(run.Initial.Z);
                writer.Write(run.Initial.W);
                writer.Write(run.Elapsed);
                writer.Write(run.Started);
                writer.Write(run.Ready);
                writer.Write(run.AbortPending);
            }
        }

        return stream.ToArray();
    }

    /// <summary>Restores a state made by <see cref="CreateCheckpoint"/>; refuses anything else and then changes nothing.</summary>
    /// <param name="data">The checkpoint.</param>
    public override MBoolResponse RestoreCheckpoint(byte[] data)
    {
        if (data == null || data.Length == 0)
        {
            return Failure("No checkpoint data given.");
        }

        bool inverse;
        Run? run = null;
        try
        {
            using var reader = new BinaryReader(new MemoryStream(data, writable: false));
            if (!string.Equals(reader.ReadString(), CheckpointMagic, StringComparison.Ordinal))
            {
                return Failure("The data is not a NodAndShake checkpoint.");
            }

            var version = reader.ReadByte();
            if (version != CheckpointVersion)
            {
                return Failure($"NodAndShake checkpoint version {version} is not supported (expected {CheckpointVersion}).");
            }

            inverse = reader.ReadBoolean();
            if (reader.ReadBoolean())
            {
                run = new Run(reader.ReadString(), reader.ReadString(), reader.ReadBoolean(), reader.ReadDouble(), reader.ReadInt32(),
                    new MQuaternion(reader.ReadDouble(), reader.ReadDouble(), reader.ReadDouble(), reader.ReadDouble()))
                {
                    Elapsed = reader.ReadDouble(),
                    Started = reader.ReadBoolean(),
                    Ready = reader.ReadBoolean(),
                    AbortPending = reader.ReadBoolean(),
                };
            }

            if (reader.BaseStream.Position != reader.BaseStream.Length)
            {
                return Failure("The NodAndShake checkpoint has trailing data.");
            }
        }
        catch (Exception e) when (e is EndOfStreamException or IOException or FormatException)
        {
            return Failure("The NodAndShake checkpoint is truncated or corrupt: " + e.Message);
        }

        if (run != null)
        {
            if (_neck == null)
            {
                return Failure("The checkpoint holds a running instruction; call Initialize with the avatar before restoring it.");
            }

            if (!(run.AngularVelocity > 0) || !double.IsFinite(run.AngularVelocity) || run.Shakes < 1 || run.Shakes > MaxShakes || !double.IsFinite(run.Elapsed) || run.Elapsed < 0)
            {
                return Failure("The NodAndShake checkpoint holds impossible values.");
            }

            run.Gesture = Plan(run);
        }

        InverseLogic = inverse;
        _run = run;
        return new MBoolResponse(true);
    }

    /// <summary>
    /// What must hold at the end of the instruction: the neck straight (identity local rotation). Given as a joint
    /// constraint on C4C5Joint relative to its parent joint (ParentObjectID = the parent joint's ID, ParentToConstraint
    /// = the neck's offset transform; Properties: Boundary=end, CoordinateSystem=Local). The start is unconstrained:
    /// any neck pose is turned to the start pose first. Empty before <see cref="Initialize"/>.
    /// </summary>
    /// <param name="instruction">The instruction (its ID names the constraint).</param>
    public override List<MConstraint> GetBoundaryConstraints(MInstruction instruction)
    {
        var neck = NeckDescription();
        if (neck == null)
        {
            return [];
        }

        var geometry = new MGeometryConstraint(neck.Parent ?? string.Empty)
        {
            ParentToConstraint = new MTransform(neck.ID, neck.Position.Clone() ?? MVector3.Zero, neck.Rotation.Clone() ?? MQuaternion.Identity),
            WeightingFactor = 1,
        };
        return [EndConstraint(instruction, geometry, "Local")];
    }

    /// <summary>
    /// As <see cref="GetBoundaryConstraints(MInstruction)"/>, but in world coordinates for the posture in
    /// <paramref name="simulationState"/>: the global transform the neck joint has when it is straight and the rest of
    /// the body stays as it is (ParentObjectID "", CoordinateSystem=Global).
    /// </summary>
    /// <param name="instruction">The instruction.</param>
    /// <param name="simulationState">The posture whose torso decides where the straight neck is.</param>
    public override List<MConstraint> GetBoundaryConstraints(MInstruction instruction, MSimulationState simulationState)
    {
        if (_neck == null || simulationState?.Current?.PostureData == null || simulationState.Current.PostureData.Count < _neck.ValueCount)
        {
            return GetBoundaryConstraints(instruction);
        }

        var straight = new List<double>(simulationState.Current.PostureData);
        _neck.Write(straight, MQuaternion.Identity);
        var avatarId = AvatarDescription.AvatarID;
        SkeletonAccess.SetChannelData(new MAvatarPostureValues(avatarId, straight));
        var geometry = new MGeometryConstraint(string.Empty)
        {
            ParentToConstraint = new MTransform(
                NeckDescription()?.ID ?? NeckJoint.ToString(),
                SkeletonAccess.GetGlobalJointPosition(avatarId, NeckJoint),
                SkeletonAccess.GetGlobalJointRotation(avatarId, NeckJoint)),
            WeightingFactor = 1,
        };
        return [EndConstraint(instruction, geometry, "Global")];
    }

    private static MConstraint EndConstraint(MInstruction? instruction, MGeometryConstraint geometry, string coordinateSystem)
    {
        return new MConstraint((instruction?.ID ?? "NodAndShake") + ":end-neck")
        {
            JointConstraint = new MJointConstraint(NeckJoint) { GeometryConstraint = geometry },
            Properties = new Dictionary<string, string>(StringComparer.Ordinal) { ["Boundary"] = "end", ["CoordinateSystem"] = coordinateSystem },
        };
    }

    private MJoint? NeckDescription() => _neck == null ? null : AvatarDescription.ZeroPosture.Joints.FirstOrDefault(j => j.Type == NeckJoint);

    private NeckGesture Plan(Run run)
    {
        var keyPoints = new List<double> { 0 };
        if (run.Nod)
        {
            keyPoints.AddRange([NodUp, NodDown, 0]);
        }
        else
        {
            for (var i = 0; i < run.Shakes; i++)
            {
                keyPoints.AddRange([-ShakeAmplitude, ShakeAmplitude, 0]);
            }
        }

        return new NeckGesture(keyPoints, run.Nod ? _lateralAxis : _verticalAxis, run.Initial, run.AngularVelocity);
    }

    private static double GestureAngle(bool nod, int shakes) =>
        nod ? NodUp + (NodUp - NodDown) - NodDown : shakes * 4 * ShakeAmplitude;

    private static MSimulationEvent Event(Run run, string type) => new(run.InstructionName, type, run.InstructionId);

    /// <summary>
    /// The nod axis (pointing to the avatar's left, so a positive angle lifts the head) and the vertical axis, both in
    /// the frame the neck's local rotation acts in, measured in the zero posture: whatever offset rotations the
    /// description gives the spine, the gesture turns about the body's own axes.
    /// </summary>
    private static (MVector3 Lateral, MVector3 Vertical) NeckAxes(MAvatarDescription description)
    {
        var probe = new IntermediateSkeleton();
        probe.InitializeAnthropometry(description);
        var id = description.AvatarID;
        var toNeck = MQuaternionExtensions.Inverse(probe.GetGlobalJointRotation(id, NeckJoint));

        // Across the shoulders (else the hips) is the body's lateral axis; an avatar with neither gets Unity's -X.
        var left = new MVector3(-1, 0, 0);
        var types = description.ZeroPosture.Joints.Select(j => j.Type).ToHashSet();
        foreach (var (l, r) in new[] { (MJointType.LeftShoulder, MJointType.RightShoulder), (MJointType.LeftHip, MJointType.RightHip) })
        {
            if (types.Contains(l) && types.Contains(r))
            {
                var across = probe.GetGlobalJointPosition(id, l).Subtract(probe.GetGlobalJointPosition(id, r));
                across.Y = 0;
                if (across.Magnitude() > 1e-6)
                {
                    left = across.Normalize();
                    break;
                }
            }
        }

        var up = new MVector3(0, 1, 0);
        return (toNeck.Multiply(left).Normalize(), toNeck.Multiply(up).Normalize());
    }

    private static bool TryReadInverseLogic(Dictionary<string, string>? properties, out bool? value, out string? error)
    {
        value = null;
        error = null;
        if (properties == null)
        {
            return true;
        }

        var key = properties.Keys.FirstOrDefault(k => string.Equals(k, InverseLogicParameter, StringComparison.OrdinalIgnoreCase));
        if (key == null)
        {
            return true;
        }

        if (!properties.GetValue(out bool parsed, key))
        {
            error = $"{InverseLogicParameter}=\"{properties[key]}\" is not a boolean; use true, false, 1 or 0.";
            return false;
        }

        value = parsed;
        return true;
    }

    private static bool TryReadParameters(MInstruction instruction, out Parameters parameters, out string? error)
    {
        var properties = instruction.Properties ?? [];
        var response = properties.TryGetValue(ResponseParameter, out var raw) ? string.Equals(raw, "1", StringComparison.Ordinal) : DefaultResponse;

        var velocity = DefaultAngularVelocity;
        if (properties.TryGetValue(AngularVelocityParameter, out var rawVelocity))
        {
            if (!properties.GetValue(out velocity, AngularVelocityParameter) || !double.IsFinite(velocity) || velocity <= 0)
            {
                parameters = default;
                error = $"{AngularVelocityParameter}=\"{rawVelocity}\" must be a number of degrees per second > 0 (invariant culture, e.g. 90.5).";
                return false;
            }
        }

        var shakes = DefaultShakes;
        if (properties.TryGetValue(ShakesParameter, out var rawShakes))
        {
            if (!properties.GetValue(out shakes, ShakesParameter) || shakes < 1 || shakes > MaxShakes)
            {
                parameters = default;
                error = $"{ShakesParameter}=\"{rawShakes}\" must be a whole number from 1 to {MaxShakes}.";
                return false;
            }
        }

        parameters = new Parameters(response, velocity, shakes);
        error = null;
        return true;
    }

    private readonly record struct Parameters(bool Response, double AngularVelocity, int Shakes);

    /// <summary>The instruction in progress: what the plan was made from, and how far it got.</summary>
    private sealed class Run(string instructionId, string instructionName, bool nod, double angularVelocity, int shakes, MQuaternion initial)
    {
        public string InstructionId { get; } = instructionId;

        public string InstructionName { get; } = instructionName;

        public bool Nod { get; } = nod;

        public double AngularVelocity { get; } = angularVelocity;

        public int Shakes { get; } = shakes;

        public MQuaternion Initial { get; } = initial;

        public NeckGesture? Gesture { get; set; }

        public double Elapsed { get; set; }

        public bool Started { get; set; }

        public bool Ready { get; set; }

        public bool AbortPending { get; set; }
    }
}
