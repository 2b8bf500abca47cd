using System.Net;
using System.Net.NetworkInformation;
using System.Net.Sockets;
using MMI.Tests;
using MMICSharp.Clients;
using MMICSharp.Tests.TestSupport;
using MMIStandard;
using Thrift;

namespace MMICSharp.Tests.Clients;

/// <summary>The connection behaviour every client shares, exercised through <see cref="MMIAdapterClient"/> against a real server.</summary>
public class ThriftClientTests
{
    // For the tests of the timeouts themselves; the others keep generous limits so a busy machine cannot fail them.
    private static readonly ThriftClientOptions Short = new() { ConnectTimeout = TimeSpan.FromMilliseconds(300), CallTimeout = TimeSpan.FromMilliseconds(500) };
    // Long enough that a loaded CI machine (the whole suite runs test assemblies in parallel on 2 cores) answers the
    // healthy calls in time, short enough that the hanging one is cut off quickly.
    private static readonly ThriftClientOptions HangCutOff = new() { ConnectTimeout = TimeSpan.FromSeconds(10), CallTimeout = TimeSpan.FromSeconds(2) };
    private static readonly ThriftClientOptions Patient = new() { ConnectTimeout = TimeSpan.FromSeconds(10), CallTimeout = TimeSpan.FromSeconds(10) };
    // How long a test waits for something that takes milliseconds before it gives up; never a measure of speed.
    private static readonly TimeSpan Patience = TimeSpan.FromSeconds(20);

    private static LoopbackThriftServer Serve(FakeAdapter adapter, int port = 0) => LoopbackThriftServer.Start(new MMIAdapter.AsyncProcessor(adapter), port);

    private static MSimulationState State() =>
        new(new MAvatarPostureValues("avatar", new List<double> { 0 }), new MAvatarPostureValues("avatar", new List<double> { 1, 2, 3 }));

    [Fact]
    public async Task Calls_return_the_answers_of_the_server_over_one_connection()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(server.Address);
        Assert.False(client.IsConnected);

        var status = await client.GetStatus();
        var echo = await client.ExecuteFunction("f", new Dictionary<string, string>(StringComparer.Ordinal) { ["x"] = "1" }, "mmu", "scene:avatar");
        var description = await client.GetAdapterDescription();

        Assert.Equal("True", status["Running"]);
        Assert.Equal(new Dictionary<string, string>(StringComparer.Ordinal) { ["x"] = "1", ["function"] = "f", ["mmu"] = "mmu", ["session"] = "scene:avatar" }, echo);
        Assert.Equal("fake-1", description.ID);
        Assert.True(client.IsConnected);
        Assert.Equal(1, server.Accepted);
        Assert.Equal("127.0.0.1", client.Host);
        Assert.Equal(server.Port, client.Port);
    }

    [Fact]
    public async Task A_port_with_nothing_listening_fails_at_once_naming_the_address_and_the_method()
    {
        using var nobody = new ReservedPort();
        var port = nobody.Port;
        await using var client = new MMIAdapterClient(new MIPAddress("127.0.0.1", port));

        var error = await Assert.ThrowsAsync<MmiConnectionException>(() => client.GetStatus());

        // Refused, not timed out: the system answered the connect with a refusal, so the 5 s connect timeout never ran out.
        Assert.IsNotType<MmiTimeoutException>(error);
        Assert.Equal(SocketError.ConnectionRefused, Assert.IsType<SocketException>(error.InnerException).SocketErrorCode);
        Assert.Contains($"127.0.0.1:{port}", error.Message, StringComparison.Ordinal);
        Assert.Contains("MMIAdapter.GetStatus", error.Message, StringComparison.Ordinal);
        Assert.Equal(("MMIAdapter", "GetStatus", "127.0.0.1", port), (error.Service, error.Method, error.Host, error.Port));
        Assert.False(client.IsConnected);
    }

    [Fact]
    public async Task A_connect_nobody_answers_times_out_after_the_connect_timeout()
    {
        using var listener = new UnansweredListener();
        await using var client = new MMIAdapterClient(new MIPAddress("127.0.0.1", listener.Port), Short);

        var error = await Assert.ThrowsAsync<MmiTimeoutException>(() => client.ConnectAsync());

        // Ended by the client's own deadline cancelling the attempt, not by a refusal or a reset from the system.
        Assert.True(error.WhileConnecting);
        Assert.Equal(Short.ConnectTimeout, error.Timeout);
        Assert.IsAssignableFrom<OperationCanceledException>(error.InnerException);
        Assert.Contains("ConnectTimeout", error.Message, StringComparison.Ordinal);
        Assert.Contains($"127.0.0.1:{listener.Port}", error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public async Task A_call_that_hangs_times_out_and_the_next_call_reconnects()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(server.Address, HangCutOff);
        await client.GetStatus();

        var error = await Assert.ThrowsAsync<MmiTimeoutException>(() => client.DoStep(0.01, State(), "mmu", "scene:avatar"));

        // DoStep never answers: the client's call deadline ended the call (a refusal or a reset would not be a timeout).
        Assert.Equal(HangCutOff.CallTimeout, error.Timeout);
        Assert.False(error.WhileConnecting);
        Assert.Equal("DoStep", error.Method);
        Assert.Contains("CallTimeout", error.Message, StringComparison.Ordinal);
        Assert.False(client.IsConnected);

        // The old connection still has DoStep's reply owed; reading the next answer from it would be wrong.
        Assert.Equal("True", (await client.GetStatus())["Running"]);
        Assert.Equal(2, server.Accepted);
    }

    [Fact]
    public async Task After_the_server_restarts_the_next_call_goes_to_the_new_server()
    {
        var adapter = new FakeAdapter();
        var server = Serve(adapter);
        var port = server.Port;

        // No repeats: the call after the restart must succeed because the dead connection is noticed before it goes out.
        await using var client = new MMIAdapterClient(server.Address, Patient with { RetryIdempotentCalls = false });
        await client.GetStatus();
        await server.DisposeAsync();
        await Eventually.HoldsAsync(() => ClientEndWasClosedByTheServer(port), Patience, "the server's close reaches the client's end of the connection");

        await using var restarted = Serve(adapter, port);
        Assert.True((await client.CreateSession("scene:avatar")).Successful);
        Assert.Equal("True", (await client.GetStatus())["Running"]);
        Assert.Equal(1, restarted.Accepted);
    }

    [Fact]
    public async Task A_read_only_call_whose_reused_connection_breaks_is_sent_once_more()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(server.Address, Patient);
        await client.GetStatus();

        adapter.DropNextCalls = 1;
        Assert.Equal("True", (await client.GetStatus())["Running"]);

        Assert.Equal(3, adapter.StatusCalls);
        Assert.Equal(2, server.Accepted);
    }

    [Fact]
    public async Task A_call_that_changes_state_is_not_repeated_and_fails_clearly()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(server.Address, Patient);
        await client.GetStatus();

        adapter.DropNextCalls = 1;
        var error = await Assert.ThrowsAsync<MmiConnectionException>(() => client.CreateSession("scene:avatar"));

        Assert.Equal(1, adapter.CreateSessionCalls);
        Assert.Equal("CreateSession", error.Method);
        Assert.Contains("broke", error.Message, StringComparison.Ordinal);
        Assert.True((await client.CreateSession("scene:avatar")).Successful);
    }

    [Fact]
    public async Task Without_retries_a_read_only_call_is_not_repeated_either()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(server.Address, Patient with { RetryIdempotentCalls = false });
        await client.GetStatus();

        adapter.DropNextCalls = 1;
        await Assert.ThrowsAsync<MmiConnectionException>(() => client.GetStatus());
        Assert.Equal(2, adapter.StatusCalls);
    }

    [Fact]
    public async Task The_first_call_on_a_new_connection_is_not_repeated()
    {
        var adapter = new FakeAdapter { DropNextCalls = 1 };
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(server.Address, Patient);

        // The connection never worked: the server itself fails on this call, so a repeat would only fail again.
        await Assert.ThrowsAsync<MmiConnectionException>(() => client.GetStatus());
        Assert.Equal(1, adapter.StatusCalls);
    }

    [Fact]
    public async Task Errors_the_server_reports_pass_through_unchanged_and_keep_the_connection()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(server.Address, Patient);

        var thrown = await Assert.ThrowsAsync<TApplicationException>(() => client.CheckPrerequisites(new MInstruction("i", "n", "t"), "mmu", "s"));
        var missing = await Assert.ThrowsAsync<TApplicationException>(() => client.GetDescription("mmu", "s"));

        Assert.Equal(TApplicationException.ExceptionType.InternalError, thrown.Type);
        Assert.Equal(TApplicationException.ExceptionType.MissingResult, missing.Type);
        Assert.True(client.IsConnected);
        Assert.Equal("True", (await client.GetStatus())["Running"]);
        Assert.Equal(1, server.Accepted);
    }

    [Fact]
    public async Task Calls_from_many_tasks_are_sent_one_at_a_time_and_each_gets_its_own_answer()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(server.Address);

        var answers = await Task.WhenAll(Enumerable.Range(0, 64).Select(i => Task.Run(() =>
            client.ExecuteFunction("f", new Dictionary<string, string>(StringComparer.Ordinal) { ["i"] = i.ToString(System.Globalization.CultureInfo.InvariantCulture) }, "mmu", "s"))));

        Assert.Equal(Enumerable.Range(0, 64).Select(i => i.ToString(System.Globalization.CultureInfo.InvariantCulture)), answers.Select(a => a["i"]), StringComparer.Ordinal);
        Assert.Equal(1, adapter.MaxConcurrentExecutes);
        Assert.Equal(1, server.Accepted);
    }

    [Fact]
    public async Task Disposing_fails_the_call_under_way_and_every_later_call_and_closes_the_connection()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        var client = new MMIAdapterClient(server.Address);
        var step = client.DoStep(0.01, State(), "mmu", "scene:avatar");
        await adapter.StepArrived.Task.WaitAsync(Patience);
        var queued = client.GetStatus();

        await client.DisposeAsync();
        client.Dispose();

        // ObjectDisposedException, not the MmiTimeoutException the 30 s call timeout would end them with: disposing
        // ended the call while DoStep still hangs at the server, and the queued call was never sent.
        await Assert.ThrowsAsync<ObjectDisposedException>(() => step.WaitAsync(Patience));
        await Assert.ThrowsAsync<ObjectDisposedException>(() => queued.WaitAsync(Patience));
        await Assert.ThrowsAsync<ObjectDisposedException>(() => client.GetStatus());
        await Assert.ThrowsAsync<ObjectDisposedException>(() => client.ConnectAsync());
        Assert.False(client.IsConnected);
        Assert.Equal(0, adapter.StatusCalls);
    }

    [Fact]
    public async Task Disposing_an_idle_client_closes_its_connection_at_the_server()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        var client = new MMIAdapterClient(server.Address);
        await client.GetStatus();
        Assert.Equal(1, server.Open);

        client.Dispose();

        await Eventually.HoldsAsync(() => server.Open == 0, Patience, "the server sees the connection closed");
    }

    [Fact]
    public async Task Cancelling_a_call_throws_OperationCanceledException_and_the_next_call_works()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(server.Address);
        using var cancel = new CancellationTokenSource();

        var step = client.DoStep(0.01, State(), "mmu", "scene:avatar", cancel.Token);
        await adapter.StepArrived.Task.WaitAsync(Patience);
        await cancel.CancelAsync();

        var error = await Assert.ThrowsAnyAsync<OperationCanceledException>(() => step.WaitAsync(Patience));
        Assert.Equal(cancel.Token, error.CancellationToken);
        Assert.Equal("True", (await client.GetStatus())["Running"]);
        await Assert.ThrowsAnyAsync<OperationCanceledException>(() => client.GetStatus(cancel.Token));
    }

    [Fact]
    public async Task A_host_name_is_resolved()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(new MIPAddress("localhost", server.Port), Patient);

        Assert.Equal("True", (await client.GetStatus())["Running"]);
    }

    [Fact]
    public async Task The_synchronous_bridge_does_not_deadlock_on_a_thread_whose_context_never_runs_continuations()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        await using var client = new MMIAdapterClient(server.Address);
        var sync = new MMIAdapter.SyncFromAsync(client);
        Dictionary<string, string>? status = null;

        // Connected first: otherwise the connect, which completes asynchronously, leaves the thread's context behind anyway.
        await client.ConnectAsync();

        var thread = new Thread(() =>
        {
            SynchronizationContext.SetSynchronizationContext(new BlockedContext());
            status = sync.GetStatus();
        });
        thread.Start();

        Assert.True(thread.Join(TimeSpan.FromSeconds(10)), "the synchronous call hung");
        Assert.Equal("True", status!["Running"]);
    }

    [Fact]
    public void Timeouts_must_be_positive_or_infinite()
    {
        var address = new MIPAddress("127.0.0.1", 9);
        Assert.Throws<ArgumentOutOfRangeException>(() => new MMIAdapterClient(address, new ThriftClientOptions { CallTimeout = TimeSpan.Zero }));
        Assert.Throws<ArgumentOutOfRangeException>(() => new MMIAdapterClient(address, new ThriftClientOptions { ConnectTimeout = TimeSpan.FromSeconds(-2) }));
        Assert.Throws<ArgumentException>(() => new MMIAdapterClient(new MIPAddress("127.0.0.1", 0)));
        Assert.Throws<ArgumentException>(() => new MMIAdapterClient(new MIPAddress("", 9)));
        using var infinite = new MMIAdapterClient(address, new ThriftClientOptions { CallTimeout = Timeout.InfiniteTimeSpan });

        Assert.Equal(TimeSpan.FromSeconds(5), ThriftClientOptions.Default.ConnectTimeout);
        Assert.Equal(TimeSpan.FromSeconds(30), ThriftClientOptions.Default.CallTimeout);
        Assert.True(ThriftClientOptions.Default.RetryIdempotentCalls);
    }

    [Fact]
    public async Task Connections_are_opened_with_Nagle_off()
    {
        var adapter = new FakeAdapter();
        await using var server = Serve(adapter);
        var (socket, transport) = await MMICSharp.Common.Communication.ThriftConnection.ConnectAsync("127.0.0.1", server.Port, TimeSpan.FromSeconds(5), default);
        using (transport)
        {
            Assert.True(socket.NoDelay);
        }
    }

    /// <summary>
    /// Whether the client's end of a connection to <paramref name="serverPort"/> has received the server's FIN
    /// (CLOSE_WAIT): from then on the client's check before a call sees the connection as closed.
    /// </summary>
    private static bool ClientEndWasClosedByTheServer(int serverPort) =>
        IPGlobalProperties.GetIPGlobalProperties().GetActiveTcpConnections().Any(c => c.RemoteEndPoint.Port == serverPort && c.State == TcpState.CloseWait);

    /// <summary>A SynchronizationContext that drops what is posted to it, like a UI thread blocked in a synchronous call.</summary>
    private sealed class BlockedContext : SynchronizationContext
    {
        public override void Post(SendOrPostCallback d, object? state)
        {
        }
    }

    /// <summary>
    /// A listening socket that never accepts and whose accept queue is full, so the kernel ignores further connection
    /// requests: a connect to it neither succeeds nor is refused, like a peer behind a firewall that drops packets.
    /// </summary>
    private sealed class UnansweredListener : IDisposable
    {
        private readonly Socket _listener = new(AddressFamily.InterNetwork, SocketType.Stream, ProtocolType.Tcp);
        private readonly List<Socket> _fillers = new();

        public UnansweredListener()
        {
            _listener.Bind(new IPEndPoint(IPAddress.Loopback, 0));
            _listener.Listen(0);
            Port = ((IPEndPoint)_listener.LocalEndPoint!).Port;
            for (var i = 0; i < 16; i++)
            {
                var filler = new Socket(AddressFamily.InterNetwork, SocketType.Stream, ProtocolType.Tcp);
                _fillers.Add(filler);
                if (!filler.ConnectAsync(IPAddress.Loopback, Port).Wait(TimeSpan.FromMilliseconds(200)))
                {
                    return;
                }
            }

            throw new InvalidOperationException("The accept queue never filled; this machine answers every connect.");
        }

        public int Port { get; }

        public void Dispose()
        {
            foreach (var filler in _fillers)
            {
                filler.Dispose();
            }

            _listener.Dispose();
        }
    }
}
