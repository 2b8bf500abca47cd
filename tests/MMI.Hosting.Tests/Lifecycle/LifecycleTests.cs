using MMI.Hosting.Tests.Support;
using MMI.Tests;
using MMICSharp.Common.Communication;
using MMIStandard;

namespace MMI.Hosting.Tests.Lifecycle;

/// <summary>
/// The lifecycle and concurrency rules of the hosting core, each checked by a stress test from outside (over Thrift):
/// MMU constructors run under the call budget, no MMU instance outlives its session, shutdown lets running calls
/// finish, MMUs cannot corrupt the scene, a client that hangs up cancels its pending calls, and MOSIM's Logger reaches
/// the host's log.
/// </summary>
public sealed class LifecycleTests
{
    private static readonly TimeSpan Patience = TimeSpan.FromSeconds(20);

    [Fact]
    public async Task A_constructor_that_hangs_in_LoadMMUs_is_answered_within_the_call_budget_while_other_sessions_go_on()
    {
        using var gate = new TempFile();
        Environment.SetEnvironmentVariable("MMI_FIXTURE_CONSTRUCTOR_GATE", gate.Path);
        await using var adapter = RunningAdapter.Start(
            FixturePackages.CreateRoot(FixturePackages.HangingConstructor, FixturePackages.Scripted),
            o => o with { CallBudget = TimeSpan.FromMilliseconds(500) });
        var hanging = adapter.Host.Catalog.FindById(FixturePackages.HangingConstructorId)!;
        var first = await adapter.ConnectAsync();
        var second = await adapter.ConnectAsync();
        Assert.True((await first.CreateSession("hang:avatar")).Successful);

        var loading = first.LoadMMUs([FixturePackages.HangingConstructorId], "hang:avatar");
        var answered = await Task.WhenAny(loading, Task.Delay(Patience));

        Assert.Same(loading, answered);
        Assert.DoesNotContain(FixturePackages.HangingConstructorId, (await loading).Keys, StringComparer.Ordinal);
        Assert.False(File.Exists(gate.Path), "the constructor must still be hanging while the call was answered");
        await Sessions.OpenAsync(second, "other:avatar", FixturePackages.ScriptedId);
        var step = await second.DoStep(1.0 / 30, Postures.State("avatar"), FixturePackages.ScriptedId, "other:avatar");
        Assert.NotNull(step.Posture);

        File.WriteAllText(gate.Path, "");
        await Eventually.HoldsAsync(() => hanging.InstanceCount == 0, Patience, "the instance whose constructor returned late is released");
    }

    [Fact]
    public async Task Closing_sessions_while_their_MMUs_load_leaves_no_instance_behind()
    {
        await using var adapter = RunningAdapter.StartWith(FixturePackages.Scripted);
        var mmu = adapter.Host.Catalog.FindById(FixturePackages.ScriptedId)!;
        var loader = await adapter.ConnectAsync();
        var closer = await adapter.ConnectAsync();
        for (var i = 0; i < 300; i++)
        {
            var session = $"race{i}:avatar";
            Assert.True((await loader.CreateSession(session)).Successful);
            var load = LoadOrRefusedAsync(loader, session);
            var close = closer.CloseSession(session);
            await Task.WhenAll(load, close);
        }

        await Eventually.HoldsAsync(() => adapter.Host.Sessions.SceneCount == 0, Patience, "every session is closed");
        await Eventually.HoldsAsync(() => mmu.InstanceCount == 0, Patience, () => $"every MMU instance is released (still held: {mmu.InstanceCount})");
    }

    [Fact]
    public async Task Stopping_the_adapter_lets_a_running_call_finish_before_the_MMUs_are_disposed()
    {
        using var release = new TempFile();
        await using var adapter = RunningAdapter.StartWith(FixturePackages.Scripted);
        var mmu = adapter.Host.Catalog.FindById(FixturePackages.ScriptedId)!;
        var client = await adapter.ConnectAsync();
        await Sessions.OpenAsync(client, "stop:avatar", FixturePackages.ScriptedId);

        var call = client.ExecuteFunction("waitForFile", new(StringComparer.Ordinal) { ["path"] = release.Path }, FixturePackages.ScriptedId, "stop:avatar");
        await Eventually.HoldsAsync(() => File.Exists(release.Path + ".started"), Patience, "the call reached the MMU");
        var stopping = adapter.Host.StopAsync();
        File.WriteAllText(release.Path, "");

        var reply = await call;
        Assert.Equal("True", reply["released"]);
        await stopping;
        Assert.Equal(0, mmu.InstanceCount);
    }

    [Fact]
    public async Task Stopping_cancels_a_call_that_outlives_the_grace_period()
    {
        using var release = new TempFile();
        await using var adapter = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted), o => o with { ShutdownGracePeriod = TimeSpan.FromMilliseconds(300) });
        var client = await adapter.ConnectAsync();
        await Sessions.OpenAsync(client, "stuck:avatar", FixturePackages.ScriptedId);

        var call = client.ExecuteFunction("waitForFile", new(StringComparer.Ordinal) { ["path"] = release.Path }, FixturePackages.ScriptedId, "stuck:avatar");
        await Eventually.HoldsAsync(() => File.Exists(release.Path + ".started"), Patience, "the call reached the MMU");
        var stopping = adapter.Host.StopAsync();

        Assert.Same(stopping, await Task.WhenAny(stopping, Task.Delay(Patience)));
        await Assert.ThrowsAnyAsync<Exception>(() => call);
        File.WriteAllText(release.Path, "");
    }

    [Fact]
    public async Task An_MMU_that_changes_what_it_read_from_the_scene_changes_neither_the_scene_nor_what_other_MMUs_read()
    {
        await using var adapter = RunningAdapter.StartWith(FixturePackages.Scripted);
        var client = await adapter.ConnectAsync();
        await Sessions.OpenAsync(client, "scene:careless", FixturePackages.ScriptedId);
        await Sessions.OpenAsync(client, "scene:careful", FixturePackages.ScriptedId);
        var box = new MSceneObject("box", "Box", new MTransform("box", new MVector3(1, 0, 0), new MQuaternion(0, 0, 0, 1)));
        Assert.True((await client.PushScene(new MSceneUpdate { AddedSceneObjects = [box] }, "scene:careless")).Successful);

        var careless = await client.ExecuteFunction("mutateScene", new(StringComparer.Ordinal) { ["id"] = "box" }, FixturePackages.ScriptedId, "scene:careless");
        var careful = await client.ExecuteFunction("readScene", new(StringComparer.Ordinal) { ["id"] = "box" }, FixturePackages.ScriptedId, "scene:careful");
        var again = await client.ExecuteFunction("readScene", new(StringComparer.Ordinal) { ["id"] = "box" }, FixturePackages.ScriptedId, "scene:careless");
        var scene = await client.GetScene("scene:careful");

        Assert.Equal("101", careless["x"]);
        Assert.Equal(("1", "Box"), (careful["x"], careful["name"]));
        Assert.Equal(("1", "Box"), (again["x"], again["name"]));
        var stored = Assert.Single(scene);
        Assert.Equal((1.0, "Box"), (stored.Transform.Position.X, stored.Name));
    }

    [Fact]
    public async Task A_call_waiting_for_a_busy_MMU_is_cancelled_when_its_client_hangs_up()
    {
        using var release = new TempFile();
        await using var adapter = RunningAdapter.StartWith(FixturePackages.Scripted);
        var holder = await adapter.ConnectAsync();
        await Sessions.OpenAsync(holder, "busy:avatar", FixturePackages.ScriptedId);
        var held = holder.ExecuteFunction("waitForFile", new(StringComparer.Ordinal) { ["path"] = release.Path }, FixturePackages.ScriptedId, "busy:avatar");
        await Eventually.HoldsAsync(() => File.Exists(release.Path + ".started"), Patience, "the MMU is busy");

        using (var leaving = new MMIAdapter.Client(await ThriftConnection.OpenAsync(adapter.Host.Address)))
        {
            await leaving.send_DoStep(1.0 / 30, Postures.State("avatar"), FixturePackages.ScriptedId, "busy:avatar");
        }

        var observer = await adapter.ConnectAsync();
        await Eventually.HoldsAsync(async () => string.Equals((await observer.GetStatus()).GetValueOrDefault("Calls cancelled"), "1", StringComparison.Ordinal), Patience, "the adapter cancelled the call of the client that hung up");
        File.WriteAllText(release.Path, "");
        await held;
        var described = await holder.ExecuteFunction("describe", [], FixturePackages.ScriptedId, "busy:avatar");
        Assert.Equal("0", described["doSteps"]);
    }

    [Fact]
    public async Task What_an_MMU_writes_to_MOSIM_s_Logger_reaches_the_adapter_s_log_with_the_MMU_named()
    {
        using var logs = new ListLoggerProvider();
        await using var adapter = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted), loggers: logs.CreateFactory());
        var client = await adapter.ConnectAsync();
        await Sessions.OpenAsync(client, "log:avatar", FixturePackages.ScriptedId);
        var text = "hello from the MMU " + Guid.NewGuid().ToString("N");

        await client.ExecuteFunction("log", new(StringComparer.Ordinal) { ["level"] = "L_INFO", ["text"] = text }, FixturePackages.ScriptedId, "log:avatar");

        var line = Assert.Single(logs.Lines, l => l.Message.Contains(text, StringComparison.Ordinal));
        Assert.Equal(Microsoft.Extensions.Logging.LogLevel.Information, line.Level);
        Assert.Contains(FixturePackages.ScriptedId, line.Category + " " + line.Message, StringComparison.Ordinal);
    }

    private static async Task LoadOrRefusedAsync(MMIAdapter.Client client, string session)
    {
        try
        {
            await client.LoadMMUs([FixturePackages.ScriptedId], session);
        }
        catch (Thrift.TApplicationException)
        {
            // The close came first: the session is unknown by then, which is the right answer.
        }
    }
}
