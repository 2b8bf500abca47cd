using System.Globalization;
using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMICSharp.Common.Numerics;
using MMIStandard;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Synthesis;

namespace MMUs.BlendReach;

/// <summary>
/// The paper's reach MMU (§4.2) without a game engine: it blends reach clips in a 3D blend space over direction ×
/// height × distance, chooses the blend parameters from a lookup table of wrist positions relative to the pelvis that
/// fills the reachable volume, and plays the blend from the incoming posture to the target and holds it there.
/// </summary>
[MMUDescription("MMI.NET contributors", "1.0", "BlendReach", "Pose/Reach", "",
    "Reaches a point with one hand by blending reach clips (paper section 4.2).",
    "Blends 75 reach clips of one arm (5 directions from across the body to behind x 5 heights from straight down to above the head x 3 distances from elbow bent to arm extended) with trilinear weights over the grid, mirrored for the other arm. The blend parameters for a target come from a lookup table of 33 x 33 x 17 samples of wrist positions relative to the pelvis that fills the reachable volume, interpolated in its tetrahedra and polished on the blend; an optional final IK refinement puts the wrist exactly on the target. Targets farther than 25 mm from every point the blend reaches are refused.",
    VendorDomain = "mmi.net")]
public sealed class BlendReachMMU : MMUBase
{
    /// <summary>Name of the instruction property with the ID of the target scene object.</summary>
    public const string TargetIdProperty = "TargetID";

    /// <summary>Name of the instruction property with the name of the target scene object (the paper's form).</summary>
    public const string GoalObjectNameProperty = "GoalObjectName";

    /// <summary>Name of the instruction property with an explicit world target "x,y,z" in metres.</summary>
    public const string TargetPositionProperty = "TargetPosition";

    /// <summary>Default blend-in time from the incoming posture, seconds.</summary>
    public const double DefaultBlendInDuration = 0.3;

    /// <summary>Default time the hand stays at the target before <c>end</c>, seconds.</summary>
    public const double DefaultHoldDuration = 0.5;

    /// <summary>The fastest a reach turns any joint, degrees per frame at 30 Hz (270°/s): reaches that would be faster,
    /// because of where they start, are lengthened.</summary>
    public const double MaxTurnPerFrame = 9;

    private static readonly Vector3D NoError = Vector3D.Zero;

    private ReachModel? _model;
    private SkeletonModel? _skeleton;
    private string _tableReport = "not initialised";
    private Active? _active;
    private List<double>? _lastPosture;

    /// <summary>Creates the MMU.</summary>
    public BlendReachMMU()
    {
        Name = "BlendReach";
        MotionType = "Pose/Reach";
    }

    /// <summary>The clips and tables of the current avatar (tests and benchmark).</summary>
    internal ReachModel? Model => _model;

    /// <summary>How the reach model was obtained at the last <see cref="Initialize"/>: "shipped" (the packaged table fitted)
    /// or "rebuilt" (sampled for this avatar's proportions), the time that took, and whether this instance shares it with
    /// an avatar of the same proportions set up before ("shared", no time spent).</summary>
    public string TableReport => _tableReport;

    /// <summary>Loads the clips onto the avatar and prepares the lookup table, or takes both from an
    /// avatar of the same proportions set up before in this process.</summary>
    /// <param name="avatarDescription">The avatar; the segments from the root to the wrists decide whether the shipped
    /// table fits and which avatars share a model.</param>
    /// <param name="properties">Optional <c>ClipsFolder</c>: a folder with blend-space.json and BVH clips, default the
    /// package's Clips folder.</param>
    /// <returns>Success, or failure with the reason in LogData.</returns>
    [MParameter("ClipsFolder", "string", "Initialize: folder with blend-space.json and the BVH clips; default the package's Clips folder.", false)]
    public override MBoolResponse Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties)
    {
        var response = base.Initialize(avatarDescription, properties);
        if (!response.Successful)
        {
            return response;
        }

        properties ??= [];
        var home = Path.GetDirectoryName(typeof(BlendReachMMU).Assembly.Location) ?? AppContext.BaseDirectory;
        var clips = properties.TryGetValue("ClipsFolder", out var folder) && !string.IsNullOrWhiteSpace(folder) ? folder : Path.Combine(home, "Clips");
        if (properties.TryGetValue("BlendMode", out var modeText))
        {
            return Failure($"BlendMode '{modeText}' is no longer an option: BlendReach blends over direction x height x distance in one 3D blend space (see its README).");
        }

        try
        {
            var shipped = properties.ContainsKey("ClipsFolder") ? null : Path.Combine(home, "Data", ReachTableBuilder.DefaultFileName);
            var (model, cached) = ReachModelCache.Shared.Get(clips, shipped, avatarDescription);
            _model = model;
            _tableReport = cached
                ? $"{model.TableSource}, shared with an avatar of the same proportions set up before"
                : string.Create(CultureInfo.InvariantCulture, $"{model.TableSource} in {model.TableTime.TotalMilliseconds:F1} ms");

            // The model's skeleton stands for this avatar: the cache key guarantees the same joint layout and the same
            // joints from the root to the wrists, which is all the reach reads or writes.
            _skeleton = model.Library.Skeleton;
        }
        catch (Exception e) when (e is IOException or ArgumentException or InvalidDataException or FormatException or UnauthorizedAccessException or System.Text.Json.JsonException or CsvHelper.CsvHelperException)
        {
            return Failure($"BlendReach could not load its clips from {clips}: {e.Message}");
        }

        _active = null;
        return new MBoolResponse(true) { LogData = [$"Reach model {TableReport}."] };
    }

    /// <summary>Starts a reach: resolves the target, converts it to the pelvis frame and looks up the blend.</summary>
    /// <param name="instruction">The reach instruction.</param>
    /// <param name="simulationState">The posture the reach starts from.</param>
    /// <returns>Success, or failure when the target is missing or more than 25 mm from every point the blend reaches
    /// (distance in LogData).</returns>
    [MParameter("TargetID", "ID", "ID of the scene object to reach (its transform position, looked up through SceneAccess).", false)]
    [MParameter("GoalObjectName", "string", "Name of the scene object to reach (the paper's parameter); used when TargetID is absent.", false)]
    [MParameter("TargetPosition", "Vector3", "Explicit world target \"x,y,z\" in metres; takes precedence over constraints and scene objects.", false)]
    [MParameter("Hand", "string", "Left or Right (default Right); the left arm mirrors the right-arm clips.", false)]
    [MParameter("Interpolate", "bool", "true (default): blend parameters interpolated between the nearest table entries; false: nearest entry only, as in the paper.", false)]
    [MParameter("Refine", "bool", "true: a final two-bone IK correction puts the wrist exactly on the target; default false.", false)]
    [MParameter("BlendInDuration", "float", "Seconds to blend from the incoming posture into the reach; default 0.3.", false)]
    [MParameter("HoldDuration", "float", "Seconds the hand stays at the target between stroke_end and end; default 0.5.", false)]
    public override MBoolResponse AssignInstruction(MInstruction instruction, MSimulationState simulationState)
    {
        if (_model is null || _skeleton is null)
        {
            return Failure("BlendReach is not initialised; call Initialize first.");
        }

        if (instruction is null)
        {
            return Failure("AssignInstruction needs an instruction.");
        }

        var current = simulationState?.Current?.PostureData;
        if (current is null || current.Count < _skeleton.ValueCount)
        {
            return Failure($"AssignInstruction needs the current posture ({_skeleton.ValueCount} values).");
        }

        _lastPosture = [.. current];
        var properties = instruction.Properties ?? [];
        if (!TryReadOptions(properties, out var options, out var error))
        {
            return Failure(error);
        }

        var plan = TryPlan(instruction, current, options, out error);
        if (plan is null)
        {
            return Failure(error);
        }

        var arm = _model.Library.Arm(options.Side);
        var blender = _model.Library.Blender(options.Side);
        var pose = _skeleton.FromValues(current);
        var final = pose.Clone();
        blender.Evaluate(plan.Weights, 1, final);
        var reached = arm.WristInPelvisFrame(final);
        var correction = options.Refine ? plan.TargetInPelvis - reached : NoError;

        // Blending in from a posture far from the reach's start (a T-pose, say) must not whip the arm round: stretch
        // the blend-in so its minimum-jerk peak (1.875 × the mean speed) stays within the clips' speed limit.
        var start = pose.Clone();
        blender.Evaluate(plan.Weights, 0, start);
        var gap = arm.Driven.Max(j => QuaternionD.AngleRadians(pose.Rotation[j], start.Rotation[j])) * 180 / Math.PI;
        options = options with { BlendInDuration = Math.Max(options.BlendInDuration, 1.875 * gap / ClipBlender.MaxAngularSpeed) };
        var duration = Math.Max(blender.Duration(plan.Weights), options.BlendInDuration);
        _active = Paced(new Active(instruction.ID, plan, options, pose, duration, correction));
        return new MBoolResponse(true)
        {
            LogData =
            [
                string.Create(CultureInfo.InvariantCulture, $"Reach with the {options.Side} hand: blend (u, v, w) = ({plan.U:F4}, {plan.V:F4}, {plan.W:F4}), nearest table entry {plan.NearestDistance:F4} m away, predicted wrist error {(plan.TargetInPelvis - reached).Length:F4} m{(options.Refine ? " before refinement" : string.Empty)}."),
            ],
        };
    }

    /// <summary>Advances the reach by <paramref name="time"/> seconds.</summary>
    /// <param name="time">The time step in seconds.</param>
    /// <param name="simulationState">The incoming posture; joints the reach does not drive pass through unchanged.</param>
    /// <returns>The posture with the spine, arm and hand of the reaching side set, and the events of this step.</returns>
    [MSimulationEvent("start", "start")]
    [MSimulationEvent("stroke_end", "stroke_end")]
    [MSimulationEvent("end", "end")]
    public override MSimulationResult DoStep(double time, MSimulationState simulationState)
    {
        var result = base.DoStep(time, simulationState);
        var active = _active;
        if (active is null || _model is null || _skeleton is null || simulationState?.Current?.PostureData is not { } incoming || incoming.Count < _skeleton.ValueCount)
        {
            return result;
        }

        result.Events = result.Events is null ? [] : [.. result.Events];
        if (!active.Started)
        {
            active.Started = true;
            result.Events.Add(new MSimulationEvent("start", mmiConstants.MSimulationEvent_Start, active.InstructionId));
        }

        active.Elapsed += Math.Max(0, time);
        var pose = _skeleton.FromValues(incoming);
        Compose(active, pose, active.Elapsed);
        var values = new List<double>(incoming);
        _skeleton.WriteValues(pose, values);
        result.Posture = new MAvatarPostureValues(simulationState.Current.AvatarID, values);
        _lastPosture = values;

        if (!active.StrokeEnded && active.Elapsed >= active.Duration)
        {
            active.StrokeEnded = true;
            result.Events.Add(new MSimulationEvent("stroke_end", mmiConstants.MSimulationEvent_Stroke_End, active.InstructionId));
        }

        if (active.StrokeEnded && !active.Ended && active.Elapsed >= active.Duration + active.Options.HoldDuration)
        {
            active.Ended = true;
            result.Events.Add(new MSimulationEvent("end", mmiConstants.MSimulationEvent_End, active.InstructionId));
        }

        return result;
    }

    /// <summary>Says whether the instruction's target can be resolved and is within 25 mm of a point the blend reaches,
    /// judged from the last posture the MMU saw (or the avatar's zero posture before any).</summary>
    /// <param name="instruction">The instruction.</param>
    /// <returns>True, or false with the reason (and the distance) in LogData.</returns>
    public override MBoolResponse CheckPrerequisites(MInstruction instruction)
    {
        if (_model is null || _skeleton is null)
        {
            return Failure("BlendReach is not initialised; call Initialize first.");
        }

        if (instruction is null)
        {
            return Failure("No instruction given.");
        }

        if (!TryReadOptions(instruction.Properties ?? [], out var options, out var error))
        {
            return Failure(error);
        }

        var posture = _lastPosture ?? _skeleton.ToValues(_skeleton.NewPose());
        var plan = TryPlan(instruction, posture, options, out error);
        return plan is null ? Failure(error) : new MBoolResponse(true)
        {
            LogData = [string.Create(CultureInfo.InvariantCulture, $"Target within reach: the blend gets the wrist within {plan.Gap:F4} m of it.")],
        };
    }

    /// <summary>Stops the current reach; the next steps pass the posture through.</summary>
    /// <param name="instructionID">The instruction to abort, or null for the current one.</param>
    /// <returns>Success.</returns>
    public override MBoolResponse Abort(string? instructionID = null)
    {
        if (instructionID is null || string.Equals(_active?.InstructionId, instructionID, StringComparison.Ordinal))
        {
            _active = null;
        }

        return new MBoolResponse(true);
    }

    /// <summary>Saves the running reach (or that there is none) so <see cref="RestoreCheckpoint"/> can continue it.</summary>
    /// <returns>UTF-8 JSON; the clips and tables are not included (they come from Initialize).</returns>
    public override byte[] CreateCheckpoint()
    {
        var a = _active;
        var state = a is null ? new Checkpoint() : new Checkpoint
        {
            InstructionId = a.InstructionId,
            Side = a.Plan.Side,
            U = a.Plan.U,
            V = a.Plan.V,
            W = a.Plan.W,
            PredictedError = a.Plan.PredictedError,
            Gap = a.Plan.Gap,
            Weights = a.Plan.Weights,
            NearestDistance = a.Plan.NearestDistance,
            NearestIndex = a.Plan.NearestIndex,
            Target = [a.Plan.TargetInPelvis.X, a.Plan.TargetInPelvis.Y, a.Plan.TargetInPelvis.Z],
            Interpolate = a.Options.Interpolate,
            Refine = a.Options.Refine,
            BlendInDuration = a.Options.BlendInDuration,
            HoldDuration = a.Options.HoldDuration,
            Start = _skeleton!.ToValues(a.Start),
            Duration = a.Duration,
            Correction = [a.Correction.X, a.Correction.Y, a.Correction.Z],
            Elapsed = a.Elapsed,
            Started = a.Started,
            StrokeEnded = a.StrokeEnded,
            Ended = a.Ended,
        };
        state.LastPosture = _lastPosture;
        return System.Text.Json.JsonSerializer.SerializeToUtf8Bytes(state);
    }

    /// <summary>Continues from a <see cref="CreateCheckpoint"/> of an MMU initialised with the same avatar.</summary>
    /// <param name="data">The checkpoint.</param>
    /// <returns>Success, or failure when the data is not a BlendReach checkpoint or the MMU is not initialised.</returns>
    public override MBoolResponse RestoreCheckpoint(byte[] data)
    {
        if (_skeleton is null || _model is null)
        {
            return Failure("BlendReach is not initialised; call Initialize first.");
        }

        Checkpoint? state;
        try
        {
            state = System.Text.Json.JsonSerializer.Deserialize<Checkpoint>(data);
        }
        catch (System.Text.Json.JsonException e)
        {
            return Failure($"Not a BlendReach checkpoint: {e.Message}");
        }

        if (state is null)
        {
            return Failure("Not a BlendReach checkpoint.");
        }

        _lastPosture = state.LastPosture;
        if (state.InstructionId is null || state.Start is null || state.Weights is null || state.Target is not { Length: 3 } || state.Correction is not { Length: 3 })
        {
            _active = null;
            return new MBoolResponse(true);
        }

        if (state.Weights.Length != _model.Library.Space.Count)
        {
            return Failure($"The checkpoint holds {state.Weights.Length} clip weights; this MMU's blend space has {_model.Library.Space.Count} clips.");
        }

        var plan = new ReachPlan(state.Side, state.U, state.V, state.W, state.Weights, state.NearestDistance, state.NearestIndex, new Vector3D(state.Target[0], state.Target[1], state.Target[2]), state.PredictedError, state.Gap);
        var options = new ReachOptions { Side = state.Side, Interpolate = state.Interpolate, Refine = state.Refine, BlendInDuration = state.BlendInDuration, HoldDuration = state.HoldDuration };
        _active = new Active(state.InstructionId, plan, options, _skeleton.FromValues(state.Start), state.Duration, new Vector3D(state.Correction[0], state.Correction[1], state.Correction[2]))
        {
            Elapsed = state.Elapsed,
            Started = state.Started,
            StrokeEnded = state.StrokeEnded,
            Ended = state.Ended,
        };
        return new MBoolResponse(true);
    }

    /// <summary>Stretches a reach in time until no joint turns more than <see cref="MaxTurnPerFrame"/> between two
    /// frames at 30 Hz: blending in from the incoming posture while the clips move adds the two speeds, and an incoming
    /// posture far from the clips' start (a T-pose, an arm raised by another MMU) adds a lot. The composed motion is
    /// played once (about a millisecond) and the reach and its blend-in are lengthened by the excess.</summary>
    private Active Paced(Active active)
    {
        for (var attempt = 0; attempt < 5; attempt++)
        {
            var peak = PeakTurnDegrees(active);
            if (peak <= MaxTurnPerFrame)
            {
                break;
            }

            var scale = peak / MaxTurnPerFrame * 1.02;
            active = new Active(active.InstructionId, active.Plan, active.Options with { BlendInDuration = active.Options.BlendInDuration * scale }, active.Start, active.Duration * scale, active.Correction);
        }

        return active;
    }

    private double PeakTurnDegrees(Active active)
    {
        var s = _skeleton!;
        var pose = active.Start.Clone();
        var gp = new Vector3D[s.Count];
        var previous = new QuaternionD[s.Count];
        var current = new QuaternionD[s.Count];
        s.Forward(pose, gp, previous);
        var peak = 0.0;
        const double frame = 1.0 / 30;
        for (var t = frame; t < active.Duration + frame; t += frame)
        {
            Compose(active, pose, t);
            s.Forward(pose, gp, current);
            for (var j = 0; j < s.Count; j++)
            {
                peak = Math.Max(peak, QuaternionD.AngleRadians(previous[j], current[j]));
            }

            (previous, current) = (current, previous);
        }

        return peak * 180 / Math.PI;
    }

    private void Compose(Active active, Pose pose, double elapsed)
    {
        var s = _skeleton!;
        var arm = _model!.Library.Arm(active.Plan.Side);
        var blender = _model.Library.Blender(active.Plan.Side);
        var phase = Math.Min(1, elapsed / active.Duration);
        var reach = pose.Clone();
        blender.Evaluate(active.Plan.Weights, phase, reach);

        if (active.Options.Refine && active.Correction.LengthSquared > 0)
        {
            // Fold the final error in gradually, so the correction is a small drift along the reach, not a jump.
            var gp = new Vector3D[s.Count];
            var gr = new QuaternionD[s.Count];
            s.Forward(reach, gp, gr);
            var body = arm.BodyAxes(reach, out _);
            var target = gp[arm.Wrist] + (body * (active.Correction * ReachSynthesizer.MinimumJerk(phase)));
            arm.SolveIk(reach, target, arm.CurrentPole(gp), gp, gr);
        }

        var blendIn = active.Options.BlendInDuration <= 0 ? 1 : ReachSynthesizer.MinimumJerk(elapsed / active.Options.BlendInDuration);
        foreach (var j in arm.Driven)
        {
            pose.Rotation[j] = QuaternionD.Slerp(active.Start.Rotation[j], reach.Rotation[j], blendIn);
            pose.Translation[j] = Vector3D.Lerp(active.Start.Translation[j], reach.Translation[j], blendIn);
        }
    }

    private ReachPlan? TryPlan(MInstruction instruction, List<double> posture, ReachOptions options, out string error)
    {
        if (!TryResolveTarget(instruction, out var world, out error))
        {
            return null;
        }

        var pose = _skeleton!.FromValues(posture);
        var gp = new Vector3D[_skeleton.Count];
        var gr = new QuaternionD[_skeleton.Count];
        _skeleton.Forward(pose, gp, gr);
        var arm = _model!.Library.Arm(options.Side);
        var body = arm.BodyAxes(pose, out _);
        var local = body.Inverse * (world - gp[arm.Pelvis]);
        var plan = _model.Plan(local, options.Side, options.Interpolate);
        if (!(plan.Gap <= ReachModel.MaxReachError))
        {
            error = string.Create(CultureInfo.InvariantCulture, $"Target is not within reach: it is {plan.Gap:F3} m from the nearest reachable point (limit {ReachModel.MaxReachError} m).");
            return null;
        }

        error = string.Empty;
        return plan;
    }

    private bool TryResolveTarget(MInstruction instruction, out Vector3D target, out string error)
    {
        var properties = instruction.Properties ?? [];
        target = Vector3D.Zero;
        error = string.Empty;
        if (properties.TryGetValue(TargetPositionProperty, out var text))
        {
            var parts = text.Split([',', ';', ' '], StringSplitOptions.RemoveEmptyEntries);
            if (parts.Length != 3 || !parts.All(p => double.TryParse(p, NumberStyles.Float, CultureInfo.InvariantCulture, out _)))
            {
                error = $"{TargetPositionProperty} '{text}' is not \"x,y,z\".";
                return false;
            }

            var v = parts.Select(p => double.Parse(p, NumberStyles.Float, CultureInfo.InvariantCulture)).ToArray();
            target = new Vector3D(v[0], v[1], v[2]);
            return true;
        }

        var constraint = instruction.Constraints?.FirstOrDefault(c => c?.GeometryConstraint?.ParentToConstraint?.Position != null);
        if (constraint?.GeometryConstraint is { } geometry)
        {
            var local = Vector3D.From(geometry.ParentToConstraint.Position);
            if (string.IsNullOrEmpty(geometry.ParentObjectID))
            {
                target = local;
                return true;
            }

            var parent = SceneAccess?.GetSceneObjectByID(geometry.ParentObjectID)?.Transform;
            if (parent?.Position is null)
            {
                error = $"The geometry constraint's parent object '{geometry.ParentObjectID}' is not in the scene.";
                return false;
            }

            target = Vector3D.From(parent.Position) + ((parent.Rotation is null ? QuaternionD.Identity : QuaternionD.From(parent.Rotation)) * local);
            return true;
        }

        MSceneObject? sceneObject = null;
        if (properties.TryGetValue(TargetIdProperty, out var id) && !string.IsNullOrEmpty(id))
        {
            sceneObject = SceneAccess?.GetSceneObjectByID(id);
            if (sceneObject is null)
            {
                error = $"The target object with ID '{id}' is not in the scene.";
                return false;
            }
        }
        else if (properties.TryGetValue(GoalObjectNameProperty, out var name) && !string.IsNullOrEmpty(name))
        {
            sceneObject = SceneAccess?.GetSceneObjectByName(name);
            if (sceneObject is null)
            {
                error = $"The target object named '{name}' is not in the scene.";
                return false;
            }
        }

        if (sceneObject?.Transform?.Position is { } position)
        {
            target = Vector3D.From(position);
            return true;
        }

        error = $"No target: give {TargetPositionProperty}, a geometry constraint, {TargetIdProperty} or {GoalObjectNameProperty}.";
        return false;
    }

    private static bool TryReadOptions(Dictionary<string, string> properties, out ReachOptions options, out string error)
    {
        options = new ReachOptions();
        error = string.Empty;
        if (properties.TryGetValue("Hand", out var hand))
        {
            if (!Enum.TryParse<ReachSide>(hand, ignoreCase: true, out var side) || !Enum.IsDefined(side))
            {
                error = $"Hand '{hand}' is neither Left nor Right.";
                return false;
            }

            options = options with { Side = side };
        }

        if (!ReadBool(properties, "Interpolate", true, out var interpolate, ref error)
            || !ReadBool(properties, "Refine", false, out var refine, ref error)
            || !ReadSeconds(properties, "BlendInDuration", DefaultBlendInDuration, out var blendIn, ref error)
            || !ReadSeconds(properties, "HoldDuration", DefaultHoldDuration, out var hold, ref error))
        {
            return false;
        }

        options = options with { Interpolate = interpolate, Refine = refine, BlendInDuration = blendIn, HoldDuration = hold };
        return true;
    }

    private static bool ReadBool(Dictionary<string, string> properties, string key, bool fallback, out bool value, ref string error)
    {
        value = fallback;
        if (!properties.TryGetValue(key, out var text))
        {
            return true;
        }

        if (text is "1")
        {
            value = true;
            return true;
        }

        if (text is "0")
        {
            value = false;
            return true;
        }

        if (bool.TryParse(text, out value))
        {
            return true;
        }

        error = $"{key} '{text}' is not true or false.";
        return false;
    }

    private static bool ReadSeconds(Dictionary<string, string> properties, string key, double fallback, out double value, ref string error)
    {
        value = fallback;
        if (!properties.TryGetValue(key, out var text))
        {
            return true;
        }

        if (double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out value) && double.IsFinite(value) && value >= 0)
        {
            return true;
        }

        error = $"{key} '{text}' is not a non-negative number of seconds.";
        return false;
    }

    private sealed record ReachOptions
    {
        public ReachSide Side { get; init; } = ReachSide.Right;

        public bool Interpolate { get; init; } = true;

        public bool Refine { get; init; }

        public double BlendInDuration { get; init; } = DefaultBlendInDuration;

        public double HoldDuration { get; init; } = DefaultHoldDuration;
    }

    private sealed class Checkpoint
    {
        public string? InstructionId { get; set; }

        public ReachSide Side { get; set; }

        public double U { get; set; }

        public double V { get; set; }

        public double W { get; set; }

        public double PredictedError { get; set; }

        public double Gap { get; set; }

        public double[]? Weights { get; set; }

        public double NearestDistance { get; set; }

        public int NearestIndex { get; set; }

        public double[]? Target { get; set; }

        public bool Interpolate { get; set; }

        public bool Refine { get; set; }

        public double BlendInDuration { get; set; }

        public double HoldDuration { get; set; }

        public List<double>? Start { get; set; }

        public double Duration { get; set; }

        public double[]? Correction { get; set; }

        public double Elapsed { get; set; }

        public bool Started { get; set; }

        public bool StrokeEnded { get; set; }

        public bool Ended { get; set; }

        public List<double>? LastPosture { get; set; }
    }

    private sealed class Active(string instructionId, ReachPlan plan, ReachOptions options, Pose start, double duration, Vector3D correction)
    {
        public string InstructionId { get; } = instructionId;

        public ReachPlan Plan { get; } = plan;

        public ReachOptions Options { get; } = options;

        public Pose Start { get; } = start;

        public double Duration { get; } = Math.Max(duration, 1e-3);

        public Vector3D Correction { get; } = correction;

        public double Elapsed { get; set; }

        public bool Started { get; set; }

        public bool StrokeEnded { get; set; }

        public bool Ended { get; set; }
    }
}
