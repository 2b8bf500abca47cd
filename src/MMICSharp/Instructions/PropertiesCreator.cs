namespace MMICSharp.MMIStandard.Utils;

/// <summary>Builds property dictionaries (instruction and MMU properties) from an inline key/value list.</summary>
/// <remarks>Non-static, like MOSIM's class of the same name, so existing code that names the type keeps compiling.</remarks>
public class PropertiesCreator
{
    /// <summary>Creates a dictionary from alternating keys and values: <c>Create("TargetID", id, "Hand", "Right")</c>.</summary>
    /// <param name="properties">Key, value, key, value, ...</param>
    /// <returns>A new dictionary with ordinal key comparison.</returns>
    /// <exception cref="ArgumentException">The count is odd, a key repeats, or an entry is null.</exception>
    public static Dictionary<string, string> Create(params string[] properties)
    {
        ArgumentNullException.ThrowIfNull(properties);
        // An odd count means a key lost its value; failing here is clearer than silently dropping the key.
        if (properties.Length % 2 != 0)
        {
            throw new ArgumentException($"Properties come in key/value pairs, but {properties.Length} strings were given.", nameof(properties));
        }

        var result = new Dictionary<string, string>(properties.Length / 2, StringComparer.Ordinal);
        for (var i = 0; i < properties.Length; i += 2)
        {
            var key = properties[i] ?? throw new ArgumentException($"The key at index {i} is null.", nameof(properties));
            // Thrift cannot write a null map value, so reject it before the instruction reaches the wire.
            var value = properties[i + 1] ?? throw new ArgumentException($"The value for '{key}' is null.", nameof(properties));
            if (!result.TryAdd(key, value))
            {
                throw new ArgumentException($"The key '{key}' is given more than once.", nameof(properties));
            }
        }

        return result;
    }
}
