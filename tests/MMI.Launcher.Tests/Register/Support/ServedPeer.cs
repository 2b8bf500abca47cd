using MMI.Tests;
using MMIHosting.Server;
using MMIStandard;
using Thrift.Processor;

namespace MMI.Launcher.Tests.Register.Support;

/// <summary>A fake adapter or service served over real Thrift (ThriftServer) on 127.0.0.1 and a free port.</summary>
internal sealed class ServedPeer<THandler> : IAsyncDisposable
{
    private readonly ThriftServer _server;

    private ServedPeer(THandler handler, ThriftServer server)
    {
        Handler = handler;
        _server = server;
        Address = new MIPAddress("127.0.0.1", server.LocalEndpoint.Port);
    }

    public THandler Handler { get; }

    public MIPAddress Address { get; }

    /// <summary>Connections accepted since start: the register's persistent connection should make this 1.</summary>
    public long ServedConnections => _server.ServedConnections;

    public int ActiveConnections => _server.ActiveConnections;

    public static ServedPeer<THandler> Start(THandler handler, Func<THandler, ITAsyncProcessor> processor)
    {
        var server = new ThriftServer(processor(handler));
        server.Start();
        return new ServedPeer<THandler>(handler, server);
    }

    /// <summary>The peer dies: stops listening and closes every connection.</summary>
    public Task StopAsync() => _server.StopAsync();

    public ValueTask DisposeAsync() => _server.DisposeAsync();
}

internal static class Peers
{
    public static ServedPeer<FakeAdapter> Adapter(params MMUDescription[] mmus) =>
        ServedPeer<FakeAdapter>.Start(new FakeAdapter(mmus), h => new MMIAdapter.AsyncProcessor(h));

    public static ServedPeer<FakeService> Service() =>
        ServedPeer<FakeService>.Start(new FakeService(), h => new MMIServiceBase.AsyncProcessor(h));

    /// <summary>An address nobody listens on while the test holds it, so connecting is refused at once.</summary>
    public static DeadPeer Dead() => new();

    public static MAdapterDescription AdapterDescription(string id, MIPAddress address, string name = "Fake adapter") =>
        new(name, id, "C#", [new MIPAddress(address.Address, address.Port)]);

    public static MServiceDescription ServiceDescription(string id, MIPAddress address, string name = "ikService") =>
        new(name, id, "C#", [new MIPAddress(address.Address, address.Port)]);

    public static MMUDescription Mmu(string id, string name, string version = "1.0") =>
        new(name, id, name + ".dll", "Pose/" + name, "C#", "tests", version);
}

/// <summary>An adapter or service that died: its port is held, not listening, so every connect to it is refused.</summary>
internal sealed class DeadPeer : IDisposable
{
    private readonly ReservedPort _port = new();

    public MIPAddress Address => new("127.0.0.1", _port.Port);

    public int Port => _port.Port;

    public void Dispose() => _port.Dispose();
}
