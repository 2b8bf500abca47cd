using MMICSharp.Manifests;

namespace MMICSharp.Common.Communication;

/// <summary>
/// JSON helpers with the signatures MOSIM's MMICSharp offers (there on Utf8Json). They use the same rules as
/// <see cref="Manifest"/>, so an IDL struct is written one way everywhere: C# property names as keys, no
/// <c>__isset</c>, optional fields only when set, enums as names.
/// </summary>
/// <remarks>
/// MOSIM's <c>SerializeBinary</c>/<c>DeserializeBinary</c> (BinaryFormatter) are not offered: BinaryFormatter is
/// removed from .NET and unsafe for untrusted data.
/// </remarks>
public static class Serialization
{
    /// <summary>Writes a value as compact JSON (one line), as MOSIM does for values passed in string properties.</summary>
    /// <typeparam name="T">Any IDL struct, collection or primitive.</typeparam>
    /// <param name="data">The value.</param>
    /// <returns>Compact JSON text; <c>null</c> for a null value.</returns>
    /// <exception cref="ManifestException">The value holds an enum number that has no name.</exception>
    public static string ToJsonString<T>(T data) => IdlJson.Serialize(data, typeof(T), indented: false);

    /// <summary>Reads a value from JSON with the manifest rules (strict JSON types, unknown keys and <c>__isset</c> ignored).</summary>
    /// <typeparam name="T">Any IDL struct, collection or primitive.</typeparam>
    /// <param name="data">JSON text.</param>
    /// <returns>The value (<see langword="null"/> for the JSON literal <c>null</c> when <typeparamref name="T"/> allows it).</returns>
    /// <exception cref="ManifestException">The text is not valid JSON for <typeparamref name="T"/>; the message names line, column and field.</exception>
    public static T FromJsonString<T>(string data)
    {
        ArgumentNullException.ThrowIfNull(data);
        using var text = new StringReader(IdlJson.WithoutBom(data));
        var value = IdlJson.Deserialize(text, typeof(T), Manifest.StringSourceName, requireObject: false);
        if (value is null && typeof(T).IsValueType && Nullable.GetUnderlyingType(typeof(T)) is null)
        {
            // Unboxing null would throw a NullReferenceException that says nothing about the input.
            throw new ManifestException(Manifest.StringSourceName, null, null, string.Empty, $"null is not a value of {typeof(T).Name}.");
        }

        return (T)value!;
    }
}
