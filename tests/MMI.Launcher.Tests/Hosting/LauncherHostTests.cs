using MMI.Launcher.Tests.Supervision;
using MMILauncher.Hosting;
using MMILauncher.Supervision;
using MMICSharp.Clients;
using Microsoft.Extensions.Logging.Abstractions;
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

    private static async Task<T> EventuallyAsync<T>(Func<Task<T>> probe, Func<T, bool> done, TimeSpan timeout, string what)
    {
        var deadline = DateTime.UtcNow + timeout;
        while (true)
        {
            try
            {
                var value = await probe();
                if (done(value))
                {
                    return value;
                }
            }
            catch (MmiConnectionException) when (DateTime.UtcNow < deadline)
            {
            }

            if (DateTime.UtcNow > deadline)
            {
                throw new TimeoutException($"{what} did not happen within {timeout.TotalSeconds} s");
            }

            await Task.Delay(100);
        }
    }

    [Fact]
    public async Task The_bundled_adapter_starts_registers_and_offers_nodandshake_and_a_sigkill_restarts_it()
    {
        using var environment = new TestEnvironment();
        await using var host = LauncherHost.Start(Options(environment, 23100), NullLoggerFactory.Instance);
        await using var register = new MMIRegisterServiceClient(host.RegisterAddress);
        var mmus = await EventuallyAsync(() => register.GetAvailableMMUs(""), m => m.Keys.Any(d => d.ID == NodAndShakeId), TimeSpan.FromSeconds(40), "NodAndShake available");
        var adapter = Assert.Single(host.Children);
        Assert.Equal($"127.0.0.1:{adapter.Port}", $"{mmus.Single(m => m.Key.ID == NodAndShakeId).Value[0].Address}:{adapter.Port}");
        var firstId = Assert.Single(await register.GetRegisteredAdapters("")).ID;

        var pid = adapter.ProcessId!.Value;
        System.Diagnostics.Process.GetProcessById(pid).Kill();
        await EventuallyAsync(() => register.GetRegisteredAdapters(""), a => a.Any(x => x.ID != firstId), TimeSpan.FromSeconds(30), "re-registration");
        Assert.Equal(1, adapter.Restarts);
        Assert.NotEqual(pid, adapter.ProcessId);
        await EventuallyAsync(() => register.GetRegisteredAdapters(""), a => a.Count == 1, TimeSpan.FromSeconds(20), "the dead registration being removed");
    }

    [Fact]
    public async Task Stopping_the_launcher_leaves_no_child_process()
    {
        using var environment = new TestEnvironment();
        var host = LauncherHost.Start(Options(environment, 23300), NullLoggerFactory.Instance);
        var child = Assert.Single(host.Children);
        await EventuallyAsync(() => Task.FromResult(child.ProcessId), p => p != null, TimeSpan.FromSeconds(20), "the adapter start");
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
        Assert.Equal(["CSharpAdapter"], host.Children.Select(c => c.Entry.Name));
        await using var collector = new StatusCollector(host.RegisterAddress);
        var snapshot = await EventuallyAsync(() => host.SnapshotAsync(collector), s => s.Executables.Any(e => e.State == "registered"), TimeSpan.FromSeconds(40), "registration");
        Assert.Contains(snapshot.Problems, p => p.Contains("Broken"));
    }
}
