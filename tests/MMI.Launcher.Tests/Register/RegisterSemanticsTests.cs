using MMI.Launcher.Tests.Register.Support;
using MMILauncher.Register;
using MMIStandard;

namespace MMI.Launcher.Tests.Register;

/// <summary>Registering and unregistering adapters and services over real Thrift (liveness off, so addresses need not be served).</summary>
public class RegisterSemanticsTests
{
    private static readonly MIPAddress First = new("127.0.0.1", 8900);
    private static readonly MIPAddress Second = new("127.0.0.1", 8901);

    [Fact]
    public async Task Two_instances_of_one_adapter_ID_at_different_addresses_are_both_listed()
    {
        await using var register = TestRegister.Start();

        Assert.True((await register.Client.RegisterAdapter(Peers.AdapterDescription("csharp", First))).Successful);
        Assert.True((await register.Client.RegisterAdapter(Peers.AdapterDescription("csharp", Second))).Successful);

        var adapters = await register.Client.GetRegisteredAdapters("ignored");
        Assert.Equal([8900, 8901], adapters.Select(a => a.Addresses[0].Port));
        Assert.All(adapters, a => Assert.Equal("csharp", a.ID));
    }

    [Fact]
    public async Task A_new_id_at_the_address_of_another_entry_replaces_it()
    {
        // An adapter restarted on its port with a fresh ID answers the old entry's liveness checks; only one process can
        // listen on a port, so the old entry must go when the new one registers.
        await using var register = TestRegister.Start();
        await register.Client.RegisterAdapter(Peers.AdapterDescription("before-restart", First));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("elsewhere", Second));
        Assert.True((await register.Client.RegisterAdapter(Peers.AdapterDescription("after-restart", First))).Successful);
        Assert.Equal(["elsewhere", "after-restart"], (await register.Client.GetRegisteredAdapters("")).Select(a => a.ID), StringComparer.Ordinal);
    }

    [Fact]
    public async Task Registering_the_same_ID_and_address_again_updates_the_entry_in_place()
    {
        await using var register = TestRegister.Start();
        var changes = new List<RegisterChange>();
        register.Server.Changed += (_, change) => { lock (changes) { changes.Add(change); } };
        await register.Client.RegisterAdapter(Peers.AdapterDescription("csharp", First, name: "old name"));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("other", Second));

        var again = await register.Client.RegisterAdapter(Peers.AdapterDescription("csharp", First, name: "new name"));

        Assert.True(again.Successful);
        Assert.Contains("Updated", Assert.Single(again.LogData));
        var adapters = await register.Client.GetRegisteredAdapters(string.Empty);
        Assert.Equal(["new name", "Fake adapter"], adapters.Select(a => a.Name), StringComparer.Ordinal); // replaced, and kept its place
        lock (changes)
        {
            Assert.Equal([RegisterChangeKind.Added, RegisterChangeKind.Added, RegisterChangeKind.Updated], changes.Select(c => c.Kind));
            Assert.Equal("new name", changes[2].Entry.Name);
        }
    }

    [Fact]
    public async Task The_same_host_in_another_case_is_the_same_address()
    {
        await using var register = TestRegister.Start();
        await register.Client.RegisterAdapter(Peers.AdapterDescription("a", new MIPAddress("MyHost", 8900)));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("a", new MIPAddress("myhost", 8900)));

        Assert.Single(await register.Client.GetRegisteredAdapters(string.Empty));
    }

    [Fact]
    public async Task Unregistering_removes_only_the_instance_at_that_address()
    {
        await using var register = TestRegister.Start();
        await register.Client.RegisterAdapter(Peers.AdapterDescription("csharp", First));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("csharp", Second));

        var response = await register.Client.UnregisterAdapter(Peers.AdapterDescription("csharp", First));

        Assert.True(response.Successful);
        Assert.Equal(8901, Assert.Single(await register.Client.GetRegisteredAdapters(string.Empty)).Addresses[0].Port);
        Assert.Contains(register.Log.Lines, l => l.Message.Contains("Unregistered adapter csharp") && l.Message.Contains("8900"));
    }

    [Fact]
    public async Task Unregistering_an_unknown_ID_or_address_fails_with_a_reason()
    {
        await using var register = TestRegister.Start();
        await register.Client.RegisterAdapter(Peers.AdapterDescription("csharp", First));

        var unknownId = await register.Client.UnregisterAdapter(Peers.AdapterDescription("python", First));
        var unknownAddress = await register.Client.UnregisterAdapter(Peers.AdapterDescription("csharp", Second));

        Assert.False(unknownId.Successful);
        Assert.Contains("no adapter with this ID is registered", Assert.Single(unknownId.LogData));
        Assert.False(unknownAddress.Successful);
        Assert.Contains("registered only at 127.0.0.1:8900", Assert.Single(unknownAddress.LogData));
        Assert.Single(await register.Client.GetRegisteredAdapters(string.Empty));
    }

    [Fact]
    public async Task Descriptions_without_ID_or_address_are_refused_with_a_reason()
    {
        await using var register = TestRegister.Start();

        var noId = await register.Client.RegisterAdapter(new MAdapterDescription("nameless", "", "C#", [First]));
        var noAddress = await register.Client.RegisterAdapter(new MAdapterDescription("a", "a", "C#", []));
        var badPort = await register.Client.RegisterService(new MServiceDescription("s", "s", "C#", [new MIPAddress("127.0.0.1", 0)]));
        var noHost = await register.Client.RegisterService(new MServiceDescription("s", "s", "C#", [new MIPAddress(" ", 8900)]));
        var unregisterNoAddress = await register.Client.UnregisterService(new MServiceDescription("s", "s", "C#", []));

        Assert.False(noId.Successful);
        Assert.Contains("no ID", Assert.Single(noId.LogData));
        Assert.False(noAddress.Successful);
        Assert.Contains("no address", Assert.Single(noAddress.LogData));
        Assert.False(badPort.Successful);
        Assert.Contains("not a host with a port", Assert.Single(badPort.LogData));
        Assert.False(noHost.Successful);
        Assert.False(unregisterNoAddress.Successful);
        Assert.Contains("Cannot unregister the service s", Assert.Single(unregisterNoAddress.LogData));
        Assert.Empty(await register.Client.GetRegisteredAdapters(string.Empty));
        Assert.Empty(await register.Client.GetRegisteredServices(string.Empty));
    }

    [Fact]
    public async Task A_missing_description_is_refused_not_an_internal_error()
    {
        await using var register = TestRegister.Start();
        MMIRegisterService.IAsync service = register.Server.Register;

        var adapter = await service.RegisterAdapter(null!);
        var unregister = await service.UnregisterService(null!);

        Assert.False(adapter.Successful);
        Assert.Contains("missing", Assert.Single(adapter.LogData));
        Assert.False(unregister.Successful);
    }

    [Fact]
    public async Task Services_are_keyed_by_ID_and_address_like_adapters()
    {
        await using var register = TestRegister.Start();
        await register.Client.RegisterService(Peers.ServiceDescription("ik", First));
        await register.Client.RegisterService(Peers.ServiceDescription("ik", Second));
        var update = await register.Client.RegisterService(Peers.ServiceDescription("ik", Second, name: "ikService v2"));

        var both = await register.Client.GetRegisteredServices(string.Empty);
        var unregistered = await register.Client.UnregisterService(Peers.ServiceDescription("ik", First));
        var unknown = await register.Client.UnregisterService(Peers.ServiceDescription("ik", First));
        var left = await register.Client.GetRegisteredServices(string.Empty);

        Assert.True(update.Successful);
        Assert.Equal([("ikService", 8900), ("ikService v2", 8901)], both.Select(s => (s.Name, s.Addresses[0].Port)));
        Assert.True(unregistered.Successful);
        Assert.False(unknown.Successful);
        Assert.Contains("registered only at 127.0.0.1:8901", Assert.Single(unknown.LogData));
        Assert.Equal(8901, Assert.Single(left).Addresses[0].Port);
        Assert.Empty(await register.Client.GetRegisteredAdapters(string.Empty)); // services and adapters are separate lists
    }

    [Fact]
    public async Task Registrations_from_many_connections_at_once_are_all_kept()
    {
        await using var register = TestRegister.Start();

        var responses = await Task.WhenAll(Enumerable.Range(0, 20).Select(async i =>
        {
            await using var client = new MMICSharp.Clients.MMIRegisterServiceClient(register.Server.Address);
            var adapter = await client.RegisterAdapter(Peers.AdapterDescription("csharp", new MIPAddress("127.0.0.1", 9100 + i)));
            var service = await client.RegisterService(Peers.ServiceDescription("ik", new MIPAddress("127.0.0.1", 9200 + i)));
            return adapter.Successful && service.Successful;
        }));

        Assert.All(responses, Assert.True);
        Assert.Equal(20, (await register.Client.GetRegisteredAdapters(string.Empty)).Select(a => a.Addresses[0].Port).Distinct().Count());
        Assert.Equal(20, (await register.Client.GetRegisteredServices(string.Empty)).Count);
    }

    [Fact]
    public async Task CreateSessionID_returns_a_new_GUID_every_time()
    {
        await using var register = TestRegister.Start();

        var ids = new List<string>();
        for (var i = 0; i < 50; i++)
        {
            ids.Add(await register.Client.CreateSessionID(new Dictionary<string, string>(StringComparer.Ordinal) { ["scene"] = "same" }));
        }

        Assert.All(ids, id => Assert.True(Guid.TryParseExact(id, "D", out _), $"'{id}' is not a GUID"));
        Assert.Equal(ids.Count, ids.Distinct(StringComparer.Ordinal).Count());
    }

    [Fact]
    public async Task A_failing_event_handler_does_not_break_registering()
    {
        await using var register = TestRegister.Start();
        register.Server.Changed += (_, _) => throw new InvalidOperationException("handler bug");

        Assert.True((await register.Client.RegisterAdapter(Peers.AdapterDescription("a", First))).Successful);
        Assert.Contains(register.Log.Lines, l => l.Message.Contains("Changed event failed"));
    }

    [Fact]
    public async Task A_second_register_on_a_taken_port_fails_with_a_clear_message()
    {
        await using var register = TestRegister.Start();

        var error = Assert.Throws<InvalidOperationException>(() => RegisterServer.Start(TestRegister.NoLiveness with
        {
            Endpoint = new System.Net.IPEndPoint(System.Net.IPAddress.Loopback, register.Server.Address.Port),
        }));

        Assert.Contains("cannot listen", error.Message);
    }
}
