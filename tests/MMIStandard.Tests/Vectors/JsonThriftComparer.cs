using System.Collections;
using System.Globalization;
using System.Text.Json;

namespace MMI.Tests.Wire.Vectors;

/// <summary>
/// Compares a decoded Thrift value with vector JSON field by field and lists every difference with its path.
/// Stricter than the generated Equals: doubles by bit pattern (Equals treats -0.0 as 0.0) and enum names too.
/// </summary>
internal sealed class JsonThriftComparer
{
    private readonly List<string> _differences = [];

    public static IReadOnlyList<string> Compare(JsonElement expected, object? actual, Type type)
    {
        var comparer = new JsonThriftComparer();
        comparer.Value(expected, actual, type, "$");
        return comparer._differences;
    }

    private void Value(JsonElement expected, object? actual, Type type, string path)
    {
        type = Nullable.GetUnderlyingType(type) ?? type;
        if (actual == null)
        {
            Fail(path, $"expected {Describe(expected)}, got null");
            return;
        }

        if (ThriftFields.IsStruct(type))
        {
            Struct(expected, actual, type, path);
        }
        else if (type == typeof(double))
        {
            var want = JsonThrift.ReadDouble(expected, path);
            var got = (double)actual;
            if (BitConverter.DoubleToInt64Bits(want) != BitConverter.DoubleToInt64Bits(got))
            {
                Fail(path, string.Create(CultureInfo.InvariantCulture,
                    $"double {want:R} (0x{BitConverter.DoubleToInt64Bits(want):X16}) expected, got {got:R} (0x{BitConverter.DoubleToInt64Bits(got):X16})"));
            }
        }
        else if (type.IsEnum)
        {
            var want = JsonThrift.ReadEnumValue(expected, path);
            var got = Convert.ToInt32(actual, CultureInfo.InvariantCulture);
            if (want != got)
            {
                Fail(path, $"enum {type.Name} value {want} expected, got {got}");
            }
            else if (expected.ValueKind == JsonValueKind.Object)
            {
                // The name documents the vector; a mismatch means the C# enum and the IDL disagree.
                var name = expected.GetProperty("name").GetString();
                var csName = Enum.GetName(type, actual);
                if (!string.Equals(name, csName, StringComparison.Ordinal))
                {
                    Fail(path, $"enum {type.Name} value {want} is named '{name}' in the vector but '{csName}' in C#");
                }

                if (expected.TryGetProperty("enum", out var enumType) && !string.Equals(enumType.GetString(), type.Name, StringComparison.Ordinal))
                {
                    Fail(path, $"vector says enum {enumType.GetString()}, C# type is {type.Name}");
                }
            }
        }
        else if (type == typeof(byte[]))
        {
            var want = Convert.FromBase64String(expected.GetProperty("base64").GetString()!);
            if (!want.AsSpan().SequenceEqual((byte[])actual))
            {
                Fail(path, $"binary {Convert.ToHexString(want)} expected, got {Convert.ToHexString((byte[])actual)}");
            }
        }
        else if (JsonThrift.IsGeneric(type, typeof(List<>)))
        {
            List(expected, (IList)actual, type.GetGenericArguments()[0], path);
        }
        else if (JsonThrift.IsGeneric(type, typeof(Dictionary<,>)))
        {
            Map(expected, (IDictionary)actual, type.GetGenericArguments()[0], type.GetGenericArguments()[1], path);
        }
        else
        {
            // Scalars: string, bool and the integer types compare by their JSON-built value.
            var want = JsonThrift.Build(expected, type, path);
            if (!Equals(want, actual))
            {
                Fail(path, $"{Show(want)} expected, got {Show(actual)}");
            }
        }
    }

    private void Struct(JsonElement expected, object actual, Type type, string path)
    {
        if (expected.ValueKind != JsonValueKind.Object)
        {
            Fail(path, $"expected {Describe(expected)}, got a {type.Name}");
            return;
        }

        var present = new Dictionary<string, JsonElement>(StringComparer.Ordinal);
        foreach (var member in expected.EnumerateObject())
        {
            var field = ThriftFields.ByIdlName(type, member.Name);
            if (field == null)
            {
                Fail(path, $"{type.Name} has no field '{member.Name}'");
                continue;
            }

            present[field.Name] = member.Value;
        }

        foreach (var field in ThriftFields.Of(type))
        {
            var fieldPath = $"{path}.{field.Name}";
            var written = field.IsWritten(actual);
            var inJson = present.TryGetValue(field.Name, out var want);
            if (field.HasIssetFlag && written != inJson)
            {
                Fail(fieldPath, inJson ? "present in the vector but unset after decoding" : "absent from the vector but set after decoding");
                continue;
            }

            if (!field.HasIssetFlag && !inJson)
            {
                Fail(fieldPath, "required field missing from the vector JSON");
                continue;
            }

            if (inJson)
            {
                Value(want, field.GetValue(actual), field.Type, fieldPath);
            }
        }
    }

    private void List(JsonElement expected, IList actual, Type elementType, string path)
    {
        if (expected.ValueKind != JsonValueKind.Array)
        {
            Fail(path, $"expected {Describe(expected)}, got a list");
            return;
        }

        if (expected.GetArrayLength() != actual.Count)
        {
            Fail(path, $"list of {expected.GetArrayLength()} expected, got {actual.Count}");
            return;
        }

        var i = 0;
        foreach (var item in expected.EnumerateArray())
        {
            Value(item, actual[i], elementType, $"{path}[{i}]");
            i++;
        }
    }

    private void Map(JsonElement expected, IDictionary actual, Type keyType, Type valueType, string path)
    {
        var entries = JsonThrift.MapEntries(expected, path).ToList();
        if (entries.Count != actual.Count)
        {
            Fail(path, $"map of {entries.Count} entries expected, got {actual.Count}");
            return;
        }

        // Enumerating the non-generic IDictionary yields DictionaryEntry in the same order as the generic one.
        var actualEntries = new List<DictionaryEntry>();
        var enumerator = actual.GetEnumerator();
        while (enumerator.MoveNext())
        {
            actualEntries.Add(enumerator.Entry);
        }

        for (var i = 0; i < entries.Count; i++)
        {
            var (key, value, entryPath) = entries[i];
            if (key is JsonElement keyJson)
            {
                Value(keyJson, actualEntries[i].Key, keyType, entryPath + ".key");
            }
            else
            {
                var wantKey = JsonThrift.BuildKey(key, keyType, entryPath);
                if (!Equals(wantKey, actualEntries[i].Key))
                {
                    Fail(entryPath, $"key {Show(wantKey)} expected at position {i}, got {Show(actualEntries[i].Key)}");
                    continue;
                }
            }

            Value(value, actualEntries[i].Value, valueType, entryPath);
        }
    }

    private void Fail(string path, string message) => _differences.Add($"{path}: {message}");

    private static string Show(object? value) => value switch
    {
        null => "null",
        string s => $"\"{s}\"",
        _ => Convert.ToString(value, CultureInfo.InvariantCulture) ?? "?",
    };

    private static string Describe(JsonElement json)
    {
        var raw = json.GetRawText();
        return raw.Length > 60 ? raw[..60] + "…" : raw;
    }
}
