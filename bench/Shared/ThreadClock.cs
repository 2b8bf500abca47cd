using System.Runtime.InteropServices;

namespace MMI.Bench;

/// <summary>
/// The CPU time the calling thread has used (Linux <c>CLOCK_THREAD_CPUTIME_ID</c>): on a shared machine wall time
/// includes the time other processes hold the core, CPU time does not. Linked into the benchmark programs that need it.
/// </summary>
internal static partial class ThreadClock
{
    private const int ThreadCpuClock = 3;

    /// <summary>Whether the clock is available (Linux only); otherwise the readings are NaN.</summary>
    public static bool Available { get; } = OperatingSystem.IsLinux();

    /// <summary>The thread's CPU time in seconds, or NaN off Linux.</summary>
    public static double Seconds()
    {
        if (!Available)
        {
            return double.NaN;
        }

        return ClockGetTime(ThreadCpuClock, out var time) == 0 ? time.Seconds + (time.Nanoseconds * 1e-9) : double.NaN;
    }

    /// <summary>The thread's CPU time in milliseconds, or NaN off Linux.</summary>
    public static double NowMilliseconds() => Seconds() * 1e3;

    [LibraryImport("libc", EntryPoint = "clock_gettime")]
    private static partial int ClockGetTime(int clock, out TimeSpec time);

    [StructLayout(LayoutKind.Sequential)]
    private struct TimeSpec
    {
        public long Seconds;
        public long Nanoseconds;
    }
}
