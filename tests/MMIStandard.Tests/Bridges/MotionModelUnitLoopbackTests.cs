using System.Net;
using System.Net.Sockets;
using Microsoft.Extensions.Logging.Abstractions;
using MMI.Tests.Wire.Vectors;
using MMIStandard;
using Thrift;
using Thrift.Processor;
using Thrift.Protocol;
using Thrift.Server;
using Thrift.Transport;
using Thrift.Transport.Client;
using Thrift.Transport.Server;

namespace MMI.Tests.Wire.Bridges;

/// <summary>
/// The sync bridges over a real socket, the way MOSIM talks to an MMU: buffered transport, compact
/// protocol, a synchronous implementation served through AsyncFromSync and called through SyncFromAsync.
/// </summary>
public sealed class MotionModelUnitLoopbackTests
{
    private static readonly TimeSpan CallTimeout = TimeSpan.FromSeconds(20);

    [Fact]
    public async Task DoStep_and_a_failing_call_cross_the_socket_through_both_bridges()
    {
        var mmu = new EchoMmu();
        await using var server = LoopbackServer.Start(mmu);
        using var transport = new TBufferedTransport(new TSocketTransport(IPAddress.Loopback, server.Port, new TConfiguration(), (int)CallTimeout.TotalMilliseconds), 8192);
        await transport.OpenAsync(CancellationToken.None);
        using var protocol = new TCompactProtocol(transport);
        using var client = new MotionModelUnit.Client(protocol);
        MotionModelUnit.Iface remote = new MotionModelUnit.SyncFromAsync(client);

        // The 258-value vector posture: -0.0, 1e-300, 5e-324 and extremes must come back bit for bit.
        var posture = PostureVector();
        Assert.Equal(258, posture.PostureData!.Count);
        var state = new MSimulationState(posture, posture) { Events = [new MSimulationEvent("step", mmiConstants.MSimulationEvent_Start, "instr-1")] };

        var result = await CallAsync(() => remote.DoStep(1.0 / 30.0, state));
        Assert.Equal(BitConverter.DoubleToInt64Bits(1.0 / 30.0), BitConverter.DoubleToInt64Bits(mmu.LastTime));
        Assert.Equal(posture.AvatarID, result.Posture!.AvatarID);
        Assert.Equal(posture.PostureData.Select(BitConverter.DoubleToInt64Bits), result.Posture.PostureData!.Select(BitConverter.DoubleToInt64Bits));
        Assert.Equal(state.Events, result.Events);
        Assert.Equal(["stepped 258 values"], result.LogData!);

        // The processor turns any handler exception into InternalError; the message text is not passed on.
        var failure = await Assert.ThrowsAsync<TApplicationException>(() => CallAsync(() => remote.Abort("instr-1")));
        Assert.Equal(TApplicationException.ExceptionType.InternalError, failure.Type);
        Assert.DoesNotContain(EchoMmu.AbortMessage, failure.Message, StringComparison.Ordinal);
        Assert.Equal("instr-1", mmu.LastAbortedInstruction);

        // The failure must not poison the connection: the next calls on the same client still work.
        var again = await CallAsync(() => remote.DoStep(2.0 / 30.0, state));
        Assert.Equal(result, again);
        var prerequisites = await CallAsync(() => remote.CheckPrerequisites(new MInstruction("instr-2", "Idle", "Pose/Idle")));
        Assert.True(prerequisites.Successful);
        Assert.Equal(3, mmu.Calls);
    }

    /// <summary>Runs a blocking bridge call off the test thread so a broken server fails the test instead of hanging it.</summary>
    private static Task<T> CallAsync<T>(Func<T> call) => Task.Run(call).WaitAsync(CallTimeout);

    private static MAvatarPostureValues PostureVector()
    {
        using var vector = WireVector.Load("MAvatarPostureValues_258");
        return (MAvatarPostureValues)JsonThrift.Build(vector.Root.GetProperty("value"), typeof(MAvatarPostureValues))!;
    }

    /// <summary>A TSimpleAsyncServer on 127.0.0.1 with an OS-chosen port, stopped on dispose.</summary>
    private sealed class LoopbackServer : IAsyncDisposable
    {
        private readonly CancellationTokenSource _stop = new();
        private readonly TServer _server;
        private readonly Task _serving;

        private LoopbackServer(MotionModelUnit.Iface implementation)
        {
            // Start the listener ourselves to learn the free port; TServerSocketTransport.Listen() then finds it active.
            var listener = new TcpListener(IPAddress.Loopback, 0);
            listener.Start();
            Port = ((IPEndPoint)listener.LocalEndpoint).Port;

            // A null logger keeps the processor from printing the deliberate Abort failure to stderr.
            var processor = new MotionModelUnit.AsyncProcessor(
                new MotionModelUnit.AsyncFromSync(implementation),
                NullLogger<MotionModelUnit.AsyncProcessor>.Instance);
            _server = new TSimpleAsyncServer(
                new TSingletonProcessorFactory(processor),
                new TServerSocketTransport(listener, new TConfiguration(), (int)CallTimeout.TotalMilliseconds),
                new TBufferedTransport.Factory(),
                new TBufferedTransport.Factory(),
                new TCompactProtocol.Factory(),
                new TCompactProtocol.Factory(),
                NullLogger.Instance);
            _serving = Task.Run(() => _server.ServeAsync(_stop.Token));
        }

        public int Port { get; }

        public static LoopbackServer Start(MotionModelUnit.Iface implementation) => new(implementation);

        public async ValueTask DisposeAsync()
        {
            await _stop.CancelAsync();

            // Accept does not observe the token; closing the listener is what ends the serve loop.
            _server.Stop();
            await _serving.WaitAsync(TimeSpan.FromSeconds(10));
            _stop.Dispose();
        }
    }

    /// <summary>Echoes the current posture back; Abort fails the way a buggy MMU would.</summary>
    private sealed class EchoMmu : MotionModelUnit.Iface
    {
        public const string AbortMessage = "the MMU failed on purpose";

        private int _calls;

        public int Calls => Volatile.Read(ref _calls);

        public double LastTime { get; private set; }

        public string? LastAbortedInstruction { get; private set; }

        public MSimulationResult DoStep(double time, MSimulationState simulationState)
        {
            Interlocked.Increment(ref _calls);
            LastTime = time;
            return new MSimulationResult(simulationState.Current)
            {
                Events = simulationState.Events,
                LogData = [$"stepped {simulationState.Current?.PostureData?.Count} values"],
            };
        }

        public MBoolResponse Abort(string instructionId)
        {
            LastAbortedInstruction = instructionId;
            throw new InvalidOperationException(AbortMessage);
        }

        public MBoolResponse CheckPrerequisites(MInstruction instruction)
        {
            Interlocked.Increment(ref _calls);
            return new MBoolResponse(string.Equals(instruction.MotionType, "Pose/Idle", StringComparison.Ordinal));
        }

        public MBoolResponse Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties) => throw new NotSupportedException();

        public MBoolResponse AssignInstruction(MInstruction motionInstruction, MSimulationState simulationState) => throw new NotSupportedException();

        public List<MConstraint> GetBoundaryConstraints(MInstruction instruction) => throw new NotSupportedException();

        public MBoolResponse Dispose(Dictionary<string, string> parameters) => throw new NotSupportedException();

        public byte[] CreateCheckpoint() => throw new NotSupportedException();

        public MBoolResponse RestoreCheckpoint(byte[] data) => throw new NotSupportedException();

        public Dictionary<string, string> ExecuteFunction(string name, Dictionary<string, string> parameters) => throw new NotSupportedException();
    }
}
