using MMIStandard;

namespace MMICSharp.Clients;

/// <summary>
/// Typed client of an MMI adapter (<see cref="MMIAdapter"/>): every method goes through one
/// <see cref="ThriftClient{TClient}"/> connection with its timeouts and reconnects.
/// </summary>
/// <remarks>
/// Calls that only read adapter state (<c>GetStatus</c>, <c>GetAdapterDescription</c>, <c>GetLoadableMMUs</c>,
/// <c>GetMMus</c>, <c>GetDescription</c>, <c>GetScene</c>, <c>GetSceneChanges</c>) count as idempotent for
/// <see cref="ThriftClientOptions.RetryIdempotentCalls"/>; every call that runs MMU code or changes a session does not.
/// For a synchronous <see cref="MMIAdapter.Iface"/> wrap the client in <see cref="MMIAdapter.SyncFromAsync"/>.
/// </remarks>
public sealed class MMIAdapterClient : ThriftClient<MMIAdapter.Client>, MMIAdapter.IAsync
{
    /// <summary>Prepares a client for the adapter at <paramref name="address"/>; it connects on the first call.</summary>
    /// <param name="address">Host and port the adapter listens on (MOSIM's launcher starts adapters from port 8900).</param>
    /// <param name="options">Timeouts and retry policy; <see cref="ThriftClientOptions.Default"/> when null.</param>
    public MMIAdapterClient(MIPAddress address, ThriftClientOptions? options = null)
        : base(address, protocol => new MMIAdapter.Client(protocol), options)
    {
    }

    /// <inheritdoc/>
    public Task<MBoolResponse> Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(Initialize), (client, token) => client.Initialize(avatarDescription, properties, mmuID, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> AssignInstruction(MInstruction instruction, MSimulationState simulationState, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(AssignInstruction), (client, token) => client.AssignInstruction(instruction, simulationState, mmuID, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MSimulationResult> DoStep(double time, MSimulationState simulationState, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(DoStep), (client, token) => client.DoStep(time, simulationState, mmuID, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<List<MConstraint>> GetBoundaryConstraints(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetBoundaryConstraints), (client, token) => client.GetBoundaryConstraints(instruction, mmuID, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> CheckPrerequisites(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(CheckPrerequisites), (client, token) => client.CheckPrerequisites(instruction, mmuID, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> Abort(string instructionID, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(Abort), (client, token) => client.Abort(instructionID, mmuID, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> Dispose(string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(Dispose), (client, token) => client.Dispose(mmuID, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<Dictionary<string, string>> ExecuteFunction(string name, Dictionary<string, string> parameters, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(ExecuteFunction), (client, token) => client.ExecuteFunction(name, parameters, mmuID, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<Dictionary<string, string>> GetStatus(CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetStatus), (client, token) => client.GetStatus(token), idempotent: true, cancellationToken);

    /// <inheritdoc/>
    public Task<MAdapterDescription> GetAdapterDescription(CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetAdapterDescription), (client, token) => client.GetAdapterDescription(token), idempotent: true, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> CreateSession(string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(CreateSession), (client, token) => client.CreateSession(sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> CloseSession(string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(CloseSession), (client, token) => client.CloseSession(sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> PushScene(MSceneUpdate sceneUpdates, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(PushScene), (client, token) => client.PushScene(sceneUpdates, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<List<MMUDescription>> GetLoadableMMUs(CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetLoadableMMUs), (client, token) => client.GetLoadableMMUs(token), idempotent: true, cancellationToken);

    /// <inheritdoc/>
    public Task<List<MMUDescription>> GetMMus(string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetMMus), (client, token) => client.GetMMus(sessionID, token), idempotent: true, cancellationToken);

    /// <inheritdoc/>
    public Task<MMUDescription> GetDescription(string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetDescription), (client, token) => client.GetDescription(mmuID, sessionID, token), idempotent: true, cancellationToken);

    /// <inheritdoc/>
    public Task<List<MSceneObject>> GetScene(string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetScene), (client, token) => client.GetScene(sessionID, token), idempotent: true, cancellationToken);

    /// <inheritdoc/>
    public Task<MSceneUpdate> GetSceneChanges(string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetSceneChanges), (client, token) => client.GetSceneChanges(sessionID, token), idempotent: true, cancellationToken);

    /// <inheritdoc/>
    public Task<Dictionary<string, string>> LoadMMUs(List<string> mmus, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(LoadMMUs), (client, token) => client.LoadMMUs(mmus, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<byte[]> CreateCheckpoint(string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(CreateCheckpoint), (client, token) => client.CreateCheckpoint(mmuID, sessionID, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> RestoreCheckpoint(string mmuID, string sessionID, byte[] checkpointData, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(RestoreCheckpoint), (client, token) => client.RestoreCheckpoint(mmuID, sessionID, checkpointData, token), idempotent: false, cancellationToken);
}
