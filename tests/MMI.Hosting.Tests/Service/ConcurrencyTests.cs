using MMI.Hosting.Tests.Support;
using MMI.Tests;

namespace MMI.Hosting.Tests.Service;

public sealed class ConcurrencyTests
{
    [Fact]
    public async Task Sixty_four_clients_on_their_own_sessions_are_all_served_at_once()
    {
        const int clients = 64;
        const int steps = 20;
        await using var adapter = RunningAdapter.StartWith(FixturePackages.Scripted);
        var id = FixturePackages.ScriptedId;
        var connected = await Task.WhenAll(Enumerable.Range(0, clients).Select(_ => adapter.ConnectAsync()));
        Assert.Equal(clients, adapter.Host.Server.ActiveConnections);

        // Every client holds its connection open while the others run: a fixed small pool would stall here.
        var barrier = new TaskCompletionSource();
        var runs = connected.Select(async (client, n) =>
        {
            var session = $"scene-{n}:avatar-{n}";
            await Sessions.OpenAsync(client, session, id);
            var state = Postures.State($"avatar-{n}");
            await client.AssignInstruction(Postures.Instruction($"i-{n}", ("Steps", "1000")), state, id, session);
            await barrier.Task;
            var last = 0.0;
            for (var i = 0; i < steps; i++)
            {
                last = (await client.DoStep(1 / 60.0, state, id, session)).Posture.PostureData[0];
            }

            return last;
        }).ToArray();
        barrier.SetResult();
        var results = await Task.WhenAll(runs).WaitAsync(TimeSpan.FromSeconds(60));
        Assert.All(results, last => Assert.Equal(steps, last));
        Assert.Equal(clients, adapter.Host.Sessions.SceneCount);
    }

    [Fact]
    public async Task Idle_sessions_are_closed_after_the_timeout()
    {
        await using var adapter = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted), o => o with { SessionTimeout = TimeSpan.FromSeconds(1.5) });
        var client = await adapter.ConnectAsync();
        await Sessions.OpenAsync(client, "idle:avatar", FixturePackages.ScriptedId);
        var mmu = adapter.Host.Catalog.FindById(FixturePackages.ScriptedId)!;
        Assert.Equal(1, mmu.InstanceCount);

        // The sweep removes the scene first and then disposes its MMU instances, so each has its own wait.
        await Eventually.HoldsAsync(() => adapter.Host.Sessions.SceneCount == 0, TimeSpan.FromSeconds(20), "the idle scene is closed");
        await Eventually.HoldsAsync(() => mmu.InstanceCount == 0, TimeSpan.FromSeconds(20), "the idle scene's MMU instance is released");
        Assert.False((await client.PushScene(new MMIStandard.MSceneUpdate(), "idle:avatar")).Successful);
    }
}
