using System.Globalization;
using System.Text;
using System.Text.RegularExpressions;
using Newtonsoft.Json;

namespace MMICSharp.Manifests;

/// <summary>
/// The one set of JSON rules for MMI IDL structs. <see cref="Manifest"/> and
/// <see cref="Common.Communication.Serialization"/> both go through here so a struct is never written two ways.
/// </summary>
internal static partial class IdlJson
{
    /// <summary>Deepest nesting accepted; real manifests stay below 10, so more means a broken or hostile file.</summary>
    private const int MaxDepth = 64;

    internal static readonly UTF8Encoding Utf8NoBom = new(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true);

    private static readonly JsonSerializerSettings Settings = new()
    {
        ContractResolver = IdlContractResolver.Instance,
        Converters = { IdlEnumConverter.Instance, StrictPrimitiveConverter.Instance },
        // Unset optionals are left out when writing; a null in a MOSIM file means "not set" when reading.
        NullValueHandling = NullValueHandling.Ignore,
        MissingMemberHandling = MissingMemberHandling.Ignore,
        ObjectCreationHandling = ObjectCreationHandling.Replace,
        // Keys such as "$type" in a file must stay plain data, never steer object creation.
        MetadataPropertyHandling = MetadataPropertyHandling.Ignore,
        TypeNameHandling = TypeNameHandling.None,
        // Otherwise a Version string like "2021-11-29" would be turned into a DateTime before our converter sees it.
        DateParseHandling = DateParseHandling.None,
        FloatParseHandling = FloatParseHandling.Double,
        FloatFormatHandling = FloatFormatHandling.String,
        Culture = CultureInfo.InvariantCulture,
        CheckAdditionalContent = true,
        MaxDepth = MaxDepth,
    };

    internal static object? Deserialize(TextReader text, Type type, string sourceName, bool requireObject)
    {
        using var reader = new JsonTextReader(text)
        {
            DateParseHandling = DateParseHandling.None,
            FloatParseHandling = FloatParseHandling.Double,
            MaxDepth = MaxDepth,
            Culture = CultureInfo.InvariantCulture,
        };
        try
        {
            if (!ReadToContent(reader))
            {
                throw new ManifestException(sourceName, null, null, null, "the text is empty; expected a JSON object.");
            }

            if (requireObject && reader.TokenType != JsonToken.StartObject)
            {
                throw new IdlValueException(reader, $"the root must be a JSON object {{ ... }} but found {StrictPrimitiveConverter.DescribeToken(reader)}.");
            }

            return JsonSerializer.Create(Settings).Deserialize(reader, type);
        }
        catch (IdlValueException e)
        {
            throw At(sourceName, e.LineNumber ?? 0, e.LinePosition ?? 0, e.Path, e.Message, e);
        }
        catch (JsonReaderException e)
        {
            throw At(sourceName, e.LineNumber, e.LinePosition, e.Path ?? reader.Path, Explain(e.Message), e);
        }
        catch (JsonSerializationException e)
        {
            var known = e.LineNumber > 0;
            throw At(sourceName, known ? e.LineNumber : reader.LineNumber, known ? e.LinePosition : reader.LinePosition,
                e.Path ?? reader.Path, Explain(e.Message), e);
        }
        catch (DecoderFallbackException e)
        {
            throw At(sourceName, reader.LineNumber, reader.LinePosition, null, "the file is not valid UTF-8 text; save it as UTF-8.", e);
        }
    }

    internal static string Serialize(object? value, Type type, bool indented)
    {
        // A fixed "\n" keeps written files byte-identical across Windows and Linux builds.
        using var text = new StringWriter(CultureInfo.InvariantCulture) { NewLine = "\n" };
        using (var writer = new JsonTextWriter(text)
               {
                   Formatting = indented ? Formatting.Indented : Formatting.None,
                   Indentation = 2,
                   FloatFormatHandling = FloatFormatHandling.String,
                   Culture = CultureInfo.InvariantCulture,
               })
        {
            try
            {
                JsonSerializer.Create(Settings).Serialize(writer, value, type);
            }
            catch (JsonSerializationException e)
            {
                throw new ManifestException("(writing " + type.Name + ")", null, null, e.Path, Explain(e.Message), e);
            }
        }

        return text.ToString();
    }

    /// <summary>Opens text for reading with BOM detection (UTF-8 and UTF-16) and strict UTF-8 decoding.</summary>
    internal static StreamReader OpenText(Stream stream) =>
        new(stream, Utf8NoBom, detectEncodingFromByteOrderMarks: true, bufferSize: 4096, leaveOpen: true);

    /// <summary>Drops a byte-order mark that survived as a character (text read with a decoder that keeps it).</summary>
    internal static string WithoutBom(string json) => json.Length > 0 && json[0] == '\uFEFF' ? json[1..] : json;

    private static bool ReadToContent(JsonReader reader)
    {
        while (reader.Read())
        {
            if (reader.TokenType != JsonToken.Comment)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// Newtonsoft counts the characters consumed on the line, so an error at the first character reports 0;
    /// people count columns from 1, and a known line always gets a column.
    /// </summary>
    private static ManifestException At(string sourceName, int line, int position, string? path, string reason, Exception inner) =>
        line > 0
            ? new ManifestException(sourceName, line, Math.Max(1, position), path, reason, inner)
            : new ManifestException(sourceName, null, null, path, reason, inner);

    /// <summary>Newtonsoft appends its own "Path 'x', line n, position m." which we already report in a structured way.</summary>
    private static string Explain(string message)
    {
        var reason = PositionSuffix().Replace(message, string.Empty).Trim();
        var converting = ConvertingValue().Match(reason);
        var shape = WrongShape().Match(reason);
        if (converting.Success)
        {
            reason = $"expected {Expected(converting.Groups["type"].Value)} but found the value {converting.Groups["value"].Value}";
        }
        else if (shape.Success)
        {
            reason = $"expected {Expected(shape.Groups["type"].Value)} but found an {shape.Groups["found"].Value}";
        }
        else if (reason.StartsWith("Unexpected end", StringComparison.Ordinal))
        {
            reason += " The JSON text ends too early: a closing } or ] or a quote is missing";
        }

        if (!reason.EndsWith('.'))
        {
            reason += ".";
        }

        if (reason.Contains("escape", StringComparison.OrdinalIgnoreCase))
        {
            reason += " In a JSON string write a backslash as \\\\ and a quote that matches the delimiter as \\\" (or \\').";
        }

        return reason;
    }

    /// <summary>Says in JSON words what a .NET type named in a Newtonsoft message stands for.</summary>
    private static string Expected(string typeName) =>
        typeName.Contains("List`1", StringComparison.Ordinal) || typeName.EndsWith("[]", StringComparison.Ordinal) ? "an array [ ... ]"
        : typeName.Contains("Dictionary`2", StringComparison.Ordinal) ? "an object { ... } of string values"
        : $"an object {{ ... }} ({typeName[(typeName.LastIndexOf('.') + 1)..]})";

    [GeneratedRegex(@"^Error converting value (?<value>.+) to type '(?<type>[^']+)'", RegexOptions.None, matchTimeoutMilliseconds: 1000)]
    private static partial Regex ConvertingValue();

    [GeneratedRegex(@"^Cannot deserialize the current JSON (?<found>object|array).* into type '(?<type>[^']+)'", RegexOptions.Singleline, matchTimeoutMilliseconds: 1000)]
    private static partial Regex WrongShape();

    [GeneratedRegex(@"\s*(Path '[^']*'[,.]?)?\s*(line \d+, position \d+\.?)?\s*$", RegexOptions.ExplicitCapture, matchTimeoutMilliseconds: 1000)]
    private static partial Regex PositionSuffix();
}
