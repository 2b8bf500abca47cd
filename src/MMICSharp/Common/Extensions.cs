using System.Globalization;

namespace MMICSharp.Common;

/// <summary>
/// Typed lookups in the string maps of the MMI (instruction properties, initialisation properties).
/// Each overload tries the keys in order and returns true for the first key that is present and whose value parses.
/// </summary>
/// <remarks>
/// Numbers are parsed with the invariant culture (a dot as decimal separator), whatever the host's culture; MOSIM's
/// <c>GetValue(out float)</c> used the current culture, which broke on hosts with a decimal comma.
/// </remarks>
public static class Extensions
{
    /// <summary>The value of the first of <paramref name="keys"/> present in <paramref name="dict"/>.</summary>
    public static bool GetValue(this Dictionary<string, string> dict, out string result, params string[] keys)
    {
        foreach (var key in keys)
        {
            if (dict != null && dict.TryGetValue(key, out var value) && value != null)
            {
                result = value;
                return true;
            }
        }

        result = string.Empty;
        return false;
    }

    /// <summary>A boolean: <c>true</c>/<c>false</c> (any case) or <c>1</c>/<c>0</c>.</summary>
    public static bool GetValue(this Dictionary<string, string> dict, out bool result, params string[] keys)
    {
        foreach (var key in keys)
        {
            if (dict != null && dict.TryGetValue(key, out var value) && value != null)
            {
                var text = value.Trim();
                if (bool.TryParse(text, out result))
                {
                    return true;
                }

                if (string.Equals(text, "1", StringComparison.Ordinal) || string.Equals(text, "0", StringComparison.Ordinal))
                {
                    result = string.Equals(text, "1", StringComparison.Ordinal);
                    return true;
                }
            }
        }

        result = false;
        return false;
    }

    /// <summary>A single-precision number in invariant culture.</summary>
    public static bool GetValue(this Dictionary<string, string> dict, out float result, params string[] keys)
    {
        return TryGet(dict, keys, static (string s, out float v) => float.TryParse(s, NumberStyles.Float, CultureInfo.InvariantCulture, out v), out result);
    }

    /// <summary>A double-precision number in invariant culture.</summary>
    public static bool GetValue(this Dictionary<string, string> dict, out double result, params string[] keys)
    {
        return TryGet(dict, keys, static (string s, out double v) => double.TryParse(s, NumberStyles.Float, CultureInfo.InvariantCulture, out v), out result);
    }

    /// <summary>An integer in invariant culture.</summary>
    public static bool GetValue(this Dictionary<string, string> dict, out int result, params string[] keys)
    {
        return TryGet(dict, keys, static (string s, out int v) => int.TryParse(s, NumberStyles.Integer, CultureInfo.InvariantCulture, out v), out result);
    }

    private delegate bool Parser<T>(string text, out T value);

    private static bool TryGet<T>(Dictionary<string, string> dict, string[] keys, Parser<T> parse, out T result)
    {
        foreach (var key in keys)
        {
            if (dict != null && dict.TryGetValue(key, out var value) && value != null && parse(value.Trim(), out result))
            {
                return true;
            }
        }

        result = default!;
        return false;
    }
}
