using System.Net;
using System.Net.Sockets;

namespace AdapterBench;

/// <summary>Reads one serialized DoStep request and writes back one serialized reply, per connection, forever.</summary>
internal sealed class RawEchoServer : IAsyncDisposable
{
    private readonly TcpListener _listener = new(IPAddress.Loopback, 0);
    private readonly CancellationTokenSource _stop = new();
    private readonly int _requestLength;
    private readonly byte[] _reply;
    private readonly Task _accepting;

    public RawEchoServer(int requestLength, byte[] reply)
    {
        _requestLength = requestLength;
        _reply = reply;
        _listener.Start(512);
        _accepting = Task.Run(AcceptAsync);
    }

    public int Port => ((IPEndPoint)_listener.LocalEndpoint).Port;

    private async Task AcceptAsync()
    {
        while (!_stop.IsCancellationRequested)
        {
            Socket socket;
            try
            {
                socket = await _listener.AcceptSocketAsync(_stop.Token).ConfigureAwait(false);
            }
            catch (Exception) when (_stop.IsCancellationRequested)
            {
                return;
            }

            socket.NoDelay = true;
            _ = Task.Run(() => ServeAsync(socket));
        }
    }

    private async Task ServeAsync(Socket socket)
    {
        using var stream = new NetworkStream(socket, ownsSocket: true);
        var request = new byte[_requestLength];
        try
        {
            while (true)
            {
                await stream.ReadExactlyAsync(request, _stop.Token).ConfigureAwait(false);
                await stream.WriteAsync(_reply, _stop.Token).ConfigureAwait(false);
            }
        }
        catch (Exception e) when (e is EndOfStreamException or IOException or SocketException or OperationCanceledException)
        {
            // The client went away or the server stops: this connection is done.
        }
    }

    public async ValueTask DisposeAsync()
    {
        _stop.Cancel();
        _listener.Stop();
        await _accepting.ConfigureAwait(false);
        _stop.Dispose();
    }
}
