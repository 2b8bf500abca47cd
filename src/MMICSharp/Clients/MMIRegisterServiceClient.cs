using MMIStandard;

namespace MMICSharp.Clients;

/// <summary>
/// Typed client of the MMI register (<see cref="MMIRegisterService"/>): every method goes through one
/// <see cref="ThriftClient{TClient}"/> connection with its timeouts and reconnects.
/// </summary>
/// <remarks>
/// <c>GetRegisteredAdapters</c>, <c>GetRegisteredServices</c> and <c>GetAvailableMMUs</c> count as idempotent for
/// <see cref="ThriftClientOptions.RetryIdempotentCalls"/>; registering, unregistering and <c>CreateSessionID</c> do not.
/// For a synchronous <see cref="MMIRegisterService.Iface"/> wrap the client in <see cref="MMIRegisterService.SyncFromAsync"/>.
/// </remarks>
public sealed class MMIRegisterServiceClient : ThriftClient<MMIRegisterService.Client>, MMIRegisterService.IAsync
{
    /// <summary>Prepares a client for the register at <paramref name="address"/>; it connects on the first call.</summary>
    /// <param name="address">Host and port of the register (MOSIM's default is 127.0.0.1:9009).</param>
    /// <param name="options">Timeouts and retry policy; <see cref="ThriftClientOptions.Default"/> when null.</param>
    public MMIRegisterServiceClient(MIPAddress address, ThriftClientOptions? options = null)
        : base(address, protocol => new MMIRegisterService.Client(protocol), options)
    {
    }

    /// <inheritdoc/>
    public Task<List<MAdapterDescription>> GetRegisteredAdapters(string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetRegisteredAdapters), (client, token) => client.GetRegisteredAdapters(sessionID, token), idempotent: true, cancellationToken);

    /// <inheritdoc/>
    public Task<List<MServiceDescription>> GetRegisteredServices(string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetRegisteredServices), (client, token) => client.GetRegisteredServices(sessionID, token), idempotent: true, cancellationToken);

    /// <inheritdoc/>
    public Task<Dictionary<MMUDescription, List<MIPAddress>>> GetAvailableMMUs(string sessionID, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(GetAvailableMMUs), (client, token) => client.GetAvailableMMUs(sessionID, token), idempotent: true, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> RegisterAdapter(MAdapterDescription adapterDescription, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(RegisterAdapter), (client, token) => client.RegisterAdapter(adapterDescription, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> UnregisterAdapter(MAdapterDescription adapterDescription, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(UnregisterAdapter), (client, token) => client.UnregisterAdapter(adapterDescription, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> RegisterService(MServiceDescription serviceDescription, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(RegisterService), (client, token) => client.RegisterService(serviceDescription, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<MBoolResponse> UnregisterService(MServiceDescription serviceDescription, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(UnregisterService), (client, token) => client.UnregisterService(serviceDescription, token), idempotent: false, cancellationToken);

    /// <inheritdoc/>
    public Task<string> CreateSessionID(Dictionary<string, string> properties, CancellationToken cancellationToken = default) =>
        CallAsync(nameof(CreateSessionID), (client, token) => client.CreateSessionID(properties, token), idempotent: false, cancellationToken);
}
