using System.Collections.Concurrent;
using Microsoft.Extensions.Logging;

namespace MMILauncher.Hosting;

/// <summary>
/// Writes the launcher's own log to a file and keeps the latest warnings for the status table. Used when the table is
/// redrawn in place on a terminal, where console log lines would tear it.
/// </summary>
internal sealed class FileLoggerProvider : ILoggerProvider
{
    private readonly StreamWriter _writer;
    private readonly ConcurrentQueue<string> _recentWarnings = new();
    private readonly LogLevel _minimum;

    public FileLoggerProvider(string path, LogLevel minimum)
    {
        Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(path))!);
        _writer = new StreamWriter(new FileStream(path, FileMode.Append, FileAccess.Write, FileShare.ReadWrite)) { AutoFlush = true };
        _minimum = minimum;
        LogPath = path;
    }

    public string LogPath { get; }

    /// <summary>The last few warnings and errors, newest last.</summary>
    public IReadOnlyList<string> RecentWarnings => _recentWarnings.ToArray();

    public ILogger CreateLogger(string categoryName) => new FileLogger(this, categoryName);

    public void Dispose() => _writer.Dispose();

    private void Write(LogLevel level, string category, string message, Exception? exception)
    {
        var line = $"{DateTime.Now:yyyy-MM-dd HH:mm:ss.fff} {level,-11} {category}: {message}";
        lock (_writer)
        {
            _writer.WriteLine(line);
            if (exception != null)
            {
                _writer.WriteLine(exception);
            }
        }

        if (level >= LogLevel.Warning)
        {
            _recentWarnings.Enqueue($"{DateTime.Now:HH:mm:ss} {message.Split('\n')[0]}");
            while (_recentWarnings.Count > 3)
            {
                _recentWarnings.TryDequeue(out _);
            }
        }
    }

    private sealed class FileLogger(FileLoggerProvider provider, string category) : ILogger
    {
        public IDisposable? BeginScope<TState>(TState state) where TState : notnull => null;

        public bool IsEnabled(LogLevel logLevel) => logLevel >= provider._minimum && logLevel != LogLevel.None;

        public void Log<TState>(LogLevel logLevel, EventId eventId, TState state, Exception? exception, Func<TState, Exception?, string> formatter)
        {
            if (IsEnabled(logLevel))
            {
                provider.Write(logLevel, category, formatter(state, exception), exception);
            }
        }
    }
}
