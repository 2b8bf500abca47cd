using System.Collections.Concurrent;
using System.Net;
using MMICoSimulation.Running;
using MMICSharp.Common;
using MMIHosting.Server;
using MMIStandard;

namespace CoSimulation.Tests.Running.Fakes;

/// <summary>
/// An adapter served over real Thrift whose one MMU (<see cref="MmuId"/>, motion type <see cref="MotionType"/>) does
/// what a test scripts through instruction properties, so failures the bundled MMUs never show can be provoked:
/// <c>Frames</c> (run length, default 10), <c>ExceptionAtFrame</c>, <c>MoveObject</c> (a scene manipulation in
/// frame 1), <c>Joint</c> (the MJointType it turns, default C4C5Joint), <c>FromZero</c> (build the output from the zero
/// posture, ignoring <c>Current</c>, as a MOSIM MMU may), <c>DegreesPerFrame</c> (turn gradually). A second MMU, <see cref="WholeMmuId"/>,
/// behaves the same, so two can run in parallel on one avatar. The MMU turns the neck to 45° about X from its first frame on: a jump the co-simulator must fade in.
/// </summary>
internal sealed class ScriptedAdapter : MMIAdapter.IAsync, IAsyncDisposable
{
    public const string MmuId = "test:Scripted/1.0";
    public const string MotionType = "Test/Scripted";
    public const string WholeMmuId = "test:Whole/1.0";
    public const string WholeMotionType = "Test/Whole";
    private readonly ThriftServer _server;
    private readonly ConcurrentDictionary<string, (MInstruction Instruction, int Frame)> _running = new(StringComparer.Ordinal);
    private readonly ConcurrentDictionary<string, PostureLayout> _layouts = new(StringComparer.Ordinal);
    private readonly ConcurrentDictionary<string, List<double>> _zero = new(StringComparer.Ordinal);

    public ScriptedAdapter()
    {
        _server = new ThriftServer(new MMIAdapter.AsyncProcessor(this), new ThriftServerOptions { Address = IPAddress.Loopback, Port = 0 });
        _server.Start();
        Address = new MIPAddress("127.0.0.1", _server.LocalEndpoint.Port);
    }

    public MIPAddress Address { get; }

    public bool RefuseInitialize { get; set; }

    public ConcurrentQueue<string> Calls { get; } = new();

    public ConcurrentQueue<MSceneUpdate> PushedScenes { get; } = new();

    public ConcurrentQueue<string> ClosedSessions { get; } = new();

    public async ValueTask DisposeAsync() => await _server.DisposeAsync();

    public Task<MBoolResponse> Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties, string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        Calls.Enqueue($"Initialize {sessionID}");
        _layouts[sessionID] = new PostureLayout(avatarDescription);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatarDescription);
        _zero[sessionID] = skeleton.GetCurrentPostureValues(avatarDescription.AvatarID).PostureData;
        return Task.FromResult(RefuseInitialize ? new MBoolResponse(false) { LogData = ["scripted refusal"] } : new MBoolResponse(true));
    }

    public Task<MBoolResponse> AssignInstruction(MInstruction instruction, MSimulationState simulationState, string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        Calls.Enqueue($"AssignInstruction {instruction.ID} {sessionID}");
        _running[sessionID + "|" + mmuID] = (instruction, 0);
        return Task.FromResult(new MBoolResponse(true));
    }

    public Task<MSimulationResult> DoStep(double time, MSimulationState simulationState, string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        var (instruction, frame) = _running[sessionID + "|" + mmuID];
        frame++;
        _running[sessionID + "|" + mmuID] = (instruction, frame);
        var layout = _layouts[sessionID];
        var props = instruction.Properties ?? [];
        // FromZero: write a whole posture built from the zero posture, as a MOSIM MMU that ignores its input would.
        var posture = new List<double>(props.ContainsKey("FromZero") ? _zero[sessionID] : simulationState.Current.PostureData);
        var jointType = props.TryGetValue("Joint", out var name) ? Enum.Parse<MJointType>(name) : MJointType.C4C5Joint;
        var neck = layout.Joints.Single(j => j.Type == jointType).Rotation!;
        var degrees = props.TryGetValue("DegreesPerFrame", out var speed) ? Math.Min(45, frame * double.Parse(speed, System.Globalization.CultureInfo.InvariantCulture)) : 45;
        var q = MQuaternionExtensions.AngleAxis(degrees, new MVector3(1, 0, 0));
        (posture[neck[0]], posture[neck[1]], posture[neck[2]], posture[neck[3]]) = (q.W, q.X, q.Y, q.Z);
        var result = new MSimulationResult(new MAvatarPostureValues(simulationState.Current.AvatarID, posture)) { Events = [], SceneManipulations = [] };
        var frames = props.TryGetValue("Frames", out var f) ? int.Parse(f, System.Globalization.CultureInfo.InvariantCulture) : 10;
        if (frame == 1)
        {
            result.Events.Add(new MSimulationEvent(instruction.Name, "start", instruction.ID));
            if (props.TryGetValue("MoveObject", out var target))
            {
                result.SceneManipulations.Add(new MSceneManipulation { Transforms = [new MTransformManipulation(target) { Position = new MVector3(1, 2, 3) }] });
            }
        }

        if (props.TryGetValue("ExceptionAtFrame", out var e) && string.Equals(e, frame.ToString(System.Globalization.CultureInfo.InvariantCulture), StringComparison.Ordinal))
        {
            result.Events.Add(new MSimulationEvent("scripted failure", "exception", instruction.ID));
        }
        else if (frame == frames)
        {
            result.Events.Add(new MSimulationEvent(instruction.Name, "end", instruction.ID));
        }

        return Task.FromResult(result);
    }

    public Task<MBoolResponse> CreateSession(string sessionID, CancellationToken cancellationToken = default)
    {
        Calls.Enqueue($"CreateSession {sessionID}");
        return Task.FromResult(new MBoolResponse(true));
    }

    public Task<MBoolResponse> CloseSession(string sessionID, CancellationToken cancellationToken = default)
    {
        ClosedSessions.Enqueue(sessionID);
        return Task.FromResult(new MBoolResponse(true));
    }

    public Task<MBoolResponse> PushScene(MSceneUpdate sceneUpdates, string sessionID, CancellationToken cancellationToken = default)
    {
        PushedScenes.Enqueue(sceneUpdates);
        return Task.FromResult(new MBoolResponse(true));
    }

    public Task<List<MMUDescription>> GetLoadableMMUs(CancellationToken cancellationToken = default) =>
        Task.FromResult(new List<MMUDescription>
        {
            new("Scripted", MmuId, "Scripted", MotionType, "C#", "test", "1.0"),
            new("Whole", WholeMmuId, "Whole", WholeMotionType, "C#", "test", "1.0"),
        });

    public Task<Dictionary<string, string>> LoadMMUs(List<string> mmus, string sessionID, CancellationToken cancellationToken = default) =>
        Task.FromResult(mmus.Where(m => m is MmuId or WholeMmuId).ToDictionary(m => m, m => "instance-1", StringComparer.Ordinal));

    public Task<Dictionary<string, string>> GetStatus(CancellationToken cancellationToken = default) => Task.FromResult(new Dictionary<string, string>(StringComparer.Ordinal) { ["Running"] = "true" });

    public Task<MAdapterDescription> GetAdapterDescription(CancellationToken cancellationToken = default) =>
        Task.FromResult(new MAdapterDescription("scripted", "scripted-" + Address.Port, "C#", [Address]));

    public Task<MBoolResponse> Abort(string instructionID, string mmuID, string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(new MBoolResponse(true));

    public Task<List<MConstraint>> GetBoundaryConstraints(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(new List<MConstraint>());

    public Task<MBoolResponse> CheckPrerequisites(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(new MBoolResponse(true));

    public Task<MBoolResponse> Dispose(string mmuID, string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(new MBoolResponse(true));

    public Task<Dictionary<string, string>> ExecuteFunction(string name, Dictionary<string, string> parameters, string mmuID, string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(new Dictionary<string, string>(StringComparer.Ordinal));

    public Task<List<MMUDescription>> GetMMus(string sessionID, CancellationToken cancellationToken = default) => GetLoadableMMUs(cancellationToken);

    public Task<MMUDescription> GetDescription(string mmuID, string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(GetLoadableMMUs().Result[0]);

    public Task<List<MSceneObject>> GetScene(string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(new List<MSceneObject>());

    public Task<MSceneUpdate> GetSceneChanges(string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(new MSceneUpdate());

    public Task<byte[]> CreateCheckpoint(string mmuID, string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(Array.Empty<byte>());

    public Task<MBoolResponse> RestoreCheckpoint(string mmuID, string sessionID, byte[] checkpointData, CancellationToken cancellationToken = default) => Task.FromResult(new MBoolResponse(false));
}
