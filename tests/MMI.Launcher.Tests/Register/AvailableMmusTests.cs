using MMI.Launcher.Tests.Register.Support;
using MMI.Tests;
using MMICSharp.Common.Communication;
using MMIStandard;

namespace MMI.Launcher.Tests.Register;

/// <summary>GetAvailableMMUs: merging the adapters' GetLoadableMMUs, unreachable adapters, and the cache.</summary>
public class AvailableMmusTests
{
    private static readonly TimeSpan Deadline = TimeSpan.FromSeconds(5);

    [Fact]
    public async Task An_MMU_offered_by_two_adapters_is_one_entry_with_both_addresses()
    {
        await using var one = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"), Peers.Mmu("reach", "BlendReach"));
        await using var two = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"), Peers.Mmu("walk", "Walk"));
        await using var register = TestRegister.Start();
        await register.Client.RegisterAdapter(Peers.AdapterDescription("csharp", one.Address));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("csharp", two.Address));

        var mmus = await register.Client.GetAvailableMMUs("ignored");

        var byId = mmus.ToDictionary(m => m.Key.ID, m => m.Value.Select(a => a.Port).ToList(), StringComparer.Ordinal);
        Assert.Equal(3, mmus.Count);
        Assert.Equal([one.Address.Port, two.Address.Port], byId["nod"]);
        Assert.Equal([one.Address.Port], byId["reach"]);
        Assert.Equal([two.Address.Port], byId["walk"]);
    }

    [Fact]
    public async Task MMUs_are_merged_by_ID_and_name_and_the_first_adapters_description_is_kept()
    {
        await using var one = Peers.Adapter(Peers.Mmu("nod", "NodAndShake", version: "1.0"));
        await using var two = Peers.Adapter(Peers.Mmu("nod", "NodAndShake", version: "2.0"), Peers.Mmu("nod", "Renamed"));
        await using var register = TestRegister.Start();
        await register.Client.RegisterAdapter(Peers.AdapterDescription("a", one.Address));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("b", two.Address));

        var mmus = await register.Client.GetAvailableMMUs(string.Empty);

        Assert.Equal(2, mmus.Count);
        var nod = Assert.Single(mmus, m => string.Equals(m.Key.Name, "NodAndShake", StringComparison.Ordinal));
        Assert.Equal("1.0", nod.Key.Version);
        Assert.Equal(2, nod.Value.Count);
        Assert.Equal(two.Address.Port, Assert.Single(Assert.Single(mmus, m => string.Equals(m.Key.Name, "Renamed", StringComparison.Ordinal)).Value).Port);
    }

    [Fact]
    public async Task An_unreachable_adapter_contributes_nothing_and_is_logged()
    {
        await using var live = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"));
        using var dead = Peers.Dead();
        await using var register = TestRegister.Start();
        await register.Client.RegisterAdapter(Peers.AdapterDescription("dead", dead.Address));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("live", live.Address));

        var mmus = await register.Client.GetAvailableMMUs(string.Empty);

        var only = Assert.Single(mmus);
        Assert.Equal("nod", only.Key.ID);
        Assert.Equal(live.Address.Port, Assert.Single(only.Value).Port);
        Assert.Contains(register.Log.Lines, l => l.Level == Microsoft.Extensions.Logging.LogLevel.Warning &&
                                                   l.Message.Contains($"Adapter dead at 127.0.0.1:{dead.Port} did not list its MMUs"));
    }

    [Fact]
    public async Task An_adapter_that_does_not_answer_is_cut_off_by_the_per_adapter_timeout()
    {
        await using var hanging = Peers.Adapter(Peers.Mmu("slow", "Slow"));
        hanging.Handler.HangOnMmus = true;
        await using var live = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"));
        await using var register = TestRegister.Start(TestRegister.NoLiveness with { MmuQueryTimeout = TimeSpan.FromMilliseconds(1500) });
        await register.Client.RegisterAdapter(Peers.AdapterDescription("hanging", hanging.Address));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("live", live.Address));

        var mmus = await register.Client.GetAvailableMMUs(string.Empty);

        // Answered at all, so before the test client's 10 s call timeout; and the register says which limit cut the
        // hanging adapter off: its 1.5 s per-adapter limit, not its 5 s call timeout.
        Assert.Equal("nod", Assert.Single(mmus).Key.ID);
        Assert.Contains(register.Log.Lines, l => l.Level == Microsoft.Extensions.Logging.LogLevel.Warning &&
                                                   l.Message.Contains($"Adapter hanging at 127.0.0.1:{hanging.Address.Port} did not list its MMUs (no answer within 1500 ms)",
                                                       StringComparison.Ordinal));
        Assert.Equal(1, hanging.Handler.MmuCalls);
    }

    [Fact]
    public async Task The_answer_is_cached_until_an_adapter_registers()
    {
        await using var one = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"));
        await using var two = Peers.Adapter(Peers.Mmu("walk", "Walk"));
        await using var register = TestRegister.Start(); // TTL one hour: only registrations refresh
        await register.Client.RegisterAdapter(Peers.AdapterDescription("one", one.Address));

        var first = await register.Client.GetAvailableMMUs(string.Empty);
        var cached = await register.Client.GetAvailableMMUs(string.Empty);
        var callsBefore = one.Handler.MmuCalls;
        await register.Client.RegisterAdapter(Peers.AdapterDescription("two", two.Address));
        var after = await register.Client.GetAvailableMMUs(string.Empty);

        Assert.Single(first);
        Assert.Single(cached);
        Assert.Equal(1, callsBefore); // the second call was served from the cache
        Assert.Equal(["nod", "walk"], after.Keys.Select(k => k.ID).Order(StringComparer.Ordinal), StringComparer.Ordinal);
        Assert.Equal(2, one.Handler.MmuCalls);
    }

    [Fact]
    public async Task The_cache_forgets_an_adapter_that_unregisters()
    {
        await using var one = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"));
        await using var two = Peers.Adapter(Peers.Mmu("walk", "Walk"));
        await using var register = TestRegister.Start();
        await register.Client.RegisterAdapter(Peers.AdapterDescription("one", one.Address));
        await register.Client.RegisterAdapter(Peers.AdapterDescription("two", two.Address));
        Assert.Equal(2, (await register.Client.GetAvailableMMUs(string.Empty)).Count);

        await register.Client.UnregisterAdapter(Peers.AdapterDescription("two", two.Address));

        Assert.Equal("nod", Assert.Single(await register.Client.GetAvailableMMUs(string.Empty)).Key.ID);
    }

    [Fact]
    public async Task After_the_TTL_an_adapter_that_rescanned_shows_its_new_MMUs()
    {
        await using var adapter = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"));
        await using var register = TestRegister.Start(TestRegister.NoLiveness with { MmuCacheTtl = TimeSpan.FromMilliseconds(100) });
        await register.Client.RegisterAdapter(Peers.AdapterDescription("one", adapter.Address));
        Assert.Single(await register.Client.GetAvailableMMUs(string.Empty));

        adapter.Handler.Mmus = [Peers.Mmu("nod", "NodAndShake"), Peers.Mmu("reach", "BlendReach")];

        await Eventually.HoldsAsync(async () => (await register.Client.GetAvailableMMUs(string.Empty)).Count == 2, Deadline,
            "GetAvailableMMUs lists the MMU the adapter added");
    }

    [Fact]
    public async Task The_snapshot_carries_the_MMUs_with_their_addresses()
    {
        await using var adapter = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"));
        await using var register = TestRegister.Start();
        await register.Client.RegisterAdapter(Peers.AdapterDescription("one", adapter.Address));

        var before = register.Server.Snapshot();
        var snapshot = await register.Server.GetSnapshotAsync();

        Assert.Empty(before.Mmus);
        Assert.Null(before.MmusQueriedAt);
        var mmu = Assert.Single(snapshot.Mmus);
        Assert.Equal("NodAndShake", mmu.Description.Name);
        Assert.Equal(adapter.Address.Port, Assert.Single(mmu.Addresses).Port);
        Assert.NotNull(snapshot.MmusQueriedAt);
        Assert.Equal("one", Assert.Single(snapshot.Adapters).Id);
    }

    /// <summary>
    /// The reply is a map keyed by a struct, which Python's generated code cannot even decode. The C# structs compare by
    /// value, so our client decodes every entry and can look an MMU up by an equal description built elsewhere.
    /// </summary>
    [Fact]
    public async Task The_struct_keyed_map_decodes_in_CSharp_and_looks_up_by_value()
    {
        var withOptionals = Peers.Mmu("reach", "BlendReach");
        withOptionals.Properties = new Dictionary<string, string>(StringComparer.Ordinal) { ["hand"] = "right" };
        withOptionals.Events = ["PositioningFinished"];
        await using var adapter = Peers.Adapter(Peers.Mmu("nod", "NodAndShake"), withOptionals);
        await using var register = TestRegister.Start();
        await register.Client.RegisterAdapter(Peers.AdapterDescription("one", adapter.Address));

        var mmus = await register.Client.GetAvailableMMUs(string.Empty);

        Assert.Equal(2, mmus.Count);
        var lookup = ThriftSerialization.DeepCopy(withOptionals);
        Assert.NotSame(withOptionals, lookup);
        Assert.True(mmus.TryGetValue(lookup, out var addresses), "an equal description finds its entry");
        Assert.Equal(adapter.Address.Port, Assert.Single(addresses!).Port);
        Assert.True(mmus.ContainsKey(Peers.Mmu("nod", "NodAndShake")));
        Assert.False(mmus.ContainsKey(Peers.Mmu("nod", "NodAndShake", version: "9")));
        Assert.Equal("right", mmus.Keys.Single(k => string.Equals(k.ID, "reach", StringComparison.Ordinal)).Properties["hand"]);
    }
}
