using System.Diagnostics;
using Microsoft.Extensions.Logging.Abstractions;
using MMI.Tests;
using MMICSharp.Clients;
using MMILauncher.Environment;
using MMILauncher.Hosting;
using MMIStandard;

namespace MMI.Cli.Tests.Samples;

/// <summary>samples/CoSimClient runs as a process against an environment with the real bundled adapter.</summary>
public sealed class CoSimClientTests
{
    [Fact]
    public async Task The_sample_nods_through_the_register_and_prints_the_neck_angle_per_frame()
    {
        using var temp = new TempFolder();
        var environment = temp.Combine("Environment");
        EnvironmentLayout.InitializeFrom(Path.Combine(RepositoryPaths.Artifacts, "Environment"), environment, overwrite: false);
        await using var host = LauncherHost.Start(new LauncherOptions
        {
            Environment = environment,
            RegisterAddress = new MIPAddress("127.0.0.1", 0),
            FirstChildPort = 24500,
        }, NullLoggerFactory.Instance);
        await WaitForNodAndShakeAsync(host.RegisterAddress, TimeSpan.FromSeconds(40));

        var client = RepositoryPaths.BuiltExecutable("samples/CoSimClient", "cosim-client");
        var start = new ProcessStartInfo("dotnet") { UseShellExecute = false, RedirectStandardOutput = true, RedirectStandardError = true };
        foreach (var arg in new[] { client, "--register", $"{host.RegisterAddress.Address}:{host.RegisterAddress.Port}" })
        {
            start.ArgumentList.Add(arg);
        }

        using var process = Process.Start(start)!;
        var stdout = process.StandardOutput.ReadToEndAsync();
        var stderr = process.StandardError.ReadToEndAsync();
        using var timeout = new CancellationTokenSource(TimeSpan.FromSeconds(60));
        try
        {
            await process.WaitForExitAsync(timeout.Token);
        }
        catch (OperationCanceledException)
        {
            process.Kill(entireProcessTree: true);
            Assert.Fail($"cosim-client did not end within 60 s: {await stdout}");
        }

        var lines = (await stdout).Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
        Assert.True(process.ExitCode == 0, $"exit {process.ExitCode}: {await stderr}");
        var frames = lines.Where(l => l.StartsWith("frame", StringComparison.Ordinal)).ToArray();
        Assert.True(frames.Length > 5, string.Join('\n', lines));
        Assert.All(frames, f => Assert.Contains("neck x=", f));
        Assert.EndsWith("end", frames[^1]);
        Assert.Equal("end", lines[^1]);
        // The neck moved: not every frame prints the same angles.
        Assert.True(frames.Select(f => f[f.IndexOf("neck", StringComparison.Ordinal)..].Replace("end", "").Replace("start", "").Replace("ready", "").Trim()).Distinct(StringComparer.Ordinal).Count() > 3);
    }

    private static async Task WaitForNodAndShakeAsync(MIPAddress address, TimeSpan timeout)
    {
        await using var register = new MMIRegisterServiceClient(address);
        await Eventually.HoldsAsync(async () => (await register.GetAvailableMMUs("")).Keys.Any(d => string.Equals(d.ID, "mmi.net:NodAndShake/1.0", StringComparison.Ordinal)), timeout,
            "the register offers NodAndShake");
    }
}
