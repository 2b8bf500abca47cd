using System.Net;
using System.Net.Sockets;

namespace MMI.Tests;

/// <summary>
/// A loopback TCP port held by a socket that is bound but not listening, for as long as the test keeps it: a connect
/// to it is refused at once, because nothing listens, and no other process can bind the port meanwhile. (A port number
/// read from a listener that was stopped again can be taken by anyone before the test uses it.)
/// </summary>
/// <remarks>
/// For a server the test starts later on a port a client was told in advance (a register that comes up late), call
/// <see cref="HandOver"/> right before starting the server: the port is free only between those two calls.
/// </remarks>
internal sealed class ReservedPort : IDisposable
{
    private readonly Socket _socket = new(AddressFamily.InterNetwork, SocketType.Stream, ProtocolType.Tcp);

    /// <summary>Binds a port of 127.0.0.1 that the system chooses.</summary>
    public ReservedPort()
    {
        _socket.Bind(new IPEndPoint(IPAddress.Loopback, 0));
        Port = ((IPEndPoint)_socket.LocalEndPoint!).Port;
    }

    /// <summary>The reserved port (of 127.0.0.1).</summary>
    public int Port { get; }

    /// <summary>Frees the port for a server the test starts on it next.</summary>
    /// <returns>The port.</returns>
    public int HandOver()
    {
        _socket.Dispose();
        return Port;
    }

    /// <summary>Frees the port.</summary>
    public void Dispose() => _socket.Dispose();
}
