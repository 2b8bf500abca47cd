using Microsoft.Extensions.Logging.Abstractions;
using MMI.Tests;
using MMICSharp.Clients;
using MMILauncher.Environment;
using MMILauncher.Hosting;
using MMILauncher.Supervision;
using MMIStandard;

namespace CoSimulation.Tests.Running;

/// <summary>
/// The real bundled environment (launcher, register, C# adapter with NodAndShake and BlendReach) in a throw-away copy
/// of artifacts/Environment, started once per test class and ready when the register lists both MMUs.
/// </summary>
public abstract class LauncherFixture : IAsyncLifetime
{
    private readonly int _firstChildPort;
    private string? _root;

    protected LauncherFixture(int firstChildPort) => _firstChildPort = firstChildPort;

    internal LauncherHost Host { get; private set; } = null!;

    public MIPAddress Register => Host.RegisterAddress;

    public async Task InitializeAsync()
    {
        _root = Path.Combine(Path.GetTempPath(), "mmi-cosim-tests", Guid.NewGuid().ToString("N"));
        EnvironmentLayout.InitializeFrom(Path.Combine(RepositoryPaths.Artifacts, "Environment"), _root, overwrite: false);
        Host = LauncherHost.Start(new LauncherOptions
        {
            Environment = _root,
            RegisterAddress = new MIPAddress("127.0.0.1", 0),
            FirstChildPort = _firstChildPort,
            LivenessInterval = TimeSpan.FromMilliseconds(500),
            LivenessFailures = 2,
            Supervision = new SupervisionPolicy { FirstRestartDelay = TimeSpan.FromMilliseconds(200), StopTimeout = TimeSpan.FromSeconds(5) },
        }, NullLoggerFactory.Instance);
        await WaitForMmusAsync(TimeSpan.FromSeconds(60));
    }

    /// <summary>Waits until the register offers both bundled MMUs (the adapter needs a few seconds to register).</summary>
    public async Task WaitForMmusAsync(TimeSpan timeout)
    {
        await using var register = new MMIRegisterServiceClient(Host.RegisterAddress);
        await Eventually.HoldsAsync(async () =>
        {
            var ids = (await register.GetAvailableMMUs("")).Keys.Select(k => k.ID).ToHashSet(StringComparer.Ordinal);
            return ids.Contains("mmi.net:NodAndShake/1.0") && ids.Contains("mmi.net:BlendReach/1.0");
        }, timeout, "the register offers both bundled MMUs");
    }

    public async Task DisposeAsync()
    {
        await Host.DisposeAsync();
        try
        {
            Directory.Delete(_root!, recursive: true);
        }
        catch (IOException)
        {
        }
        catch (UnauthorizedAccessException)
        {
        }
    }
}

public sealed class SampleRunsFixture() : LauncherFixture(24100);

public sealed class BlendingFixture() : LauncherFixture(24200);

public sealed class AdapterFailureFixture() : LauncherFixture(24300);
