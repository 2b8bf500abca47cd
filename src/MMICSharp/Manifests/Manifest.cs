using MMIStandard;

namespace MMICSharp.Manifests;

/// <summary>
/// Reads and writes <c>description.json</c> manifests: <see cref="MMUDescription"/> for MMUs and
/// <see cref="MExecutableDescription"/> for adapters and services.
/// </summary>
/// <remarks>
/// <para>Reading accepts what MOSIM writes (Utf8Json): the generated <c>"__isset"</c> object and any other unknown key
/// are ignored, enums may be names or numbers, a UTF-8 byte-order mark is skipped, strings may be single-quoted as
/// the paper allows, and <c>null</c> means "not set". Property names match case-insensitively.</para>
/// <para>Reading is strict about JSON types, because MOSIM is: a number given as a string (<c>"Major": "1"</c>), a
/// string given as a number (<c>"Priority": 3</c> in <c>Properties</c>), a quoted boolean, an unknown enum value, broken
/// JSON or a bad escape all throw <see cref="ManifestException"/> naming the file, line, column and field.</para>
/// <para>Missing required fields are not a read error: the value keeps its default (<c>""</c>) and
/// the validator of the packaging library (<c>MMIPackaging.Manifests.ManifestValidator</c>) reports it, so a tool can show every problem at once.</para>
/// <para>Writing produces indented UTF-8 JSON without a BOM and with <c>"\n"</c> line ends: no <c>__isset</c>,
/// optional fields only when set, enums as names.</para>
/// </remarks>
public static class Manifest
{
    /// <summary>The file name of a manifest inside an MMU, adapter or service folder.</summary>
    public const string FileName = "description.json";

    /// <summary>Source name used in error messages for JSON given as a string.</summary>
    public const string StringSourceName = "(string)";

    /// <summary>Reads an MMU manifest from a file.</summary>
    /// <param name="path">Path of the description.json file.</param>
    /// <returns>The description as written in the file (the ID is not trimmed; the validator reports surrounding white space).</returns>
    /// <exception cref="ManifestException">The file cannot be read or is not a valid MMUDescription JSON.</exception>
    public static MMUDescription ReadMmuDescription(string path) => ReadFile<MMUDescription>(path);

    /// <summary>Reads an MMU manifest from a stream (left open).</summary>
    /// <param name="stream">UTF-8 (or BOM-marked UTF-16) JSON text.</param>
    /// <param name="sourceName">Name used in error messages, for example the zip entry.</param>
    /// <returns>The description as written.</returns>
    /// <exception cref="ManifestException">The text is not a valid MMUDescription JSON.</exception>
    public static MMUDescription ReadMmuDescription(Stream stream, string sourceName) => Read<MMUDescription>(stream, sourceName);

    /// <summary>Reads an MMU manifest from JSON text.</summary>
    /// <param name="json">The JSON text.</param>
    /// <param name="sourceName">Name used in error messages. Defaults to <see cref="StringSourceName"/>.</param>
    /// <returns>The description as written.</returns>
    /// <exception cref="ManifestException">The text is not a valid MMUDescription JSON.</exception>
    public static MMUDescription ParseMmuDescription(string json, string sourceName = StringSourceName) => Parse<MMUDescription>(json, sourceName);

    /// <summary>Reads an adapter or service manifest from a file.</summary>
    /// <param name="path">Path of the description.json file.</param>
    /// <returns>The description as written in the file.</returns>
    /// <exception cref="ManifestException">The file cannot be read or is not a valid MExecutableDescription JSON.</exception>
    public static MExecutableDescription ReadExecutableDescription(string path) => ReadFile<MExecutableDescription>(path);

    /// <summary>Reads an adapter or service manifest from a stream (left open).</summary>
    /// <param name="stream">UTF-8 (or BOM-marked UTF-16) JSON text.</param>
    /// <param name="sourceName">Name used in error messages.</param>
    /// <returns>The description as written.</returns>
    /// <exception cref="ManifestException">The text is not a valid MExecutableDescription JSON.</exception>
    public static MExecutableDescription ReadExecutableDescription(Stream stream, string sourceName) => Read<MExecutableDescription>(stream, sourceName);

    /// <summary>Reads an adapter or service manifest from JSON text.</summary>
    /// <param name="json">The JSON text.</param>
    /// <param name="sourceName">Name used in error messages. Defaults to <see cref="StringSourceName"/>.</param>
    /// <returns>The description as written.</returns>
    /// <exception cref="ManifestException">The text is not a valid MExecutableDescription JSON.</exception>
    public static MExecutableDescription ParseExecutableDescription(string json, string sourceName = StringSourceName) => Parse<MExecutableDescription>(json, sourceName);

    /// <summary>Reads any IDL struct (for example an <see cref="MHandPose"/> file) from a stream (left open) with the manifest rules.</summary>
    /// <typeparam name="T">A generated MMIStandard class.</typeparam>
    /// <param name="stream">UTF-8 (or BOM-marked UTF-16) JSON text whose root is an object.</param>
    /// <param name="sourceName">Name used in error messages.</param>
    /// <returns>The struct.</returns>
    /// <exception cref="ManifestException">The text is not a valid JSON form of <typeparamref name="T"/>.</exception>
    public static T Read<T>(Stream stream, string sourceName)
        where T : class
    {
        ArgumentNullException.ThrowIfNull(stream);
        ArgumentNullException.ThrowIfNull(sourceName);
        using var text = IdlJson.OpenText(stream);
        return (T)IdlJson.Deserialize(text, typeof(T), sourceName, requireObject: true)!;
    }

    /// <summary>Reads any IDL struct from JSON text with the manifest rules.</summary>
    /// <typeparam name="T">A generated MMIStandard class.</typeparam>
    /// <param name="json">JSON text whose root is an object.</param>
    /// <param name="sourceName">Name used in error messages. Defaults to <see cref="StringSourceName"/>.</param>
    /// <returns>The struct.</returns>
    /// <exception cref="ManifestException">The text is not a valid JSON form of <typeparamref name="T"/>.</exception>
    public static T Parse<T>(string json, string sourceName = StringSourceName)
        where T : class
    {
        ArgumentNullException.ThrowIfNull(json);
        ArgumentNullException.ThrowIfNull(sourceName);
        using var text = new StringReader(IdlJson.WithoutBom(json));
        return (T)IdlJson.Deserialize(text, typeof(T), sourceName, requireObject: true)!;
    }

    /// <summary>Writes a manifest (or any IDL struct) as indented JSON text.</summary>
    /// <typeparam name="T">A generated MMIStandard class.</typeparam>
    /// <param name="description">The value to write.</param>
    /// <returns>Indented JSON with <c>"\n"</c> line ends, without <c>__isset</c>; optional fields only when set; enums as names.</returns>
    /// <exception cref="ManifestException">The value holds an enum number that has no name.</exception>
    public static string Write<T>(T description)
        where T : class
    {
        ArgumentNullException.ThrowIfNull(description);
        return IdlJson.Serialize(description, typeof(T), indented: true) + "\n";
    }

    /// <summary>Writes a manifest as UTF-8 JSON (no BOM) to a stream, which is left open.</summary>
    /// <typeparam name="T">A generated MMIStandard class.</typeparam>
    /// <param name="description">The value to write.</param>
    /// <param name="stream">Destination.</param>
    /// <exception cref="ManifestException">The value cannot be written.</exception>
    public static void Write<T>(T description, Stream stream)
        where T : class
    {
        ArgumentNullException.ThrowIfNull(stream);
        var bytes = IdlJson.Utf8NoBom.GetBytes(Write(description));
        stream.Write(bytes);
    }

    /// <summary>
    /// Writes a manifest to a file. The text goes to a temporary file beside the target first and replaces the
    /// target only when complete, so a failure never leaves a half-written or emptied description.json behind.
    /// </summary>
    /// <typeparam name="T">A generated MMIStandard class.</typeparam>
    /// <param name="description">The value to write.</param>
    /// <param name="path">Destination file; its folder must exist.</param>
    /// <exception cref="ManifestException">The value cannot be written or the file cannot be replaced.</exception>
    public static void WriteFile<T>(T description, string path)
        where T : class
    {
        ArgumentNullException.ThrowIfNull(path);
        string text;
        try
        {
            text = Write(description);
        }
        catch (ManifestException e)
        {
            throw new ManifestException(path, null, null, e.FieldPath, e.Reason + " Nothing was written.", e);
        }

        var full = Path.GetFullPath(path);
        var temp = Path.Combine(Path.GetDirectoryName(full) ?? ".", $".{Path.GetFileName(full)}.{Guid.NewGuid():N}.tmp");
        try
        {
            File.WriteAllText(temp, text, IdlJson.Utf8NoBom);
            File.Move(temp, full, overwrite: true);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            TryDelete(temp);
            throw new ManifestException(path, null, null, null, $"cannot write the file: {e.Message}", e);
        }
    }

    private static T ReadFile<T>(string path)
        where T : class
    {
        ArgumentNullException.ThrowIfNull(path);
        FileStream stream;
        try
        {
            stream = File.OpenRead(path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException or NotSupportedException)
        {
            var reason = e is FileNotFoundException or DirectoryNotFoundException ? "the file does not exist." : $"cannot read the file: {e.Message}";
            throw new ManifestException(path, null, null, null, reason, e);
        }

        using (stream)
        {
            return Read<T>(stream, path);
        }
    }

    private static void TryDelete(string path)
    {
        try
        {
            File.Delete(path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            // The temporary file is only litter; the original error is what the caller needs to see.
        }
    }
}
