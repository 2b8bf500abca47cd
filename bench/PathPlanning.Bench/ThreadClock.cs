using System.Runtime.InteropServices;

namespace PathPlanning.Bench;

/// <summary>The CPU time the calling thread has used (Linux <c>CLOCK_THREAD_CPUTIME_ID</c>), which on a shared machine
/// shows the cost of a call apart from the time the scheduler gave to others; NaN elsewhere.</summary>
internal static partial class ThreadClock
{
    private const int ThreadCpuTimeId = 3;

    public static double NowMilliseconds()
    {
        if (!OperatingSystem.IsLinux())
        {
            return double.NaN;
        }

        return ClockGetTime(ThreadCpuTimeId, out var t) == 0 ? (t.Seconds * 1e3) + (t.Nanoseconds / 1e6) : double.NaN;
    }

    [DllImport("libc", EntryPoint = "clock_gettime")]
    private static extern int ClockGetTime(int clock, out TimeSpec time);

    [StructLayout(LayoutKind.Sequential)]
    private struct TimeSpec
    {
        public long Seconds;
        public long Nanoseconds;
    }
}
