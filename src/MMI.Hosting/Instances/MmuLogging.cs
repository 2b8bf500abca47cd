using Microsoft.Extensions.Logging;
using MMICSharp.Adapter;

namespace MMIHosting.Instances;

/// <summary>
/// Routes MOSIM's static <see cref="MMICSharp.Adapter.Logger"/> (which MMUs call as <c>MMICSharp.Adapter.Logger.Log(...)</c>) to the
/// logging of the host that runs the calling MMU, naming the MMU and its session. The logger is process-wide, so the
/// host is found from the call: every MMU call runs with its instance's logger in an <see cref="AsyncLocal{T}"/>.
/// </summary>
internal static class MmuLogging
{
    private static readonly AsyncLocal<Target?> CurrentCall = new();
    private static readonly Lock InstallLock = new();
    private static volatile ILogger? _fallback;

    /// <summary>
    /// Installs the routing logger as <see cref="MMICSharp.Adapter.Logger.Instance"/> unless the process has set its own, and makes
    /// <paramref name="fallback"/> the target of log calls made outside any MMU call (e.g. an MMU's own threads).
    /// </summary>
    public static void Install(ILogger fallback)
    {
        lock (InstallLock)
        {
            _fallback = fallback;
            var current = Logger.Instance;
            if (current is RoutingLogger || (current.GetType() == typeof(Logger) && current.Level == Log_level.L_SILENT))
            {
                Logger.Instance = current as RoutingLogger ?? new RoutingLogger();
            }
        }
    }

    /// <summary>Runs <paramref name="call"/> with <paramref name="logger"/> (for the MMU of <paramref name="session"/>) as the target of MOSIM's Logger.</summary>
    public static T With<T>(ILogger logger, string session, Func<T> call)
    {
        var previous = CurrentCall.Value;
        CurrentCall.Value = new Target(logger, session);
        try
        {
            return call();
        }
        finally
        {
            CurrentCall.Value = previous;
        }
    }

    private sealed class RoutingLogger : Logger
    {
        public RoutingLogger()
        {
            // The host's logging decides what is written; MOSIM's level filter lets everything through.
            Level = Log_level.L_DEBUG;
        }

        protected override void LogError(string text) => Write(LogLevel.Error, text);

        protected override void LogInfo(string text) => Write(LogLevel.Information, text);

        protected override void LogDebug(string text) => Write(LogLevel.Debug, text);

        private static void Write(LogLevel level, string text)
        {
            if (CurrentCall.Value is { } call)
            {
                call.Logger.Log(level, "Session {Session}: {Text}", call.Session, text);
            }
            else
            {
                _fallback?.Log(level, "{Text}", text);
            }
        }
    }

    private sealed record Target(ILogger Logger, string Session);
}
