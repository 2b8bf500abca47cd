using Microsoft.Extensions.Logging.Abstractions;
using MMI.Launcher.Tests.Supervision;
using MMI.Tests;
using MMICSharp.Clients;
using MMILauncher.Hosting;
using MMILauncher.Supervision;
using MMIStandard;

namespace MMI.Launcher.Tests.Hosting;

/// <summary>The launcher with the real bundled C# adapter as a child process.</summary>
public sealed class LauncherHostTests
{
    private const string NodAndShakeId = "mmi.net:NodAndShake/1.0";

    private static LauncherOptions Options(TestEnvironment environment, int firstPort) => new()
    {
        Environment = environment.Root,
        RegisterAddress = new MIPAddress("127.0.0.1", 0),
        FirstChildPort = firstPort,
        LivenessInterval = TimeSpan.FromMilliseconds(500),
        LivenessFailures = 2,
        Supervision = new SupervisionPolicy { FirstRestartDelay = TimeSpan.FromMilliseconds(200), StopTimeout = TimeSpan.FromSeconds(5) },
    };

    [Fact]
    public async Task The_bundled_adapter_starts_registers_and_offers_nodandshake_and_a_sigkill_restarts_it()
    {
        using var environment = new TestEnvironment();
        await using var host = LauncherHost.Start(Options(environment, 23100), NullLoggerFactory.Instance);
        await using var register = new MMIRegisterServiceClient(host.RegisterAddress);
        var mmus = await Eventually.ValueAsync(async () => await register.GetAvailableMMUs("") is var m && m.Keys.Any(d => string.Equals(d.ID, NodAndShakeId, StringComparison.Ordinal)) ? m : null,
            TimeSpan.FromSeconds(40), "the register offers NodAndShake");
        var adapter = Assert.Single(host.Children);
        Assert.Equal($"127.0.0.1:{adapter.Port}", $"{mmus.Single(m => string.Equals(m.Key.ID, NodAndShakeId, StringComparison.Ordinal)).Value[0].Address}:{adapter.Port}");
        var firstId = Assert.Single(await register.GetRegisteredAdapters("")).ID;

        var pid = adapter.ProcessId!.Value;
        System.Diagnostics.Process.GetProcessById(pid).Kill();
        await Eventually.HoldsAsync(async () => (await register.GetRegisteredAdapters("")).Any(x => !string.Equals(x.ID, firstId, StringComparison.Ordinal)), TimeSpan.FromSeconds(30), "the restarted adapter registers");
        Assert.Equal(1, adapter.Restarts);
        Assert.NotEqual(pid, adapter.ProcessId);
        await Eventually.HoldsAsync(async () => (await register.GetRegisteredAdapters("")).Count == 1, TimeSpan.FromSeconds(20), "the dead registration is removed");
    }

    [Fact]
    public async Task Stopping_the_launcher_leaves_no_child_process()
    {
        using var environment = new TestEnvironment();
        var host = LauncherHost.Start(Options(environment, 23300), NullLoggerFactory.Instance);
        var child = Assert.Single(host.Children);
        await Eventually.HoldsAsync(() => child.ProcessId != null, TimeSpan.FromSeconds(20), "the adapter process starts");
        var pid = child.ProcessId!.Value;
        await host.DisposeAsync();
        Assert.False(ChildSupervisorTests.IsAlive(pid));
        Assert.Equal(ChildState.Stopped, child.State);
    }

    [Fact]
    public async Task A_broken_description_is_reported_and_the_rest_start()
    {
        using var environment = new TestEnvironment();
        var broken = Path.Combine(environment.Layout.Adapters, "Broken");
        Directory.CreateDirectory(broken);
        File.WriteAllText(Path.Combine(broken, "description.json"), "{ not json");
        await using var host = LauncherHost.Start(Options(environment, 23500), NullLoggerFactory.Instance);
        Assert.Contains(host.Problems, p => p.Contains("Broken"));
        Assert.Equal(["CSharpAdapter"], host.Children.Select(c => c.Entry.Name), StringComparer.Ordinal);
        await using var collector = new StatusCollector(host.RegisterAddress);
        var snapshot = await Eventually.ValueAsync(async () => await host.SnapshotAsync(collector) is var s && s.Executables.Any(e => string.Equals(e.State, "registered", StringComparison.Ordinal)) ? s : null,
            TimeSpan.FromSeconds(40), "the adapter shows as registered");
        Assert.Contains(snapshot.Problems, p => p.Contains("Broken"));
    }
}
