using System.Net;
using System.Net.Sockets;
using MMICSharp.Common.Communication;
using MMIStandard;
using Thrift.Processor;
using Thrift.Protocol;
using Thrift.Server;
using Thrift.Transport;
using Thrift.Transport.Server;

namespace MMICSharp.Tests.TestSupport;

/// <summary>A real Thrift server on 127.0.0.1 and a free port, speaking buffered transport + compact protocol like MOSIM.</summary>
internal sealed class LoopbackThriftServer : IAsyncDisposable
{
    private readonly CancellationTokenSource _stop = new();
    private readonly Task _serving;

    private LoopbackThriftServer(ITAsyncProcessor processor)
    {
        var listener = new TcpListener(IPAddress.Loopback, 0);
        listener.Start();
        Port = ((IPEndPoint)listener.LocalEndpoint).Port;
        var transport = new TServerSocketTransport(listener, ThriftConnection.CreateConfiguration());
        var server = new TThreadPoolAsyncServer(processor, transport, new TBufferedTransport.Factory(), new TCompactProtocol.Factory());
        _serving = Task.Run(() => server.ServeAsync(_stop.Token));
    }

    public int Port { get; }

    public MIPAddress Address => new("127.0.0.1", Port);

    public static LoopbackThriftServer Start(ITAsyncProcessor processor) => new(processor);

    public async ValueTask DisposeAsync()
    {
        _stop.Cancel();
        await Task.WhenAny(_serving, Task.Delay(TimeSpan.FromSeconds(5)));
        _stop.Dispose();
    }
}
