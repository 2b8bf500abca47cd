using Microsoft.Extensions.Logging;

namespace MMICSharp.Adapter;

/// <summary>Verbosity of <see cref="Logger"/>, from silent to debug.</summary>
public enum Log_level
{
    /// <summary>Nothing is logged.</summary>
    L_SILENT = 0,

    /// <summary>Errors only.</summary>
    L_ERROR = 1,

    /// <summary>Errors and information.</summary>
    L_INFO = 2,

    /// <summary>Everything.</summary>
    L_DEBUG = 3,
}

/// <summary>
/// The logger MOSIM MMUs call (<c>MMICSharp.Adapter.Logger.Log(Log_level.L_INFO, "...")</c>). By default it is silent;
/// a host sets <see cref="Instance"/>, e.g. to one that forwards to its <see cref="ILogger"/>.
/// </summary>
public class Logger
{
    private readonly ILogger? _sink;

    /// <summary>A logger that writes to the console (errors to standard error).</summary>
    public Logger()
    {
    }

    /// <summary>A logger that forwards to <paramref name="sink"/>.</summary>
    public Logger(ILogger sink)
    {
        _sink = sink ?? throw new ArgumentNullException(nameof(sink));
    }

    /// <summary>The logger <see cref="Log"/> writes to. Defaults to a silent console logger.</summary>
    public static Logger Instance { get; set; } = new Logger { Level = Log_level.L_SILENT };

    /// <summary>The most verbose level that is written. Defaults to <see cref="Log_level.L_ERROR"/>.</summary>
    public Log_level Level { get; set; } = Log_level.L_ERROR;

    /// <summary>Writes <paramref name="text"/> through <see cref="Instance"/> if its level allows it.</summary>
    public static void Log(Log_level logLevel, string text)
    {
        Instance.CreateLog(logLevel, text);
    }

    /// <summary>Writes <paramref name="text"/> if <paramref name="logLevel"/> is enabled by <see cref="Level"/>.</summary>
    public void CreateLog(Log_level logLevel, string text)
    {
        if (logLevel == Log_level.L_SILENT || logLevel > Level)
        {
            return;
        }

        switch (logLevel)
        {
            case Log_level.L_ERROR:
                LogError(text);
                break;
            case Log_level.L_INFO:
                LogInfo(text);
                break;
            default:
                LogDebug(text);
                break;
        }
    }

    /// <summary>Writes an error.</summary>
    protected virtual void LogError(string text)
    {
        if (_sink != null)
        {
            _sink.LogError("{Text}", text);
        }
        else
        {
            Console.Error.WriteLine("ERROR: " + text);
        }
    }

    /// <summary>Writes information.</summary>
    protected virtual void LogInfo(string text)
    {
        if (_sink != null)
        {
            _sink.LogInformation("{Text}", text);
        }
        else
        {
            Console.WriteLine("INFO: " + text);
        }
    }

    /// <summary>Writes a debug message.</summary>
    protected virtual void LogDebug(string text)
    {
        if (_sink != null)
        {
            _sink.LogDebug("{Text}", text);
        }
        else
        {
            Console.WriteLine("DEBUG: " + text);
        }
    }
}
