using System.Runtime.InteropServices;

namespace InverseKinematics.Bench;

/// <summary>CPU time of the calling thread (Linux CLOCK_THREAD_CPUTIME_ID): on a shared machine wall time includes
/// the time other processes hold the core, CPU time does not.</summary>
internal static partial class ThreadClock
{
    private const int ThreadCpuClock = 3;

    /// <summary>Whether the clock is available (Linux only); otherwise <see cref="Seconds"/> returns NaN.</summary>
    public static bool Available { get; } = OperatingSystem.IsLinux();

    /// <summary>The thread's CPU time in seconds, or NaN off Linux.</summary>
    public static double Seconds()
    {
        if (!Available)
        {
            return double.NaN;
        }

        _ = ClockGetTime(ThreadCpuClock, out var time);
        return time.Seconds + (time.Nanoseconds * 1e-9);
    }

    [LibraryImport("libc", EntryPoint = "clock_gettime")]
    private static partial int ClockGetTime(int clock, out TimeSpec time);

    [StructLayout(LayoutKind.Sequential)]
    private struct TimeSpec
    {
        public long Seconds;
        public long Nanoseconds;
    }
}
