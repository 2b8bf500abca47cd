using Microsoft.Extensions.Logging;
using MMI.Launcher.Tests.Register.Support;
using MMI.Tests;
using MMILauncher.Register;

namespace MMI.Launcher.Tests.Register;

/// <summary>Liveness: GetStatus every 100 ms on one connection per entry, removal after 2 failures in a row.</summary>
public class LivenessTests
{
    private static readonly TimeSpan Deadline = TimeSpan.FromSeconds(5);

    [Fact]
    public async Task An_adapter_that_registers_and_dies_is_removed_and_the_removal_is_logged_while_a_live_one_stays()
    {
        await using var dying = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"));
        await using var live = Peers.Adapter(Peers.Mmu("walk", "Walk"));
        await using var register = TestRegister.Start(TestRegister.FastLiveness);
        var removed = new TaskCompletionSource<RegisterChange>(TaskCreationOptions.RunContinuationsAsynchronously);
        register.Server.Changed += (_, change) =>
        {
            if (change.Kind == RegisterChangeKind.Removed)
            {
                removed.TrySetResult(change);
            }
        };
        await register.Client.RegisterAdapter(Peers.AdapterDescription("dying", dying.Address));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("live", live.Address));
        await Eventually.HoldsAsync(() => dying.Handler.StatusCalls > 0 && live.Handler.StatusCalls > 0, Deadline, "both adapters are checked");

        await dying.StopAsync();

        var change = await removed.Task.WaitAsync(Deadline);
        Assert.Equal("dying", change.Entry.Id);
        Assert.Equal(RegisterRemovalReason.Unreachable, change.Reason);
        Assert.Contains("2 consecutive liveness checks", change.Detail);
        Assert.Contains(register.Log.Lines, l => l.Level == LogLevel.Warning && l.Message.StartsWith($"Removed adapter dying (Fake adapter) at 127.0.0.1:{dying.Address.Port}", StringComparison.Ordinal));
        Assert.Equal("live", Assert.Single(await register.Client.GetRegisteredAdapters(string.Empty)).ID);
        Assert.Equal("walk", Assert.Single(await register.Client.GetAvailableMMUs(string.Empty)).Key.ID);

        // The live one keeps passing its checks, well beyond the two failures it would take to drop it.
        var checks = live.Handler.StatusCalls;
        await Eventually.HoldsAsync(() => live.Handler.StatusCalls >= checks + 5, Deadline, "the live adapter is still checked");
        Assert.Equal("live", Assert.Single(await register.Client.GetRegisteredAdapters(string.Empty)).ID);
    }

    [Fact]
    public async Task An_adapter_registered_by_a_process_the_launcher_did_not_start_is_listed_checked_and_offers_its_MMUs()
    {
        await using var outside = Peers.Adapter(Peers.Mmu("py", "PythonMMU"));
        await using var register = TestRegister.Start(TestRegister.FastLiveness);

        // Exactly what a stand-alone adapter (e.g. MOSIM's Python adapter) does: its own client, its own description.
        await using (var own = new MMICSharp.Clients.MMIRegisterServiceClient(register.Server.Address))
        {
            Assert.True((await own.RegisterAdapter(new MMIStandard.MAdapterDescription("Python adapter", "py-adapter", "Python", [outside.Address]))).Successful);
        }

        await Eventually.HoldsAsync(() => outside.Handler.StatusCalls >= 3, Deadline, "the outside adapter is checked like any other");
        Assert.Equal("Python adapter", Assert.Single(await register.Client.GetRegisteredAdapters(string.Empty)).Name);
        Assert.Equal(outside.Address.Port, Assert.Single(Assert.Single(await register.Client.GetAvailableMMUs(string.Empty)).Value).Port);
        Assert.Equal(0, register.Server.Snapshot().Adapters.Single().ConsecutiveFailures);
    }

    [Fact]
    public async Task A_service_that_dies_is_removed_and_a_live_service_stays()
    {
        await using var dying = Peers.Service();
        await using var live = Peers.Service();
        await using var register = TestRegister.Start(TestRegister.FastLiveness);
        await register.Client.RegisterService(Peers.ServiceDescription("ik", dying.Address));
        await register.Client.RegisterService(Peers.ServiceDescription("ik", live.Address));
        await Eventually.HoldsAsync(() => dying.Handler.StatusCalls > 0, Deadline, "the service is checked");

        await dying.StopAsync();

        await Eventually.HoldsAsync(async () => (await register.Client.GetRegisteredServices(string.Empty)).Count == 1, Deadline, "the dead service is removed");
        Assert.Equal(live.Address.Port, Assert.Single(await register.Client.GetRegisteredServices(string.Empty)).Addresses[0].Port);
        Assert.Contains(register.Log.Lines, l => l.Level == LogLevel.Warning && l.Message.StartsWith("Removed service ik", StringComparison.Ordinal));
    }

    [Fact]
    public async Task Checks_reuse_one_connection_per_entry()
    {
        await using var adapter = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"));
        await using var service = Peers.Service();
        await using var register = TestRegister.Start(TestRegister.FastLiveness);
        await register.Client.RegisterAdapter(Peers.AdapterDescription("a", adapter.Address));
        await register.Client.RegisterService(Peers.ServiceDescription("s", service.Address));

        await Eventually.HoldsAsync(() => adapter.Handler.StatusCalls >= 5 && service.Handler.StatusCalls >= 5, Deadline, "five checks each");
        await register.Client.GetAvailableMMUs(string.Empty); // the MMU query goes over the same connection

        Assert.Equal(1, adapter.ServedConnections);
        Assert.Equal(1, service.ServedConnections);
    }

    [Fact]
    public async Task Unregistering_closes_the_entrys_connection()
    {
        await using var adapter = Peers.Adapter();
        await using var register = TestRegister.Start(TestRegister.FastLiveness);
        await register.Client.RegisterAdapter(Peers.AdapterDescription("a", adapter.Address));
        await Eventually.HoldsAsync(() => adapter.ActiveConnections == 1, Deadline, "the register connects to check the adapter");

        await register.Client.UnregisterAdapter(Peers.AdapterDescription("a", adapter.Address));

        await Eventually.HoldsAsync(() => adapter.ActiveConnections == 0, Deadline, "the register closes its connection");
    }

    [Fact]
    public async Task The_snapshot_shows_last_seen_and_consecutive_failures()
    {
        await using var live = Peers.Adapter();
        using var dead = Peers.Dead();
        await using var register = TestRegister.Start(TestRegister.FastLiveness with { MaxConsecutiveFailures = 1000 });
        await register.Client.RegisterAdapter(Peers.AdapterDescription("live", live.Address));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("dead", dead.Address));

        await Eventually.HoldsAsync(() => register.Server.Snapshot().Adapters.Single(a => string.Equals(a.Id, "dead", StringComparison.Ordinal)).ConsecutiveFailures >= 3, Deadline,
            "the dead adapter's failures are counted");

        var snapshot = register.Server.Snapshot();
        var liveState = snapshot.Adapters.Single(a => string.Equals(a.Id, "live", StringComparison.Ordinal));
        var deadState = snapshot.Adapters.Single(a => string.Equals(a.Id, "dead", StringComparison.Ordinal));
        Assert.NotNull(liveState.LastSeen);
        Assert.Equal(0, liveState.ConsecutiveFailures);
        Assert.Null(liveState.LastError);
        Assert.Null(deadState.LastSeen);
        Assert.False(string.IsNullOrEmpty(deadState.LastError));
        Assert.Equal($"127.0.0.1:{dead.Port}", deadState.Endpoint);
    }

    [Fact]
    public async Task Registering_again_resets_the_failure_count()
    {
        using var dead = Peers.Dead();
        await using var register = TestRegister.Start(TestRegister.FastLiveness with { MaxConsecutiveFailures = 1000 });
        await register.Client.RegisterAdapter(Peers.AdapterDescription("dead", dead.Address));
        await Eventually.HoldsAsync(() => register.Server.Snapshot().Adapters.Single().ConsecutiveFailures >= 3, Deadline, "failures are counted");
        await register.Server.Liveness.StopAsync();

        await register.Client.RegisterAdapter(Peers.AdapterDescription("dead", dead.Address));

        Assert.Equal(0, register.Server.Snapshot().Adapters.Single().ConsecutiveFailures);
    }
}
