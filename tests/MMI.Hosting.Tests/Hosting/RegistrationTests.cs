using MMI.Hosting.Tests.Support;
using MMI.Tests;

namespace MMI.Hosting.Tests.Hosting;

public sealed class RegistrationTests
{
    private static readonly TimeSpan Patience = TimeSpan.FromSeconds(20);

    [Fact]
    public async Task Two_adapters_register_with_their_own_ids_and_unregister_on_stop()
    {
        await using var register = FakeRegister.Start();
        await using var first = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted), o => o with { RegisterAddress = register.Address });
        await using var second = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted), o => o with { RegisterAddress = register.Address });

        await Eventually.HoldsAsync(() => register.Adapters.Count == 2, Patience, "both adapters are registered");
        Assert.NotEqual(first.Host.Description.ID, second.Host.Description.ID, StringComparer.Ordinal);
        Assert.Equal(first.Host.Address.Port, register.Adapters[first.Host.Description.ID].Addresses[0].Port);

        await first.Host.StopAsync();
        Assert.Equal([second.Host.Description.ID], register.Adapters.Keys);
        Assert.Contains(first.Host.Description.ID, register.Unregistered, StringComparer.Ordinal);
    }

    [Fact]
    public async Task The_adapter_waits_for_a_late_register_and_registers_again_after_a_restart()
    {
        // The register's port is held, not listening, until the register starts: the adapter's connects are refused.
        using var late = new ReservedPort();
        await using var adapter = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted),
            o => o with { RegisterAddress = new MMIStandard.MIPAddress("127.0.0.1", late.Port), RegisterCheckInterval = TimeSpan.FromMilliseconds(200) });
        await Eventually.HoldsAsync(() => adapter.Host.FailedRegistrationAttempts >= 2, Patience, "the adapter tried the absent register and tries again");
        Assert.False(adapter.Host.IsRegistered);

        var register = FakeRegister.Start(late.HandOver());
        await Eventually.HoldsAsync(() => register.Adapters.ContainsKey(adapter.Host.Description.ID), Patience, "the adapter registers with the late register");
        await register.DisposeAsync();

        await using var restarted = FakeRegister.Start(late.Port);
        await Eventually.HoldsAsync(() => restarted.Adapters.ContainsKey(adapter.Host.Description.ID), Patience, "the adapter registers again after the restart");
        // The register records the call before the adapter has its answer and counts it, so wait for the count too.
        await Eventually.HoldsAsync(() => adapter.Host.Registrations >= 2, Patience, () => $"the adapter counts two registrations (so far {adapter.Host.Registrations})");
    }

    [Fact]
    public async Task No_register_flag_keeps_the_adapter_unregistered()
    {
        await using var register = FakeRegister.Start();
        await using var adapter = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted),
            o => o with { RegisterAddress = register.Address, Register = false });

        // Decided at start: no registration is kept, so nothing will ever register this adapter. An adapter started
        // after it that does register shows the register at work.
        Assert.False(adapter.Host.KeepsRegistration);
        await using var registering = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted), o => o with { RegisterAddress = register.Address });
        await Eventually.HoldsAsync(() => register.Adapters.ContainsKey(registering.Host.Description.ID), Patience, "the other adapter registers");
        Assert.Equal([registering.Host.Description.ID], register.Adapters.Keys);
    }

    [Fact]
    public async Task Two_adapters_cannot_share_a_port()
    {
        await using var first = RunningAdapter.StartWith(FixturePackages.Scripted);
        Assert.Throws<System.Net.Sockets.SocketException>(() => MMIHosting.Adapter.AdapterHost.Start(new MMIHosting.Adapter.AdapterOptions { Address = first.Host.Address }));
    }
}
