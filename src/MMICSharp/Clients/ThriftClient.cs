using System.Net.Sockets;
using MMICSharp.Common.Communication;
using MMIStandard;
using Thrift;
using Thrift.Protocol;
using Thrift.Transport;

namespace MMICSharp.Clients;

/// <summary>
/// One connection to an MMI peer for a generated Thrift client: connects on first use, bounds each call by a timeout,
/// runs one call at a time, and replaces the connection after a transport failure. Speaks what MOSIM peers speak: TCP
/// (Nagle off) + <see cref="Thrift.Transport.TBufferedTransport"/> + <see cref="TCompactProtocol"/>.
/// </summary>
/// <typeparam name="TClient">The generated client, e.g. <see cref="MMIAdapter.Client"/>.</typeparam>
/// <remarks>
/// <para>
/// Thread-safe: calls from many threads are queued and sent one after another on the one connection (a generated
/// client cannot interleave calls). For parallel calls to one peer use several clients.
/// </para>
/// <para>
/// Errors: a failure to connect, a broken connection and an elapsed timeout throw <see cref="MmiConnectionException"/>
/// (<see cref="MmiTimeoutException"/> for the timeouts) naming the peer and the method; the connection is closed and the
/// next call connects again. An error the peer reports (<see cref="TApplicationException"/>) is thrown unchanged and
/// keeps the connection. Invalid data in either direction (<see cref="TProtocolException"/>, e.g. a required field left
/// null) is thrown unchanged and closes the connection, since the stream may be left mid-message. Cancelling through
/// the caller's token throws <see cref="OperationCanceledException"/> and closes the connection for the same reason.
/// </para>
/// <para>
/// Before a call reuses the connection it checks, without blocking, whether the peer has closed it (a peer that
/// restarted) and connects again if so; such a call then succeeds. A connection that breaks while a call is under way
/// fails that call; see <see cref="ThriftClientOptions.RetryIdempotentCalls"/> for the calls that are repeated.
/// </para>
/// </remarks>
public abstract class ThriftClient<TClient> : IAsyncDisposable, IDisposable
    where TClient : TBaseClient
{
    private readonly Func<TProtocol, TClient> _create;
    private readonly string _service;
    // Never disposed: a call finishing after Dispose must still be able to release it.
    private readonly SemaphoreSlim _gate = new(1, 1);
    private readonly CancellationTokenSource _disposing = new();

    // Both fields are used only by the caller holding _gate; Dispose touches _connection only to abort its socket.
    private Connection? _connection;
    private CancellationTokenSource _deadline = new();
    private volatile bool _disposed;

    /// <summary>Prepares a client for the peer at <paramref name="address"/>; nothing is connected yet.</summary>
    /// <param name="address">Host (name or IP address) and TCP port of the peer. Copied: later changes to it have no effect.</param>
    /// <param name="create">Builds the generated client on a fresh connection's protocol, e.g. <c>p =&gt; new MMIAdapter.Client(p)</c>.</param>
    /// <param name="options">Timeouts and retry policy; <see cref="ThriftClientOptions.Default"/> when null.</param>
    /// <exception cref="ArgumentException">The address has no host or a port outside 1..65535, or a timeout is not positive.</exception>
    protected ThriftClient(MIPAddress address, Func<TProtocol, TClient> create, ThriftClientOptions? options)
    {
        ArgumentNullException.ThrowIfNull(address);
        ArgumentNullException.ThrowIfNull(create);
        if (string.IsNullOrWhiteSpace(address.Address))
        {
            throw new ArgumentException("The address has no host.", nameof(address));
        }

        if (address.Port is < 1 or > 65535)
        {
            throw new ArgumentException($"The port {address.Port} is not a TCP port (1..65535).", nameof(address));
        }

        Options = options ?? ThriftClientOptions.Default;
        Options.Validate();
        Host = address.Address;
        Port = address.Port;
        _create = create;

        // The generated client is nested in a class named after the IDL service; messages use the IDL name.
        _service = typeof(TClient).DeclaringType?.Name ?? typeof(TClient).Name;
    }

    /// <summary>Host name or IP address of the peer.</summary>
    public string Host { get; }

    /// <summary>TCP port of the peer.</summary>
    public int Port { get; }

    /// <summary>The timeouts and retry policy in force.</summary>
    public ThriftClientOptions Options { get; }

    /// <summary>
    /// Whether a connection is open, as far as this client knows: false before the first call, after a failure and after
    /// disposal. A peer that went away is noticed at the next call.
    /// </summary>
    public bool IsConnected => !_disposed && Volatile.Read(ref _connection) is { IsClosed: false };

    /// <summary>Connects now instead of at the first call, e.g. to find out early whether the peer is up.</summary>
    /// <param name="cancellationToken">Cancels the attempt.</param>
    /// <returns>Completes once connected; at once if a connection is open.</returns>
    /// <exception cref="MmiConnectionException">The peer cannot be reached (<see cref="MmiTimeoutException"/> if not within <see cref="ThriftClientOptions.ConnectTimeout"/>).</exception>
    /// <exception cref="ObjectDisposedException">The client is disposed.</exception>
    public async Task ConnectAsync(CancellationToken cancellationToken = default)
    {
        await EnterAsync(cancellationToken).ConfigureAwait(false);
        try
        {
            await GetConnectionAsync(nameof(ConnectAsync), cancellationToken).ConfigureAwait(false);
        }
        finally
        {
            Leave();
        }
    }

    /// <summary>Runs one call on the connection with the behaviour described on <see cref="ThriftClient{TClient}"/>.</summary>
    /// <typeparam name="TResult">What the IDL method returns.</typeparam>
    /// <param name="method">The IDL method name, for error messages.</param>
    /// <param name="call">Calls the generated client; must pass on the token it is given.</param>
    /// <param name="idempotent">
    /// True if the method only reads state, so it may be sent again after a broken reused connection
    /// (<see cref="ThriftClientOptions.RetryIdempotentCalls"/>).
    /// </param>
    /// <param name="cancellationToken">The caller's token.</param>
    /// <exception cref="MmiConnectionException">Connecting failed or the connection broke.</exception>
    /// <exception cref="MmiTimeoutException">Connecting or the call exceeded its timeout.</exception>
    /// <exception cref="TApplicationException">The peer reported an error.</exception>
    /// <exception cref="ObjectDisposedException">The client is or was disposed during the call.</exception>
    /// <exception cref="OperationCanceledException"><paramref name="cancellationToken"/> was cancelled.</exception>
    protected async Task<TResult> CallAsync<TResult>(string method, Func<TClient, CancellationToken, Task<TResult>> call, bool idempotent,
        CancellationToken cancellationToken)
    {
        ArgumentNullException.ThrowIfNull(call);
        cancellationToken.ThrowIfCancellationRequested();
        await EnterAsync(cancellationToken).ConfigureAwait(false);
        try
        {
            for (var attempt = 1; ; attempt++)
            {
                var connection = await GetConnectionAsync(method, cancellationToken).ConfigureAwait(false);
                var reused = connection.Answered;
                try
                {
                    return await InvokeAsync(connection, method, call, cancellationToken).ConfigureAwait(false);
                }
                catch (MmiConnectionException exception) when (exception is not MmiTimeoutException && attempt == 1 && reused && idempotent &&
                                                               Options.RetryIdempotentCalls)
                {
                    // A reused connection that breaks has most likely died before the call went out on it (the peer
                    // restarted after the check above); a call that only reads is safe to send again on a new one.
                }
            }
        }
        finally
        {
            Leave();
        }
    }

    /// <summary>As <see cref="CallAsync{TResult}"/>, for IDL methods that return <c>void</c>.</summary>
    /// <param name="method">The IDL method name, for error messages.</param>
    /// <param name="call">Calls the generated client; must pass on the token it is given.</param>
    /// <param name="idempotent">True if the method only reads state.</param>
    /// <param name="cancellationToken">The caller's token.</param>
    /// <exception cref="MmiConnectionException">Connecting failed, the connection broke, or a timeout elapsed.</exception>
    /// <exception cref="TApplicationException">The peer reported an error.</exception>
    protected Task CallAsync(string method, Func<TClient, CancellationToken, Task> call, bool idempotent, CancellationToken cancellationToken)
    {
        ArgumentNullException.ThrowIfNull(call);
        return CallAsync(method, async (client, token) =>
        {
            await call(client, token).ConfigureAwait(false);
            return true;
        }, idempotent, cancellationToken);
    }

    /// <summary>Closes the connection. A call under way fails with <see cref="ObjectDisposedException"/>, as do later calls.</summary>
    public void Dispose()
    {
        Dispose(disposing: true);
        GC.SuppressFinalize(this);
    }

    /// <summary>Closes the connection, as <see cref="Dispose()"/>; does not wait for the peer.</summary>
    /// <returns>A completed task.</returns>
    public ValueTask DisposeAsync()
    {
        Dispose();
        return ValueTask.CompletedTask;
    }

    /// <summary>Closes the connection and stops queued calls.</summary>
    /// <param name="disposing">False when called from a finalizer, which has nothing to do.</param>
    protected virtual void Dispose(bool disposing)
    {
        if (!disposing || _disposed)
        {
            return;
        }

        _disposed = true;
        _disposing.Cancel();

        // A call under way owns the Thrift objects; closing only the socket makes it fail at once, and it cleans up.
        Volatile.Read(ref _connection)?.Abort();
        if (_gate.Wait(0))
        {
            Leave();
        }
    }

    private Task EnterAsync(CancellationToken cancellationToken)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        // Wait(0) never blocks: it takes the gate when it is free, so the common uncontended call stays synchronous.
#pragma warning disable VSTHRD103
        if (_gate.Wait(0))
#pragma warning restore VSTHRD103
        {
            return Task.CompletedTask;
        }

        return EnterSlowAsync(cancellationToken);
    }

    private async Task EnterSlowAsync(CancellationToken cancellationToken)
    {
        using var wait = CancellationTokenSource.CreateLinkedTokenSource(cancellationToken, _disposing.Token);
        try
        {
            await _gate.WaitAsync(wait.Token).ConfigureAwait(false);
        }
        catch (OperationCanceledException cancelled) when (_disposed && !cancellationToken.IsCancellationRequested)
        {
            throw new ObjectDisposedException(GetType().FullName, cancelled);
        }

        if (_disposed)
        {
            Leave();
            throw new ObjectDisposedException(GetType().FullName);
        }
    }

    private void Leave()
    {
        if (_disposed)
        {
            DropConnection();
        }

        _gate.Release();
    }

    private async ValueTask<Connection> GetConnectionAsync(string method, CancellationToken cancellationToken)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        var connection = _connection;
        if (connection != null && (connection.IsClosed || connection.PeerHasClosed()))
        {
            DropConnection();
            connection = null;
        }

        if (connection == null)
        {
            connection = await OpenAsync(method, cancellationToken).ConfigureAwait(false);
            Volatile.Write(ref _connection, connection);
            if (_disposed)
            {
                // Dispose ran while connecting and could not see this connection.
                DropConnection();
                throw new ObjectDisposedException(GetType().FullName);
            }
        }

        return connection;
    }

    private async Task<Connection> OpenAsync(string method, CancellationToken cancellationToken)
    {
        using var attempt = CancellationTokenSource.CreateLinkedTokenSource(cancellationToken, _disposing.Token);
        try
        {
            var (socket, transport) = await ThriftConnection.ConnectAsync(Host, Port, Options.ConnectTimeout, attempt.Token).ConfigureAwait(false);
            try
            {
                return new Connection(socket, _create(new TCompactProtocol(transport)));
            }
            catch
            {
                transport.Dispose();
                throw;
            }
        }
        catch (OperationCanceledException) when (cancellationToken.IsCancellationRequested)
        {
            throw;
        }
        catch (OperationCanceledException cancelled) when (_disposed)
        {
            throw new ObjectDisposedException(GetType().FullName, cancelled);
        }
        catch (OperationCanceledException exception)
        {
            throw new MmiTimeoutException(
                $"{_service}.{method}: cannot connect to {Host}:{Port} within {Milliseconds(Options.ConnectTimeout)} (ConnectTimeout).",
                _service, method, Host, Port, Options.ConnectTimeout, whileConnecting: true, exception);
        }
        catch (Exception exception) when (exception is SocketException or IOException or TTransportException)
        {
            throw new MmiConnectionException(
                $"{_service}.{method}: cannot connect to {Host}:{Port}: {exception.Message}",
                _service, method, Host, Port, exception);
        }
    }

    private async Task<TResult> InvokeAsync<TResult>(Connection connection, string method, Func<TClient, CancellationToken, Task<TResult>> call,
        CancellationToken cancellationToken)
    {
        var deadline = _deadline;
        var timeout = Options.CallTimeout;
        CancellationTokenRegistration caller = default;
        CancellationTokenRegistration abort = default;
        try
        {
            if (cancellationToken.CanBeCanceled)
            {
                caller = cancellationToken.UnsafeRegister(static state => ((CancellationTokenSource)state!).Cancel(), deadline);
            }

            // Closing the socket ends the call however deep in Thrift it waits, whether or not that code honours the token.
            abort = deadline.Token.UnsafeRegister(static state => ((Connection)state!).Abort(), connection);
            if (timeout != Timeout.InfiniteTimeSpan)
            {
                deadline.CancelAfter(timeout);
            }

            var result = await Start(call, connection.Client, deadline.Token).ConfigureAwait(false);
            connection.Answered = true;
            return result;
        }
        catch (TApplicationException)
        {
            // The peer answered with a whole message: the stream is in step and the connection stays.
            connection.Answered = true;
            throw;
        }
        catch (Exception exception)
        {
            DropConnection();
            if (_disposed)
            {
                throw new ObjectDisposedException(GetType().FullName, exception);
            }

            if (cancellationToken.IsCancellationRequested)
            {
                throw new OperationCanceledException($"{_service}.{method} on {Host}:{Port} was cancelled; the connection was closed.", exception,
                    cancellationToken);
            }

            if (deadline.IsCancellationRequested)
            {
                throw new MmiTimeoutException(
                    $"{_service}.{method} on {Host}:{Port} did not answer within {Milliseconds(timeout)} (CallTimeout); the connection was closed.",
                    _service, method, Host, Port, timeout, whileConnecting: false, exception);
            }

            if (exception is TTransportException or IOException or SocketException or ObjectDisposedException or OperationCanceledException)
            {
                throw new MmiConnectionException(
                    $"{_service}.{method} on {Host}:{Port} failed, the connection broke: {exception.Message}",
                    _service, method, Host, Port, exception);
            }

            throw;
        }
        finally
        {
            // Disposing the registrations waits for a running callback, so no abort can hit a later call's connection; the
            // callbacks only cancel a token, so the wait is short and asynchronous disposal would add nothing.
#pragma warning disable VSTHRD103
            caller.Dispose();
            abort.Dispose();
#pragma warning restore VSTHRD103
            if (!deadline.TryReset())
            {
                deadline.Dispose();
                _deadline = new CancellationTokenSource();
            }
        }
    }

    // The generated client awaits without ConfigureAwait(false). Started on a thread with a single-threaded
    // SynchronizationContext (a UI or game loop) and waited for synchronously, as the SyncFromAsync bridges do, its
    // continuations would queue behind the blocked thread forever; started without the context, they run on the pool.
    private static Task<TResult> Start<TResult>(Func<TClient, CancellationToken, Task<TResult>> call, TClient client, CancellationToken token)
    {
        var context = SynchronizationContext.Current;
        if (context == null)
        {
            return call(client, token);
        }

        SynchronizationContext.SetSynchronizationContext(null);
        try
        {
            return call(client, token);
        }
        finally
        {
            SynchronizationContext.SetSynchronizationContext(context);
        }
    }

    private void DropConnection()
    {
        var connection = Interlocked.Exchange(ref _connection, null);
        connection?.Close();
    }

    private static string Milliseconds(TimeSpan timeout) => $"{timeout.TotalMilliseconds:0} ms";

    private sealed class Connection
    {
        private readonly TcpClient _socket;
        private int _closed;

        public Connection(TcpClient socket, TClient client)
        {
            _socket = socket;
            Client = client;
        }

        public TClient Client { get; }

        /// <summary>Whether a call on this connection has been answered, i.e. it is a reused, once-good connection.</summary>
        public bool Answered { get; set; }

        public bool IsClosed => Volatile.Read(ref _closed) != 0;

        /// <summary>
        /// Between calls nothing may be readable: readability means the peer closed the connection (or sent bytes nobody
        /// asked for, which leaves the stream out of step just the same).
        /// </summary>
        public bool PeerHasClosed()
        {
            try
            {
                return _socket.Client.Poll(0, SelectMode.SelectRead);
            }
            catch (Exception exception) when (exception is SocketException or ObjectDisposedException)
            {
                return true;
            }
        }

        /// <summary>Closes the socket only; safe from any thread while a call is under way.</summary>
        public void Abort()
        {
            if (Interlocked.Exchange(ref _closed, 1) == 0)
            {
                _socket.Dispose();
            }
        }

        /// <summary>Releases everything; only by the caller holding the gate.</summary>
        public void Close()
        {
            Abort();
            Client.Dispose();
        }
    }
}
