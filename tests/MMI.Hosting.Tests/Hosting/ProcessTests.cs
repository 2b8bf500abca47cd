using System.Diagnostics;
using MMI.Hosting.Tests.Support;
using MMI.Tests;
using MMICSharp.Common.Communication;
using MMIHosting.Adapter;
using MMIStandard;

namespace MMI.Hosting.Tests.Hosting;

/// <summary>The adapter as MOSIM's launcher starts it: a separate process with -a/-r/-m.</summary>
public sealed class ProcessTests
{
    [Fact]
    public async Task Started_with_mosim_flags_it_registers_serves_and_unregisters_on_sigterm()
    {
        await using var register = FakeRegister.Start();
        using var root = FixturePackages.CreateRoot(FixturePackages.Scripted);
        // Port 0: the adapter binds a port the system chooses and registers the one it got; the calls below go there.
        using var process = StartAdapter($"-a 127.0.0.1:0 -r 127.0.0.1:{register.Port} -m \"{root.Path}\"");
        try
        {
            await Eventually.HoldsAsync(() => register.Adapters.Count == 1, TimeSpan.FromSeconds(20), () => "the adapter process registers; its output: " + process.Output());
            var adapter = register.Adapters.Values.Single();
            var port = adapter.Addresses[0].Port;
            Assert.NotEqual(0, port);
            // The console logger writes from its own thread, so the line may follow the registration.
            await Eventually.HoldsAsync(() => process.Output().Contains($"MMUs on 127.0.0.1:{port}.", StringComparison.Ordinal), TimeSpan.FromSeconds(20),
                () => $"the adapter logs that it serves on port {port}; its output: {process.Output()}");

            using var client = new MMIAdapter.Client(await ThriftConnection.OpenAsync(adapter.Addresses[0]));
            await Sessions.OpenAsync(client, "scene:avatar", FixturePackages.ScriptedId);
            var state = Postures.State("avatar");
            await client.AssignInstruction(Postures.Instruction("i-1", ("Steps", "2")), state, FixturePackages.ScriptedId, "scene:avatar");
            await client.DoStep(0.1, state, FixturePackages.ScriptedId, "scene:avatar");
            var end = await client.DoStep(0.1, state, FixturePackages.ScriptedId, "scene:avatar");
            Assert.Contains(end.Events, e => string.Equals(e.Type, mmiConstants.MSimulationEvent_End, StringComparison.Ordinal));
        }
        finally
        {
            Signal(process, "TERM");
        }

        Assert.True(process.WaitForExit(15000), "the adapter did not stop on SIGTERM");
        Assert.Equal(0, process.ExitCode);
        Assert.Empty(register.Adapters);
        Assert.Contains("Unregistered", process.Output());
    }

    [Fact]
    public void A_port_in_use_is_a_clear_error()
    {
        var busy = new System.Net.Sockets.TcpListener(System.Net.IPAddress.Loopback, 0);
        busy.Start();
        try
        {
            var port = ((System.Net.IPEndPoint)busy.LocalEndpoint).Port;
            using var process = StartAdapter($"-a 127.0.0.1:{port} --no-register");
            // The wait includes the end of the output, so the message is complete.
            Assert.True(process.WaitForExit(20000));
            Assert.Equal(AdapterCommandLine.BindError, process.ExitCode);
            Assert.Contains($"Cannot listen on 127.0.0.1:{port}", process.Output());
        }
        finally
        {
            busy.Stop();
        }
    }

    private static CapturedProcess StartAdapter(string arguments)
    {
        var dll = RepositoryPaths.BuiltExecutable("src/Adapter.CSharp", "MMIAdapterCSharp");
        var info = new ProcessStartInfo("dotnet", $"\"{dll}\" {arguments}")
        {
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        return new CapturedProcess(Process.Start(info)!);
    }

    private static void Signal(Process process, string signal)
    {
        if (!process.HasExited)
        {
            Process.Start("kill", $"-{signal} {process.Id}")!.WaitForExit();
        }
    }
}

/// <summary>A child process whose output is collected as it runs.</summary>
internal sealed class CapturedProcess : IDisposable
{
    private readonly System.Text.StringBuilder _output = new();

    public CapturedProcess(Process process)
    {
        Process = process;
        process.OutputDataReceived += (_, e) => Append(e.Data);
        process.ErrorDataReceived += (_, e) => Append(e.Data);
        process.BeginOutputReadLine();
        process.BeginErrorReadLine();
    }

    public Process Process { get; }

    public int Id => Process.Id;

    public bool HasExited => Process.HasExited;

    public int ExitCode => Process.ExitCode;

    public bool WaitForExit(int milliseconds)
    {
        var exited = Process.WaitForExit(milliseconds);
        if (exited)
        {
            Process.WaitForExit();
        }

        return exited;
    }

    public string Output()
    {
        lock (_output)
        {
            return _output.ToString();
        }
    }

    private void Append(string? line)
    {
        if (line != null)
        {
            lock (_output)
            {
                _output.AppendLine(line);
            }
        }
    }

    public void Dispose()
    {
        if (!Process.HasExited)
        {
            Process.Kill(entireProcessTree: true);
        }

        Process.Dispose();
    }

    public static implicit operator Process(CapturedProcess captured) => captured.Process;
}
