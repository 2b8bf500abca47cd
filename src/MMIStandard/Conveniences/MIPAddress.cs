using System.Diagnostics.CodeAnalysis;
using System.Globalization;

namespace MMIStandard;

/// <summary>Network endpoint: host and TCP port (IDL: core.thrift).</summary>
public partial class MIPAddress
{
    /// <summary>Reads <c>host:port</c>, e.g. <c>127.0.0.1:9009</c> (the form MOSIM's command lines use).</summary>
    /// <exception cref="FormatException">The text is not <c>host:port</c> with a port between 1 and 65535.</exception>
    public static MIPAddress Parse(string text)
    {
        return TryParse(text, out var address, out var error) ? address : throw new FormatException(error);
    }

    /// <summary>Reads <c>host:port</c>; on failure <paramref name="error"/> says why.</summary>
    public static bool TryParse(string? text, [NotNullWhen(true)] out MIPAddress? address, [NotNullWhen(false)] out string? error) =>
        TryParse(text, 1, out address, out error);

    /// <summary>
    /// Reads <c>host:port</c> of an address to listen on, where port 0 is allowed and means "let the system choose a free
    /// port"; on failure <paramref name="error"/> says why.
    /// </summary>
    public static bool TryParseListenAddress(string? text, [NotNullWhen(true)] out MIPAddress? address, [NotNullWhen(false)] out string? error) =>
        TryParse(text, 0, out address, out error);

    private static bool TryParse(string? text, int lowestPort, [NotNullWhen(true)] out MIPAddress? address, [NotNullWhen(false)] out string? error)
    {
        address = null;
        var trimmed = text?.Trim() ?? string.Empty;
        var colon = trimmed.LastIndexOf(':');
        if (colon <= 0 || colon == trimmed.Length - 1)
        {
            error = $"'{text}' is not an address of the form host:port (e.g. 127.0.0.1:9009).";
            return false;
        }

        var host = trimmed[..colon].Trim('[', ']');
        if (!int.TryParse(trimmed[(colon + 1)..], NumberStyles.None, CultureInfo.InvariantCulture, out var port) || port < lowestPort || port > 65535)
        {
            error = $"'{text}' has no valid port; ports are {lowestPort} to 65535.";
            return false;
        }

        address = new MIPAddress(host, port);
        error = null;
        return true;
    }
}
