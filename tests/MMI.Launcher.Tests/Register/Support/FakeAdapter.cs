using MMIStandard;

namespace MMI.Launcher.Tests.Register.Support;

/// <summary>
/// The part of an adapter the register uses: GetStatus (liveness) and GetLoadableMMUs (MMU list), with counters and
/// switches for the tests. Every other method is not needed by the register and fails.
/// </summary>
internal sealed class FakeAdapter : MMIAdapter.IAsync
{
    private volatile List<MMUDescription> _mmus;
    private int _statusCalls;
    private int _mmuCalls;

    public FakeAdapter(params MMUDescription[] mmus) => _mmus = [.. mmus];

    /// <summary>What GetLoadableMMUs answers; replace it to simulate a rescan of the MMU folder.</summary>
    public List<MMUDescription> Mmus
    {
        get => _mmus;
        set => _mmus = value;
    }

    /// <summary>When set, GetLoadableMMUs never answers (until the server stops).</summary>
    public bool HangOnMmus { get; set; }

    public int StatusCalls => Volatile.Read(ref _statusCalls);

    public int MmuCalls => Volatile.Read(ref _mmuCalls);

    public Task<Dictionary<string, string>> GetStatus(CancellationToken cancellationToken = default)
    {
        Interlocked.Increment(ref _statusCalls);
        return Task.FromResult(new Dictionary<string, string>(StringComparer.Ordinal) { ["Running since"] = "now", ["Version"] = "fake" });
    }

    public async Task<List<MMUDescription>> GetLoadableMMUs(CancellationToken cancellationToken = default)
    {
        Interlocked.Increment(ref _mmuCalls);
        if (HangOnMmus)
        {
            await Task.Delay(Timeout.Infinite, cancellationToken);
        }

        return [.. _mmus];
    }

    public Task<MAdapterDescription> GetAdapterDescription(CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MBoolResponse> Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties, string mmuID, string sessionID,
        CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MBoolResponse> AssignInstruction(MInstruction instruction, MSimulationState simulationState, string mmuID, string sessionID,
        CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MSimulationResult> DoStep(double time, MSimulationState simulationState, string mmuID, string sessionID,
        CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<List<MConstraint>> GetBoundaryConstraints(MInstruction instruction, string mmuID, string sessionID,
        CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MBoolResponse> CheckPrerequisites(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException();

    public Task<MBoolResponse> Abort(string instructionID, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException();

    public Task<MBoolResponse> Dispose(string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<Dictionary<string, string>> ExecuteFunction(string name, Dictionary<string, string> parameters, string mmuID, string sessionID,
        CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MBoolResponse> CreateSession(string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MBoolResponse> CloseSession(string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MBoolResponse> PushScene(MSceneUpdate sceneUpdates, string sessionID, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException();

    public Task<List<MMUDescription>> GetMMus(string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MMUDescription> GetDescription(string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException();

    public Task<List<MSceneObject>> GetScene(string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MSceneUpdate> GetSceneChanges(string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<Dictionary<string, string>> LoadMMUs(List<string> mmus, string sessionID, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException();

    public Task<byte[]> CreateCheckpoint(string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MBoolResponse> RestoreCheckpoint(string mmuID, string sessionID, byte[] checkpointData, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException();
}

/// <summary>The part of a service the register uses: GetStatus. Everything else fails.</summary>
internal sealed class FakeService : MMIServiceBase.IAsync
{
    private int _statusCalls;

    public int StatusCalls => Volatile.Read(ref _statusCalls);

    public Task<Dictionary<string, string>> GetStatus(CancellationToken cancellationToken = default)
    {
        Interlocked.Increment(ref _statusCalls);
        return Task.FromResult(new Dictionary<string, string>(StringComparer.Ordinal) { ["Running"] = "True" });
    }

    public Task<MServiceDescription> GetDescription(CancellationToken cancellationToken = default) => throw new NotSupportedException();

    public Task<MBoolResponse> Setup(MAvatarDescription avatar, Dictionary<string, string> properties, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException();

    public Task<Dictionary<string, string>> Consume(Dictionary<string, string> properties, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException();

    public Task<MBoolResponse> Dispose(Dictionary<string, string> properties, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException();

    public Task<MBoolResponse> Restart(Dictionary<string, string> properties, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException();
}
