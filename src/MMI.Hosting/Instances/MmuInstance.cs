using System.Diagnostics;
using Microsoft.Extensions.Logging;
using MMICSharp.Common;
using MMIHosting.Loading;
using MMIHosting.Sessions;
using MMIStandard;

namespace MMIHosting.Instances;

/// <summary>
/// One MMU object created for one avatar of one session by <see cref="MmuInstanceFactory"/>. Calls into it are
/// serialised (MMUs are not thread-safe) and run under a time budget: a call that overruns is answered without its
/// result while the MMU finishes in the background, and further calls are answered <see cref="CallStatus.Busy"/>
/// until it does. A call whose caller stops waiting (the client hung up, the host stops) is not started, or is no
/// longer waited for. Every call holds the scene's read lock, so a PushScene never changes the scene during a call.
/// </summary>
public sealed class MmuInstance : IAsyncDisposable
{
    private readonly SemaphoreSlim _gate = new(1, 1);
    private readonly MmuCallStatistics _statistics;
    private readonly ILogger _logger;
    private volatile string? _overrunningCall;
    private volatile bool _initialized;
    private volatile bool _disposed;
    private volatile string? _currentInstructionId;
    private int _released;

    internal MmuInstance(LoadedMmu mmu, IMotionModelUnitDev unit, SceneSession scene, SessionId session, MmuInstanceOptions options, MmuCallStatistics statistics, ILogger logger)
    {
        Mmu = mmu;
        Unit = unit;
        Scene = scene;
        Session = session;
        Options = options;
        InstanceId = Guid.NewGuid().ToString();
        _statistics = statistics;
        _logger = logger;
    }

    /// <summary>The package the instance was created from.</summary>
    public LoadedMmu Mmu { get; }

    /// <summary>The MMU's ID (its description's).</summary>
    public string MmuId => Mmu.ID;

    /// <summary>A unique id of this instance (what LoadMMUs answers).</summary>
    public string InstanceId { get; }

    /// <summary>The session the instance belongs to.</summary>
    public SessionId Session { get; }

    /// <summary>The scene the instance reads.</summary>
    public SceneSession Scene { get; }

    /// <summary>The budgets and services the instance was created with.</summary>
    public MmuInstanceOptions Options { get; }

    /// <summary>Whether <see cref="InitializeAsync"/> succeeded (and no Dispose came since).</summary>
    public bool IsInitialized => _initialized;

    /// <summary>Whether the instance was disposed (its session closed).</summary>
    public bool IsDisposed => _disposed;

    /// <summary>ID of the instruction last assigned, for the Reference of events the host raises on the MMU's behalf.</summary>
    public string? CurrentInstructionId
    {
        get => _currentInstructionId;
        set => _currentInstructionId = value;
    }

    internal IMotionModelUnitDev Unit { get; }

    /// <summary>
    /// Initializes the MMU as every host does: a fresh intermediate skeleton built from <paramref name="avatar"/> as its
    /// <c>SkeletonAccess</c>, then the MMU's <c>Initialize</c>, under the call budget.
    /// </summary>
    /// <param name="avatar">The avatar the MMU animates.</param>
    /// <param name="properties">The initialisation properties; none when null.</param>
    /// <param name="cancellation">Stops waiting for the MMU.</param>
    /// <param name="budget">How long Initialize may take; the call budget when null.</param>
    /// <returns>How Initialize ended; <see cref="IsInitialized"/> is set when it succeeded.</returns>
    /// <exception cref="ArgumentException">The avatar description cannot be turned into a skeleton.</exception>
    public async Task<CallOutcome<MBoolResponse>> InitializeAsync(MAvatarDescription avatar, Dictionary<string, string>? properties, CancellationToken cancellation = default, TimeSpan? budget = null)
    {
        ArgumentNullException.ThrowIfNull(avatar);
        IntermediateSkeleton skeleton;
        try
        {
            skeleton = new IntermediateSkeleton();
            skeleton.InitializeAnthropometry(avatar);
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            throw new ArgumentException($"The avatar description '{avatar.AvatarID}' cannot be used to build a skeleton: {e.Message}", nameof(avatar), e);
        }

        var outcome = await InvokeAsync("Initialize", unit =>
        {
            unit.SkeletonAccess = skeleton;
            return unit.Initialize(avatar, properties ?? []);
        }, budget ?? Options.CallBudget, cancellation).ConfigureAwait(false);
        _initialized = outcome is { Status: CallStatus.Completed, Value.Successful: true };
        return outcome;
    }

    /// <summary>Runs an MMU method under its budget: the step budget for <c>DoStep</c>, the call budget for everything else.</summary>
    /// <typeparam name="T">What the method returns.</typeparam>
    /// <param name="method">The MMI method's name, for messages and the budget.</param>
    /// <param name="call">The call.</param>
    /// <param name="cancellation">Stops waiting (the caller hung up, or the host stops).</param>
    /// <returns>How the call ended.</returns>
    public Task<CallOutcome<T>> InvokeAsync<T>(string method, Func<IMotionModelUnitDev, T> call, CancellationToken cancellation = default) =>
        InvokeAsync(method, call, string.Equals(method, "DoStep", StringComparison.Ordinal) ? Options.StepBudget : Options.CallBudget, cancellation);

    /// <summary>Runs an MMU method under an explicit budget.</summary>
    /// <typeparam name="T">What the method returns.</typeparam>
    /// <param name="method">The MMI method's name, for messages.</param>
    /// <param name="call">The call.</param>
    /// <param name="budget">How long the caller waits; <see cref="Timeout.InfiniteTimeSpan"/> runs the call inline without a budget.</param>
    /// <param name="cancellation">Stops waiting (the caller hung up, or the host stops).</param>
    /// <returns>How the call ended.</returns>
    public async Task<CallOutcome<T>> InvokeAsync<T>(string method, Func<IMotionModelUnitDev, T> call, TimeSpan budget, CancellationToken cancellation = default)
    {
        ArgumentNullException.ThrowIfNull(call);
        var started = Stopwatch.GetTimestamp();
        if (_disposed)
        {
            return new CallOutcome<T>(CallStatus.Disposed, default, null, TimeSpan.Zero, null);
        }

        try
        {
            if (budget == Timeout.InfiniteTimeSpan)
            {
                await _gate.WaitAsync(cancellation).ConfigureAwait(false);
                try
                {
                    return _disposed ? new CallOutcome<T>(CallStatus.Disposed, default, null, Stopwatch.GetElapsedTime(started), null) : Count(Run(call, started));
                }
                finally
                {
                    _gate.Release();
                }
            }

            if (!await _gate.WaitAsync(budget, cancellation).ConfigureAwait(false))
            {
                return Count(new CallOutcome<T>(CallStatus.Busy, default, null, Stopwatch.GetElapsedTime(started), _overrunningCall ?? "another call"));
            }
        }
        catch (OperationCanceledException) when (cancellation.IsCancellationRequested)
        {
            return Count(new CallOutcome<T>(CallStatus.Cancelled, default, null, Stopwatch.GetElapsedTime(started), null));
        }

        if (_disposed)
        {
            _gate.Release();
            return new CallOutcome<T>(CallStatus.Disposed, default, null, Stopwatch.GetElapsedTime(started), null);
        }

        var work = Task.Run(() => Run(call, started), CancellationToken.None);
        _ = work.ContinueWith(static (_, state) =>
        {
            var instance = (MmuInstance)state!;
            instance._overrunningCall = null;
            instance._gate.Release();
        }, this, CancellationToken.None, TaskContinuationOptions.ExecuteSynchronously, TaskScheduler.Default);

        var remaining = budget - Stopwatch.GetElapsedTime(started);
        try
        {
            return Count(await work.WaitAsync(remaining > TimeSpan.Zero ? remaining : TimeSpan.Zero, cancellation).ConfigureAwait(false));
        }
        catch (TimeoutException)
        {
            if (!work.IsCompleted)
            {
                _overrunningCall = method;
            }

            return Count(new CallOutcome<T>(CallStatus.TimedOut, default, null, Stopwatch.GetElapsedTime(started), null));
        }
        catch (OperationCanceledException) when (cancellation.IsCancellationRequested)
        {
            if (!work.IsCompleted)
            {
                _overrunningCall = method + " (whose caller stopped waiting)";
            }

            return Count(new CallOutcome<T>(CallStatus.Cancelled, default, null, Stopwatch.GetElapsedTime(started), null));
        }
    }

    /// <summary>Marks the MMU as not initialized (after an MMI <c>Dispose</c> call, which keeps the instance).</summary>
    internal void ResetInitialized() => _initialized = false;

    private CallOutcome<T> Count<T>(CallOutcome<T> outcome)
    {
        _statistics.Count(outcome.Status);
        return outcome;
    }

    private CallOutcome<T> Run<T>(Func<IMotionModelUnitDev, T> call, long started)
    {
        Scene.EnterRead();
        try
        {
            var value = MmuLogging.With(_logger, Session.ToString(), () => call(Unit));
            return new CallOutcome<T>(CallStatus.Completed, value, null, Stopwatch.GetElapsedTime(started), null);
        }
        catch (Exception e)
        {
            return new CallOutcome<T>(CallStatus.Threw, default, e, Stopwatch.GetElapsedTime(started), null);
        }
        finally
        {
            Scene.ExitRead();
        }
    }

    /// <summary>
    /// Ends the instance: the MMU's <c>Dispose</c> (under the call budget, after a call still running), its service
    /// connections, and the instance is given back to its package — whatever the MMU does — so a retired package can
    /// unload. Later calls are answered <see cref="CallStatus.Disposed"/>.
    /// </summary>
    /// <param name="budget">How long Dispose (and a call still running before it) may take; the call budget when null.</param>
    /// <returns>How the MMU's Dispose ended.</returns>
    public async Task<CallOutcome<MBoolResponse>> CloseAsync(TimeSpan? budget = null)
    {
        if (_disposed)
        {
            return new CallOutcome<MBoolResponse>(CallStatus.Disposed, default, null, TimeSpan.Zero, null);
        }

        var outcome = await InvokeAsync("Dispose", unit =>
        {
            _disposed = true;
            try
            {
                return unit.Dispose([]);
            }
            finally
            {
                (unit.ServiceAccess as IDisposable)?.Dispose();
            }
        }, budget ?? Options.CallBudget).ConfigureAwait(false);
        _disposed = true;
        _initialized = false;
        if (outcome.Status != CallStatus.Completed)
        {
            _logger.LogWarning("Disposing MMU '{MmuId}' of session {Session} did not complete: {Status} {Message}", MmuId, Session, outcome.Status, outcome.Error?.Message ?? outcome.BusyWith);
        }

        Release();
        return outcome;
    }

    /// <inheritdoc/>
    public async ValueTask DisposeAsync() => await CloseAsync().ConfigureAwait(false);

    private void Release()
    {
        if (Interlocked.Exchange(ref _released, 1) == 0)
        {
            Mmu.Release();
        }
    }
}
