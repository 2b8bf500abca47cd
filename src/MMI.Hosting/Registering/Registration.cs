using Microsoft.Extensions.Logging;
using MMICSharp.Clients;
using MMIStandard;

namespace MMIHosting.Registering;

/// <summary>
/// Keeps the adapter registered with the MMI register: registers on start, retries with backoff while the register is
/// down, checks every few seconds on one persistent connection that the register still lists the adapter (a restarted
/// register has forgotten it) and registers again, and unregisters on shutdown.
/// </summary>
internal sealed class Registration : IAsyncDisposable
{
    private static readonly TimeSpan MaxBackoff = TimeSpan.FromSeconds(10);
    private static readonly TimeSpan CallTimeout = TimeSpan.FromSeconds(5);
    private readonly MIPAddress _register;
    private readonly MAdapterDescription _description;
    private readonly TimeSpan _checkInterval;
    private readonly ILogger _logger;
    private readonly CancellationTokenSource _stop = new();
    private readonly MMIRegisterServiceClient _client;
    private Task? _loop;
    private volatile bool _registered;
    private int _failedAttempts;

    public Registration(MIPAddress register, MAdapterDescription description, TimeSpan checkInterval, ILogger logger)
    {
        _register = register;
        _description = description;
        _checkInterval = checkInterval;
        _logger = logger;
        // One persistent connection for registering and every liveness check; the client reconnects after failures.
        _client = new MMIRegisterServiceClient(register, new ThriftClientOptions { ConnectTimeout = CallTimeout, CallTimeout = CallTimeout });
    }

    /// <summary>Whether the register currently lists this adapter (as of the last check).</summary>
    public bool IsRegistered => _registered;

    /// <summary>Number of successful RegisterAdapter calls (more than one after a register restart).</summary>
    public int Registrations { get; private set; }

    /// <summary>
    /// Number of attempts to register or to check the registration that failed (the register unreachable or refusing)
    /// since start: it counts up while the register is down, each attempt after the backoff.
    /// </summary>
    public int FailedAttempts => Volatile.Read(ref _failedAttempts);

    public void Start() => _loop = Task.Run(RunAsync);

    private async Task RunAsync()
    {
        var backoff = TimeSpan.FromMilliseconds(250);
        var failures = 0;
        while (!_stop.IsCancellationRequested)
        {
            try
            {
                // Calls are not cancelled on shutdown (they time out by themselves): a RegisterAdapter cut off in flight could
                // still reach the register after the UnregisterAdapter sent on a new connection, and leave a stale entry.
                if (!_registered || !await IsListedAsync(CancellationToken.None).ConfigureAwait(false))
                {
                    var response = await _client.RegisterAdapter(_description, CancellationToken.None).ConfigureAwait(false);
                    if (!response.Successful)
                    {
                        throw new InvalidOperationException("the register refused: " + string.Join(" ", response.LogData ?? []));
                    }

                    Registrations++;
                    _logger.LogInformation(Registrations == 1 ? "Registered as {Id} with the register at {Register}." : "Registered again as {Id} with the register at {Register} (it had restarted).",
                        _description.ID, $"{_register.Address}:{_register.Port}");
                    _registered = true;
                }

                failures = 0;
                backoff = TimeSpan.FromMilliseconds(250);
                await Task.Delay(_checkInterval, _stop.Token).ConfigureAwait(false);
            }
            catch (Exception) when (_stop.IsCancellationRequested)
            {
                // Stopping: whatever the interrupted call threw, the registration itself is still in place.
                break;
            }
            catch (Exception e)
            {
                _registered = false;
                failures++;
                Interlocked.Increment(ref _failedAttempts);
                if (failures == 1 || failures % 20 == 0)
                {
                    _logger.LogWarning("The register at {Register} cannot be reached ({Message}); retrying every {Delay} s at most.",
                        $"{_register.Address}:{_register.Port}", e.Message, MaxBackoff.TotalSeconds);
                }

                try
                {
                    await Task.Delay(backoff, _stop.Token).ConfigureAwait(false);
                }
                catch (OperationCanceledException)
                {
                    break;
                }

                backoff = TimeSpan.FromTicks(Math.Min(backoff.Ticks * 2, MaxBackoff.Ticks));
            }
        }
    }

    private async Task<bool> IsListedAsync(CancellationToken token)
    {
        var adapters = await _client.GetRegisteredAdapters(string.Empty, token).ConfigureAwait(false);
        return adapters?.Any(a => string.Equals(a.ID, _description.ID, StringComparison.Ordinal)) == true;
    }

    /// <summary>Stops checking and unregisters (best effort: a register that is gone has nothing to forget).</summary>
    public async ValueTask DisposeAsync()
    {
        await _stop.CancelAsync().ConfigureAwait(false);
        if (_loop != null)
        {
            await _loop.ConfigureAwait(false);
        }

        // Unregister even if the last check failed: the register may still list the adapter.
        if (Registrations > 0)
        {
            try
            {
                await _client.UnregisterAdapter(_description).ConfigureAwait(false);
                _logger.LogInformation("Unregistered {Id} from the register.", _description.ID);
            }
            catch (Exception e)
            {
                _logger.LogWarning("Unregistering from the register failed: {Message}", e.Message);
            }
        }

        await _client.DisposeAsync().ConfigureAwait(false);
        _stop.Dispose();
    }
}
