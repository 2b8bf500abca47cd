using System.Globalization;
using MMIServices.CollisionDetection.Geometry;

namespace MMIServices.CollisionDetection.ServiceSupport;

/// <summary>
/// Reads service call properties, which MMI passes as strings. Numbers are accepted as MOSIM writes them — JSON numbers
/// (<c>Serialization.ToJsonString</c>: "0.3", "1", "1E-05"), optionally inside JSON string quotes — with '.' as the
/// decimal separator whatever the culture. A present but malformed or out-of-range value is refused with a
/// <see cref="ServicePropertyException"/>; an absent key gives the default. Keys are case-sensitive.
/// </summary>
public static class ServiceProperties
{
    /// <summary>A number property.</summary>
    /// <param name="properties">The call's properties; null counts as empty.</param>
    /// <param name="key">The key.</param>
    /// <param name="defaultValue">The value when the key is absent.</param>
    /// <param name="min">Smallest accepted value.</param>
    /// <param name="max">Largest accepted value.</param>
    /// <param name="unit">The unit, for the message (e.g. "m").</param>
    /// <returns>The value.</returns>
    /// <exception cref="ServicePropertyException">The value is not a finite number in [min, max].</exception>
    public static double Number(IReadOnlyDictionary<string, string>? properties, string key, double defaultValue, double min, double max, string unit)
    {
        if (properties is null || !properties.TryGetValue(key, out var text))
        {
            return defaultValue;
        }

        if (!TryParseNumber(text, out var value))
        {
            throw new ServicePropertyException(key, text, $"Property '{key}' = '{text}' is not a number (expected a JSON number with '.' as decimal separator).");
        }

        if (value < min || value > max)
        {
            throw new ServicePropertyException(key, text, $"Property '{key}' = '{text}' is out of range: expected {Invariant.Number(min)} to {Invariant.Number(max)} {unit}.");
        }

        return value;
    }

    /// <summary>A Boolean property ("true"/"false" in any casing, as <see cref="bool.TryParse(string, out bool)"/> reads it).</summary>
    /// <param name="properties">The call's properties; null counts as empty.</param>
    /// <param name="key">The key.</param>
    /// <param name="defaultValue">The value when the key is absent.</param>
    /// <returns>The value.</returns>
    /// <exception cref="ServicePropertyException">The value is neither true nor false.</exception>
    public static bool Boolean(IReadOnlyDictionary<string, string>? properties, string key, bool defaultValue)
    {
        if (properties is null || !properties.TryGetValue(key, out var text))
        {
            return defaultValue;
        }

        return bool.TryParse(Unquote(text), out var value)
            ? value
            : throw new ServicePropertyException(key, text, $"Property '{key}' = '{text}' is not a Boolean (expected true or false).");
    }

    /// <summary>A text property.</summary>
    /// <param name="properties">The call's properties; null counts as empty.</param>
    /// <param name="key">The key.</param>
    /// <returns>The value, or null when the key is absent.</returns>
    public static string? Text(IReadOnlyDictionary<string, string>? properties, string key) =>
        properties is not null && properties.TryGetValue(key, out var text) ? text : null;

    /// <summary>Parses a JSON number (optionally in JSON string quotes) with the invariant culture.</summary>
    /// <param name="text">The text.</param>
    /// <param name="value">The finite value.</param>
    /// <returns>True for a finite number.</returns>
    public static bool TryParseNumber(string? text, out double value)
    {
        value = 0;
        if (text is null)
        {
            return false;
        }

        return double.TryParse(Unquote(text), NumberStyles.Float, CultureInfo.InvariantCulture, out value) && double.IsFinite(value);
    }

    private static string Unquote(string text)
    {
        var t = text.Trim();
        return t.Length >= 2 && t[0] == '"' && t[^1] == '"' ? t[1..^1].Trim() : t;
    }
}

/// <summary>A call property whose value cannot be used; the message names the key, the value and what is expected.</summary>
public sealed class ServicePropertyException : ArgumentException
{
    /// <summary>Creates the exception.</summary>
    /// <param name="key">The property key.</param>
    /// <param name="value">The value given.</param>
    /// <param name="message">What is wrong.</param>
    public ServicePropertyException(string key, string? value, string message)
        : base(message, "properties")
    {
        Key = key;
        Value = value;
    }

    /// <summary>The property key.</summary>
    public string Key { get; }

    /// <summary>The value given.</summary>
    public string? Value { get; }
}
