using System.Diagnostics;
using System.Text;

namespace MMI.Templates.Tests.Support;

/// <summary>What a dotnet child process did.</summary>
public sealed record ProcessResult(string Command, int ExitCode, string Output)
{
    public override string ToString() => $"{Command} (exit {ExitCode}):\n{Output}";
}

/// <summary>
/// Runs the dotnet CLI as a child process, with a time limit and its whole output kept for the failure message.
/// </summary>
internal static class DotNet
{
    // Variables a test host may carry that would point a child build at the host's MSBuild or package folder,
    // not the one the child's own nuget.config and SDK resolution choose.
    private static readonly string[] HostVariables =
    [
        "MSBuildExtensionsPath", "MSBuildSDKsPath", "MSBUILD_EXE_PATH", "MSBuildLoadMicrosoftTargetsReadOnly", "NUGET_PACKAGES",
    ];

    /// <summary>The dotnet executable the tests run under (the SDK's host), else the one on PATH.</summary>
    public static string Executable
    {
        get
        {
            var host = Environment.GetEnvironmentVariable("DOTNET_HOST_PATH");
            return !string.IsNullOrEmpty(host) && File.Exists(host) ? host : "dotnet";
        }
    }

    /// <summary>Runs <c>dotnet args</c> in <paramref name="workingDirectory"/> and fails the test unless it exits 0.</summary>
    public static ProcessResult Succeed(string workingDirectory, TimeSpan timeout, params string[] args)
    {
        var result = Run(workingDirectory, timeout, args);
        Assert.True(result.ExitCode == 0, result.ToString());
        return result;
    }

    /// <summary>Runs <c>dotnet args</c>; kills the process tree and fails the test when it outlives <paramref name="timeout"/>.</summary>
    public static ProcessResult Run(string workingDirectory, TimeSpan timeout, params string[] args)
    {
        var start = new ProcessStartInfo(Executable)
        {
            WorkingDirectory = workingDirectory,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        foreach (var arg in args)
        {
            start.ArgumentList.Add(arg);
        }

        foreach (var name in HostVariables)
        {
            start.Environment.Remove(name);
        }

        // Build servers and reused MSBuild nodes would outlive the test run and hold files in the temp folders.
        start.Environment["MSBUILDDISABLENODEREUSE"] = "1";
        start.Environment["DOTNET_CLI_USE_MSBUILD_SERVER"] = "0";
        start.Environment["DOTNET_CLI_TELEMETRY_OPTOUT"] = "1";
        start.Environment["DOTNET_NOLOGO"] = "1";
        start.Environment["DOTNET_CLI_UI_LANGUAGE"] = "en";

        var command = "dotnet " + string.Join(' ', args.Select(a => a.Contains(' ', StringComparison.Ordinal) ? $"\"{a}\"" : a));
        var output = new StringBuilder();
        using var process = new Process { StartInfo = start };
        process.OutputDataReceived += (_, e) => Append(output, e.Data);
        process.ErrorDataReceived += (_, e) => Append(output, e.Data);
        var stopwatch = Stopwatch.StartNew();
        process.Start();
        process.BeginOutputReadLine();
        process.BeginErrorReadLine();
        if (!process.WaitForExit(timeout))
        {
            process.Kill(entireProcessTree: true);
            process.WaitForExit();
            Assert.Fail($"{command} did not end within {timeout.TotalSeconds:0} s:\n{Text(output)}");
        }

        // The parameterless wait also waits for the redirected streams to be drained.
        process.WaitForExit();
        return new ProcessResult($"{command} [{stopwatch.Elapsed.TotalSeconds:0.0} s in {workingDirectory}]", process.ExitCode, Text(output));
    }

    private static void Append(StringBuilder output, string? line)
    {
        if (line == null)
        {
            return;
        }

        lock (output)
        {
            output.AppendLine(line);
        }
    }

    private static string Text(StringBuilder output)
    {
        lock (output)
        {
            return output.ToString();
        }
    }
}
