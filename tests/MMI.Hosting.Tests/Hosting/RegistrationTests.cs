using MMI.Hosting.Tests.Support;

namespace MMI.Hosting.Tests.Hosting;

public sealed class RegistrationTests
{
    [Fact]
    public async Task Two_adapters_register_with_their_own_ids_and_unregister_on_stop()
    {
        await using var register = FakeRegister.Start();
        await using var first = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted), o => o with { RegisterAddress = register.Address });
        await using var second = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted), o => o with { RegisterAddress = register.Address });

        Assert.True(await register.WaitForAsync(r => r.Adapters.Count == 2));
        Assert.NotEqual(first.Host.Description.ID, second.Host.Description.ID);
        Assert.Equal(first.Host.Address.Port, register.Adapters[first.Host.Description.ID].Addresses[0].Port);

        await first.Host.StopAsync();
        Assert.Equal([second.Host.Description.ID], register.Adapters.Keys);
        Assert.Contains(first.Host.Description.ID, register.Unregistered);
    }

    [Fact]
    public async Task The_adapter_waits_for_a_late_register_and_registers_again_after_a_restart()
    {
        var port = FreePort();
        await using var adapter = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted),
            o => o with { RegisterAddress = new MMIStandard.MIPAddress("127.0.0.1", port), RegisterCheckInterval = TimeSpan.FromMilliseconds(200) });
        await Task.Delay(600);
        Assert.False(adapter.Host.IsRegistered);

        var register = FakeRegister.Start(port);
        Assert.True(await register.WaitForAsync(r => r.Adapters.ContainsKey(adapter.Host.Description.ID)), "never registered with the late register");
        await register.DisposeAsync();

        await using var restarted = FakeRegister.Start(port);
        Assert.True(await restarted.WaitForAsync(r => r.Adapters.ContainsKey(adapter.Host.Description.ID)), "did not register again after the restart");
        // The register records the call before the adapter has its answer and counts it, so wait for the count too.
        var deadline = DateTime.UtcNow.AddSeconds(10);
        while (adapter.Host.Registrations < 2 && DateTime.UtcNow < deadline)
        {
            await Task.Delay(20);
        }

        Assert.True(adapter.Host.Registrations >= 2, $"registrations: {adapter.Host.Registrations}");
    }

    [Fact]
    public async Task No_register_flag_keeps_the_adapter_unregistered()
    {
        await using var register = FakeRegister.Start();
        await using var adapter = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted),
            o => o with { RegisterAddress = register.Address, Register = false });
        await Task.Delay(500);
        Assert.Empty(register.Adapters);
    }

    [Fact]
    public async Task Two_adapters_cannot_share_a_port()
    {
        await using var first = RunningAdapter.StartWith(FixturePackages.Scripted);
        Assert.Throws<System.Net.Sockets.SocketException>(() => MMIHosting.Adapter.AdapterHost.Start(new MMIHosting.Adapter.AdapterOptions { Address = first.Host.Address }));
    }

    internal static int FreePort()
    {
        var listener = new System.Net.Sockets.TcpListener(System.Net.IPAddress.Loopback, 0);
        listener.Start();
        var port = ((System.Net.IPEndPoint)listener.LocalEndpoint).Port;
        listener.Stop();
        return port;
    }
}
