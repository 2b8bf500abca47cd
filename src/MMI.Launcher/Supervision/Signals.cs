using System.Diagnostics;
using System.Runtime.InteropServices;

namespace MMILauncher.Supervision;

/// <summary>Asks a child process to stop the way a terminal would (SIGTERM), which .NET's <see cref="Process"/> cannot.</summary>
internal static class Signals
{
    private const int SigTerm = 15;

    /// <summary>Sends SIGTERM on Unix; on Windows there is no equivalent for console children, so nothing is sent and the caller's kill timeout applies.</summary>
    /// <returns>Whether a signal was sent.</returns>
    public static bool Terminate(Process process)
    {
        if (OperatingSystem.IsWindows())
        {
            return false;
        }

        try
        {
            return !process.HasExited && Kill(process.Id, SigTerm) == 0;
        }
        catch (InvalidOperationException)
        {
            return false;
        }
    }

    [DllImport("libc", EntryPoint = "kill", SetLastError = true)]
    private static extern int Kill(int pid, int signal);
}
