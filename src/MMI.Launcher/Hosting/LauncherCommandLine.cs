using System.CommandLine;
using System.Runtime.InteropServices;
using Microsoft.Extensions.Logging;
using MMICSharp.Clients;
using MMIHosting.CommandLine;
using MMILauncher.Environment;
using MMILauncher.Status;
using MMIStandard;

namespace MMILauncher.Hosting;

/// <summary>The <c>mmi-launcher</c> command line: <c>run</c>, <c>status</c> and <c>env init</c>.</summary>
public static class LauncherCommandLine
{
    private static readonly MIPAddress DefaultRegister = new("127.0.0.1", 9009);

    /// <summary>Builds the root command with the <c>run</c>, <c>status</c> and <c>env</c> verbs.</summary>
    /// <returns>The command, ready to parse arguments.</returns>
    public static RootCommand Build()
    {
        var root = new RootCommand("mmi-launcher: hosts the MMI register and starts, supervises and registers the adapters and services of an MMI environment.");
        root.Subcommands.Add(RunCommand());
        root.Subcommands.Add(StatusCommand());
        root.Subcommands.Add(EnvCommand());
        return root;
    }

    /// <summary>Parses <paramref name="args"/> and runs the verb they name.</summary>
    /// <param name="args">The process arguments.</param>
    /// <returns>The process exit code.</returns>
    public static Task<int> RunAsync(string[] args) =>
        Build().Parse(args).InvokeAsync(new InvocationConfiguration { ProcessTerminationTimeout = null });

    private static Option<string> EnvironmentOption(string description, Func<string> defaultValue) => new("--env")
    {
        Description = description,
        DefaultValueFactory = _ => defaultValue(),
    };

    private static MIPAddress Value(ParseResult parse, Option<MIPAddress?> option, MIPAddress fallback) => parse.GetValue(option) ?? fallback;

    private static Command RunCommand()
    {
        var env = EnvironmentOption("The environment folder (Adapters/, Services/, MMUs/); created if missing.", () => "Environment");
        var address = CommonOptions.Address("--address", "Where the register listens, ip:port (port 0 picks a free one).", DefaultRegister, listen: true);
        var logLevel = CommonOptions.LogLevel();
        var command = new Command("run", "Start the register and every adapter and service of the environment, show a live status table, stop everything on Ctrl+C.")
        {
            env, address, logLevel,
        };
        command.SetAction((parse, token) => RunEnvironmentAsync(parse.GetValue(env)!, Value(parse, address, DefaultRegister), parse.GetValue(logLevel), token));
        return command;
    }

    private static Command StatusCommand()
    {
        var register = CommonOptions.Address("--register", "The register to ask, ip:port.", DefaultRegister, listen: false);
        var json = new Option<bool>("--json") { Description = "Print JSON instead of the table." };
        var command = new Command("status", "Ask a running register for its adapters, services and MMUs and print the status table.") { register, json };
        command.SetAction(async (parse, token) =>
        {
            var collector = new StatusCollector(Value(parse, register, DefaultRegister));
            await using var collectorScope = collector.ConfigureAwait(false);
            try
            {
                var snapshot = await collector.CollectAsync(token: token).ConfigureAwait(false);
                await Console.Out.WriteAsync(parse.GetValue(json) ? StatusTable.RenderJson(snapshot) : StatusTable.Render(snapshot)).ConfigureAwait(false);
                return 0;
            }
            catch (MmiConnectionException e)
            {
                await Console.Error.WriteLineAsync($"No register answers at {e.Host}:{e.Port}: {e.Message}").ConfigureAwait(false);
                return 1;
            }
        });
        return command;
    }

    private static Command EnvCommand()
    {
        var folder = new Argument<string>("DIR") { Description = "Where to lay out the environment.", DefaultValueFactory = _ => "Environment" };
        var force = new Option<bool>("--force") { Description = "Overwrite files that exist." };
        var init = new Command("init", "Lay out an environment with the bundled C# adapter and MMUs.") { folder, force };
        init.SetAction(parse =>
        {
            try
            {
                var target = parse.GetValue(folder)!;
                var written = EnvironmentLayout.InitializeFromBundle(target, parse.GetValue(force));
                Console.Out.WriteLine($"Environment {Path.GetFullPath(target)}: {written} files written (Adapters/, Services/, MMUs/).");
                return 0;
            }
            catch (Exception e) when (e is DirectoryNotFoundException or IOException or UnauthorizedAccessException)
            {
                Console.Error.WriteLine(e.Message);
                return 1;
            }
        });
        return new Command("env", "Manage environment folders.") { init };
    }

    private static async Task<int> RunEnvironmentAsync(string environment, MIPAddress address, LogLevel level, CancellationToken token)
    {
        var inPlace = !Console.IsOutputRedirected;
        var layout = new EnvironmentLayout(environment).EnsureCreated();
        using var file = new FileLoggerProvider(Path.Combine(layout.Logs, "launcher.log"), level);
        using var loggers = LoggerFactory.Create(builder =>
        {
            builder.SetMinimumLevel(level);
            builder.AddProvider(file);
            if (!inPlace)
            {
                builder.AddMmiConsole();
            }
        });
        using var stop = CancellationTokenSource.CreateLinkedTokenSource(token);
        using var sigint = PosixSignalRegistration.Create(PosixSignal.SIGINT, context => { context.Cancel = true; stop.Cancel(); });
        using var sigterm = PosixSignalRegistration.Create(PosixSignal.SIGTERM, context => { context.Cancel = true; stop.Cancel(); });

        LauncherHost host;
        try
        {
            host = LauncherHost.Start(new LauncherOptions { Environment = environment, RegisterAddress = address }, loggers);
        }
        catch (System.Net.Sockets.SocketException e)
        {
            await Console.Error.WriteLineAsync($"The register cannot listen on {address.Address}:{address.Port}: {e.Message}").ConfigureAwait(false);
            return 3;
        }

        await using (host.ConfigureAwait(false))
        {
            var collector = new StatusCollector(host.RegisterAddress);
            await using var collectorScope = collector.ConfigureAwait(false);
            var printer = new LiveStatusPrinter(Console.Out, inPlace);
            while (!stop.IsCancellationRequested)
            {
                try
                {
                    var snapshot = await host.SnapshotAsync(collector, stop.Token).ConfigureAwait(false);
                    printer.Show(inPlace ? snapshot with { Problems = [.. snapshot.Problems, .. file.RecentWarnings] } : snapshot);
                    await Task.Delay(TimeSpan.FromSeconds(1), stop.Token).ConfigureAwait(false);
                }
                catch (OperationCanceledException)
                {
                    break;
                }
                catch (MmiConnectionException e)
                {
                    await Console.Error.WriteLineAsync($"The status cannot be read from the register: {e.Message}").ConfigureAwait(false);
                }
            }

            await Console.Out.WriteLineAsync("Stopping every adapter and service …").ConfigureAwait(false);
            await host.StopAsync().ConfigureAwait(false);
        }

        await Console.Out.WriteLineAsync("Stopped.").ConfigureAwait(false);
        return 0;
    }
}
