using System.Globalization;
using System.Numerics;
using Newtonsoft.Json;

namespace MMICSharp.Manifests;

/// <summary>
/// Raised inside the JSON reader when a value has the wrong JSON type; carries the reader's position so
/// <see cref="IdlJson"/> can turn it into a <see cref="ManifestException"/> that points at the field.
/// </summary>
internal sealed class IdlValueException : JsonException
{
    internal IdlValueException(JsonReader reader, string reason)
        : base(reason)
    {
        Path = reader.Path;
        if (reader is IJsonLineInfo info && info.HasLineInfo())
        {
            LineNumber = info.LineNumber;
            LinePosition = info.LinePosition;
        }
    }

    internal string Path { get; }

    internal int? LineNumber { get; }

    internal int? LinePosition { get; }
}

/// <summary>
/// Reads strings, booleans and numbers without Newtonsoft's silent conversions. MOSIM's own reader (Utf8Json)
/// refuses <c>"Major": "1"</c>, and the paper warns about exactly that mistake, so accepting it here would let a
/// file pass our tools and then fail in MOSIM. Writing is left to Newtonsoft (<see cref="CanWrite"/> is false).
/// </summary>
internal sealed class StrictPrimitiveConverter : JsonConverter
{
    internal static readonly StrictPrimitiveConverter Instance = new();

    private static readonly HashSet<Type> Handled =
    [
        typeof(string), typeof(bool), typeof(sbyte), typeof(byte), typeof(short), typeof(int), typeof(long),
        typeof(double), typeof(float),
    ];

    public override bool CanWrite => false;

    public override bool CanConvert(Type objectType) =>
        Handled.Contains(Nullable.GetUnderlyingType(objectType) ?? objectType);

    public override void WriteJson(JsonWriter writer, object? value, JsonSerializer serializer) =>
        throw new NotSupportedException("Writing is done by the serializer itself.");

    public override object? ReadJson(JsonReader reader, Type objectType, object? existingValue, JsonSerializer serializer)
    {
        var nullable = Nullable.GetUnderlyingType(objectType);
        var type = nullable ?? objectType;
        if (reader.TokenType == JsonToken.Null)
        {
            // A null list item or map value would be sent as a missing required element by Thrift; refuse it early.
            if (nullable is not null)
            {
                return null;
            }

            throw new IdlValueException(reader, $"null is not allowed here; expected {Describe(type)}.");
        }

        if (type == typeof(string))
        {
            return reader.TokenType == JsonToken.String
                ? (string)reader.Value!
                : throw Mismatch(reader, type, reader.TokenType is JsonToken.Integer or JsonToken.Float
                    ? " Put the value in quotes: this field is a string."
                    : string.Empty);
        }

        if (type == typeof(bool))
        {
            return reader.TokenType == JsonToken.Boolean
                ? (bool)reader.Value!
                : throw Mismatch(reader, type, reader.TokenType == JsonToken.String ? " Write true or false without quotes." : string.Empty);
        }

        if (type == typeof(double) || type == typeof(float))
        {
            return ReadFloatingPoint(reader, type);
        }

        return ReadInteger(reader, type);
    }

    private static object ReadFloatingPoint(JsonReader reader, Type type)
    {
        double value;
        switch (reader.TokenType)
        {
            case JsonToken.Integer:
                value = reader.Value is BigInteger big ? (double)big : Convert.ToDouble(reader.Value, CultureInfo.InvariantCulture);
                break;
            case JsonToken.Float:
                value = Convert.ToDouble(reader.Value, CultureInfo.InvariantCulture);
                break;
            case JsonToken.String when reader.Value is "NaN" or "Infinity" or "-Infinity":
                // JSON has no literal for these; the serializer writes them as these three strings, so they read back.
                value = double.Parse((string)reader.Value, CultureInfo.InvariantCulture);
                break;
            case JsonToken.String:
                throw Mismatch(reader, type, " Numbers must not be quoted, and use a dot as the decimal separator.");
            default:
                throw Mismatch(reader, type, string.Empty);
        }

        return type == typeof(float) ? (float)value : value;
    }

    private static object ReadInteger(JsonReader reader, Type type)
    {
        if (reader.TokenType != JsonToken.Integer)
        {
            var hint = reader.TokenType switch
            {
                JsonToken.String => " Numbers must not be quoted.",
                JsonToken.Float => " This field takes whole numbers only.",
                _ => string.Empty,
            };
            throw Mismatch(reader, type, hint);
        }

        var raw = reader.Value is BigInteger big ? big : new BigInteger(Convert.ToInt64(reader.Value, CultureInfo.InvariantCulture));
        var (min, max) = type switch
        {
            _ when type == typeof(sbyte) => ((BigInteger)sbyte.MinValue, (BigInteger)sbyte.MaxValue),
            _ when type == typeof(byte) => (byte.MinValue, byte.MaxValue),
            _ when type == typeof(short) => (short.MinValue, short.MaxValue),
            _ when type == typeof(int) => (int.MinValue, int.MaxValue),
            _ => ((BigInteger)long.MinValue, (BigInteger)long.MaxValue),
        };
        if (raw < min || raw > max)
        {
            throw new IdlValueException(reader, $"{raw} is out of range for {Describe(type)} ({min} to {max}).");
        }

        return Convert.ChangeType((long)raw, type, CultureInfo.InvariantCulture);
    }

    private static IdlValueException Mismatch(JsonReader reader, Type expected, string hint) =>
        new(reader, $"expected {Describe(expected)} but found {DescribeToken(reader)}.{hint}");

    internal static string Describe(Type type) => type switch
    {
        _ when type == typeof(string) => "a string",
        _ when type == typeof(bool) => "true or false",
        _ when type == typeof(double) || type == typeof(float) => "a number",
        _ when type == typeof(short) => "a whole number (16-bit)",
        _ when type == typeof(int) => "a whole number (32-bit)",
        _ when type == typeof(long) => "a whole number (64-bit)",
        _ => "a whole number",
    };

    internal static string DescribeToken(JsonReader reader) => reader.TokenType switch
    {
        JsonToken.String => $"the string \"{reader.Value}\"",
        JsonToken.Integer or JsonToken.Float => $"the number {Convert.ToString(reader.Value, CultureInfo.InvariantCulture)}",
        JsonToken.Boolean => $"the value {((bool)reader.Value! ? "true" : "false")}",
        JsonToken.StartObject => "an object",
        JsonToken.StartArray => "an array",
        JsonToken.Null => "null",
        _ => reader.TokenType.ToString(),
    };
}

/// <summary>
/// Enums of the IDL: written as names (as MOSIM writes them), read from a name or from the number
/// (MOSIM's own files mix both, e.g. <c>"Type": 65</c>). Values outside the enum are refused because the
/// receiving side would map them to nothing.
/// </summary>
internal sealed class IdlEnumConverter : JsonConverter
{
    internal static readonly IdlEnumConverter Instance = new();

    public override bool CanConvert(Type objectType) => (Nullable.GetUnderlyingType(objectType) ?? objectType).IsEnum;

    public override void WriteJson(JsonWriter writer, object? value, JsonSerializer serializer)
    {
        if (value is null)
        {
            writer.WriteNull();
            return;
        }

        var type = value.GetType();
        if (!Enum.IsDefined(type, value))
        {
            // Refuse instead of writing a number nobody can read back as a name.
            throw new JsonSerializationException(
                $"{Convert.ToInt64(value, CultureInfo.InvariantCulture)} is not a value of {type.Name}; use one of {string.Join(", ", Enum.GetNames(type))}.",
                writer.Path, 0, 0, null);
        }

        writer.WriteValue(Enum.GetName(type, value));
    }

    public override object? ReadJson(JsonReader reader, Type objectType, object? existingValue, JsonSerializer serializer)
    {
        var nullable = Nullable.GetUnderlyingType(objectType);
        var type = nullable ?? objectType;
        switch (reader.TokenType)
        {
            case JsonToken.Null when nullable is not null:
                return null;
            case JsonToken.String:
                var text = ((string)reader.Value!).Trim();
                var names = Enum.GetNames(type);
                var name = names.FirstOrDefault(n => string.Equals(n, text, StringComparison.Ordinal))
                    ?? names.FirstOrDefault(n => string.Equals(n, text, StringComparison.OrdinalIgnoreCase));
                return name is not null
                    ? Enum.Parse(type, name)
                    : throw new IdlValueException(reader, $"\"{reader.Value}\" is not a value of {type.Name}; use one of {string.Join(", ", names)} (or its number).");
            case JsonToken.Integer:
                var number = Convert.ToInt64(reader.Value, CultureInfo.InvariantCulture);
                var value = Enum.ToObject(type, number);
                return Enum.IsDefined(type, value)
                    ? value
                    : throw new IdlValueException(reader, $"{number} is not a value of {type.Name}; use one of {string.Join(", ", Enum.GetValues(type).Cast<object>().Select(v => $"{Enum.GetName(type, v)}={Convert.ToInt64(v, CultureInfo.InvariantCulture)}"))}.");
            default:
                throw new IdlValueException(reader, $"expected a {type.Name} name or number but found {StrictPrimitiveConverter.DescribeToken(reader)}.");
        }
    }
}
