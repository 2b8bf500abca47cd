using System.Net;
using Microsoft.Extensions.Logging;
using MMILauncher.Environment;
using MMILauncher.Register;
using MMILauncher.Status;
using MMILauncher.Supervision;
using MMIStandard;

namespace MMILauncher.Hosting;

/// <summary>
/// A running MMI environment: the register, and one supervised child process per adapter and service of the
/// environment folder, each registered with the register by itself.
/// </summary>
public sealed class LauncherHost : IAsyncDisposable
{
    private readonly ILogger _logger;
    private int _stopped;

    private LauncherHost(EnvironmentLayout environment, RegisterServer register, IReadOnlyList<ChildSupervisor> children, IReadOnlyList<string> problems, ILogger logger)
    {
        Environment = environment;
        Register = register;
        Children = children;
        Problems = problems;
        _logger = logger;
    }

    internal EnvironmentLayout Environment { get; }

    internal RegisterServer Register { get; }

    /// <summary>Where the register listens (with the real port when port 0 was asked for).</summary>
    public MIPAddress RegisterAddress => Register.Address;

    internal IReadOnlyList<ChildSupervisor> Children { get; }

    /// <summary>Broken descriptions found in Adapters/ and Services/; everything else was started.</summary>
    public IReadOnlyList<string> Problems { get; }

    /// <summary>Starts the register, then every adapter and service of the environment as a supervised child process.</summary>
    /// <param name="options">The environment folder, the register's address, supervision and liveness settings.</param>
    /// <param name="loggers">Where the launcher logs.</param>
    /// <returns>The running environment; dispose it to stop everything.</returns>
    /// <exception cref="System.Net.Sockets.SocketException">The register's address cannot be bound.</exception>
    public static LauncherHost Start(LauncherOptions options, ILoggerFactory loggers)
    {
        var logger = loggers.CreateLogger("mmi-launcher");
        var environment = new EnvironmentLayout(options.Environment).EnsureCreated();
        var ip = IPAddress.Parse(string.Equals(options.RegisterAddress.Address, "localhost", StringComparison.Ordinal) ? "127.0.0.1" : options.RegisterAddress.Address);
        var register = RegisterServer.Start(new RegisterOptions
        {
            Endpoint = new IPEndPoint(ip, options.RegisterAddress.Port),
            LivenessInterval = options.LivenessInterval,
            MaxConsecutiveFailures = options.LivenessFailures,
        }, loggers);
        logger.LogInformation("MMI register listens on {Address}:{Port}; environment {Environment}.", register.Address.Address, register.Address.Port, environment.Root);

        var (adapters, adapterProblems) = ExecutableEntry.Discover(environment.Adapters, ExecutableKind.Adapter);
        var (services, serviceProblems) = ExecutableEntry.Discover(environment.Services, ExecutableKind.Service);
        var problems = adapterProblems.Concat(serviceProblems).ToArray();
        foreach (var problem in problems)
        {
            logger.LogError("Not started: {Problem}", problem);
        }

        var ports = new PortAllocator(ip, options.FirstChildPort, Math.Min(65535, options.FirstChildPort + 1000));
        var children = adapters.Concat(services)
            .Select(entry => new ChildSupervisor(entry, environment, register.Address, ports, options.Supervision, loggers.CreateLogger($"mmi-launcher.{entry.Name}")))
            .ToArray();
        foreach (var child in children)
        {
            child.Start();
        }

        return new LauncherHost(environment, register, children, problems, logger);
    }

    internal async Task<StatusSnapshot> SnapshotAsync(StatusCollector collector, CancellationToken token = default) =>
        await collector.CollectAsync(Children, Problems, token).ConfigureAwait(false);

    /// <summary>Stops every child (SIGTERM, then kill after the timeout) and then the register; leaves no process behind.</summary>
    public async Task StopAsync()
    {
        if (Interlocked.Exchange(ref _stopped, 1) == 1)
        {
            return;
        }

        _logger.LogInformation("Stopping {Count} children and the register.", Children.Count);
        await Task.WhenAll(Children.Select(c => c.StopAsync())).ConfigureAwait(false);
        await Register.StopAsync().ConfigureAwait(false);
    }

    /// <summary>Stops everything and releases the children's resources.</summary>
    /// <returns>When everything has stopped.</returns>
    public async ValueTask DisposeAsync()
    {
        await StopAsync().ConfigureAwait(false);
        foreach (var child in Children)
        {
            await child.DisposeAsync().ConfigureAwait(false);
        }
    }
}
