using MMIStandard;
using Thrift;
using Thrift.Protocol;
using Thrift.Transport;
using Thrift.Transport.Client;

namespace MMICSharp.Common.Communication;

/// <summary>
/// Opens client connections the way every MOSIM peer expects them: an unframed TCP socket wrapped in a
/// <see cref="TBufferedTransport"/>, spoken with <see cref="TCompactProtocol"/>.
/// </summary>
public static class ThriftConnection
{
    /// <summary>Default time to establish a connection: 5 seconds.</summary>
    public static readonly TimeSpan DefaultConnectTimeout = TimeSpan.FromSeconds(5);

    /// <summary>Buffer size of the transport: 64 KiB, so a full-body DoStep (258 doubles each way) is one write.</summary>
    public const int BufferSize = 64 * 1024;

    /// <summary>
    /// Limits applied to every connection: messages up to 64 MiB, so a hostile length prefix cannot make a peer allocate
    /// unbounded memory, and nesting up to 64 levels.
    /// </summary>
    public static TConfiguration CreateConfiguration()
    {
        return new TConfiguration { MaxMessageSize = 64 * 1024 * 1024, RecursionLimit = 64 };
    }

    /// <summary>Connects to <paramref name="address"/> and returns the protocol to build a generated <c>Client</c> on.</summary>
    /// <param name="address">Host and TCP port of the server.</param>
    /// <param name="connectTimeout">How long to wait for the connection; <see cref="DefaultConnectTimeout"/> when null.</param>
    /// <param name="cancellationToken">Cancels the attempt.</param>
    /// <exception cref="TTransportException">The server cannot be reached in time.</exception>
    /// <remarks>Prefer <see cref="MMICSharp.Clients.ThriftClient{TClient}"/>, which adds call timeouts and reconnects.</remarks>
    public static async Task<TProtocol> OpenAsync(MIPAddress address, TimeSpan? connectTimeout = null, CancellationToken cancellationToken = default)
    {
        ArgumentNullException.ThrowIfNull(address);
        var timeout = connectTimeout ?? DefaultConnectTimeout;
        try
        {
            var (_, transport) = await ConnectAsync(address.Address, address.Port, timeout, cancellationToken).ConfigureAwait(false);
            return new TCompactProtocol(transport);
        }
        catch (Exception exception) when (exception is not OperationCanceledException || !cancellationToken.IsCancellationRequested)
        {
            var reason = exception is OperationCanceledException ? "timed out" : exception.Message;
            throw new TTransportException(TTransportException.ExceptionType.NotOpen,
                $"Cannot connect to {address.Address}:{address.Port} within {timeout.TotalMilliseconds:0} ms: {reason}");
        }
    }

    /// <summary>
    /// Opens a TCP connection with Nagle's algorithm off and wraps it in the buffered transport MOSIM peers expect.
    /// </summary>
    /// <remarks>
    /// The socket is connected here rather than by <see cref="TSocketTransport.OpenAsync(CancellationToken)"/> so the
    /// connect honours <paramref name="cancellationToken"/> and the timeout, and so NoDelay is certain: every call is a
    /// small request awaited by its caller, and a delayed ACK would add tens of milliseconds to each round trip.
    /// </remarks>
    /// <exception cref="OperationCanceledException">The timeout elapsed or <paramref name="cancellationToken"/> was cancelled.</exception>
    /// <exception cref="System.Net.Sockets.SocketException">The connection was refused or the host is unknown.</exception>
    internal static async Task<(System.Net.Sockets.TcpClient Socket, TTransport Transport)> ConnectAsync(
        string host, int port, TimeSpan timeout, CancellationToken cancellationToken)
    {
        ArgumentException.ThrowIfNullOrEmpty(host);
        var tcp = new System.Net.Sockets.TcpClient { NoDelay = true };
        try
        {
            using (var deadline = CancellationTokenSource.CreateLinkedTokenSource(cancellationToken))
            {
                if (timeout != Timeout.InfiniteTimeSpan)
                {
                    deadline.CancelAfter(timeout);
                }

                if (System.Net.IPAddress.TryParse(host, out var ip))
                {
                    await tcp.ConnectAsync(ip, port, deadline.Token).ConfigureAwait(false);
                }
                else
                {
                    await tcp.ConnectAsync(host, port, deadline.Token).ConfigureAwait(false);
                }
            }

            var socket = new TSocketTransport(tcp, CreateConfiguration());
            return (tcp, new FixedBufferTransport(socket, BufferSize));
        }
        catch
        {
            tcp.Dispose();
            throw;
        }
    }

    /// <summary>Blocking form of <see cref="OpenAsync"/> for synchronous MMU code.</summary>
    public static TProtocol Open(MIPAddress address, TimeSpan? connectTimeout = null)
    {
        // The synchronous door for MMU code, which runs on pool threads without a synchronization context.
#pragma warning disable VSTHRD002
        return OpenAsync(address, connectTimeout).GetAwaiter().GetResult();
#pragma warning restore VSTHRD002
    }
}
