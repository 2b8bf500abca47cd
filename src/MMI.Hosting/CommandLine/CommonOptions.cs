using System.CommandLine;
using System.CommandLine.Parsing;
using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Console;
using MMIStandard;

namespace MMIHosting.CommandLine;

/// <summary>
/// The command-line options every MMI.NET executable shares (the adapter, the launcher, <c>mmi</c> and the services),
/// so they are spelled, parsed and documented the same way everywhere.
/// </summary>
public static class CommonOptions
{
    /// <summary>The help name of address options.</summary>
    public const string AddressHelpName = "ip:port";

    /// <summary>
    /// An <c>ip:port</c> option. Absent, it reads as <see langword="null"/> (the caller applies its default); given, it
    /// must be a valid address — for <paramref name="listen"/> options also <c>0.0.0.0</c> and port 0.
    /// </summary>
    /// <param name="name">The option's name, e.g. <c>--address</c>.</param>
    /// <param name="description">What the address is for.</param>
    /// <param name="shownDefault">The default the caller applies, shown in the help; none when null.</param>
    /// <param name="listen">Whether the address is one to listen on (port 0 and 0.0.0.0 allowed) rather than one to connect to.</param>
    /// <param name="aliases">Short forms, e.g. <c>-a</c>.</param>
    /// <returns>The option.</returns>
    public static Option<MIPAddress?> Address(string name, string description, MIPAddress? shownDefault, bool listen, params string[] aliases) => new(name, aliases)
    {
        Description = shownDefault is null ? description : $"{description} [default: {shownDefault.Address}:{shownDefault.Port}]",
        HelpName = AddressHelpName,
        CustomParser = result => ParseAddress(result, listen),
    };

    /// <summary>The <c>--log-level</c> option (default Information).</summary>
    /// <returns>The option.</returns>
    public static Option<LogLevel> LogLevel() => new("--log-level")
    {
        Description = "Least severe log level written: Trace, Debug, Information, Warning, Error, Critical or None.",
        DefaultValueFactory = _ => Microsoft.Extensions.Logging.LogLevel.Information,
    };

    /// <summary>The <c>--log-json</c> option: JSON lines instead of text.</summary>
    /// <returns>The option.</returns>
    public static Option<bool> LogJson() => new("--log-json") { Description = "Write logs as JSON lines instead of text." };

    /// <summary>Adds the console logger of MMI.NET's executables: one line per entry, no colours, UTC-free times.</summary>
    /// <param name="builder">The logging builder.</param>
    /// <param name="json">JSON lines instead of text.</param>
    /// <param name="timestamps">Whether lines start with the time of day.</param>
    /// <returns>The builder.</returns>
    public static ILoggingBuilder AddMmiConsole(this ILoggingBuilder builder, bool json = false, bool timestamps = true)
    {
        ArgumentNullException.ThrowIfNull(builder);
        if (json)
        {
            return builder.AddJsonConsole(o => o.TimestampFormat = "yyyy-MM-ddTHH:mm:ss.fffZ ");
        }

        return builder.AddSimpleConsole(o =>
        {
            o.SingleLine = true;
            o.TimestampFormat = timestamps ? "HH:mm:ss.fff " : null;
            o.ColorBehavior = LoggerColorBehavior.Disabled;
        });
    }

    /// <summary>A logger factory writing to the console at <paramref name="level"/> and above.</summary>
    /// <param name="level">The least severe level written.</param>
    /// <param name="json">JSON lines instead of text.</param>
    /// <param name="timestamps">Whether lines start with the time of day.</param>
    /// <returns>The factory; dispose it to flush.</returns>
    public static ILoggerFactory ConsoleLoggers(LogLevel level, bool json = false, bool timestamps = true) =>
        LoggerFactory.Create(builder => builder.SetMinimumLevel(level).AddMmiConsole(json, timestamps));

    private static MIPAddress? ParseAddress(ArgumentResult result, bool listen)
    {
        if (result.Tokens.Count == 0)
        {
            return null;
        }

        var text = result.Tokens[0].Value;
        var ok = listen ? MIPAddress.TryParseListenAddress(text, out var address, out var error) : MIPAddress.TryParse(text, out address, out error);
        if (!ok)
        {
            result.AddError(error!);
        }

        return address;
    }
}
