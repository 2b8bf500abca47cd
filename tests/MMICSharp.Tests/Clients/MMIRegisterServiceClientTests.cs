using MMICSharp.Clients;
using MMICSharp.Tests.TestSupport;
using MMIStandard;

namespace MMICSharp.Tests.Clients;

public class MMIRegisterServiceClientTests
{
    private sealed class Register : MMIRegisterService.Iface
    {
        public List<MAdapterDescription> Adapters { get; } = new();

        public List<MServiceDescription> Services { get; } = new();

        public List<MAdapterDescription> GetRegisteredAdapters(string sessionID) => Adapters;

        public List<MServiceDescription> GetRegisteredServices(string sessionID) => Services;

        public Dictionary<MMUDescription, List<MIPAddress>> GetAvailableMMUs(string sessionID) => new();

        public MBoolResponse RegisterAdapter(MAdapterDescription adapterDescription)
        {
            Adapters.Add(adapterDescription);
            return new MBoolResponse(true);
        }

        public MBoolResponse UnregisterAdapter(MAdapterDescription adapterDescription) =>
            new(Adapters.RemoveAll(a => string.Equals(a.ID, adapterDescription.ID, StringComparison.Ordinal)) > 0);

        public MBoolResponse RegisterService(MServiceDescription serviceDescription)
        {
            Services.Add(serviceDescription);
            return new MBoolResponse(true);
        }

        public MBoolResponse UnregisterService(MServiceDescription serviceDescription) =>
            new(Services.RemoveAll(s => string.Equals(s.ID, serviceDescription.ID, StringComparison.Ordinal)) > 0);

        public string CreateSessionID(Dictionary<string, string> properties) => "session-" + properties["scene"];
    }

    [Fact]
    public async Task Every_kind_of_register_call_reaches_the_register()
    {
        var register = new Register();
        await using var server = LoopbackThriftServer.Start(new MMIRegisterService.AsyncProcessor(new MMIRegisterService.AsyncFromSync(register)));
        await using var client = new MMIRegisterServiceClient(server.Address);
        var adapter = new MAdapterDescription("adapter", "a-1", "C#", new List<MIPAddress> { new("127.0.0.1", 8900) });
        var service = new MServiceDescription("ikService", "ik-1", "C#", new List<MIPAddress> { new("127.0.0.1", 8901) });

        Assert.True((await client.RegisterAdapter(adapter)).Successful);
        Assert.True((await client.RegisterService(service)).Successful);
        var adapters = await client.GetRegisteredAdapters("s");
        var services = await client.GetRegisteredServices("s");
        var mmus = await client.GetAvailableMMUs("s");
        var session = await client.CreateSessionID(new Dictionary<string, string>(StringComparer.Ordinal) { ["scene"] = "1" });
        Assert.True((await client.UnregisterAdapter(adapter)).Successful);
        Assert.True((await client.UnregisterService(service)).Successful);

        Assert.Equal(8900, Assert.Single(adapters).Addresses[0].Port);
        Assert.Equal("ik-1", Assert.Single(services).ID);
        Assert.Empty(mmus);
        Assert.Equal("session-1", session);
        Assert.Empty(register.Adapters);
        Assert.Empty(register.Services);
        Assert.Equal(1, server.Accepted);
    }

    [Fact]
    public async Task The_synchronous_bridge_serves_MOSIM_style_code()
    {
        var register = new Register();
        register.Services.Add(new MServiceDescription("ikService", "ik-1", "C#", new List<MIPAddress>()));
        await using var server = LoopbackThriftServer.Start(new MMIRegisterService.AsyncProcessor(new MMIRegisterService.AsyncFromSync(register)));
        using var client = new MMIRegisterServiceClient(server.Address);

        MMIRegisterService.Iface sync = new MMIRegisterService.SyncFromAsync(client);

        Assert.Equal("ikService", Assert.Single(sync.GetRegisteredServices("s")).Name);
    }

    [Fact]
    public async Task An_unreachable_register_names_the_register_service()
    {
        await using var client = new MMIRegisterServiceClient(new MIPAddress("127.0.0.1", 1));

        var error = await Assert.ThrowsAsync<MmiConnectionException>(() => client.RegisterAdapter(new MAdapterDescription()));

        Assert.StartsWith("MMIRegisterService.RegisterAdapter: cannot connect to 127.0.0.1:1", error.Message, StringComparison.Ordinal);
    }
}
