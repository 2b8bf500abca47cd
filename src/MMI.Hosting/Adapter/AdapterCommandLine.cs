using System.CommandLine;
using System.Globalization;
using System.Net.Sockets;
using System.Runtime.InteropServices;
using Microsoft.Extensions.Logging;
using MMIHosting.CommandLine;
using MMIStandard;

namespace MMIHosting.Adapter;

/// <summary>
/// The adapter's command line. It accepts MOSIM's launcher contract unchanged
/// (<c>-a 127.0.0.1:8900 -r 127.0.0.1:9009 -m "path"</c>, also <c>--address=…</c>) plus its own options.
/// </summary>
public static class AdapterCommandLine
{
    /// <summary>Exit code when the adapter cannot listen on its address.</summary>
    public const int BindError = 3;

    private static readonly MIPAddress DefaultAddress = new("127.0.0.1", 8900);

    /// <summary>Builds the root command; <see cref="RunAsync"/> invokes it.</summary>
    /// <param name="run">What to do with the parsed options (the real adapter by default; tests substitute it).</param>
    public static RootCommand Build(Func<AdapterOptions, LogLevel, bool, CancellationToken, Task<int>>? run = null)
    {
        run ??= RunAdapterAsync;
        var address = CommonOptions.Address("--address", "Address to listen on, ip:port; 0.0.0.0:<port> listens on all interfaces, port 0 picks a free one.", DefaultAddress, listen: true, "-a");
        var register = CommonOptions.Address("--raddress", "Address of the MMI register, ip:port (e.g. 127.0.0.1:9009). Without it the adapter runs unregistered.", null, listen: false, "-r");
        var mmuPaths = new Option<string[]>("--mmupath", "-m")
        {
            Description = "Folder whose subfolders and .zip files are MMU packages; repeat for several folders.",
            Arity = ArgumentArity.OneOrMore,
            AllowMultipleArgumentsPerToken = false,
        };
        var noRegister = new Option<bool>("--no-register") { Description = "Do not register with the register even if --raddress is given (MMUs still reach services through it)." };
        var sessionTimeout = new Option<double>("--session-timeout")
        {
            Description = "Close a scene after this many seconds without a call; 0 never closes.",
            DefaultValueFactory = _ => 1800,
        };
        var stepBudget = new Option<double>("--step-budget")
        {
            Description = "Milliseconds a DoStep may take before it is answered with the input posture and an exception event; 0 waits forever.",
            DefaultValueFactory = _ => 2000,
        };
        var callBudget = new Option<double>("--call-budget")
        {
            Description = "The same for every other MMU call (Initialize, AssignInstruction, …), in milliseconds; 0 waits forever.",
            DefaultValueFactory = _ => 60000,
        };
        var maxMessage = new Option<int>("--max-message-size")
        {
            Description = "Largest Thrift message accepted, in bytes.",
            DefaultValueFactory = _ => 64 * 1024 * 1024,
        };
        var logLevel = CommonOptions.LogLevel();
        var jsonLogs = CommonOptions.LogJson();

        var root = new RootCommand("MMIAdapterCSharp: serves C# MMU packages (description.json + dll) to co-simulators over Thrift (MMIAdapter service).")
        {
            address, register, mmuPaths, noRegister, sessionTimeout, stepBudget, callBudget, maxMessage, logLevel, jsonLogs,
        };
        foreach (var option in new[] { sessionTimeout, stepBudget, callBudget })
        {
            option.Validators.Add(result =>
            {
                var value = result.GetValueOrDefault<double>();
                if (value < 0 || double.IsNaN(value))
                {
                    result.AddError($"{option.Name} must be zero or positive; got {value.ToString(CultureInfo.InvariantCulture)}.");
                }
            });
        }

        maxMessage.Validators.Add(result =>
        {
            if (result.GetValueOrDefault<int>() < 1024)
            {
                result.AddError("--max-message-size must be at least 1024 bytes.");
            }
        });
        root.SetAction((parse, token) =>
        {
            var options = new AdapterOptions
            {
                Address = parse.GetValue(address) ?? DefaultAddress,
                RegisterAddress = parse.GetValue(register),
                MmuRoots = parse.GetValue(mmuPaths) ?? [],
                Register = !parse.GetValue(noRegister),
                SessionTimeout = Span(parse.GetValue(sessionTimeout), TimeSpan.FromSeconds),
                StepBudget = Span(parse.GetValue(stepBudget), TimeSpan.FromMilliseconds),
                CallBudget = Span(parse.GetValue(callBudget), TimeSpan.FromMilliseconds),
                MaxMessageSize = parse.GetValue(maxMessage),
            };
            return run(options, parse.GetValue(logLevel), parse.GetValue(jsonLogs), token);
        });
        return root;
    }

    /// <summary>Parses <paramref name="args"/> and runs the adapter until Ctrl+C or SIGTERM.</summary>
    /// <returns>The process exit code.</returns>
    public static async Task<int> RunAsync(string[] args)
    {
        var parsed = Build().Parse(args);
        // Shutdown is handled by RunAdapterAsync's signal handlers, which unregister and stop every session first.
        return await parsed.InvokeAsync(new InvocationConfiguration { ProcessTerminationTimeout = null }).ConfigureAwait(false);
    }

    private static TimeSpan Span(double value, Func<double, TimeSpan> unit) => value == 0 ? Timeout.InfiniteTimeSpan : unit(value);

    private static async Task<int> RunAdapterAsync(AdapterOptions options, LogLevel level, bool json, CancellationToken token)
    {
        using var loggers = CommonOptions.ConsoleLoggers(level, json);
        var logger = loggers.CreateLogger("MMIAdapterCSharp");
        using var stop = CancellationTokenSource.CreateLinkedTokenSource(token);
        using var sigint = PosixSignalRegistration.Create(PosixSignal.SIGINT, Stop);
        using var sigterm = PosixSignalRegistration.Create(PosixSignal.SIGTERM, Stop);

        AdapterHost host;
        try
        {
            host = AdapterHost.Start(options, loggers);
        }
        catch (SocketException e)
        {
            logger.LogCritical("Cannot listen on {Address}:{Port}: {Message}", options.Address.Address, options.Address.Port, e.Message);
            return BindError;
        }

        try
        {
            await Task.Delay(Timeout.Infinite, stop.Token).ConfigureAwait(false);
        }
        catch (OperationCanceledException)
        {
        }

        logger.LogInformation("Stopping: unregistering, closing sessions, unloading MMUs.");
        await host.StopAsync().ConfigureAwait(false);
        return 0;

        void Stop(PosixSignalContext context)
        {
            context.Cancel = true;
            stop.Cancel();
        }
    }
}
