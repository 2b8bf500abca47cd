using System.Net;
using MMIHosting.Server;
using MMIStandard;

namespace CoSimulation.Tests.Running.Fakes;

/// <summary>A register that lists adapters but answers GetAvailableMMUs with nothing, as some MOSIM registers do.</summary>
internal sealed class AdaptersOnlyRegister : MMIRegisterService.IAsync, IAsyncDisposable
{
    private readonly ThriftServer _server;
    private readonly MIPAddress _adapter;

    public AdaptersOnlyRegister(MIPAddress adapter)
    {
        _adapter = adapter;
        _server = new ThriftServer(new MMIRegisterService.AsyncProcessor(this), new ThriftServerOptions { Address = IPAddress.Loopback, Port = 0 });
        _server.Start();
        Address = new MIPAddress("127.0.0.1", _server.LocalEndpoint.Port);
    }

    public MIPAddress Address { get; }

    public async ValueTask DisposeAsync() => await _server.DisposeAsync();

    public Task<List<MAdapterDescription>> GetRegisteredAdapters(string sessionID, CancellationToken cancellationToken = default) =>
        Task.FromResult(new List<MAdapterDescription> { new("scripted", "scripted", "C#", [_adapter]) });

    public Task<List<MServiceDescription>> GetRegisteredServices(string sessionID, CancellationToken cancellationToken = default) => Task.FromResult(new List<MServiceDescription>());

    public Task<Dictionary<MMUDescription, List<MIPAddress>>> GetAvailableMMUs(string sessionID, CancellationToken cancellationToken = default) =>
        Task.FromResult(new Dictionary<MMUDescription, List<MIPAddress>>());

    public Task<MBoolResponse> RegisterAdapter(MAdapterDescription adapterDescription, CancellationToken cancellationToken = default) => Task.FromResult(new MBoolResponse(true));

    public Task<MBoolResponse> UnregisterAdapter(MAdapterDescription adapterDescription, CancellationToken cancellationToken = default) => Task.FromResult(new MBoolResponse(true));

    public Task<MBoolResponse> RegisterService(MServiceDescription serviceDescription, CancellationToken cancellationToken = default) => Task.FromResult(new MBoolResponse(true));

    public Task<MBoolResponse> UnregisterService(MServiceDescription serviceDescription, CancellationToken cancellationToken = default) => Task.FromResult(new MBoolResponse(true));

    public Task<string> CreateSessionID(Dictionary<string, string> properties, CancellationToken cancellationToken = default) => Task.FromResult("fallback-scene");
}
