using System.Net;
using System.Net.Sockets;
using MMICSharp.Common.Communication;
using MMIStandard;
using Thrift.Protocol;
using Thrift.Transport.Client;

namespace AdapterBench;

/// <summary>One connection of the load generator; <see cref="StepAsync"/> is one measured round trip.</summary>
internal interface IBenchClient : IAsyncDisposable
{
    ValueTask StepAsync();
}

/// <summary>Sends the serialized DoStep bytes and reads the serialized reply bytes: the floor set by loopback TCP.</summary>
internal sealed class RawEchoClient : IBenchClient
{
    private readonly Socket _socket;
    private readonly NetworkStream _stream;
    private readonly byte[] _request;
    private readonly byte[] _reply;

    private RawEchoClient(Socket socket, byte[] request, int replyLength)
    {
        _socket = socket;
        _stream = new NetworkStream(socket, ownsSocket: true);
        _request = request;
        _reply = new byte[replyLength];
    }

    public static async Task<IBenchClient> ConnectAsync(int port, byte[] request, int replyLength)
    {
        var socket = new Socket(AddressFamily.InterNetwork, SocketType.Stream, ProtocolType.Tcp) { NoDelay = true };
        await socket.ConnectAsync(IPAddress.Loopback, port).ConfigureAwait(false);
        return new RawEchoClient(socket, request, replyLength);
    }

    public async ValueTask StepAsync()
    {
        await _stream.WriteAsync(_request).ConfigureAwait(false);
        await _stream.ReadExactlyAsync(_reply).ConfigureAwait(false);
    }

    public ValueTask DisposeAsync()
    {
        _stream.Dispose();
        _socket.Dispose();
        return ValueTask.CompletedTask;
    }
}

/// <summary>
/// A generated Thrift client over FixedBufferTransport (64 KiB, wire-identical to TBufferedTransport) + TCompactProtocol — what MOSIM clients speak — on a
/// socket with Nagle off. Built here rather than through <see cref="ThriftConnection.OpenAsync"/> so that Nagle is off
/// by this program's own doing for all three targets alike (the bench checks and prints what OpenAsync does), since
/// Nagle plus delayed ACKs would dominate every figure.
/// </summary>
internal sealed class ThriftDoStepClient : IBenchClient
{
    private readonly MMIAdapter.Client _client;
    private readonly MSimulationState _state;
    private readonly string _sessionId;
    private long _failedSteps;

    private ThriftDoStepClient(MMIAdapter.Client client, MSimulationState state, string sessionId)
    {
        _client = client;
        _state = state;
        _sessionId = sessionId;
    }

    public MMIAdapter.Client Client => _client;

    /// <summary>Steps answered with an <c>exception</c> event (the adapter's way of saying a DoStep did not run).</summary>
    public long FailedSteps => Interlocked.Read(ref _failedSteps);

    public static async Task<MMIAdapter.Client> OpenAsync(int port)
    {
        var tcp = new TcpClient(AddressFamily.InterNetwork) { NoDelay = true };
        await tcp.ConnectAsync(IPAddress.Loopback, port).ConfigureAwait(false);
        var socket = new TSocketTransport(tcp, ThriftConnection.CreateConfiguration());
        var buffered = new FixedBufferTransport(socket, ThriftConnection.BufferSize);
        return new MMIAdapter.Client(new TCompactProtocol(buffered));
    }

    /// <summary>A client of the bare echo: no session, the DoStep goes straight to the handler.</summary>
    public static async Task<IBenchClient> ConnectEchoAsync(int port, int index)
    {
        var client = await OpenAsync(port).ConfigureAwait(false);
        return new ThriftDoStepClient(client, Workload.State(Workload.AvatarId(index)), Workload.SessionId("echo", index));
    }

    /// <summary>A client of the adapter with its own session, set up as a co-simulator does before stepping.</summary>
    public static async Task<IBenchClient> ConnectAdapterAsync(int port, string run, int index)
    {
        var client = await OpenAsync(port).ConfigureAwait(false);
        var sessionId = Workload.SessionId(run, index);
        var avatarId = Workload.AvatarId(index);
        var state = Workload.State(avatarId);
        Require((await client.CreateSession(sessionId).ConfigureAwait(false)).Successful, "CreateSession", sessionId);
        var loaded = await client.LoadMMUs([Workload.MmuId], sessionId).ConfigureAwait(false);
        Require(loaded.ContainsKey(Workload.MmuId), "LoadMMUs", sessionId);
        var init = await client.Initialize(MMICSharp.Common.DefaultAvatar.Create(avatarId), [], Workload.MmuId, sessionId).ConfigureAwait(false);
        Require(init.Successful, "Initialize", sessionId, init.LogData);
        // Steps = int.MaxValue so the MMU never reaches its end event during a run.
        var instruction = new MInstruction($"bench-{run}-{index}", "bench", "Test/Scripted") { Properties = new(StringComparer.Ordinal) { ["Steps"] = int.MaxValue.ToString(System.Globalization.CultureInfo.InvariantCulture) } };
        var assign = await client.AssignInstruction(instruction, state, Workload.MmuId, sessionId).ConfigureAwait(false);
        Require(assign.Successful, "AssignInstruction", sessionId, assign.LogData);
        return new ThriftDoStepClient(client, state, sessionId);
    }

    public async ValueTask StepAsync()
    {
        var result = await _client.DoStep(Workload.TimeStep, _state, Workload.MmuId, _sessionId).ConfigureAwait(false);
        if (result.Posture?.PostureData is not { Count: > 0 } || HasException(result))
        {
            Interlocked.Increment(ref _failedSteps);
        }
    }

    public async Task CloseSessionAsync() => await _client.CloseSession(_sessionId).ConfigureAwait(false);

    public ValueTask DisposeAsync()
    {
        _client.Dispose();
        return ValueTask.CompletedTask;
    }

    private static bool HasException(MSimulationResult result)
    {
        if (result.Events == null)
        {
            return false;
        }

        foreach (var e in result.Events)
        {
            if (string.Equals(e.Type, mmiConstants.MSimulationEvent_Exception, StringComparison.Ordinal))
            {
                return true;
            }
        }

        return false;
    }

    private static void Require(bool ok, string call, string sessionId, List<string>? log = null)
    {
        if (!ok)
        {
            throw new InvalidOperationException($"{call} failed for {sessionId}: {string.Join(" ", log ?? [])}");
        }
    }
}
