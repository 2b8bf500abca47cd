using System.Net;
using System.Net.Sockets;
using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Abstractions;
using MMIHosting.Loading;
using MMIHosting.Registering;
using MMIHosting.Server;
using MMIHosting.Sessions;
using MMIPackaging.Manifests;
using MMIStandard;

namespace MMIHosting.Adapter;

/// <summary>
/// A running C# adapter: the MMU catalog, the sessions, the Thrift server and the registration, started together and
/// stopped together. The command line uses it; so can tests and benchmarks, in-process.
/// </summary>
public sealed class AdapterHost : IAsyncDisposable
{
    private readonly ILogger _logger;
    private readonly string _shadowRoot;
    private readonly Timer _idleSweep;
    private Registration? _registration;
    private int _stopped;

    private AdapterHost(AdapterOptions options, ILoggerFactory loggers, MmuCatalog catalog, SessionRegistry sessions, AdapterService service, ThriftServer server, string shadowRoot)
    {
        Options = options;
        _logger = loggers.CreateLogger("MMIAdapterCSharp");
        Catalog = catalog;
        Sessions = sessions;
        Service = service;
        Server = server;
        _shadowRoot = shadowRoot;
        var sweep = options.SessionTimeout == Timeout.InfiniteTimeSpan
            ? Timeout.InfiniteTimeSpan
            : TimeSpan.FromTicks(Math.Clamp(options.SessionTimeout.Ticks / 4, TimeSpan.FromMilliseconds(50).Ticks, TimeSpan.FromSeconds(30).Ticks));
        _idleSweep = new Timer(_ => _ = SweepAsync(), null, sweep, sweep);
    }

    /// <summary>The settings the adapter runs with.</summary>
    public AdapterOptions Options { get; }

    /// <summary>Where the adapter listens (with the real port when <see cref="AdapterOptions.Address"/> asked for port 0).</summary>
    public MIPAddress Address => Description.Addresses[0];

    /// <summary>The registration record: name, unique ID of this instance, language <c>C#</c>, address.</summary>
    public MAdapterDescription Description => Service.Description;

    /// <summary>Whether the register lists this adapter right now (false without a register).</summary>
    public bool IsRegistered => _registration?.IsRegistered ?? false;

    internal MmuCatalog Catalog { get; }

    internal SessionRegistry Sessions { get; }

    internal AdapterService Service { get; }

    internal ThriftServer Server { get; }

    internal int Registrations => _registration?.Registrations ?? 0;

    /// <summary>Attempts to reach the register that failed so far (see <see cref="Registration.FailedAttempts"/>); 0 without a registration.</summary>
    internal int FailedRegistrationAttempts => _registration?.FailedAttempts ?? 0;

    /// <summary>
    /// Whether the adapter keeps a registration with the register: decided at start, false without a register address or
    /// with <see cref="AdapterOptions.Register"/> off, and then it never calls the register to register.
    /// </summary>
    internal bool KeepsRegistration => _registration != null;

    /// <summary>Scans the MMU roots, starts serving and, if asked, registers.</summary>
    /// <param name="options">Address, register, MMU roots and limits.</param>
    /// <param name="loggers">Where logs go; nowhere when null.</param>
    /// <exception cref="SocketException">The address cannot be bound.</exception>
    public static AdapterHost Start(AdapterOptions options, ILoggerFactory? loggers = null)
    {
        ArgumentNullException.ThrowIfNull(options);
        loggers ??= NullLoggerFactory.Instance;
        ReserveThreadsForMmus();
        var logger = loggers.CreateLogger("MMIAdapterCSharp");
        var shadowRoot = Path.Combine(Path.GetTempPath(), "mmi-adapter-csharp", $"{Environment.ProcessId}-{Guid.NewGuid():N}");
        var catalog = new MmuCatalog(options.MmuRoots, shadowRoot, loggers.CreateLogger("MMIAdapterCSharp.Loading"));
        foreach (var root in catalog.Roots.Where(r => !Directory.Exists(r)))
        {
            logger.LogWarning("The MMU root {Root} does not exist (yet); it is scanned again when it appears.", root);
        }

        catalog.Rescan();
        var bind = ResolveBindAddress(options.Address.Address);
        var sessions = new SessionRegistry();
        var description = new MAdapterDescription(options.Name, Guid.NewGuid().ToString(), MmuLanguages.CSharp, [new MIPAddress(options.Address.Address, options.Address.Port)])
        {
            Properties = new Dictionary<string, string>(StringComparer.Ordinal) { ["MMU roots"] = string.Join(Path.PathSeparator, catalog.Roots), ["Version"] = AdapterInfo.Version },
        };
        var service = new AdapterService(catalog, sessions, options, description, loggers);
        var server = new ThriftServer(new MMIAdapter.AsyncProcessor(service),
            new ThriftServerOptions { Address = bind, Port = options.Address.Port, MaxMessageSize = options.MaxMessageSize },
            loggers.CreateLogger("MMIAdapterCSharp.Connections"));
        server.Bind();
        description.Addresses[0].Port = server.LocalEndpoint.Port;
        server.Start();
        catalog.StartWatching(options.RescanInterval, TimeSpan.FromMilliseconds(300));
        var host = new AdapterHost(options, loggers, catalog, sessions, service, server, shadowRoot);
        logger.LogInformation("Adapter {Id} serves {Count} MMUs on {Address}:{Port}.", description.ID, catalog.Loaded.Count, options.Address.Address, server.LocalEndpoint.Port);
        if (options.Register && options.RegisterAddress != null)
        {
            host._registration = new Registration(options.RegisterAddress, description, options.RegisterCheckInterval, loggers.CreateLogger("MMIAdapterCSharp.Registration"));
            host._registration.Start();
        }

        return host;
    }

    /// <summary>
    /// MMU code is synchronous, so every MMU call in progress holds a pool thread, and one that overruns its budget keeps
    /// holding it. The pool adds threads only slowly (about two per second) beyond its minimum, which is the core count;
    /// a couple of slow MMUs on a 2-core machine would then delay every other call, budgets and replies included.
    /// Raising the minimum lets the pool start threads for them at once.
    /// </summary>
    private static void ReserveThreadsForMmus()
    {
        ThreadPool.GetMinThreads(out var workers, out var completionPorts);
        var wanted = Math.Max(workers, 64 + System.Environment.ProcessorCount);
        if (wanted > workers)
        {
            ThreadPool.SetMinThreads(wanted, completionPorts);
        }
    }

    /// <summary>Rescans the MMU roots now instead of waiting for the file-system watcher.</summary>
    /// <returns>Whether anything changed.</returns>
    public bool Rescan() => Catalog.Rescan();

    private async Task SweepAsync()
    {
        try
        {
            await Service.CloseIdleSessionsAsync().ConfigureAwait(false);
        }
        catch (Exception e)
        {
            _logger.LogError(e, "Closing idle sessions failed.");
        }
    }

    /// <summary>Unregisters, stops serving, closes every session and unloads the MMUs.</summary>
    public async Task StopAsync()
    {
        if (Interlocked.Exchange(ref _stopped, 1) == 1)
        {
            return;
        }

        await _idleSweep.DisposeAsync().ConfigureAwait(false);
        if (_registration != null)
        {
            await _registration.DisposeAsync().ConfigureAwait(false);
        }

        // Running calls finish (or are cancelled after the grace period) before the sessions they use are disposed.
        await Server.StopAsync(Options.ShutdownGracePeriod).ConfigureAwait(false);
        await Service.CloseAllSessionsAsync(Options.ShutdownGracePeriod).ConfigureAwait(false);
        Catalog.Dispose();
        foreach (var mmu in Catalog.Loaded)
        {
            mmu.Retire();
        }

        LoadedMmu.TryDelete(_shadowRoot);
        _logger.LogInformation("Adapter {Id} stopped.", Description.ID);
    }

    /// <inheritdoc/>
    public async ValueTask DisposeAsync() => await StopAsync().ConfigureAwait(false);

    private static IPAddress ResolveBindAddress(string host)
    {
        if (IPAddress.TryParse(host, out var ip))
        {
            return ip;
        }

        if (string.Equals(host, "localhost", StringComparison.OrdinalIgnoreCase))
        {
            return IPAddress.Loopback;
        }

        return Dns.GetHostAddresses(host).FirstOrDefault(a => a.AddressFamily == AddressFamily.InterNetwork)
            ?? throw new SocketException((int)SocketError.HostNotFound);
    }
}
