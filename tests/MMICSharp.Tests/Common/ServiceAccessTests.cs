using MMICSharp.Clients;
using MMICSharp.Common;
using MMICSharp.Tests.TestSupport;
using MMIStandard;

namespace MMICSharp.Tests.Common;

public class ServiceAccessTests
{
    private sealed class FakeRegister : MMIRegisterService.Iface
    {
        public List<MServiceDescription> Services { get; } = new();

        public List<MAdapterDescription> GetRegisteredAdapters(string sessionID) => new();

        public List<MServiceDescription> GetRegisteredServices(string sessionID) => Services;

        public Dictionary<MMUDescription, List<MIPAddress>> GetAvailableMMUs(string sessionID) => new();

        public MBoolResponse RegisterAdapter(MAdapterDescription adapterDescription) => new(true);

        public MBoolResponse UnregisterAdapter(MAdapterDescription adapterDescription) => new(true);

        public MBoolResponse RegisterService(MServiceDescription serviceDescription) => new(true);

        public MBoolResponse UnregisterService(MServiceDescription serviceDescription) => new(true);

        public string CreateSessionID(Dictionary<string, string> properties) => Guid.NewGuid().ToString();
    }

    private sealed class MirrorIK : MInverseKinematicsService.Iface
    {
        public MAvatarPostureValues ComputeIK(MAvatarPostureValues postureValues, List<MIKProperty> properties) => postureValues;

        public MIKServiceResult CalculateIKPosture(MAvatarPostureValues postureValues, List<MConstraint> constraints, Dictionary<string, string> properties)
        {
            var moved = postureValues.PostureData.Select(v => v + constraints.Count).ToList();
            return new MIKServiceResult(new MAvatarPostureValues(postureValues.AvatarID, moved), true, new List<double> { 0 });
        }

        public Dictionary<string, string> GetStatus() => new(StringComparer.Ordinal) { ["Running"] = "True" };

        public MServiceDescription GetDescription() => new(ServiceNames.InverseKinematics, "ik", "C#", new List<MIPAddress>());

        public MBoolResponse Setup(MAvatarDescription avatar, Dictionary<string, string> properties) => new(true);

        public Dictionary<string, string> Consume(Dictionary<string, string> properties) => new(StringComparer.Ordinal) { ["echo"] = properties["ping"] };

        public MBoolResponse Dispose(Dictionary<string, string> properties) => new(true);

        public MBoolResponse Restart(Dictionary<string, string> properties) => new(true);
    }

    [Fact]
    public async Task Services_are_found_by_name_through_the_register_and_called_over_thrift()
    {
        var register = new FakeRegister();
        await using var registerServer = LoopbackThriftServer.Start(new MMIRegisterService.AsyncProcessor(new MMIRegisterService.AsyncFromSync(register)));
        await using var ikServer = LoopbackThriftServer.Start(new MInverseKinematicsService.AsyncProcessor(new MInverseKinematicsService.AsyncFromSync(new MirrorIK())));
        register.Services.Add(new MServiceDescription(ServiceNames.InverseKinematics, "ik-1", "C#", new List<MIPAddress> { ikServer.Address }));

        using var access = new ServiceAccess(registerServer.Address, "session");
        var posture = new MAvatarPostureValues("a", new List<double> { 1, 2 });
        var result = access.IKService.CalculateIKPosture(posture, new List<MConstraint> { new("c") }, new Dictionary<string, string>(StringComparer.Ordinal));

        Assert.True(result.Success);
        Assert.Equal(new[] { 2.0, 3.0 }, result.Posture.PostureData);
        Assert.Same(access.IKService, access.IKService);
        Assert.Equal("pong", access.Consume(ikServer.Address, new Dictionary<string, string>(StringComparer.Ordinal) { ["ping"] = "pong" })["echo"]);
    }

    [Fact]
    public async Task A_service_the_register_does_not_know_fails_with_the_names_it_does_know()
    {
        var register = new FakeRegister();
        register.Services.Add(new MServiceDescription("retargetingService", "r", "C#", new List<MIPAddress> { new("127.0.0.1", 1) }));
        await using var registerServer = LoopbackThriftServer.Start(new MMIRegisterService.AsyncProcessor(new MMIRegisterService.AsyncFromSync(register)));

        using var access = new ServiceAccess(registerServer.Address, "session");
        var error = Assert.Throws<InvalidOperationException>(() => access.PathPlanningService);
        Assert.Contains("pathPlanningService", error.Message, StringComparison.Ordinal);
        Assert.Contains("retargetingService", error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void An_unreachable_register_fails_with_its_address()
    {
        // Port 1 on loopback has no listener on a test machine: the connection is refused at once.
        using var access = new ServiceAccess(new MIPAddress("127.0.0.1", 1), "session") { ConnectTimeout = TimeSpan.FromSeconds(2) };
        var error = Assert.Throws<InvalidOperationException>(access.Initialize);
        Assert.Contains("127.0.0.1:1", error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public async Task A_service_that_restarted_is_reached_again_by_the_next_call()
    {
        var register = new FakeRegister();
        await using var registerServer = LoopbackThriftServer.Start(new MMIRegisterService.AsyncProcessor(new MMIRegisterService.AsyncFromSync(register)));
        var processor = new MInverseKinematicsService.AsyncProcessor(new MInverseKinematicsService.AsyncFromSync(new MirrorIK()));
        var ikServer = LoopbackThriftServer.Start(processor);
        var port = ikServer.Port;
        register.Services.Add(new MServiceDescription(ServiceNames.InverseKinematics, "ik-1", "C#", new List<MIPAddress> { ikServer.Address }));
        using var access = new ServiceAccess(registerServer.Address, "session");
        Assert.Equal("True", access.IKService.GetStatus()["Running"]);

        await ikServer.DisposeAsync();
        Assert.Throws<MmiConnectionException>(() => access.IKService.GetStatus());
        await using var restarted = LoopbackThriftServer.Start(processor, port);

        Assert.Equal("True", access.IKService.GetStatus()["Running"]);
        Assert.Equal(1, restarted.Accepted);
    }

    [Fact]
    public void The_connect_timeout_is_part_of_the_client_options()
    {
        using var access = new ServiceAccess(new MIPAddress("127.0.0.1", 1), "session");
        Assert.Equal(ThriftClientOptions.Default, access.ClientOptions);

        access.ClientOptions = new ThriftClientOptions { CallTimeout = TimeSpan.FromSeconds(2) };
        access.ConnectTimeout = TimeSpan.FromSeconds(1);

        Assert.Equal(new ThriftClientOptions { ConnectTimeout = TimeSpan.FromSeconds(1), CallTimeout = TimeSpan.FromSeconds(2) }, access.ClientOptions);
    }
}
