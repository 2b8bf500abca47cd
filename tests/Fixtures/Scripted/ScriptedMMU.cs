using System.Globalization;
using System.Text;
using MMICSharp.Common;
using MMIStandard;

namespace MmiFixture.Scripted;

/// <summary>
/// An MMU whose behaviour the test scripts through instruction and initialisation properties: how many steps until
/// <c>end</c>, where to throw, how long to sleep, which file to wait for. It reports what the adapter gave it through
/// ExecuteFunction("describe").
/// </summary>
/// <remarks>
/// Waiting for a file holds the MMU busy for as long as the test wants and no longer: the MMU writes
/// <c>&lt;path&gt;.started</c> when it begins to wait, and returns once the test creates <c>&lt;path&gt;</c> (at most a
/// minute, so a failed test cannot hang the run).
/// </remarks>
public sealed class ScriptedMMU : MMUBase
{
    private MInstruction? _instruction;
    private int _step;
    private int _steps = 3;
    private int _throwAtStep = -1;
    private int _sleepMs;
    private string? _waitForFile;
    private bool _ended;
    private int _doSteps;

    public override MBoolResponse Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties)
    {
        if (properties.ContainsKey("ThrowInInitialize"))
        {
            throw new InvalidOperationException("scripted Initialize failure");
        }

        if (properties.ContainsKey("FailInitialize"))
        {
            return new MBoolResponse(false) { LogData = ["scripted refusal"] };
        }

        return base.Initialize(avatarDescription, properties);
    }

    public override MBoolResponse AssignInstruction(MInstruction instruction, MSimulationState simulationState)
    {
        var properties = instruction.Properties ?? [];
        if (properties.ContainsKey("ThrowInAssign"))
        {
            throw new ArgumentException("scripted AssignInstruction failure", nameof(instruction));
        }

        _instruction = instruction;
        _step = 0;
        _ended = false;
        _steps = Int(properties, "Steps", 3);
        _throwAtStep = Int(properties, "ThrowAtStep", -1);
        _sleepMs = Int(properties, "SleepMs", 0);
        _waitForFile = properties.GetValueOrDefault("WaitForFile");
        return new MBoolResponse(true);
    }

    public override MSimulationResult DoStep(double time, MSimulationState simulationState)
    {
        if (_sleepMs > 0)
        {
            Thread.Sleep(_sleepMs);
        }

        if (_waitForFile != null)
        {
            WaitForFile(_waitForFile);
        }

        _step++;
        Interlocked.Increment(ref _doSteps);
        if (_step == _throwAtStep)
        {
            throw new InvalidOperationException($"scripted DoStep failure at step {_step}");
        }

        var posture = simulationState.Current;
        var events = new List<MSimulationEvent>();
        if (_instruction != null && _step == 1)
        {
            events.Add(new MSimulationEvent("started", mmiConstants.MSimulationEvent_Start, _instruction.ID));
        }

        if (_instruction != null && !_ended && _step >= _steps)
        {
            _ended = true;
            events.Add(new MSimulationEvent("finished", mmiConstants.MSimulationEvent_End, _instruction.ID));
        }

        if (posture.PostureData is { Count: > 0 } values)
        {
            values[0] = _step;
        }

        return new MSimulationResult(posture) { Events = events, LogData = [$"step {_step}"] };
    }

    public override List<MConstraint> GetBoundaryConstraints(MInstruction instruction) => [new MConstraint("boundary-" + instruction?.ID)];

    public override MBoolResponse CheckPrerequisites(MInstruction instruction) =>
        instruction.Properties?.ContainsKey("Unmet") == true ? new MBoolResponse(false) { LogData = ["scripted: unmet"] } : new MBoolResponse(true);

    public override MBoolResponse Abort(string? instructionID = null) => new(true) { LogData = [$"aborted {instructionID} at step {_step}"] };

    public override byte[] CreateCheckpoint() => Encoding.UTF8.GetBytes(string.Join('|', _instruction?.ID ?? "", _step, _steps, _ended));

    public override MBoolResponse RestoreCheckpoint(byte[] data)
    {
        var parts = Encoding.UTF8.GetString(data).Split('|');
        if (parts.Length != 4)
        {
            return new MBoolResponse(false) { LogData = ["not a checkpoint of this MMU"] };
        }

        _step = int.Parse(parts[1], CultureInfo.InvariantCulture);
        _steps = int.Parse(parts[2], CultureInfo.InvariantCulture);
        _ended = bool.Parse(parts[3]);
        return new MBoolResponse(true);
    }

    public override Dictionary<string, string> ExecuteFunction(string name, Dictionary<string, string> parameters)
    {
        switch (name)
        {
            case "echo":
                return new Dictionary<string, string>(parameters, StringComparer.Ordinal);
            case "throw":
                throw new NotSupportedException("scripted ExecuteFunction failure");
            case "sleep":
                Thread.Sleep(Int(parameters, "ms", 0));
                return new(StringComparer.Ordinal) { ["slept"] = "true" };
            case "waitForFile":
                return new(StringComparer.Ordinal) { ["released"] = WaitForFile(parameters["path"]).ToString() };
            case "mutateScene":
                // What a careless MMU does: change the object it was handed.
                var target = SceneAccess.GetSceneObjectByID(parameters["id"]);
                target.Transform.Position.X += 100;
                target.Name = "mutated";
                return new(StringComparer.Ordinal) { ["x"] = target.Transform.Position.X.ToString(CultureInfo.InvariantCulture) };
            case "readScene":
                var read = SceneAccess.GetSceneObjectByID(parameters["id"]);
                return new(StringComparer.Ordinal) { ["x"] = read.Transform.Position.X.ToString(CultureInfo.InvariantCulture), ["name"] = read.Name };
            case "log":
                MMICSharp.Adapter.Logger.Log(Enum.Parse<MMICSharp.Adapter.Log_level>(parameters["level"]), parameters["text"]);
                return new(StringComparer.Ordinal) { ["logged"] = "true" };
            case "describe":
                return new(StringComparer.Ordinal)
                {
                    ["id"] = ID,
                    ["name"] = Name,
                    ["step"] = _step.ToString(CultureInfo.InvariantCulture),
                    ["doSteps"] = Volatile.Read(ref _doSteps).ToString(CultureInfo.InvariantCulture),
                    ["sceneObjects"] = SceneAccess.GetSceneObjects().Count.ToString(CultureInfo.InvariantCulture),
                    ["sceneObjectNames"] = string.Join(",", SceneAccess.GetSceneObjects().Select(o => o.Name).Order(StringComparer.Ordinal)),
                    ["skeleton"] = SkeletonAccess?.GetType().Name ?? "none",
                    ["avatar"] = AvatarDescription?.AvatarID ?? "none",
                    ["serviceAccess"] = ServiceAccess.GetType().Name,
                    ["adapter"] = AdapterEndpoint?.Description?.ID ?? "none",
                    ["instance"] = RuntimeHelpersHash(),
                };
            default:
                return base.ExecuteFunction(name, parameters);
        }
    }

    /// <summary>Writes <paramref name="path"/>.started, then waits until <paramref name="path"/> exists (at most a minute).</summary>
    /// <returns>Whether the file appeared.</returns>
    private static bool WaitForFile(string path)
    {
        File.WriteAllText(path + ".started", "");
        var deadline = DateTime.UtcNow.AddMinutes(1);
        while (!File.Exists(path) && DateTime.UtcNow < deadline)
        {
            Thread.Sleep(10);
        }

        return File.Exists(path);
    }

    private string RuntimeHelpersHash() => System.Runtime.CompilerServices.RuntimeHelpers.GetHashCode(this).ToString(CultureInfo.InvariantCulture);

    private static int Int(Dictionary<string, string> properties, string key, int fallback) =>
        properties.TryGetValue(key, out var text) && int.TryParse(text, NumberStyles.Integer, CultureInfo.InvariantCulture, out var value) ? value : fallback;
}
