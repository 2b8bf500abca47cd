using System.Collections.Concurrent;
using System.Net;
using MMIHosting.Server;
using MMIStandard;

namespace MMI.Hosting.Tests.Support;

/// <summary>A minimal MMI register (the launcher's arrives with its own issue): it records adapters by ID.</summary>
internal sealed class FakeRegister : MMIRegisterService.IAsync, IAsyncDisposable
{
    private readonly ThriftServer _server;

    private FakeRegister(int port)
    {
        _server = new ThriftServer(new MMIRegisterService.AsyncProcessor(this), new ThriftServerOptions { Address = IPAddress.Loopback, Port = port });
        _server.Start();
    }

    public ConcurrentDictionary<string, MAdapterDescription> Adapters { get; } = new(StringComparer.Ordinal);

    public ConcurrentQueue<string> Unregistered { get; } = new();

    public int Port => _server.LocalEndpoint.Port;

    public MIPAddress Address => new("127.0.0.1", Port);

    /// <summary>Starts a register on a port the system chooses, or on <paramref name="port"/> (a restart, or a port the test held).</summary>
    public static FakeRegister Start(int port = 0) => new(port);

    public Task<List<MAdapterDescription>> GetRegisteredAdapters(string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(Adapters.Values.ToList());

    public Task<List<MServiceDescription>> GetRegisteredServices(string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(new List<MServiceDescription>());

    public Task<Dictionary<MMUDescription, List<MIPAddress>>> GetAvailableMMUs(string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(new Dictionary<MMUDescription, List<MIPAddress>>());

    public Task<MBoolResponse> RegisterAdapter(MAdapterDescription adapterDescription, CancellationToken cancellationToken = default)
    {
        Adapters[adapterDescription.ID] = adapterDescription;
        return Task.FromResult(new MBoolResponse(true));
    }

    public Task<MBoolResponse> UnregisterAdapter(MAdapterDescription adapterDescription, CancellationToken cancellationToken = default)
    {
        Adapters.TryRemove(adapterDescription.ID, out _);
        Unregistered.Enqueue(adapterDescription.ID);
        return Task.FromResult(new MBoolResponse(true));
    }

    public Task<MBoolResponse> RegisterService(MServiceDescription serviceDescription, CancellationToken cancellationToken = default) => Task.FromResult(new MBoolResponse(true));

    public Task<MBoolResponse> UnregisterService(MServiceDescription serviceDescription, CancellationToken cancellationToken = default) => Task.FromResult(new MBoolResponse(true));

    public Task<string> CreateSessionID(Dictionary<string, string> properties, CancellationToken cancellationToken = default) => Task.FromResult(Guid.NewGuid().ToString());

    public async ValueTask DisposeAsync() => await _server.DisposeAsync();
}
