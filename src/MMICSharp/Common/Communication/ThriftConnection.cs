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
    public static async Task<TProtocol> OpenAsync(MIPAddress address, TimeSpan? connectTimeout = null, CancellationToken cancellationToken = default)
    {
        ArgumentNullException.ThrowIfNull(address);
        var timeout = (int)(connectTimeout ?? DefaultConnectTimeout).TotalMilliseconds;
        var socket = new TSocketTransport(address.Address, address.Port, connectClient: false, CreateConfiguration(), timeout);
        var buffered = new TBufferedTransport(socket, BufferSize);
        try
        {
            using var deadline = CancellationTokenSource.CreateLinkedTokenSource(cancellationToken);
            deadline.CancelAfter(timeout);
            await buffered.OpenAsync(deadline.Token).ConfigureAwait(false);
        }
        catch (Exception exception) when (exception is not TTransportException)
        {
            buffered.Dispose();
            throw new TTransportException(TTransportException.ExceptionType.NotOpen,
                $"Cannot connect to {address.Address}:{address.Port} within {timeout} ms: {exception.Message}");
        }

        return new TCompactProtocol(buffered);
    }

    /// <summary>Blocking form of <see cref="OpenAsync"/> for synchronous MMU code.</summary>
    public static TProtocol Open(MIPAddress address, TimeSpan? connectTimeout = null)
    {
        return OpenAsync(address, connectTimeout).GetAwaiter().GetResult();
    }
}
