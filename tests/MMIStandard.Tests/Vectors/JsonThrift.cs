using System.Collections;
using System.Globalization;
using System.Text.Json;

namespace MMI.Tests.Wire.Vectors;

/// <summary>
/// The vector JSON conventions (see testdata/wire-vectors/README.md): structs keyed by IDL field name with only
/// the set fields, enums as {enum,name,value}, doubles as numbers or {"double":"Infinity"}, binary as
/// {"base64":...}, string-keyed maps as objects and struct-keyed maps as [key, value] pairs.
/// </summary>
internal static class JsonThrift
{
    /// <summary>Builds a value of <paramref name="type"/> (a generated struct, collection or scalar) from vector JSON.</summary>
    public static object? Build(JsonElement json, Type type, string path = "$")
    {
        var underlying = Nullable.GetUnderlyingType(type);
        if (underlying != null)
        {
            return json.ValueKind == JsonValueKind.Null ? null : Build(json, underlying, path);
        }

        if (ThriftFields.IsStruct(type))
        {
            Expect(json, JsonValueKind.Object, path);
            var value = Activator.CreateInstance(type)!;
            foreach (var member in json.EnumerateObject())
            {
                var field = ThriftFields.ByIdlName(type, member.Name)
                    ?? throw new InvalidDataException($"{path}: {type.Name} has no field '{member.Name}'.");
                field.SetValue(value, Build(member.Value, field.Type, $"{path}.{member.Name}"));
            }

            return value;
        }

        if (type == typeof(string))
        {
            Expect(json, JsonValueKind.String, path);
            return json.GetString();
        }

        if (type == typeof(bool))
        {
            return json.ValueKind switch
            {
                JsonValueKind.True => true,
                JsonValueKind.False => false,
                _ => throw new InvalidDataException($"{path}: expected a bool, got {json.ValueKind}."),
            };
        }

        if (type == typeof(double))
        {
            return ReadDouble(json, path);
        }

        if (type == typeof(sbyte) || type == typeof(short) || type == typeof(int) || type == typeof(long))
        {
            Expect(json, JsonValueKind.Number, path);
            return Convert.ChangeType(json.GetInt64(), type, CultureInfo.InvariantCulture);
        }

        if (type.IsEnum)
        {
            return Enum.ToObject(type, ReadEnumValue(json, path));
        }

        if (type == typeof(byte[]))
        {
            Expect(json, JsonValueKind.Object, path);
            return Convert.FromBase64String(json.GetProperty("base64").GetString()!);
        }

        if (IsGeneric(type, typeof(List<>)))
        {
            Expect(json, JsonValueKind.Array, path);
            var list = (IList)Activator.CreateInstance(type)!;
            var elementType = type.GetGenericArguments()[0];
            var i = 0;
            foreach (var item in json.EnumerateArray())
            {
                list.Add(Build(item, elementType, $"{path}[{i++}]"));
            }

            return list;
        }

        if (IsGeneric(type, typeof(Dictionary<,>)))
        {
            var map = (IDictionary)Activator.CreateInstance(type)!;
            var keyType = type.GetGenericArguments()[0];
            var valueType = type.GetGenericArguments()[1];
            foreach (var (key, value, entryPath) in MapEntries(json, path))
            {
                // Dictionary keeps insertion order while nothing is removed, so the wire order follows the JSON order.
                map.Add(BuildKey(key, keyType, entryPath)!, Build(value, valueType, entryPath));
            }

            return map;
        }

        throw new NotSupportedException($"{path}: no JSON mapping for {type}.");
    }

    public static double ReadDouble(JsonElement json, string path)
    {
        if (json.ValueKind == JsonValueKind.Number)
        {
            // double.Parse is IEEE round-trip exact on .NET Core 3.0+, including "-0.0" and 5e-324.
            return double.Parse(json.GetRawText(), NumberStyles.Float, CultureInfo.InvariantCulture);
        }

        if (json.ValueKind == JsonValueKind.Object && json.TryGetProperty("double", out var special))
        {
            return special.GetString() switch
            {
                "Infinity" => double.PositiveInfinity,
                "-Infinity" => double.NegativeInfinity,
                "NaN" => double.NaN,
                var other => throw new InvalidDataException($"{path}: unknown special double '{other}'."),
            };
        }

        throw new InvalidDataException($"{path}: expected a double, got {json.ValueKind}.");
    }

    public static int ReadEnumValue(JsonElement json, string path)
    {
        if (json.ValueKind == JsonValueKind.Number)
        {
            return json.GetInt32();
        }

        Expect(json, JsonValueKind.Object, path);
        return json.GetProperty("value").GetInt32();
    }

    public static bool IsGeneric(Type type, Type definition) => type.IsGenericType && type.GetGenericTypeDefinition() == definition;

    /// <summary>The entries of a map in JSON order: an object's properties (key = string), or [key, value] pairs (key = JsonElement).</summary>
    public static IEnumerable<(object Key, JsonElement Value, string Path)> MapEntries(JsonElement json, string path)
    {
        if (json.ValueKind == JsonValueKind.Object)
        {
            foreach (var member in json.EnumerateObject())
            {
                yield return (member.Name, member.Value, $"{path}[{member.Name}]");
            }
        }
        else if (json.ValueKind == JsonValueKind.Array)
        {
            var i = 0;
            foreach (var pair in json.EnumerateArray())
            {
                if (pair.ValueKind != JsonValueKind.Array || pair.GetArrayLength() != 2)
                {
                    throw new InvalidDataException($"{path}[{i}]: a map entry must be a [key, value] pair.");
                }

                yield return (pair[0], pair[1], $"{path}[{i}]");
                i++;
            }
        }
        else
        {
            throw new InvalidDataException($"{path}: expected a map (object or pair array), got {json.ValueKind}.");
        }
    }

    public static object? BuildKey(object key, Type keyType, string path)
    {
        if (key is JsonElement element)
        {
            return Build(element, keyType, path + ".key");
        }

        // An object key is always text; only string maps occur as objects, but an enum key may be spelled as a number or name.
        var text = (string)key;
        if (keyType == typeof(string))
        {
            return text;
        }

        if (keyType.IsEnum)
        {
            return int.TryParse(text, NumberStyles.Integer, CultureInfo.InvariantCulture, out var number)
                ? Enum.ToObject(keyType, number)
                : Enum.Parse(keyType, text);
        }

        return Convert.ChangeType(text, keyType, CultureInfo.InvariantCulture);
    }

    private static void Expect(JsonElement json, JsonValueKind kind, string path)
    {
        if (json.ValueKind != kind)
        {
            throw new InvalidDataException($"{path}: expected {kind}, got {json.ValueKind}.");
        }
    }
}
