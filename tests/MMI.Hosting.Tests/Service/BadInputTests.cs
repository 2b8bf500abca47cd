using System.Net.Sockets;
using MMI.Hosting.Tests.Support;
using MMI.Tests;
using MMIStandard;
using Thrift;

namespace MMI.Hosting.Tests.Service;

/// <summary>Nothing a client sends may take down the adapter or the connection; every refusal says why.</summary>
public sealed class BadInputTests : IAsyncLifetime
{
    private const string Session = "scene-1:avatar-1";
    private static readonly TimeSpan Patience = TimeSpan.FromSeconds(20);
    private RunningAdapter _adapter = null!;
    private MMIAdapter.Client _client = null!;
    private static string Mmu => FixturePackages.ScriptedId;

    public async Task InitializeAsync()
    {
        _adapter = RunningAdapter.Start(FixturePackages.CreateRoot(FixturePackages.Scripted),
            o => o with { StepBudget = TimeSpan.FromMilliseconds(300), CallBudget = TimeSpan.FromMilliseconds(300) });
        _client = await _adapter.ConnectAsync();
    }

    public async Task DisposeAsync() => await _adapter.DisposeAsync();

    private async Task StillServes() => Assert.NotEmpty(await _client.GetLoadableMMUs());

    [Fact]
    public async Task Unknown_sessions_are_refused_with_the_id_in_the_message()
    {
        var state = Postures.State();
        var init = await _client.Initialize(Postures.Avatar(), [], Mmu, "no-such:session");
        Assert.False(init.Successful);
        Assert.Contains("Unknown session 'no-such:session'", init.LogData[0]);

        var step = await _client.DoStep(0.1, state, Mmu, "no-such:session");
        Assert.Equal(state.Current.PostureData, step.Posture.PostureData);
        Assert.Equal(mmiConstants.MSimulationEvent_Exception, Assert.Single(step.Events).Type);
        Assert.Contains("Unknown session", step.LogData[0]);

        foreach (var call in new Func<Task>[]
                 {
                     () => _client.ExecuteFunction("echo", [], Mmu, "nope"),
                     () => _client.CreateCheckpoint(Mmu, "nope"),
                     () => _client.GetScene("nope"),
                     () => _client.GetSceneChanges("nope"),
                     () => _client.GetMMus("nope"),
                     () => _client.LoadMMUs([Mmu], "nope"),
                     () => _client.GetBoundaryConstraints(Postures.Instruction("i"), Mmu, "nope"),
                 })
        {
            var error = await Assert.ThrowsAsync<TApplicationException>(call);
            Assert.Contains("Unknown session 'nope'", error.Message);
        }

        Assert.False((await _client.PushScene(new MSceneUpdate(), "nope")).Successful);
        Assert.False((await _client.Abort("i", Mmu, "nope")).Successful);
        Assert.False((await _client.Dispose(Mmu, "nope")).Successful);
        Assert.False((await _client.RestoreCheckpoint(Mmu, "nope", [1])).Successful);
        Assert.False((await _client.CheckPrerequisites(Postures.Instruction("i"), Mmu, "nope")).Successful);
        await StillServes();
    }

    [Fact]
    public async Task Unknown_mmus_and_calls_out_of_order_are_refused()
    {
        await _client.CreateSession(Session);
        var init = await _client.Initialize(Postures.Avatar(), [], "not-loaded", Session);
        Assert.Contains("MMU 'not-loaded' is not loaded", init.LogData[0]);

        await _client.LoadMMUs([Mmu], Session);
        var assign = await _client.AssignInstruction(Postures.Instruction("i-1"), Postures.State(), Mmu, Session);
        Assert.False(assign.Successful);
        Assert.Contains("not initialized", assign.LogData[0]);
        var step = await _client.DoStep(0.1, Postures.State(), Mmu, Session);
        Assert.Contains("not initialized", step.LogData[0]);

        Assert.True((await _client.Initialize(Postures.Avatar(), [], Mmu, Session)).Successful);
        Assert.Contains("got no instruction", (await _client.AssignInstruction(null!, Postures.State(), Mmu, Session)).LogData[0]);
        Assert.Contains("no ID", (await _client.AssignInstruction(new MInstruction("", "x", "y"), Postures.State(), Mmu, Session)).LogData[0]);
        Assert.Contains("needs an avatar description", (await _client.Initialize(null!, [], Mmu, Session)).LogData[0]);
        var noState = await Assert.ThrowsAsync<TApplicationException>(() => _client.DoStep(0.1, null!, Mmu, Session));
        Assert.Contains("needs a simulation state", noState.Message);
        await StillServes();
    }

    [Fact]
    public async Task A_throwing_mmu_is_answered_with_its_message_and_stack_top()
    {
        await _client.CreateSession(Session);
        await _client.LoadMMUs([Mmu], Session);
        var init = await _client.Initialize(Postures.Avatar(), new(StringComparer.Ordinal) { ["ThrowInInitialize"] = "1" }, Mmu, Session);
        Assert.False(init.Successful);
        Assert.Contains("threw InvalidOperationException in Initialize: scripted Initialize failure", init.LogData[0]);
        Assert.Contains("ScriptedMMU.Initialize", init.LogData[1]);

        Assert.True((await _client.Initialize(Postures.Avatar(), [], Mmu, Session)).Successful);
        var assign = await _client.AssignInstruction(Postures.Instruction("i-0", ("ThrowInAssign", "1")), Postures.State(), Mmu, Session);
        Assert.Contains("ArgumentException", assign.LogData[0]);

        var state = Postures.State();
        await _client.AssignInstruction(Postures.Instruction("i-1", ("ThrowAtStep", "2")), state, Mmu, Session);
        Assert.DoesNotContain((await _client.DoStep(0.1, state, Mmu, Session)).LogData, l => l.Contains("threw"));
        var failed = await _client.DoStep(0.1, state, Mmu, Session);
        Assert.Equal(state.Current.PostureData, failed.Posture.PostureData);
        var exception = Assert.Single(failed.Events);
        Assert.Equal(mmiConstants.MSimulationEvent_Exception, exception.Type);
        Assert.Equal("i-1", exception.Reference);
        Assert.Contains("scripted DoStep failure at step 2", failed.LogData[0]);
        Assert.Contains("ScriptedMMU.DoStep", failed.LogData[1]);

        var function = await Assert.ThrowsAsync<TApplicationException>(() => _client.ExecuteFunction("throw", [], Mmu, Session));
        Assert.Contains("NotSupportedException", function.Message);
        Assert.Equal(3, (await _client.DoStep(0.1, state, Mmu, Session)).Posture.PostureData[0]);
    }

    [Fact]
    public async Task An_mmu_over_its_budget_is_answered_in_time_and_refused_until_it_returns()
    {
        using var release = new TempFile();
        await Sessions.OpenAsync(_client, Session, Mmu);
        var state = Postures.State();
        await _client.AssignInstruction(Postures.Instruction("i-1", ("WaitForFile", release.Path)), state, Mmu, Session);

        // The MMU cannot return from DoStep before the test releases it: this answer was given within the budget, not after the MMU.
        var late = await _client.DoStep(0.1, state, Mmu, Session);
        Assert.Contains("did not return from DoStep within its budget of 300 ms", late.LogData[0]);
        Assert.Equal(state.Current.PostureData, late.Posture.PostureData);
        await Eventually.HoldsAsync(() => release.Reached, Patience, "the step reached the MMU");

        var busy = await _client.ExecuteFunction("echo", [], Mmu, Session).ContinueWith(t => t.Exception?.InnerException, TaskScheduler.Default);
        Assert.True(Assert.IsType<TApplicationException>(busy).Message.Contains("still running DoStep", StringComparison.Ordinal), busy.Message);

        release.Release();
        await Eventually.HoldsAsync(async () => (await _client.ExecuteFunction("echo", new(StringComparer.Ordinal) { ["x"] = "1" }, Mmu, Session)) is { Count: 1 } echo && string.Equals(echo["x"], "1", StringComparison.Ordinal),
            Patience, "the MMU, back from DoStep, is served again");
    }

    [Fact]
    public async Task Overrunning_mmus_in_other_sessions_do_not_delay_a_healthy_one()
    {
        // Each overrunning MMU keeps a pool thread; with only the core count of threads the healthy call would queue
        // behind them until the pool grows (about half a second per thread).
        // The healthy DoStep has the same 300 ms budget, so a call that queued for a thread would be answered without
        // the MMU's result. It is answered with it while the six overrunning MMUs demonstrably still hold their threads.
        const int stuck = 6;
        var releases = Enumerable.Range(0, stuck).Select(_ => new TempFile()).ToArray();
        var clients = new List<(MMIAdapter.Client Client, string Session)>();
        try
        {
            for (var i = 0; i < stuck; i++)
            {
                var client = await _adapter.ConnectAsync();
                var session = $"stuck-{i}:a";
                await Sessions.OpenAsync(client, session, Mmu);
                await client.AssignInstruction(Postures.Instruction($"s-{i}", ("WaitForFile", releases[i].Path)), Postures.State("a"), Mmu, session);
                clients.Add((client, session));
            }

            await Sessions.OpenAsync(_client, Session, Mmu);
            await _client.AssignInstruction(Postures.Instruction("healthy", ("Steps", "10")), Postures.State(), Mmu, Session);
            var overruns = clients.Select(c => c.Client.DoStep(0.1, Postures.State("a"), Mmu, c.Session)).ToArray();
            await Eventually.HoldsAsync(() => releases.All(r => r.Reached), Patience, "every overrunning MMU is inside DoStep");

            var result = await _client.DoStep(0.1, Postures.State(), Mmu, Session);

            Assert.Equal(1, result.Posture.PostureData[0]);
            Assert.DoesNotContain(result.LogData, l => l.Contains("did not return", StringComparison.Ordinal));
            Assert.All(await Task.WhenAll(overruns), r => Assert.Contains("did not return", r.LogData[0]));
        }
        finally
        {
            foreach (var release in releases)
            {
                release.Release();
            }
        }

        // Each overrunning MMU has returned once its session is served again; only then are the files removed.
        foreach (var (client, session) in clients)
        {
            await Eventually.HoldsAsync(async () => (await client.ExecuteFunction("echo", new(StringComparer.Ordinal) { ["x"] = "1" }, Mmu, session)).ContainsKey("x"),
                Patience, $"the MMU of {session} is back from DoStep");
        }

        foreach (var release in releases)
        {
            release.Dispose();
        }
    }

    [Fact]
    public async Task A_struct_without_its_required_fields_gets_a_clear_protocol_error()
    {
        await Sessions.OpenAsync(_client, Session, Mmu);
        var other = await _adapter.ConnectAsync();
        var broken = await Assert.ThrowsAsync<TApplicationException>(() =>
            other.AssignInstruction(new MInstruction { Name = "no id", MotionType = "Test/Scripted" }, Postures.State(), Mmu, Session));
        Assert.Equal(TApplicationException.ExceptionType.ProtocolError, broken.Type);
        Assert.Contains("AssignInstruction", broken.Message);
        Assert.Contains("required field is missing", broken.Message);
        await StillServes();
    }

    [Fact]
    public async Task Garbage_bytes_close_only_that_connection()
    {
        using (var raw = new TcpClient())
        {
            await raw.ConnectAsync(_adapter.Host.Address.Address, _adapter.Host.Address.Port);
            var stream = raw.GetStream();
            await stream.WriteAsync(Enumerable.Range(0, 4096).Select(i => (byte)(i * 37)).ToArray());
            var buffer = new byte[256];
            var read = await ReadUntilClosedAsync(stream, buffer);
            Assert.True(read >= 0);
        }

        await StillServes();
        var second = await _adapter.ConnectAsync();
        Assert.NotEmpty(await second.GetLoadableMMUs());
    }

    [Fact]
    public async Task A_hostile_length_prefix_is_refused_without_allocating_it()
    {
        using var raw = new TcpClient();
        await raw.ConnectAsync(_adapter.Host.Address.Address, _adapter.Host.Address.Port);
        var stream = raw.GetStream();
        var before = GC.GetTotalAllocatedBytes(precise: false);
        // Compact protocol: id 0x82, type/version 0x21 (call), seqid 1, then a method name claiming 2^31-1 bytes.
        await stream.WriteAsync(new byte[] { 0x82, 0x21, 0x01, 0xFF, 0xFF, 0xFF, 0xFF, 0x07, (byte)'D', (byte)'o' });
        await ReadUntilClosedAsync(stream, new byte[64]);
        var allocated = GC.GetTotalAllocatedBytes(precise: false) - before;
        Assert.True(allocated < 256L * 1024 * 1024, $"allocated {allocated} bytes");
        await StillServes();
    }

    private static async Task<int> ReadUntilClosedAsync(NetworkStream stream, byte[] buffer)
    {
        using var timeout = new CancellationTokenSource(TimeSpan.FromSeconds(10));
        var total = 0;
        try
        {
            int read;
            while ((read = await stream.ReadAsync(buffer, timeout.Token)) > 0)
            {
                total += read;
            }
        }
        catch (IOException)
        {
            // A reset is a close too.
        }

        Assert.False(timeout.IsCancellationRequested, "the adapter kept the connection open");
        return total;
    }
}
