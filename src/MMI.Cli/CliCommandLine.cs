using System.CommandLine;
using System.Globalization;
using Microsoft.Extensions.Logging;
using MMICli.Commands;
using MMICoSimulation.Output;
using MMICSharp.Manifests;
using MMIHosting.CommandLine;
using MMIPackaging;
using MMIPackaging.Manifests;
using MMIStandard;

namespace MMICli;

/// <summary>The <c>mmi</c> command line: <c>run</c>, <c>simulate</c>, <c>info</c>, <c>validate</c> and <c>pack</c>.</summary>
public static class CliCommandLine
{
    private static readonly MIPAddress DefaultRegister = new("127.0.0.1", 9009);

    /// <summary>Builds the root command with the <c>run</c>, <c>simulate</c>, <c>info</c>, <c>validate</c> and <c>pack</c> verbs.</summary>
    /// <returns>The command, ready to parse arguments.</returns>
    public static RootCommand Build()
    {
        var root = new RootCommand("mmi: run task scenarios over MMI, simulate one MMU in-process, inspect, validate and pack MMU packages.");
        root.Subcommands.Add(RunCommandLine());
        root.Subcommands.Add(SimulateCommandLine());
        root.Subcommands.Add(InfoCommandLine());
        root.Subcommands.Add(ValidateCommandLine());
        root.Subcommands.Add(PackCommandLine());
        return root;
    }

    /// <summary>Parses <paramref name="args"/> and runs the verb they name.</summary>
    /// <param name="args">The process arguments.</param>
    /// <returns>The process exit code.</returns>
    public static Task<int> RunAsync(string[] args) =>
        Build().Parse(args).InvokeAsync(new InvocationConfiguration { ProcessTerminationTimeout = null });

    private static TextWriter Out(ParseResult parse) => parse.InvocationConfiguration.Output;

    private static TextWriter Err(ParseResult parse) => parse.InvocationConfiguration.Error;

    private static Option<string> OutOption() => new("--out")
    {
        Description = "Folder the BVH, CSV, events log and HTML viewer are written to.",
        HelpName = "DIR",
        DefaultValueFactory = _ => "out",
    };

    private static Command RunCommandLine()
    {
        var scenario = new Argument<string>("SCENARIO") { Description = "The scenario file (JSON)." };
        var register = CommonOptions.Address("--register", "The register to run against, ip:port.", DefaultRegister, listen: false);
        var env = new Option<string?>("--env") { Description = "Start the launcher on this environment folder for the run and stop it afterwards (instead of --register).", HelpName = "DIR" };
        var output = OutOption();
        var command = new Command("run", "Run a task scenario over Thrift through a register and write the motion (BVH, CSV, events, HTML viewer).")
        {
            scenario, register, env, output,
        };
        command.Validators.Add(result =>
        {
            if (result.GetResult(register) is { Implicit: false } && result.GetResult(env) is { Implicit: false })
            {
                result.AddError("Give either --register or --env, not both.");
            }
        });
        command.SetAction((parse, token) => RunCommand.RunAsync(parse.GetValue(scenario)!, parse.GetValue(register), parse.GetValue(env), parse.GetValue(output)!, Out(parse), Err(parse), token));
        return command;
    }

    private static Command SimulateCommandLine()
    {
        var package = new Argument<string>("PACKAGE") { Description = "An MMU package (folder or .zip), or a folder of packages (then --motion-type picks one)." };
        var set = PropertyOption("--set", "An instruction property, key=value; repeat for several (for example --set Response=1).");
        var init = PropertyOption("--init", "A property passed to the MMU's Initialize, key=value; repeat for several.");
        var duration = new Option<double>("--duration") { Description = "Simulated seconds at most; the run ends earlier when the MMU raises 'end'.", HelpName = "s", DefaultValueFactory = _ => 20 };
        // No DefaultValueFactory: help would print 1/30 as 0.03333333333333333.
        var dt = new Option<double?>("--dt") { Description = "Seconds per step. [default: 1/30]", HelpName = "s" };
        var motionType = new Option<string?>("--motion-type") { Description = "The motion type of the MMU to run when PACKAGE holds several." };
        var output = OutOption();
        var command = new Command("simulate", "Step one MMU in this process, without adapter or network (like fmpy simulate), and write the same outputs as run.")
        {
            package, set, init, duration, dt, motionType, output,
        };
        command.SetAction(parse => SimulateAsync(parse, new SimulateOptions(
            parse.GetValue(package)!,
            ParseProperties(parse.GetValue(set) ?? []),
            parse.GetValue(duration),
            parse.GetValue(dt) ?? 1.0 / 30,
            parse.GetValue(motionType),
            ParseProperties(parse.GetValue(init) ?? [])), parse.GetValue(output)!));
        return command;
    }

    private static Option<string[]> PropertyOption(string name, string description)
    {
        var option = new Option<string[]>(name)
        {
            Description = description,
            HelpName = "key=value",
            AllowMultipleArgumentsPerToken = false,
            Arity = ArgumentArity.ZeroOrMore,
        };
        option.Validators.Add(result =>
        {
            foreach (var token in result.Tokens.Where(t => !t.Value.Contains('=', StringComparison.Ordinal) || t.Value.StartsWith('=')))
            {
                result.AddError($"{name} expects key=value; got '{token.Value}'.");
            }
        });
        return option;
    }

    internal static Dictionary<string, string> ParseProperties(IEnumerable<string> pairs)
    {
        var properties = new Dictionary<string, string>(StringComparer.Ordinal);
        foreach (var pair in pairs)
        {
            var cut = pair.IndexOf('=', StringComparison.Ordinal);
            // A later --set of the same key wins, as with environment variables.
            properties[pair[..cut]] = pair[(cut + 1)..];
        }

        return properties;
    }

    private static async Task<int> SimulateAsync(ParseResult parse, SimulateOptions options, string output)
    {
        using var loggers = CommonOptions.ConsoleLoggers(LogLevel.Warning, timestamps: false);
        SimulationOutcome outcome;
        var watch = System.Diagnostics.Stopwatch.StartNew();
        try
        {
            outcome = await InProcessSimulator.RunAsync(options, loggers.CreateLogger("mmi.simulate")).ConfigureAwait(false);
        }
        catch (SimulationSetupException e)
        {
            await Err(parse).WriteLineAsync(e.Message).ConfigureAwait(false);
            return 1;
        }

        var recording = outcome.Recording;
        var files = RunOutputs.Write([recording], output, outcome.Mmu.Name);
        var console = Out(parse);
        var steps = recording.Frames.Count - 1;
        await console.WriteLineAsync($"{outcome.Mmu.Name} ({outcome.Mmu.ID}): {(outcome.Error != null ? "FAILED" : outcome.Ended ? "ended" : "did not end")} after {steps} steps ({(steps * options.Dt).ToString("0.###", CultureInfo.InvariantCulture)} s simulated, {watch.Elapsed.TotalSeconds.ToString("0.00", CultureInfo.InvariantCulture)} s wall time).").ConfigureAwait(false);
        await console.WriteLineAsync($"  Events: {(recording.Events.Count == 0 ? "none" : string.Join(", ", recording.Events.Select(e => string.Create(CultureInfo.InvariantCulture, $"{e.Type}@{e.Frame}"))))}").ConfigureAwait(false);
        await console.WriteLineAsync("  Files:").ConfigureAwait(false);
        foreach (var file in files.All)
        {
            await console.WriteLineAsync("    " + Path.GetFullPath(file)).ConfigureAwait(false);
        }

        if (outcome.Error != null)
        {
            await Err(parse).WriteLineAsync(outcome.Error).ConfigureAwait(false);
            return 1;
        }

        if (!outcome.Ended)
        {
            await Err(parse).WriteLineAsync($"The MMU did not raise 'end' within {options.Duration.ToString("0.###", CultureInfo.InvariantCulture)} s; raise --duration if it needs longer.").ConfigureAwait(false);
            return 2;
        }

        return 0;
    }

    private static Command InfoCommandLine()
    {
        var package = new Argument<string>("PACKAGE") { Description = "An MMU package: a folder or a .zip." };
        var command = new Command("info", "Show an MMU package's manifest, parameters, events and files.") { package };
        command.SetAction(parse =>
        {
            var path = parse.GetValue(package)!;
            try
            {
                Out(parse).Write(PackageInfo.Render(MmuPackage.Open(path)));
                return 0;
            }
            catch (Exception e) when (e is MmuPackageException or ManifestException)
            {
                Err(parse).WriteLine(e.Message);
                Err(parse).WriteLine($"Run `mmi validate {path}` for every problem.");
                return 1;
            }
        });
        return command;
    }

    private static Option<bool> NoLoadOption() => new("--no-load")
    {
        Description = "Skip the load test (loading the MMU as the adapter does, then constructor, Initialize and one DoStep).",
    };

    private static Option<double> TimeoutOption()
    {
        var option = new Option<double>("--timeout")
        {
            Description = "Seconds the load test may take before it counts as hanging.",
            HelpName = "s",
            DefaultValueFactory = _ => ValidationOptions.DefaultTimeout.TotalSeconds,
        };
        option.Validators.Add(result =>
        {
            if (result.GetValueOrDefault<double>() is not (> 0 and <= 3600))
            {
                result.AddError("--timeout must be more than 0 and at most 3600 seconds.");
            }
        });
        return option;
    }

    private static Command ValidateCommandLine()
    {
        var path = new Argument<string>("PACKAGE|FILE") { Description = "A description.json file, or an MMU package (folder or .zip)." };
        var format = new Option<string>("--format") { Description = "Output format: text or json.", DefaultValueFactory = _ => "text" };
        format.AcceptOnlyFromAmong("text", "json");
        var noLoad = NoLoadOption();
        var timeout = TimeoutOption();
        var command = new Command("validate", "Check a manifest or package (manifest, layout, media files, and a load test of the MMU) and list every error and warning with file, line and field; the exit code is the number of errors.")
        {
            path, format, noLoad, timeout,
        };
        command.SetAction(async (parse, token) =>
        {
            var target = parse.GetValue(path)!;
            if (!File.Exists(target) && !Directory.Exists(target))
            {
                await Err(parse).WriteLineAsync($"{target}: no such file or folder.").ConfigureAwait(false);
                return 1;
            }

            var problems = await ValidateCommand.ValidateAsync(target, new ValidationOptions(!parse.GetValue(noLoad), TimeSpan.FromSeconds(parse.GetValue(timeout)))).ConfigureAwait(false);
            await Out(parse).WriteAsync(string.Equals(parse.GetValue(format), "json", StringComparison.Ordinal) ? PackageValidation.RenderJson(problems, target) : PackageValidation.RenderText(problems, target)).ConfigureAwait(false);
            return problems.Count(p => p.Severity == ManifestSeverity.Error);
        });
        return command;
    }

    private static Command PackCommandLine()
    {
        var folder = new Argument<string>("FOLDER") { Description = "The package folder: description.json at the top, or one root folder holding it; the zip keeps the layout." };
        var output = new Option<string?>("--out") { Description = "The zip to write. [default: ./<Name>-<Version>.zip from the manifest]", HelpName = "FILE.zip" };
        var force = new Option<bool>("--force") { Description = "Replace the zip if it exists." };
        var noLoad = NoLoadOption();
        var timeout = TimeoutOption();
        var command = new Command("pack", "Validate a package folder like validate and, if it has no error, write it as a deterministic zip (same files, same bytes); the exit code is the number of errors.")
        {
            folder, output, force, noLoad, timeout,
        };
        command.SetAction(parse => PackCommand.RunAsync(
            parse.GetValue(folder)!,
            parse.GetValue(output),
            parse.GetValue(force),
            new ValidationOptions(!parse.GetValue(noLoad), TimeSpan.FromSeconds(parse.GetValue(timeout))),
            Out(parse),
            Err(parse)));
        return command;
    }
}
