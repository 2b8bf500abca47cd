using System.Globalization;
using Microsoft.Extensions.Logging;
using MMICoSimulation.Output;
using MMICoSimulation.Running;
using MMICoSimulation.Scenarios;
using MMICSharp.Clients;
using MMIHosting.CommandLine;
using MMILauncher.Hosting;
using MMIStandard;
using Spectre.Console;

namespace MMICli.Commands;

/// <summary><c>mmi run</c>: a scenario over Thrift against a register, or against an environment started here.</summary>
internal static class RunCommand
{
    public static async Task<int> RunAsync(string scenarioPath, MIPAddress? register, string? environment, string output, TextWriter console, TextWriter error, CancellationToken token)
    {
        if (environment is not null && !Directory.Exists(environment))
        {
            await error.WriteLineAsync($"The environment {environment} does not exist; lay one out with `mmi-launcher env init`.").ConfigureAwait(false);
            return 1;
        }

        Scenario scenario;
        try
        {
            scenario = Scenario.Load(scenarioPath);
        }
        catch (Exception e) when (e is not OperationCanceledException)
        {
            // Whatever the scenario loader throws is a problem with the file, reported without a stack trace.
            await error.WriteLineAsync($"The scenario {scenarioPath} cannot be read: {e.Message}").ConfigureAwait(false);
            return 1;
        }

        if (environment is null)
        {
            return await RunAgainstAsync(scenario, register ?? new MIPAddress("127.0.0.1", 9009), output, console, error, token).ConfigureAwait(false);
        }

        using var loggers = CommonOptions.ConsoleLoggers(LogLevel.Warning, timestamps: false);
        await console.WriteLineAsync($"Starting the environment {Path.GetFullPath(environment)} …").ConfigureAwait(false);
        var host = LauncherHost.Start(new LauncherOptions { Environment = environment, RegisterAddress = new MIPAddress("127.0.0.1", 0) }, loggers);
        try
        {
            var mmus = await WaitForMmusAsync(host.RegisterAddress, TimeSpan.FromSeconds(60), token).ConfigureAwait(false);
            await console.WriteLineAsync($"The register at {host.RegisterAddress.Address}:{host.RegisterAddress.Port} offers {mmus} MMUs.").ConfigureAwait(false);
            return await RunAgainstAsync(scenario, host.RegisterAddress, output, console, error, token).ConfigureAwait(false);
        }
        catch (TimeoutException e)
        {
            await error.WriteLineAsync(e.Message).ConfigureAwait(false);
            return 1;
        }
        finally
        {
            await host.DisposeAsync().ConfigureAwait(false);
        }
    }

    /// <summary>
    /// Adapters register a few seconds after the launcher starts them; the run waits until the register's MMU list
    /// is non-empty and has not changed for a second, so a scenario never starts against half an environment.
    /// </summary>
    private static async Task<int> WaitForMmusAsync(MIPAddress address, TimeSpan timeout, CancellationToken token)
    {
        var register = new MMIRegisterServiceClient(address);
        await using var registerScope = register.ConfigureAwait(false);
        var deadline = DateTime.UtcNow + timeout;
        var last = "";
        var stableSince = DateTime.UtcNow;
        while (true)
        {
            var offered = "";
            var count = 0;
            try
            {
                var available = await register.GetAvailableMMUs(string.Empty, token).ConfigureAwait(false);
                count = available.Count;
                offered = string.Join(",", available.Select(m => $"{m.Key.ID}@{string.Join('+', (m.Value ?? []).Select(a => $"{a.Address}:{a.Port}"))}").Order(StringComparer.Ordinal));
            }
            catch (MmiConnectionException)
            {
                // The register is still starting.
            }

            if (!string.Equals(offered, last, StringComparison.Ordinal))
            {
                last = offered;
                stableSince = DateTime.UtcNow;
            }
            else if (count > 0 && DateTime.UtcNow - stableSince >= TimeSpan.FromSeconds(1))
            {
                return count;
            }

            if (DateTime.UtcNow > deadline)
            {
                if (count > 0)
                {
                    return count;
                }

                throw new TimeoutException($"No adapter of the environment offered an MMU within {timeout.TotalSeconds:0} s; see the environment's Logs folder.");
            }

            await Task.Delay(200, token).ConfigureAwait(false);
        }
    }

    private static async Task<int> RunAgainstAsync(Scenario scenario, MIPAddress register, string output, TextWriter console, TextWriter error, CancellationToken token)
    {
        RunResult result;
        try
        {
            result = await RunWithProgressAsync(scenario, register, console, token).ConfigureAwait(false);
        }
        catch (MmiConnectionException e)
        {
            // The engine reports failures inside a run in its result; a register that does not answer fails before that.
            await error.WriteLineAsync($"No register answers at {e.Host}:{e.Port}: {e.Message}").ConfigureAwait(false);
            return 1;
        }

        // Written also after a failure: what was produced up to it is what a person needs to find the cause.
        RunOutputFiles? files = null;
        if (result.Recordings.Count > 0)
        {
            files = RunOutputs.Write(result.Recordings, output, scenario.Name);
        }

        await console.WriteAsync(Summary(result, files)).ConfigureAwait(false);
        if (!result.Succeeded)
        {
            await error.WriteLineAsync($"The run failed: {result.Error}").ConfigureAwait(false);
            return 1;
        }

        return 0;
    }

    private static async Task<RunResult> RunWithProgressAsync(Scenario scenario, MIPAddress register, TextWriter console, CancellationToken token)
    {
        RunResult result;
        if (!Console.IsOutputRedirected && ReferenceEquals(console, Console.Out))
        {
            result = await AnsiConsole.Progress()
                .Columns(new TaskDescriptionColumn(), new ProgressBarColumn(), new PercentageColumn(), new ElapsedTimeColumn())
                .StartAsync(async context =>
                {
                    // Spectre reads descriptions as markup; a name with brackets must not be taken for a style.
                    var task = context.AddTask(Markup.Escape(scenario.Name), maxValue: 1);
                    var progress = new ImmediateProgress<RunProgress>(p =>
                    {
                        task.MaxValue = Math.Max(1, p.MaxFrames);
                        task.Value = p.Frame;
                        task.Description = Markup.Escape($"{scenario.Name} {p.Time.ToString("0.00", CultureInfo.InvariantCulture)} s {string.Join(", ", p.RunningInstructions)}".TrimEnd());
                    });
                    var finished = await ScenarioRunner.RunAsync(scenario, register, null, progress, token).ConfigureAwait(false);
                    task.Value = task.MaxValue;
                    return finished;
                }).ConfigureAwait(false);
        }
        else
        {
            var printer = new PlainProgressPrinter(console);
            result = await ScenarioRunner.RunAsync(scenario, register, null, new ImmediateProgress<RunProgress>(printer.Show), token).ConfigureAwait(false);
        }

        return result;
    }

    public static string Summary(RunResult result, RunOutputFiles? files)
    {
        var events = result.Recordings.SelectMany(r => r.Events).ToArray();
        var instructions = events.Select(e => e.InstructionId).Distinct(StringComparer.Ordinal).Count();
        var lines = new List<string>
        {
            $"Scenario {result.ScenarioName}: {(result.Succeeded ? "succeeded" : "FAILED")}",
            $"  Instructions: {instructions}",
            $"  Events:       {events.Length}",
            $"  Frames:       {result.Frames}",
            $"  Wall time:    {result.WallTime.TotalSeconds.ToString("0.00", CultureInfo.InvariantCulture)} s",
        };
        if (files is null)
        {
            lines.Add("  Files:        none (nothing was recorded)");
        }
        else
        {
            lines.Add("  Files:");
            lines.AddRange(files.All.Select(f => "    " + Path.GetFullPath(f)));
        }

        return string.Join('\n', lines) + "\n";
    }
}

/// <summary>Calls back on the reporting thread, in order; <see cref="Progress{T}"/> would post to the thread pool and reorder.</summary>
internal sealed class ImmediateProgress<T>(Action<T> report) : IProgress<T>
{
    public void Report(T value) => report(value);
}

/// <summary>Progress for redirected output: a line per simulated second and whenever the running instructions change.</summary>
internal sealed class PlainProgressPrinter(TextWriter output)
{
    private int _lastSecond = -1;
    private string? _lastRunning;

    public void Show(RunProgress progress)
    {
        var running = string.Join(", ", progress.RunningInstructions);
        var second = (int)Math.Floor(progress.Time);
        if (second == _lastSecond && string.Equals(running, _lastRunning, StringComparison.Ordinal))
        {
            return;
        }

        _lastSecond = second;
        _lastRunning = running;
        output.WriteLine(string.Create(CultureInfo.InvariantCulture, $"frame {progress.Frame}/{progress.MaxFrames}  t={progress.Time:0.00} s  running: {(running.Length == 0 ? "-" : running)}"));
    }
}
