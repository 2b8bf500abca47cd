using System.Diagnostics;
using MMIHosting.Loading;
using MMICSharp.Common;

namespace MMIHosting.Sessions;

/// <summary>How one call into an MMU ended.</summary>
internal enum CallStatus
{
    /// <summary>The MMU returned.</summary>
    Completed,

    /// <summary>The MMU threw; <see cref="CallOutcome{T}.Error"/> holds the exception.</summary>
    Threw,

    /// <summary>The MMU did not return within the budget; the call is answered and the MMU finishes in the background.</summary>
    TimedOut,

    /// <summary>An earlier call that exceeded its budget is still running, so this one was not started.</summary>
    Busy,
}

/// <summary>The result of <see cref="MmuInstance.InvokeAsync{T}"/>.</summary>
internal readonly record struct CallOutcome<T>(CallStatus Status, T? Value, Exception? Error, TimeSpan Elapsed, string? BusyWith);

/// <summary>
/// One MMU object created for one avatar of one session. Calls into it are serialised (MMUs are not thread-safe) and
/// run under a time budget: a call that overruns is answered without its result while the MMU finishes in the
/// background, and further calls are refused until it does.
/// </summary>
internal sealed class MmuInstance
{
    private readonly SemaphoreSlim _gate = new(1, 1);
    private volatile string? _overrunningCall;
    private int _released;

    public MmuInstance(LoadedMmu mmu, IMotionModelUnitDev unit, string instanceId)
    {
        Mmu = mmu;
        Unit = unit;
        InstanceId = instanceId;
    }

    public LoadedMmu Mmu { get; }

    public IMotionModelUnitDev Unit { get; }

    public string InstanceId { get; }

    public string MmuId => Mmu.ID;

    /// <summary>Set once Initialize returned successfully.</summary>
    public volatile bool IsInitialized;

    /// <summary>ID of the instruction last assigned, for the Reference of events the adapter raises on the MMU's behalf.</summary>
    public volatile string? CurrentInstructionId;

    /// <summary>
    /// Runs <paramref name="call"/> on the MMU, holding the scene's read lock so a concurrent PushScene never changes the
    /// scene under it.
    /// </summary>
    /// <param name="method">Name of the MMI method, for messages.</param>
    /// <param name="call">The call.</param>
    /// <param name="budget">How long the caller waits; <see cref="Timeout.InfiniteTimeSpan"/> runs the call inline without a budget.</param>
    /// <param name="scene">The session's scene.</param>
    public async Task<CallOutcome<T>> InvokeAsync<T>(string method, Func<IMotionModelUnitDev, T> call, TimeSpan budget, SceneSession scene)
    {
        var started = Stopwatch.GetTimestamp();
        if (budget == Timeout.InfiniteTimeSpan)
        {
            await _gate.WaitAsync().ConfigureAwait(false);
            try
            {
                return Run(call, scene, started);
            }
            finally
            {
                _gate.Release();
            }
        }

        if (!await _gate.WaitAsync(budget).ConfigureAwait(false))
        {
            return new CallOutcome<T>(CallStatus.Busy, default, null, Stopwatch.GetElapsedTime(started), _overrunningCall ?? "another call");
        }

        var work = Task.Run(() => Run(call, scene, started));
        _ = work.ContinueWith(static (_, state) =>
        {
            var instance = (MmuInstance)state!;
            instance._overrunningCall = null;
            instance._gate.Release();
        }, this, CancellationToken.None, TaskContinuationOptions.ExecuteSynchronously, TaskScheduler.Default);

        var remaining = budget - Stopwatch.GetElapsedTime(started);
        try
        {
            return await work.WaitAsync(remaining > TimeSpan.Zero ? remaining : TimeSpan.Zero).ConfigureAwait(false);
        }
        catch (TimeoutException)
        {
            if (!work.IsCompleted)
            {
                _overrunningCall = method;
            }

            return new CallOutcome<T>(CallStatus.TimedOut, default, null, Stopwatch.GetElapsedTime(started), null);
        }
    }

    private CallOutcome<T> Run<T>(Func<IMotionModelUnitDev, T> call, SceneSession scene, long started)
    {
        scene.EnterRead();
        try
        {
            var value = call(Unit);
            return new CallOutcome<T>(CallStatus.Completed, value, null, Stopwatch.GetElapsedTime(started), null);
        }
        catch (Exception e)
        {
            return new CallOutcome<T>(CallStatus.Threw, default, e, Stopwatch.GetElapsedTime(started), null);
        }
        finally
        {
            scene.ExitRead();
        }
    }

    /// <summary>Gives the instance back to its package (once), so a retired package can unload.</summary>
    public void Release()
    {
        if (Interlocked.Exchange(ref _released, 1) == 0)
        {
            Mmu.Release();
        }
    }
}
