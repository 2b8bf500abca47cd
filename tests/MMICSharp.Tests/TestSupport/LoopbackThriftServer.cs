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
    private readonly ConnectionCounter _connections = new();
    private readonly TThreadPoolAsyncServer _server;

    private LoopbackThriftServer(ITAsyncProcessor processor, int port)
    {
        var listener = new TcpListener(IPAddress.Loopback, port);

        if (port != 0)
        {
            // A restarted server takes the port of the one before, whose closed connections may still be in TIME_WAIT.
            // (On Linux .NET sets SO_REUSEPORT with this as well, which is why DisposeAsync must close the listener.)
            listener.Server.SetSocketOption(SocketOptionLevel.Socket, SocketOptionName.ReuseAddress, true);
        }

        listener.Start();
        Port = ((IPEndPoint)listener.LocalEndpoint).Port;
        var transport = new TServerSocketTransport(listener, ThriftConnection.CreateConfiguration());
        _server = new TThreadPoolAsyncServer(processor, transport, new TBufferedTransport.Factory(), new TCompactProtocol.Factory());
        _server.SetEventHandler(_connections);
        _serving = Task.Run(() => _server.ServeAsync(_stop.Token));
    }

    public int Port { get; }

    public MIPAddress Address => new("127.0.0.1", Port);

    /// <summary>Connections accepted so far.</summary>
    public int Accepted => Volatile.Read(ref _connections.Accepted);

    /// <summary>Connections whose handler is still running.</summary>
    public int Open => Volatile.Read(ref _connections.Open);

    /// <summary>Starts a server on a free port, or on <paramref name="port"/> (e.g. to restart one that was stopped).</summary>
    public static LoopbackThriftServer Start(ITAsyncProcessor processor, int port = 0) => new(processor, port);

    public async ValueTask DisposeAsync()
    {
        _stop.Cancel();

        // Cancelling alone can end ServeAsync without closing the listener, which would keep accepting into a queue nobody reads.
        _server.Stop();
        await Task.WhenAny(_serving, Task.Delay(TimeSpan.FromSeconds(5)));
        _stop.Dispose();
    }

    private sealed class ConnectionCounter : ITServerEventHandler
    {
        public int Accepted;
        public int Open;

        public Task PreServeAsync(CancellationToken cancellationToken) => Task.CompletedTask;

        public Task<object?> CreateContextAsync(TProtocol input, TProtocol output, CancellationToken cancellationToken)
        {
            Interlocked.Increment(ref Accepted);
            Interlocked.Increment(ref Open);
            return Task.FromResult<object?>(null);
        }

        public Task DeleteContextAsync(object serverContext, TProtocol input, TProtocol output, CancellationToken cancellationToken)
        {
            Interlocked.Decrement(ref Open);
            return Task.CompletedTask;
        }

        public Task ProcessContextAsync(object serverContext, TTransport transport, CancellationToken cancellationToken) => Task.CompletedTask;
    }
}
