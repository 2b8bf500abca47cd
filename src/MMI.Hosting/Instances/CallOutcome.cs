namespace MMIHosting.Instances;

/// <summary>How one call into an MMU ended.</summary>
public enum CallStatus
{
    /// <summary>The MMU returned.</summary>
    Completed,

    /// <summary>The MMU threw; <see cref="CallOutcome{T}.Error"/> holds the exception.</summary>
    Threw,

    /// <summary>The MMU did not return within the budget; the call is answered and the MMU finishes in the background.</summary>
    TimedOut,

    /// <summary>An earlier call that exceeded its budget is still running, so this one was not started.</summary>
    Busy,

    /// <summary>The caller stopped waiting (it hung up, or the host is stopping); the call was not started, or goes on in the background.</summary>
    Cancelled,

    /// <summary>The instance was disposed (its session closed), so the call was not started.</summary>
    Disposed,
}

/// <summary>The result of a call into an MMU (<see cref="MmuInstance.InvokeAsync{T}(string, Func{MMICSharp.Common.IMotionModelUnitDev, T}, CancellationToken)"/>).</summary>
/// <typeparam name="T">What the MMU method returns.</typeparam>
/// <param name="Status">How the call ended.</param>
/// <param name="Value">What the MMU returned, when <see cref="CallStatus.Completed"/>.</param>
/// <param name="Error">What the MMU threw, when <see cref="CallStatus.Threw"/>.</param>
/// <param name="Elapsed">From the request to the answer.</param>
/// <param name="BusyWith">The overrunning call that made this one <see cref="CallStatus.Busy"/>.</param>
public readonly record struct CallOutcome<T>(CallStatus Status, T? Value, Exception? Error, TimeSpan Elapsed, string? BusyWith);

/// <summary>Counts how MMU calls of one host ended other than normally, for <c>GetStatus</c>.</summary>
public sealed class MmuCallStatistics
{
    private long _threw;
    private long _timedOut;
    private long _busy;
    private long _cancelled;

    /// <summary>Calls in which the MMU threw.</summary>
    public long Threw => Interlocked.Read(ref _threw);

    /// <summary>Calls answered without the MMU's result because it overran its budget.</summary>
    public long TimedOut => Interlocked.Read(ref _timedOut);

    /// <summary>Calls not started because an earlier one was still overrunning.</summary>
    public long Busy => Interlocked.Read(ref _busy);

    /// <summary>Calls whose caller hung up (or the host stopped) before they were answered.</summary>
    public long Cancelled => Interlocked.Read(ref _cancelled);

    internal void Count(CallStatus status)
    {
        switch (status)
        {
            case CallStatus.Threw:
                Interlocked.Increment(ref _threw);
                break;
            case CallStatus.TimedOut:
                Interlocked.Increment(ref _timedOut);
                break;
            case CallStatus.Busy:
                Interlocked.Increment(ref _busy);
                break;
            case CallStatus.Cancelled:
                Interlocked.Increment(ref _cancelled);
                break;
        }
    }
}
