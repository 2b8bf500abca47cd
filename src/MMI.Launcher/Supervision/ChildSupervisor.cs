using System.Diagnostics;
using System.Globalization;
using Microsoft.Extensions.Logging;
using MMILauncher.Environment;
using MMIStandard;

namespace MMILauncher.Supervision;

/// <summary>
/// Starts one adapter or service with MOSIM's contract (<c>&lt;exe&gt; -a ip:port -r registerIp:registerPort
/// [-m "&lt;env&gt;/MMUs/"]</c>), captures its output to <c>Logs/&lt;name&gt;.log</c>, restarts it with exponential
/// backoff when it exits unexpectedly (giving up after a crash loop), and stops it gracefully (SIGTERM, then kill).
/// </summary>
internal sealed class ChildSupervisor : IAsyncDisposable
{
    private readonly ExecutableEntry _entry;
    private readonly EnvironmentLayout _environment;
    private readonly MIPAddress _register;
    private readonly PortAllocator _ports;
    private readonly SupervisionPolicy _policy;
    private readonly ILogger _logger;
    private readonly Queue<string> _tail = new();
    private readonly Queue<DateTime> _failures = new();
    private readonly Lock _lock = new();
    private readonly CancellationTokenSource _stopping = new();
    private Process? _process;
    private StreamWriter? _log;
    private Task? _loop;
    private int _consecutiveFailures;
    private int? _lastExitCode;

    public ChildSupervisor(ExecutableEntry entry, EnvironmentLayout environment, MIPAddress register, PortAllocator ports, SupervisionPolicy policy, ILogger logger)
    {
        _entry = entry;
        _environment = environment;
        _register = register;
        _ports = ports;
        _policy = policy;
        _logger = logger;
        LogFile = Path.Combine(environment.Logs, SafeFileName(entry.Name) + ".log");
    }

    public ExecutableEntry Entry => _entry;

    public ChildState State { get; private set; } = ChildState.Pending;

    /// <summary>The port the child was told to listen on (0 before the first start).</summary>
    public int Port { get; private set; }

    public string Host => _register.Address;

    public int Restarts { get; private set; }

    /// <summary>
    /// Exit code of the child's last process that ended, null while none has: the child's own code, or 128 + the signal
    /// number on Unix when a signal ended it (137 when <see cref="StopAsync"/> had to kill it after SIGTERM).
    /// </summary>
    public int? LastExitCode
    {
        get
        {
            lock (_lock)
            {
                return _lastExitCode;
            }
        }
    }

    public int? ProcessId
    {
        get
        {
            lock (_lock)
            {
                return _process is { HasExited: false } p ? p.Id : null;
            }
        }
    }

    public string LogFile { get; }

    /// <summary>Why the child is <see cref="ChildState.Failed"/> or <see cref="ChildState.CrashLoop"/>.</summary>
    public string? Problem { get; private set; }

    /// <summary>The last lines the child wrote.</summary>
    public IReadOnlyList<string> Tail
    {
        get
        {
            lock (_tail)
            {
                return _tail.ToArray();
            }
        }
    }

    public void Start() => _loop = Task.Run(SuperviseAsync);

    private async Task SuperviseAsync()
    {
        var token = _stopping.Token;
        while (!token.IsCancellationRequested)
        {
            Process process;
            try
            {
                process = Launch();
            }
            catch (Exception e) when (e is System.ComponentModel.Win32Exception or InvalidOperationException or IOException)
            {
                Problem = $"cannot start {_entry.FileName}: {e.Message}";
                _logger.LogError("{Name} cannot be started: {Problem}", _entry.Name, Problem);
                SetState(ChildState.Failed);
                return;
            }

            var started = DateTime.UtcNow;
            try
            {
                // Also waits until the asynchronous output readers have delivered the last lines.
                await process.WaitForExitAsync(token).ConfigureAwait(false);
            }
            catch (OperationCanceledException)
            {
                // StopAsync ends and disposes the process.
                return;
            }

            var exitCode = process.ExitCode;
            RecordExit(exitCode);
            ForgetProcess(process);
            CloseLog($"exited with code {exitCode}");
            if (token.IsCancellationRequested)
            {
                return;
            }

            if (DateTime.UtcNow - started >= _policy.StableAfter)
            {
                _consecutiveFailures = 0;
            }

            _consecutiveFailures++;
            _failures.Enqueue(DateTime.UtcNow);
            while (_failures.Count > 0 && DateTime.UtcNow - _failures.Peek() > _policy.CrashLoopWindow)
            {
                _failures.Dequeue();
            }

            var tail = string.Join(System.Environment.NewLine, Tail.TakeLast(10).Select(l => "    " + l));
            if (_failures.Count >= _policy.CrashLoopLimit)
            {
                Problem = $"exited {_failures.Count} times within {_policy.CrashLoopWindow.TotalSeconds:0} s (last exit code {exitCode}); not restarted. See {LogFile}.";
                _logger.LogError("{Name} is in a crash loop and is not restarted again: {Problem}{NewLine}{Tail}", _entry.Name, Problem, System.Environment.NewLine, tail);
                SetState(ChildState.CrashLoop);
                _ports.Release(Port);
                return;
            }

            var delay = TimeSpan.FromTicks(Math.Min(_policy.MaxRestartDelay.Ticks, _policy.FirstRestartDelay.Ticks << Math.Min(_consecutiveFailures - 1, 20)));
            _logger.LogWarning("{Name} exited unexpectedly with code {Code}; restarting in {Delay} s. Last output:{NewLine}{Tail}",
                _entry.Name, exitCode, delay.TotalSeconds.ToString("0.0", CultureInfo.InvariantCulture), System.Environment.NewLine, tail);
            SetState(ChildState.Restarting);
            try
            {
                await Task.Delay(delay, token).ConfigureAwait(false);
            }
            catch (OperationCanceledException)
            {
                return;
            }

            Restarts++;
        }
    }

    private Process Launch()
    {
        var previous = Port;
        if (previous != 0)
        {
            _ports.Release(previous);
        }

        Port = _ports.Allocate(previous == 0 ? null : previous);
        var info = new ProcessStartInfo(_entry.FileName)
        {
            WorkingDirectory = _entry.Folder,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            RedirectStandardInput = true,
            UseShellExecute = false,
        };
        foreach (var argument in _entry.LeadingArguments)
        {
            info.ArgumentList.Add(argument);
        }

        info.ArgumentList.Add("-a");
        info.ArgumentList.Add($"{_register.Address}:{Port}");
        info.ArgumentList.Add("-r");
        info.ArgumentList.Add($"{_register.Address}:{_register.Port}");
        if (_entry.Kind == ExecutableKind.Adapter)
        {
            info.ArgumentList.Add("-m");
            info.ArgumentList.Add(_environment.Mmus);
        }

        OpenLog(info);
        var process = new Process { StartInfo = info, EnableRaisingEvents = true };
        process.OutputDataReceived += (_, e) => Capture(e.Data);
        process.ErrorDataReceived += (_, e) => Capture(e.Data);
        if (!process.Start())
        {
            throw new InvalidOperationException("the process did not start.");
        }

        process.BeginOutputReadLine();
        process.BeginErrorReadLine();
        lock (_lock)
        {
            _process = process;
        }

        _logger.LogInformation("Started {Kind} {Name} (pid {Pid}) on {Host}:{Port}.", _entry.Kind, _entry.Name, process.Id, _register.Address, Port);
        SetState(ChildState.Running);
        return process;
    }

    private static bool HasExited(Process process)
    {
        try
        {
            return process.HasExited;
        }
        catch (InvalidOperationException)
        {
            // Disposed by the supervision loop, which saw it exit.
            return true;
        }
    }

    /// <summary>Gives back an exited process's handle and pipes; each restart would otherwise keep them until finalisation.</summary>
    private void ForgetProcess(Process process)
    {
        lock (_lock)
        {
            if (ReferenceEquals(_process, process))
            {
                _process = null;
            }
        }

        process.Dispose();
    }

    private void OpenLog(ProcessStartInfo info)
    {
        Directory.CreateDirectory(_environment.Logs);
        var log = new StreamWriter(new FileStream(LogFile, FileMode.Append, FileAccess.Write, FileShare.ReadWrite)) { AutoFlush = true };
        log.WriteLine($"=== {DateTime.UtcNow:u} start: {info.FileName} {string.Join(' ', info.ArgumentList.Select(Quote))}");
        lock (_lock)
        {
            _log = log;
        }
    }

    private void CloseLog(string why)
    {
        lock (_lock)
        {
            _log?.WriteLine($"=== {DateTime.UtcNow:u} {why}");
            _log?.Dispose();
            _log = null;
        }
    }

    private void Capture(string? line)
    {
        if (line == null)
        {
            return;
        }

        lock (_tail)
        {
            _tail.Enqueue(line);
            while (_tail.Count > _policy.TailLines)
            {
                _tail.Dequeue();
            }
        }

        lock (_lock)
        {
            _log?.WriteLine(line);
        }
    }

    private void RecordExit(int exitCode)
    {
        lock (_lock)
        {
            _lastExitCode = exitCode;
        }
    }

    private void SetState(ChildState state)
    {
        State = state;
    }

    /// <summary>Stops the child: SIGTERM, then kill (with its whole process tree) after the stop timeout.</summary>
    public async Task StopAsync()
    {
        if (_stopping.IsCancellationRequested)
        {
            return;
        }

        await _stopping.CancelAsync().ConfigureAwait(false);
        Process? process;
        lock (_lock)
        {
            process = _process;
        }

        if (process != null && !HasExited(process))
        {
            Signals.Terminate(process);
            using var grace = new CancellationTokenSource(_policy.StopTimeout);
            try
            {
                await process.WaitForExitAsync(grace.Token).ConfigureAwait(false);
            }
            catch (OperationCanceledException)
            {
                _logger.LogWarning("{Name} did not stop within {Timeout} s after SIGTERM; killing it.", _entry.Name, _policy.StopTimeout.TotalSeconds);
                process.Kill(entireProcessTree: true);
                await process.WaitForExitAsync().ConfigureAwait(false);
            }
        }

        if (_loop != null)
        {
            await _loop.ConfigureAwait(false);
        }

        if (process != null)
        {
            try
            {
                RecordExit(process.ExitCode);
            }
            catch (InvalidOperationException)
            {
                // The supervision loop saw it exit first and recorded the code before disposing it.
            }

            ForgetProcess(process);
        }

        CloseLog("stopped by the launcher");
        if (Port != 0)
        {
            _ports.Release(Port);
        }

        SetState(ChildState.Stopped);
    }

    public async ValueTask DisposeAsync()
    {
        await StopAsync().ConfigureAwait(false);
        _stopping.Dispose();
    }

    private static string Quote(string argument) => argument.Contains(' ') ? $"\"{argument}\"" : argument;

    private static string SafeFileName(string name) =>
        new(name.Select(c => Path.GetInvalidFileNameChars().Contains(c) || c == ' ' ? '_' : c).ToArray());
}
