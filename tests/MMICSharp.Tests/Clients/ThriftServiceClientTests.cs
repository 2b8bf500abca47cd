using MMICSharp.Clients;
using MMICSharp.Tests.TestSupport;
using MMIStandard;
using Thrift;

namespace MMICSharp.Tests.Clients;

public class ThriftServiceClientTests
{
    private sealed class IK : MInverseKinematicsService.IAsync
    {
        public int StatusCalls;

        public Task<MAvatarPostureValues> ComputeIK(MAvatarPostureValues postureValues, List<MIKProperty> properties, CancellationToken cancellationToken = default) =>
            Task.FromResult(postureValues);

        public async Task<MIKServiceResult> CalculateIKPosture(MAvatarPostureValues postureValues, List<MConstraint> constraints,
            Dictionary<string, string> properties, CancellationToken cancellationToken = default)
        {
            if (properties.ContainsKey("hang"))
            {
                await Task.Delay(Timeout.Infinite, cancellationToken);
            }

            var moved = postureValues.PostureData.Select(v => v + constraints.Count).ToList();
            return new MIKServiceResult(new MAvatarPostureValues(postureValues.AvatarID, moved), true, new List<double>());
        }

        public Task<Dictionary<string, string>> GetStatus(CancellationToken cancellationToken = default)
        {
            if (Interlocked.Increment(ref StatusCalls) == 2)
            {
                // The generated processor closes the connection instead of answering.
                throw new Thrift.Transport.TTransportException("the test drops this connection");
            }

            return Task.FromResult(new Dictionary<string, string>(StringComparer.Ordinal) { ["Running"] = "True" });
        }

        public Task<MServiceDescription> GetDescription(CancellationToken cancellationToken = default) => throw new InvalidOperationException("no description");

        public Task<MBoolResponse> Setup(MAvatarDescription avatar, Dictionary<string, string> properties, CancellationToken cancellationToken = default) =>
            Task.FromResult(new MBoolResponse(true));

        public Task<Dictionary<string, string>> Consume(Dictionary<string, string> properties, CancellationToken cancellationToken = default) =>
            Task.FromResult(properties);

        public Task<MBoolResponse> Dispose(Dictionary<string, string> properties, CancellationToken cancellationToken = default) =>
            Task.FromResult(new MBoolResponse(true));

        public Task<MBoolResponse> Restart(Dictionary<string, string> properties, CancellationToken cancellationToken = default) =>
            Task.FromResult(new MBoolResponse(true));
    }

    private sealed class Callback : MCoSimulationEventCallback.IAsync
    {
        public List<double> Times { get; } = new();

        public Task OnEvent(MCoSimulationEvents @event, CancellationToken cancellationToken = default)
        {
            lock (Times)
            {
                Times.Add(@event.SimulationTime);
            }

            return Task.CompletedTask;
        }

        public Task OnFrameEnd(MAvatarPostureValues newPosture, CancellationToken cancellationToken = default) => throw new NotSupportedException("not used by these tests");
    }

    private static ThriftServiceClient<MInverseKinematicsService.IAsync, MInverseKinematicsService.Client> Connect(LoopbackThriftServer server,
        ThriftClientOptions? options = null, IEnumerable<string>? idempotent = null) =>
        new(server.Address, p => new MInverseKinematicsService.Client(p), options, idempotent);

    [Fact]
    public async Task Methods_of_the_service_and_of_its_base_service_are_forwarded()
    {
        var ik = new IK();
        await using var server = LoopbackThriftServer.Start(new MInverseKinematicsService.AsyncProcessor(ik));
        await using var client = Connect(server);
        var posture = new MAvatarPostureValues("a", new List<double> { 1, 2 });

        var result = await client.Service.CalculateIKPosture(posture, new List<MConstraint> { new("c") }, new Dictionary<string, string>(StringComparer.Ordinal));
        var status = await client.Service.GetStatus();
        var error = await Assert.ThrowsAsync<TApplicationException>(() => client.Service.GetDescription());

        Assert.Equal(new[] { 2.0, 3.0 }, result.Posture.PostureData);
        Assert.Equal("True", status["Running"]);
        Assert.Equal(TApplicationException.ExceptionType.InternalError, error.Type);
        Assert.Equal(1, server.Accepted);
    }

    [Fact]
    public async Task Void_methods_are_forwarded()
    {
        var callback = new Callback();
        await using var server = LoopbackThriftServer.Start(new MCoSimulationEventCallback.AsyncProcessor(callback));
        await using var client = new ThriftServiceClient<MCoSimulationEventCallback.IAsync, MCoSimulationEventCallback.Client>(
            server.Address, p => new MCoSimulationEventCallback.Client(p));

        await client.Service.OnEvent(new MCoSimulationEvents(new List<MSimulationEvent>(), 1.5, 3));

        Assert.Equal(new[] { 1.5 }, callback.Times);
        await Assert.ThrowsAsync<TApplicationException>(() => client.Service.OnFrameEnd(new MAvatarPostureValues("a", new List<double>())));
    }

    [Fact]
    public async Task The_call_timeout_applies_and_the_next_call_reconnects()
    {
        await using var server = LoopbackThriftServer.Start(new MInverseKinematicsService.AsyncProcessor(new IK()));
        await using var client = Connect(server, new ThriftClientOptions { CallTimeout = TimeSpan.FromMilliseconds(500) });
        var posture = new MAvatarPostureValues("a", new List<double> { 1 });

        var error = await Assert.ThrowsAsync<MmiTimeoutException>(() =>
            client.Service.CalculateIKPosture(posture, new List<MConstraint>(), new Dictionary<string, string>(StringComparer.Ordinal) { ["hang"] = "" }));

        // The call never answers: the options' call timeout ended it, not a broken connection.
        Assert.Equal(TimeSpan.FromMilliseconds(500), error.Timeout);
        Assert.False(error.WhileConnecting);
        Assert.Equal(("MInverseKinematicsService", "CalculateIKPosture"), (error.Service, error.Method));
        Assert.Equal(posture.PostureData, (await client.Service.ComputeIK(posture, new List<MIKProperty>())).PostureData);
        Assert.Equal(2, server.Accepted);
    }

    [Fact]
    public async Task Only_the_methods_named_idempotent_are_repeated()
    {
        var ik = new IK();
        await using var server = LoopbackThriftServer.Start(new MInverseKinematicsService.AsyncProcessor(ik));
        await using var repeating = Connect(server, idempotent: new[] { "GetStatus" });
        await using var plain = Connect(server);

        await repeating.Service.GetStatus();
        Assert.Equal("True", (await repeating.Service.GetStatus())["Running"]);
        Assert.Equal(3, ik.StatusCalls);

        ik.StatusCalls = 1;
        await plain.Service.Consume(new Dictionary<string, string>(StringComparer.Ordinal));
        await Assert.ThrowsAsync<MmiConnectionException>(() => plain.Service.GetStatus());
    }

    [Fact]
    public void Only_an_interface_can_be_the_service()
    {
        Assert.Throws<NotSupportedException>(() =>
            new ThriftServiceClient<MInverseKinematicsService.Client, MInverseKinematicsService.Client>(new MIPAddress("127.0.0.1", 9), p => new(p)));
    }
}
