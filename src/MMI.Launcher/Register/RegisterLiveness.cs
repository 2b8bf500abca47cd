using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Abstractions;

namespace MMILauncher.Register;

/// <summary>
/// Checks every registered adapter and service with GetStatus every <see cref="RegisterOptions.LivenessInterval"/>
/// and removes an entry after <see cref="RegisterOptions.MaxConsecutiveFailures"/> failed checks in a row (logged as a
/// warning). All entries of one round are checked at once, each on its entry's persistent connection, so one slow peer
/// delays no other and checking opens no connection per check (a peer that restarted is reconnected to once).
/// </summary>
/// <remarks>
/// A failure is anything but an answer within <see cref="RegisterOptions.CallTimeout"/>: refused or broken connection,
/// timeout, or an error the peer reports. A successful check resets the count, and so does registering again.
/// </remarks>
internal sealed class RegisterLiveness : IAsyncDisposable
{
    private readonly RegisterService _register;
    private readonly RegisterOptions _options;
    private readonly ILogger _logger;
    private readonly TimeProvider _time;
    private readonly CancellationTokenSource _stop = new();
    private Task? _loop;
    private long _rounds;

    /// <summary>Prepares the checks of <paramref name="register"/>; <see cref="Start"/> begins them.</summary>
    /// <param name="register">The register whose entries are checked and removed.</param>
    /// <param name="logger">Receives failed checks and recoveries; silent when null.</param>
    /// <param name="time">Clock for the interval and for <see cref="RegisteredEntryState.LastSeen"/>; the system clock when null.</param>
    public RegisterLiveness(RegisterService register, ILogger? logger = null, TimeProvider? time = null)
    {
        _register = register ?? throw new ArgumentNullException(nameof(register));
        _options = register.Options;
        _logger = logger ?? NullLogger.Instance;
        _time = time ?? TimeProvider.System;
    }

    /// <summary>Rounds of checks completed (for tests and diagnostics).</summary>
    public long Rounds => Interlocked.Read(ref _rounds);

    /// <summary>Starts checking: the first round runs one interval from now, so a peer has time to come up after registering.</summary>
    public void Start()
    {
        if (_loop != null)
        {
            throw new InvalidOperationException("Liveness checking is already started.");
        }

        _loop = Task.Run(RunAsync);
    }

    /// <summary>One round: checks every entry once, at once, and removes those that failed too often.</summary>
    /// <param name="cancellationToken">Ends the round; checks cut short count as neither success nor failure.</param>
    public async Task CheckOnceAsync(CancellationToken cancellationToken = default)
    {
        var entries = _register.Entries();
        await Task.WhenAll(entries.Select(e => CheckAsync(e, cancellationToken))).ConfigureAwait(false);
        Interlocked.Increment(ref _rounds);
    }

    /// <summary>Stops checking and waits for a round under way to end.</summary>
    public async Task StopAsync()
    {
        if (!_stop.IsCancellationRequested)
        {
            await _stop.CancelAsync().ConfigureAwait(false);
        }

        if (_loop != null)
        {
            await _loop.ConfigureAwait(false);
        }
    }

    /// <inheritdoc/>
    public async ValueTask DisposeAsync()
    {
        await StopAsync().ConfigureAwait(false);
        _stop.Dispose();
    }

    private async Task RunAsync()
    {
        using var timer = new PeriodicTimer(_options.LivenessInterval, _time);
        try
        {
            while (await timer.WaitForNextTickAsync(_stop.Token).ConfigureAwait(false))
            {
                try
                {
                    await CheckOnceAsync(_stop.Token).ConfigureAwait(false);
                }
                catch (Exception e) when (!_stop.IsCancellationRequested)
                {
                    // CheckAsync catches per entry; this is a bug guard so one bad round does not end liveness for good.
                    _logger.LogError(e, "A round of liveness checks failed.");
                }
            }
        }
        catch (OperationCanceledException) when (_stop.IsCancellationRequested)
        {
        }
    }

    private async Task CheckAsync(RegisteredEntry entry, CancellationToken cancellationToken)
    {
        var what = entry.Kind == RegisterEntryKind.Adapter ? "Adapter" : "Service";
        try
        {
            await entry.ProbeAsync(cancellationToken).ConfigureAwait(false);
            var failedBefore = entry.ReportSuccess(_time.GetUtcNow());
            if (failedBefore > 0)
            {
                _logger.LogInformation("{Kind} {Id} at {Endpoint} answers again after {Failures} failed check(s).", what, entry.Key.Id, entry.Endpoint, failedBefore);
            }
        }
        catch (Exception) when (cancellationToken.IsCancellationRequested || entry.IsRemoved)
        {
            // Stopping, or the entry left (unregistered) while being checked and its connection was closed.
        }
        catch (Exception e)
        {
            var failures = entry.ReportFailure(e.Message);
            if (failures >= _options.MaxConsecutiveFailures)
            {
                _register.Remove(entry, RegisterRemovalReason.Unreachable,
                    $"{failures} consecutive liveness checks (GetStatus) failed; the last: {e.Message}");
            }
            else
            {
                _logger.LogInformation("{Kind} {Id} at {Endpoint} did not answer GetStatus ({Failures}/{Max}): {Message}", what, entry.Key.Id, entry.Endpoint,
                    failures, _options.MaxConsecutiveFailures, e.Message);
            }
        }
    }
}
