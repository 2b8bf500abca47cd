using System.Net;
using System.Net.Sockets;
using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Abstractions;
using MMIHosting.Server;
using MMIStandard;

namespace MMILauncher.Register;

/// <summary>
/// Hosts the MMI register: a <see cref="ThriftServer"/> (TBufferedTransport + TCompactProtocol, as MOSIM peers
/// expect) serving <see cref="RegisterService"/>, plus its <see cref="RegisterLiveness"/> checks.
/// </summary>
/// <example>
/// <code>
/// await using var register = RegisterServer.Start(new RegisterOptions(), loggerFactory);
/// register.Changed += (_, change) =&gt; table.Refresh();
/// var snapshot = await register.GetSnapshotAsync();
/// </code>
/// </example>
internal sealed class RegisterServer : IAsyncDisposable
{
    private readonly ThriftServer _server;
    private readonly ILogger _logger;
    private int _stopped;

    private RegisterServer(RegisterService register, RegisterLiveness liveness, ThriftServer server, MIPAddress address, ILogger logger)
    {
        Register = register;
        Liveness = liveness;
        _server = server;
        Address = address;
        _logger = logger;
    }

    /// <summary>
    /// Raised after an adapter or service was added, updated or removed (see <see cref="RegisterService.Changed"/> for
    /// the threading rules).
    /// </summary>
    public event EventHandler<RegisterChange>? Changed
    {
        add => Register.Changed += value;
        remove => Register.Changed -= value;
    }

    /// <summary>
    /// Where clients reach the register: the bound endpoint, with the port the system chose for port 0, and with
    /// 127.0.0.1 (::1) in place of the any-address, which is not an address to connect to.
    /// </summary>
    public MIPAddress Address { get; }

    /// <summary>The register itself (entries, MMU cache, snapshots, events).</summary>
    public RegisterService Register { get; }

    /// <summary>The liveness checks of the entries.</summary>
    public RegisterLiveness Liveness { get; }

    /// <summary>Binds <see cref="RegisterOptions.Endpoint"/>, starts serving and starts the liveness checks.</summary>
    /// <param name="options">Endpoint, liveness and cache settings; defaults (127.0.0.1:9009) when null.</param>
    /// <param name="loggerFactory">Source of the loggers of the register, its liveness checks and its server; silent when null.</param>
    /// <param name="time">Clock for timestamps, the cache and the check interval; the system clock when null.</param>
    /// <exception cref="InvalidOperationException">The endpoint cannot be bound (e.g. another register runs on it).</exception>
    public static RegisterServer Start(RegisterOptions? options = null, ILoggerFactory? loggerFactory = null, TimeProvider? time = null)
    {
        options ??= new RegisterOptions();
        options.Validate();
        loggerFactory ??= NullLoggerFactory.Instance;
        var logger = loggerFactory.CreateLogger("MMILauncher.Register");
        var register = new RegisterService(options, logger, time);
        var processor = new MMIRegisterService.AsyncProcessor(register, loggerFactory.CreateLogger<MMIRegisterService.AsyncProcessor>());
        var server = new ThriftServer(processor, new ThriftServerOptions { Address = options.Endpoint.Address, Port = options.Endpoint.Port },
            loggerFactory.CreateLogger<ThriftServer>());
        try
        {
            server.Start();
        }
        catch (SocketException e)
        {
            register.Dispose();
            throw new InvalidOperationException(
                $"The register cannot listen on {options.Endpoint}: {e.Message}" +
                (e.SocketErrorCode == SocketError.AddressAlreadyInUse ? " (is another register running there?)" : string.Empty), e);
        }

        var bound = server.LocalEndpoint;
        var host = bound.Address.Equals(IPAddress.Any) ? IPAddress.Loopback
            : bound.Address.Equals(IPAddress.IPv6Any) ? IPAddress.IPv6Loopback
            : bound.Address;
        var address = new MIPAddress(host.ToString(), bound.Port);
        var liveness = new RegisterLiveness(register, logger, time);
        liveness.Start();
        logger.LogInformation("The MMI register listens on {Address}:{Port}.", address.Address, address.Port);
        return new RegisterServer(register, liveness, server, address, logger);
    }

    /// <summary>The register right now, with the MMU list of its last query (see <see cref="RegisterService.Snapshot"/>).</summary>
    public RegisterSnapshot Snapshot() => Register.Snapshot();

    /// <summary>The register right now, with a current MMU list (see <see cref="RegisterService.GetSnapshotAsync"/>).</summary>
    /// <param name="cancellationToken">Cancels the MMU query.</param>
    public Task<RegisterSnapshot> GetSnapshotAsync(CancellationToken cancellationToken = default) => Register.GetSnapshotAsync(cancellationToken);

    /// <summary>
    /// Stops the liveness checks, stops serving (open connections are closed) and closes the register's connections
    /// to its entries. Registered peers are not told; they notice when their own checks of the register fail.
    /// Safe to call more than once.
    /// </summary>
    public async Task StopAsync()
    {
        if (Interlocked.Exchange(ref _stopped, 1) != 0)
        {
            return;
        }

        await Liveness.DisposeAsync().ConfigureAwait(false);
        await _server.DisposeAsync().ConfigureAwait(false);
        Register.Dispose();
        _logger.LogInformation("The MMI register at {Address}:{Port} stopped.", Address.Address, Address.Port);
    }

    /// <inheritdoc/>
    public async ValueTask DisposeAsync() => await StopAsync().ConfigureAwait(false);
}
