using Microsoft.Extensions.Logging.Abstractions;
using MMI.Tests;
using MMILauncher.Environment;
using MMILauncher.Supervision;
using MMIStandard;

namespace MMI.Launcher.Tests.Supervision;

/// <summary>Supervision of real child processes (bash scripts standing in for adapters).</summary>
public sealed class ChildSupervisorTests : IDisposable
{
    private static readonly SupervisionPolicy Fast = new()
    {
        FirstRestartDelay = TimeSpan.FromMilliseconds(50),
        MaxRestartDelay = TimeSpan.FromMilliseconds(200),
        CrashLoopLimit = 4,
        CrashLoopWindow = TimeSpan.FromSeconds(30),
        StopTimeout = TimeSpan.FromSeconds(1),
    };

    private readonly EnvironmentLayout _environment = new EnvironmentLayout(Path.Combine(Path.GetTempPath(), "mmi-launcher-tests", Guid.NewGuid().ToString("N"))).EnsureCreated();

    public void Dispose() => Directory.Delete(_environment.Root, recursive: true);

    private ChildSupervisor Supervise(string name, string script, SupervisionPolicy? policy = null)
    {
        var folder = Path.Combine(_environment.Adapters, name);
        Directory.CreateDirectory(folder);
        File.WriteAllText(Path.Combine(folder, "run.sh"), script);
        File.WriteAllText(Path.Combine(folder, "description.json"),
            $$"""{ "Name": "{{name}}", "ID": "test:{{name}}/1", "Language": "C#", "ExecutableName": "run.sh", "Author": "t", "Version": "1" }""");
        var entry = ExecutableEntry.Read(folder, ExecutableKind.Adapter);
        return new ChildSupervisor(entry, _environment, new MIPAddress("127.0.0.1", 9009), new PortAllocator(System.Net.IPAddress.Loopback, 20000, 20999), policy ?? Fast, NullLogger.Instance);
    }

    private static readonly TimeSpan Patience = TimeSpan.FromSeconds(20);

    [Fact]
    public async Task A_child_gets_mosims_arguments_and_its_output_goes_to_its_log()
    {
        await using var child = Supervise("Echo", "echo \"args: $@\"\nexec sleep 30\n");
        child.Start();
        await Eventually.HoldsAsync(() => child.Tail.Count > 0, Patience, "the child writes a line");
        Assert.Equal(ChildState.Running, child.State);
        Assert.Equal($"args: -a 127.0.0.1:{child.Port} -r 127.0.0.1:9009 -m {_environment.Mmus}", child.Tail[0]);
        Assert.InRange(child.Port, 20000, 20999);
        await Eventually.HoldsAsync(() => File.Exists(child.LogFile) && ReadShared(child.LogFile).Contains("args: -a"), Patience, "the line reaches the child's log");
    }

    [Fact]
    public async Task A_crashing_child_is_restarted_with_backoff_until_the_crash_loop_limit()
    {
        await using var child = Supervise("Crash", "echo \"crash number $$\"\nexit 3\n");
        child.Start();
        await Eventually.HoldsAsync(() => child.State == ChildState.CrashLoop, Patience, () => $"the child is in a crash loop (state {child.State})");
        Assert.Equal(Fast.CrashLoopLimit - 1, child.Restarts);
        Assert.Contains("exited 4 times", child.Problem);
        Assert.Contains("last exit code 3", child.Problem);
        Assert.Contains(child.Tail, line => line.StartsWith("crash number", StringComparison.Ordinal));
        Assert.Equal(4, ReadShared(child.LogFile).Split("exited with code 3").Length - 1);
    }

    [Fact]
    public async Task Stop_sends_sigterm_and_kills_a_child_that_ignores_it()
    {
        // The polite child gets a stop timeout it never needs, so only a kill after a missed SIGTERM could change its exit code.
        await using var polite = Supervise("Polite", "trap 'echo got TERM; exit 0' TERM\necho ready\nwhile true; do sleep 0.05; done\n", Fast with { StopTimeout = TimeSpan.FromMinutes(1) });
        await using var stubborn = Supervise("Stubborn", "trap '' TERM\necho ready\nwhile true; do sleep 0.05; done\n");
        polite.Start();
        stubborn.Start();
        await Eventually.HoldsAsync(() => polite.Tail.Contains("ready", StringComparer.Ordinal) && stubborn.Tail.Contains("ready", StringComparer.Ordinal), Patience, "both children are ready");
        var politePid = polite.ProcessId!.Value;
        var stubbornPid = stubborn.ProcessId!.Value;

        await polite.StopAsync();
        Assert.Equal(0, polite.LastExitCode); // its TERM trap's exit code: it stopped, it was not killed
        await Eventually.HoldsAsync(() => polite.Tail.Contains("got TERM", StringComparer.Ordinal), Patience, "the polite child's last words reach its tail");
        await stubborn.StopAsync();
        Assert.Equal(ChildState.Stopped, stubborn.State);
        Assert.Equal(128 + 9, stubborn.LastExitCode); // SIGKILL after the stop timeout
        Assert.False(IsAlive(politePid));
        Assert.False(IsAlive(stubbornPid));
    }

    [Fact]
    public async Task A_missing_interpreter_fails_clearly_without_restarts()
    {
        var folder = Path.Combine(_environment.Services, "NoInterpreter");
        Directory.CreateDirectory(folder);
        File.WriteAllText(Path.Combine(folder, "svc.py"), "");
        File.WriteAllText(Path.Combine(folder, "description.json"),
            """{ "Name": "NoInterpreter", "ID": "t:n/1", "Language": "Python", "ExecutableName": "svc.py", "Author": "t", "Version": "1", "Properties": { "Interpreter": "/no/such/python" } }""");
        await using var child = new ChildSupervisor(ExecutableEntry.Read(folder, ExecutableKind.Service), _environment, new MIPAddress("127.0.0.1", 9009),
            new PortAllocator(System.Net.IPAddress.Loopback, 21000, 21100), Fast, NullLogger.Instance);
        child.Start();
        await Eventually.HoldsAsync(() => child.State == ChildState.Failed, Patience, () => $"the child failed (state {child.State})");
        Assert.Contains("/no/such/python", child.Problem);
        Assert.Equal(0, child.Restarts);
    }

    internal static bool IsAlive(int pid)
    {
        try
        {
            using var process = System.Diagnostics.Process.GetProcessById(pid);
            return !process.HasExited;
        }
        catch (ArgumentException)
        {
            return false;
        }
    }

    private static string ReadShared(string path)
    {
        using var stream = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.ReadWrite);
        return new StreamReader(stream).ReadToEnd();
    }
}

/// <summary>Runs alone, because it counts the open file descriptors of the test process.</summary>
[CollectionDefinition(nameof(FileDescriptorCount), DisableParallelization = true)]
public sealed class FileDescriptorCount;

/// <summary>A supervisor that restarts a child many times must give each exited process back.</summary>
[Collection(nameof(FileDescriptorCount))]
public sealed class ChildSupervisorRestartTests : IDisposable
{
    private readonly EnvironmentLayout _environment = new EnvironmentLayout(Path.Combine(Path.GetTempPath(), "mmi-launcher-tests", Guid.NewGuid().ToString("N"))).EnsureCreated();

    public void Dispose() => Directory.Delete(_environment.Root, recursive: true);

    [Fact]
    public async Task Restarting_a_child_many_times_leaves_no_process_handle_or_pipe_open()
    {
        const int restarts = 40;
        var folder = Path.Combine(_environment.Adapters, "Crasher");
        Directory.CreateDirectory(folder);
        File.WriteAllText(Path.Combine(folder, "run.sh"), "exit 1\n");
        File.WriteAllText(Path.Combine(folder, "description.json"),
            """{ "Name": "Crasher", "ID": "test:Crasher/1", "Language": "C#", "ExecutableName": "run.sh", "Author": "t", "Version": "1" }""");
        var policy = new SupervisionPolicy
        {
            FirstRestartDelay = TimeSpan.FromMilliseconds(1),
            MaxRestartDelay = TimeSpan.FromMilliseconds(5),
            CrashLoopLimit = restarts * 10,
            CrashLoopWindow = TimeSpan.FromMinutes(10),
            StopTimeout = TimeSpan.FromSeconds(1),
        };
        var before = OpenFileDescriptors();
        await using (var child = new ChildSupervisor(ExecutableEntry.Read(folder, ExecutableKind.Adapter), _environment, new MIPAddress("127.0.0.1", 9009),
            new PortAllocator(System.Net.IPAddress.Loopback, 21000, 21999), policy, NullLogger.Instance))
        {
            child.Start();
            await Eventually.HoldsAsync(() => child.Restarts >= restarts, TimeSpan.FromSeconds(120), $"the child was restarted {restarts} times");
            await child.StopAsync();
        }

        var after = OpenFileDescriptors();
        Assert.True(after - before < restarts / 4, $"{after - before} more file descriptors are open after {restarts} restarts ({before} before, {after} after)");
    }

    private static int OpenFileDescriptors() => Directory.GetFiles("/proc/self/fd").Length;
}
