using System.Net;
using System.Net.Sockets;
using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Abstractions;
using MMICSharp.Common.Communication;
using Thrift;
using Thrift.Processor;
using Thrift.Protocol;
using Thrift.Protocol.Entities;
using Thrift.Transport;
using Thrift.Transport.Client;

namespace MMIHosting.Server;

/// <summary>Settings of a <see cref="ThriftServer"/>.</summary>
public sealed record ThriftServerOptions
{
    /// <summary>Interface to listen on. Defaults to <see cref="IPAddress.Loopback"/> (127.0.0.1), never all interfaces unless asked.</summary>
    public IPAddress Address { get; init; } = IPAddress.Loopback;

    /// <summary>TCP port; 0 lets the system choose a free one (read it from <see cref="ThriftServer.LocalEndpoint"/>). Defaults to 0.</summary>
    public int Port { get; init; }

    /// <summary>Size of the read and write buffer of each connection in bytes. Defaults to <see cref="ThriftConnection.BufferSize"/> (64 KiB), so one full-body DoStep is one socket write.</summary>
    public int BufferSize { get; init; } = ThriftConnection.BufferSize;

    /// <summary>Largest message accepted, in bytes. Defaults to 64 MiB (see <see cref="ThriftConnection.CreateConfiguration"/>).</summary>
    public int MaxMessageSize { get; init; } = 64 * 1024 * 1024;

    /// <summary>Most connections served at once; further ones are closed at once and logged. Defaults to 4096.</summary>
    public int MaxConnections { get; init; } = 4096;

    /// <summary>
    /// A call still running after this long has its connection checked for a client that hung up (a closed socket),
    /// every such interval; the call's cancellation token then fires. Defaults to 100 ms.
    /// </summary>
    public TimeSpan HangUpCheckInterval { get; init; } = TimeSpan.FromMilliseconds(100);
}

/// <summary>
/// A Thrift server the way MOSIM peers expect it (unframed TCP, <see cref="TBufferedTransport"/>,
/// <see cref="TCompactProtocol"/>), serving every connection on its own asynchronous loop, so any number of clients
/// are served in parallel without a fixed pool.
/// </summary>
/// <remarks>
/// <para>A connection that sends bytes which are not a valid message is closed and logged; the server and every other
/// connection go on. A handler may refuse a call with <see cref="MmiCallRefusedException"/>, which the client receives
/// as a <see cref="TApplicationException"/> with that message.</para>
/// <para>Every call gets a cancellation token that fires when its client hangs up while the call runs (the server
/// checks the sockets of long calls) or when the server is stopped and the grace period is over.</para>
/// <para><see cref="StopAsync(TimeSpan)"/> stops accepting, closes the idle connections, lets running calls finish and
/// reply within the grace period, then cancels what is left and waits until every connection loop has ended, so the
/// host can dispose what the calls used.</para>
/// </remarks>
public sealed class ThriftServer : IAsyncDisposable
{
    private readonly ITAsyncProcessor _processor;
    private readonly ThriftServerOptions _options;
    private readonly ILogger _logger;
    private readonly CancellationTokenSource _stopping = new();
    private readonly Dictionary<TcpClient, Connection> _connections = [];
    private readonly Lock _connectionsLock = new();
    private TcpListener? _listener;
    private Task? _acceptLoop;
    private Timer? _hangUpCheck;
    private long _servedConnections;
    private long _hangUps;

    /// <summary>Creates a server for <paramref name="processor"/>; call <see cref="Start"/> to listen.</summary>
    /// <param name="processor">The generated <c>AsyncProcessor</c> of the service.</param>
    /// <param name="options">Address, port and limits; defaults when null.</param>
    /// <param name="logger">Receives connection failures; silent when null.</param>
    public ThriftServer(ITAsyncProcessor processor, ThriftServerOptions? options = null, ILogger? logger = null)
    {
        _processor = processor ?? throw new ArgumentNullException(nameof(processor));
        _options = options ?? new ThriftServerOptions();
        _logger = logger ?? NullLogger.Instance;
    }

    /// <summary>The address and port the server listens on; valid after <see cref="Start"/>.</summary>
    public IPEndPoint LocalEndpoint => (IPEndPoint)(_listener ?? throw new InvalidOperationException("The server has not been started.")).LocalEndpoint;

    /// <summary>Number of connections open right now.</summary>
    public int ActiveConnections
    {
        get
        {
            lock (_connectionsLock)
            {
                return _connections.Count;
            }
        }
    }

    /// <summary>Number of connections accepted since start.</summary>
    public long ServedConnections => Interlocked.Read(ref _servedConnections);

    /// <summary>Number of calls cancelled because their client hung up while they ran.</summary>
    public long HangUps => Interlocked.Read(ref _hangUps);

    /// <summary>Binds the port without accepting yet, so <see cref="LocalEndpoint"/> is known before the first call arrives.</summary>
    /// <exception cref="SocketException">The address cannot be bound (e.g. the port is in use).</exception>
    public void Bind()
    {
        if (_listener != null)
        {
            return;
        }

        var listener = new TcpListener(_options.Address, _options.Port);
        AllowRebindOverTimeWait(listener.Server);
        listener.Start(backlog: 512);
        _listener = listener;
    }

    /// <summary>Binds the port (unless <see cref="Bind"/> did) and starts accepting connections.</summary>
    /// <exception cref="SocketException">The address cannot be bound (e.g. the port is in use).</exception>
    public void Start()
    {
        if (_acceptLoop != null)
        {
            throw new InvalidOperationException("The server is already started.");
        }

        Bind();
        _acceptLoop = Task.Run(AcceptLoopAsync);
        _hangUpCheck = new Timer(_ => CheckForHangUps(), null, _options.HangUpCheckInterval, _options.HangUpCheckInterval);
    }

    /// <summary>Stops with a grace period of 5 seconds; see <see cref="StopAsync(TimeSpan)"/>.</summary>
    /// <returns>When every connection loop has ended.</returns>
    public Task StopAsync() => StopAsync(TimeSpan.FromSeconds(5));

    /// <summary>
    /// Stops accepting and closes the idle connections; lets the running calls finish and reply for up to
    /// <paramref name="gracePeriod"/>; then cancels the calls still running and closes their connections; returns when
    /// every connection loop has ended.
    /// </summary>
    /// <param name="gracePeriod">How long running calls may take to finish.</param>
    /// <returns>When every connection loop has ended.</returns>
    public async Task StopAsync(TimeSpan gracePeriod)
    {
        Task[] loops;
        lock (_connectionsLock)
        {
            if (_stopping.IsCancellationRequested)
            {
                loops = [];
            }
            else
            {
                // Under the lock, so no connection is tracked after the stop began (TryTrack checks the token under it);
                // the callbacks it runs only end the accept loop.
#pragma warning disable VSTHRD103
                _stopping.Cancel();
#pragma warning restore VSTHRD103
                loops = _connections.Values.Select(c => c.Loop).ToArray();
                foreach (var connection in _connections.Values.Where(c => !c.InCall))
                {
                    connection.Close();
                }
            }
        }

        _listener?.Stop();
        if (_acceptLoop != null)
        {
            await _acceptLoop.ConfigureAwait(false);
        }

        if (_hangUpCheck != null)
        {
            await _hangUpCheck.DisposeAsync().ConfigureAwait(false);
        }

        var all = Task.WhenAll(loops);
        if (await Task.WhenAny(all, Task.Delay(gracePeriod)).ConfigureAwait(false) != all)
        {
            Connection[] remaining;
            lock (_connectionsLock)
            {
                remaining = [.. _connections.Values];
            }

            _logger.LogWarning("{Count} calls did not finish within the grace period of {Grace} s; they are cancelled.", remaining.Length, gracePeriod.TotalSeconds);
            foreach (var connection in remaining)
            {
                connection.Cancel();
                connection.Close();
            }
        }

        await all.ConfigureAwait(false);
    }

    /// <inheritdoc/>
    public async ValueTask DisposeAsync()
    {
        await StopAsync().ConfigureAwait(false);
        _stopping.Dispose();
    }

    private void CheckForHangUps()
    {
        Connection[] busy;
        lock (_connectionsLock)
        {
            busy = _connections.Values.Where(c => c.InCallLongerThan(_options.HangUpCheckInterval)).ToArray();
        }

        foreach (var connection in busy)
        {
            if (connection.ClientHungUp())
            {
                Interlocked.Increment(ref _hangUps);
                _logger.LogInformation("The client at {Remote} hung up during a call; the call is cancelled.", connection.Remote);
                connection.Cancel();
            }
        }
    }

    /// <summary>
    /// Lets a restarted server bind its port while connections of the previous one linger in TIME_WAIT, without letting
    /// a second live server share the port. .NET's <see cref="SocketOptionName.ReuseAddress"/> cannot be used: on Linux
    /// it also sets SO_REUSEPORT, and two adapters would then silently split one port's connections.
    /// </summary>
    private static void AllowRebindOverTimeWait(Socket socket)
    {
        if (OperatingSystem.IsLinux())
        {
            socket.SetRawSocketOption(1 /* SOL_SOCKET */, 2 /* SO_REUSEADDR */, BitConverter.GetBytes(1));
        }
        else if (OperatingSystem.IsMacOS() || OperatingSystem.IsFreeBSD())
        {
            socket.SetRawSocketOption(0xffff /* SOL_SOCKET */, 0x0004 /* SO_REUSEADDR */, BitConverter.GetBytes(1));
        }
        else if (OperatingSystem.IsWindows())
        {
            socket.ExclusiveAddressUse = true;
        }
    }

    private async Task AcceptLoopAsync()
    {
        var listener = _listener!;
        while (!_stopping.IsCancellationRequested)
        {
            TcpClient client;
            try
            {
                client = await listener.AcceptTcpClientAsync(_stopping.Token).ConfigureAwait(false);
            }
            catch (Exception) when (_stopping.IsCancellationRequested)
            {
                break;
            }
            catch (SocketException e)
            {
                // A client that resets before accept completes must not end the loop.
                _logger.LogDebug("Accept failed: {Message}", e.Message);
                continue;
            }

            if (!TryTrack(client))
            {
                _logger.LogWarning("Refused a connection from {Remote}: {Max} connections are open already, or the server is stopping.", client.Client.RemoteEndPoint, _options.MaxConnections);
                client.Close();
                continue;
            }

            Interlocked.Increment(ref _servedConnections);
        }
    }

    private bool TryTrack(TcpClient client)
    {
        lock (_connectionsLock)
        {
            if (_connections.Count >= _options.MaxConnections || _stopping.IsCancellationRequested)
            {
                return false;
            }

            var connection = new Connection(client);
            _connections.Add(client, connection);
            // Started under the lock, so StopAsync either refuses the connection or sees its loop.
            connection.Loop = Task.Run(() => ServeAsync(connection));
            return true;
        }
    }

    private async Task ServeAsync(Connection connection)
    {
        var client = connection.Client;
        var remote = connection.Remote;
        var configuration = new TConfiguration { MaxMessageSize = _options.MaxMessageSize, RecursionLimit = 64 };
        try
        {
            client.NoDelay = true;
            using var socket = new TSocketTransport(client, configuration);
            using var transport = new FixedBufferTransport(socket, _options.BufferSize);
            var input = new CallRecordingProtocol(new TCompactProtocol(transport));
            var output = new TCompactProtocol(transport);
            var token = connection.Token;
            while (!_stopping.IsCancellationRequested)
            {
                transport.ResetMessageSizeAndConsumedBytes();
                if (!await transport.PeekAsync(token).ConfigureAwait(false))
                {
                    break;
                }

                input.ForgetMessage();
                connection.BeginCall();
                try
                {
                    if (!await _processor.ProcessAsync(input, output, token).ConfigureAwait(false))
                    {
                        break;
                    }
                }
                catch (MmiCallRefusedException refusal)
                {
                    await ReplyAsync(output, input.LastMessage!.Value, TApplicationException.ExceptionType.InternalError, refusal.Message, token).ConfigureAwait(false);
                }
                catch (TProtocolException invalid) when (input.LastMessage is { } call)
                {
                    // A well-framed call whose arguments break the IDL (e.g. a required field missing): tell the caller what was
                    // wrong. The rest of the message is unread, so the stream cannot be trusted any more and the connection closes.
                    await ReplyAsync(output, call, TApplicationException.ExceptionType.ProtocolError,
                        $"The arguments of {call.Name} are not valid: {Explain(invalid)}", token).ConfigureAwait(false);
                    throw;
                }
                finally
                {
                    connection.EndCall();
                }
            }
        }
        catch (Exception) when (_stopping.IsCancellationRequested || connection.Token.IsCancellationRequested)
        {
        }
        catch (TTransportException hangUp) when (hangUp.Type == TTransportException.ExceptionType.EndOfFile)
        {
            // The client hung up between calls: the normal end of a connection.
            _logger.LogDebug("The connection from {Remote} was closed by the client.", remote);
        }
        catch (Exception e) when (e is TTransportException or TProtocolException or IOException or SocketException or ObjectDisposedException)
        {
            _logger.LogInformation("Closed the connection from {Remote}: {Message}", remote, DescribeFailure(e));
        }
        catch (Exception e)
        {
            _logger.LogError(e, "Closed the connection from {Remote} after an unexpected failure.", remote);
        }
        finally
        {
            lock (_connectionsLock)
            {
                _connections.Remove(client);
            }

            client.Dispose();
            connection.Dispose();
        }
    }

    private static string Explain(TProtocolException invalid)
    {
        var what = invalid.GetExceptionType() switch
        {
            TProtocolException.INVALID_DATA => "a required field is missing or a value is invalid",
            TProtocolException.NEGATIVE_SIZE => "a length or count is negative",
            TProtocolException.SIZE_LIMIT => "a length or count exceeds the message size limit",
            TProtocolException.DEPTH_LIMIT => "structs are nested too deeply",
            _ => "the data does not follow the IDL",
        };
        return string.IsNullOrEmpty(invalid.Message) || string.Equals(invalid.Message, invalid.GetType().FullName, StringComparison.Ordinal) ? what + "." : $"{what} ({invalid.Message}).";
    }

    private static string DescribeFailure(Exception e) => e switch
    {
        TProtocolException p => $"it sent bytes that are not a valid Thrift compact message: {Explain(p)}",
        _ => e.Message,
    };

    private static async Task ReplyAsync(TProtocol output, TMessage call, TApplicationException.ExceptionType type, string message, CancellationToken token)
    {
        var error = new TApplicationException(type, message);
        await output.WriteMessageBeginAsync(new TMessage(call.Name, TMessageType.Exception, call.SeqID), token).ConfigureAwait(false);
        await error.WriteAsync(output, token).ConfigureAwait(false);
        await output.WriteMessageEndAsync(token).ConfigureAwait(false);
        await output.Transport.FlushAsync(token).ConfigureAwait(false);
    }

    /// <summary>One client connection: its loop, whether a call is running, and the token its calls get.</summary>
    private sealed class Connection : IDisposable
    {
        private readonly CancellationTokenSource _cancel;
        private long _callStarted;

        public Connection(TcpClient client)
        {
            Client = client;
            Remote = client.Client.RemoteEndPoint?.ToString() ?? "?";
            // Not linked to the server's stopping token: on shutdown running calls get the grace period before they are cancelled.
            _cancel = new CancellationTokenSource();
        }

        public TcpClient Client { get; }

        public string Remote { get; }

        public Task Loop { get; set; } = Task.CompletedTask;

        public CancellationToken Token => _cancel.Token;

        public bool InCall => Interlocked.Read(ref _callStarted) != 0;

        public void BeginCall() => Interlocked.Exchange(ref _callStarted, System.Diagnostics.Stopwatch.GetTimestamp());

        public void EndCall() => Interlocked.Exchange(ref _callStarted, 0);

        public bool InCallLongerThan(TimeSpan time)
        {
            var started = Interlocked.Read(ref _callStarted);
            return started != 0 && System.Diagnostics.Stopwatch.GetElapsedTime(started) > time;
        }

        /// <summary>
        /// Whether the client closed its side: the socket reads as ready with nothing to read. A pipelining client's next
        /// request is data, not a hang-up.
        /// </summary>
        public bool ClientHungUp()
        {
            try
            {
                var socket = Client.Client;
                return socket.Poll(0, SelectMode.SelectRead) && socket.Available == 0;
            }
            catch (Exception e) when (e is ObjectDisposedException or SocketException)
            {
                return true;
            }
        }

        public void Cancel()
        {
            try
            {
                _cancel.Cancel();
            }
            catch (ObjectDisposedException)
            {
                // The loop has ended meanwhile.
            }
        }

        public void Close() => Client.Close();

        public void Dispose() => _cancel.Dispose();
    }

    /// <summary>Remembers the name and sequence id of the call being read, so a refusal can be answered to it.</summary>
    private sealed class CallRecordingProtocol(TProtocol protocol) : TProtocolDecorator(protocol)
    {
        /// <summary>The call whose header was read in this round; null until then.</summary>
        public TMessage? LastMessage { get; private set; }

        public void ForgetMessage() => LastMessage = null;

        public override async ValueTask<TMessage> ReadMessageBeginAsync(CancellationToken cancellationToken)
        {
            var message = await base.ReadMessageBeginAsync(cancellationToken).ConfigureAwait(false);
            LastMessage = message;
            return message;
        }
    }
}
