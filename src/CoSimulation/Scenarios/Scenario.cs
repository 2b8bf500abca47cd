using MMICSharp.Instructions;
using MMIStandard;

namespace MMICoSimulation.Scenarios;

/// <summary>
/// A task scenario: avatars, a scene and the instructions they carry out, read from a scenario JSON file
/// (format in docs/scenarios.md, schema in docs/scenario.schema.json).
/// </summary>
public sealed class Scenario
{
    /// <summary>Frame rate used when the file gives none.</summary>
    public const double DefaultFrameRate = 30;

    /// <summary>Maximum duration in seconds used when the file gives none.</summary>
    public const double DefaultMaxDuration = 60;

    /// <summary>Avatar ID of the one default avatar of a scenario without an <c>avatars</c> list.</summary>
    public const string DefaultAvatarId = "avatar";

    internal Scenario(
        string name,
        string? sourcePath,
        double frameRate,
        double maxDuration,
        IReadOnlyList<ScenarioAvatar> avatars,
        IReadOnlyList<ScenarioSceneObject> sceneObjects,
        IReadOnlyList<ScenarioInstruction> instructions,
        IReadOnlyDictionary<string, int> priorities)
    {
        Name = name;
        SourcePath = sourcePath;
        FrameRate = frameRate;
        MaxDuration = maxDuration;
        Avatars = avatars;
        SceneObjects = sceneObjects;
        Instructions = instructions;
        Priorities = priorities;
    }

    /// <summary>The scenario's name: the <c>name</c> field, or the file name without extension.</summary>
    public string Name { get; }

    /// <summary>The file it was read from (full path), or null when parsed from text.</summary>
    public string? SourcePath { get; }

    /// <summary>Frames per second of the run (default 30).</summary>
    public double FrameRate { get; }

    /// <summary>Seconds of simulated time after which an unfinished run fails (default 60).</summary>
    public double MaxDuration { get; }

    /// <summary>The avatars, at least one.</summary>
    public IReadOnlyList<ScenarioAvatar> Avatars { get; }

    /// <summary>The scene objects, pushed to every session before the first frame.</summary>
    public IReadOnlyList<ScenarioSceneObject> SceneObjects { get; }

    /// <summary>The instructions, in file order (which breaks priority ties).</summary>
    public IReadOnlyList<ScenarioInstruction> Instructions { get; }

    /// <summary>Priority per motion type; lower runs first, higher ones get its output as input.</summary>
    public IReadOnlyDictionary<string, int> Priorities { get; }

    /// <summary>Reads a scenario file.</summary>
    /// <param name="path">Path to the JSON file; relative avatar description paths are resolved against its folder.</param>
    /// <returns>The scenario.</returns>
    /// <exception cref="ScenarioException">The file cannot be read or is not a valid scenario; the message names file, line, column and field.</exception>
    public static Scenario Load(string path)
    {
        ArgumentNullException.ThrowIfNull(path);
        string json;
        try
        {
            json = File.ReadAllText(path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or NotSupportedException or ArgumentException)
        {
            throw new ScenarioException(path, 0, 0, null, $"cannot read the file: {e.Message}", e);
        }

        return ScenarioParser.Parse(json, path, Path.GetFullPath(path));
    }

    /// <summary>Parses scenario JSON text.</summary>
    /// <param name="json">The text.</param>
    /// <param name="sourceName">Name used in error messages and for the default scenario name (a file name or path);
    /// relative avatar description paths are resolved against its folder when it has one, else the working directory.</param>
    /// <returns>The scenario.</returns>
    /// <exception cref="ScenarioException">The text is not a valid scenario.</exception>
    public static Scenario Parse(string json, string sourceName)
    {
        ArgumentNullException.ThrowIfNull(json);
        ArgumentNullException.ThrowIfNull(sourceName);
        return ScenarioParser.Parse(json, sourceName, null);
    }

    /// <summary>The priority of an instruction: its own override, else its motion type's, else 0.</summary>
    /// <param name="instruction">An instruction of this scenario.</param>
    /// <param name="motionType">The motion type it runs with (the MMU's, when routed by MMU ID).</param>
    /// <returns>The priority.</returns>
    public int PriorityOf(ScenarioInstruction instruction, string? motionType)
    {
        ArgumentNullException.ThrowIfNull(instruction);
        if (instruction.Priority is { } own)
        {
            return own;
        }

        return motionType != null && Priorities.TryGetValue(motionType, out var p) ? p : 0;
    }
}

/// <summary>An avatar of a scenario.</summary>
/// <param name="Id">Avatar ID (also the second half of its session ID).</param>
/// <param name="Description">Its description: <c>DefaultAvatar.Create(id)</c> or the file given.</param>
/// <param name="DescriptionPath">The description file, if one was given.</param>
/// <param name="Position">Where its root stands (world, metres).</param>
/// <param name="Rotation">Its root rotation.</param>
public sealed record ScenarioAvatar(string Id, MAvatarDescription Description, string? DescriptionPath, MVector3 Position, MQuaternion Rotation);

/// <summary>A scene object of a scenario.</summary>
/// <param name="Id">Scene object ID.</param>
/// <param name="Name">Its name (what <c>GoalObjectName</c> refers to); defaults to the ID.</param>
/// <param name="Position">World position in metres.</param>
/// <param name="Rotation">World rotation.</param>
/// <param name="Properties">Free properties passed on in <c>MSceneObject.Properties</c>.</param>
public sealed record ScenarioSceneObject(string Id, string Name, MVector3 Position, MQuaternion Rotation, IReadOnlyDictionary<string, string> Properties);

/// <summary>An instruction of a scenario.</summary>
/// <param name="Id">Instruction ID; conditions refer to it (<c>id:end</c>).</param>
/// <param name="Name">Its name; defaults to the ID.</param>
/// <param name="AvatarId">The avatar that carries it out.</param>
/// <param name="MotionType">Motion type to route by, if given.</param>
/// <param name="MmuId">MMU ID to route to, if given (the <c>mmu</c> field or the <c>MMUID</c> property).</param>
/// <param name="Properties">Instruction properties, as strings.</param>
/// <param name="Constraints">Constraints (geometry constraints from the file).</param>
/// <param name="StartCondition">When it starts; null = at frame 1.</param>
/// <param name="EndCondition">When it is aborted; null = never (it runs to its <c>end</c> event).</param>
/// <param name="Priority">Priority override; null = by motion type.</param>
public sealed record ScenarioInstruction(
    string Id,
    string Name,
    string AvatarId,
    string? MotionType,
    string? MmuId,
    IReadOnlyDictionary<string, string> Properties,
    IReadOnlyList<MConstraint> Constraints,
    Condition? StartCondition,
    Condition? EndCondition,
    int? Priority);
