using MMIStandard;

namespace AdapterBench;

/// <summary>
/// The bare Thrift echo: a handler whose DoStep hands the input posture straight back, so a server running it costs
/// only transport, protocol and processor — the baseline the adapter's own overhead is measured against. Every other
/// method is outside the benchmark.
/// </summary>
internal sealed class EchoService : MMIAdapter.IAsync
{
    public Task<MSimulationResult> DoStep(double time, MSimulationState simulationState, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        Task.FromResult(new MSimulationResult(simulationState.Current));

    public Task<MBoolResponse> Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties, string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MBoolResponse> AssignInstruction(MInstruction instruction, MSimulationState simulationState, string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<List<MConstraint>> GetBoundaryConstraints(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MBoolResponse> CheckPrerequisites(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MBoolResponse> Abort(string instructionID, string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MBoolResponse> Dispose(string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<Dictionary<string, string>> ExecuteFunction(string name, Dictionary<string, string> parameters, string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<Dictionary<string, string>> GetStatus(CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MAdapterDescription> GetAdapterDescription(CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MBoolResponse> CreateSession(string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MBoolResponse> CloseSession(string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MBoolResponse> PushScene(MSceneUpdate sceneUpdates, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<List<MMUDescription>> GetLoadableMMUs(CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<List<MMUDescription>> GetMMus(string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MMUDescription> GetDescription(string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<List<MSceneObject>> GetScene(string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MSceneUpdate> GetSceneChanges(string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<Dictionary<string, string>> LoadMMUs(List<string> mmus, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<byte[]> CreateCheckpoint(string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    public Task<MBoolResponse> RestoreCheckpoint(string mmuID, string sessionID, byte[] checkpointData, CancellationToken cancellationToken = default) => throw NotBenchmarked();

    private static NotSupportedException NotBenchmarked() => new("The bare echo server only answers DoStep.");
}
