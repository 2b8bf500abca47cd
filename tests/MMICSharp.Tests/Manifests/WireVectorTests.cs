using MMI.Tests;
using MMICSharp.Common.Communication;
using MMICSharp.Manifests;
using Newtonsoft.Json.Linq;
using Thrift.Protocol;

namespace MMICSharp.Tests.Manifests;

/// <summary>
/// Cross-checks the JSON rules against the independent wire vectors in testdata/wire-vectors: each vector's value is
/// rewritten the way MOSIM writes files (enums as names or numbers, "__isset" and unknown keys in every struct),
/// read with the manifest reader, and encoded with Thrift; the bytes must equal the vector's compact encoding. So the
/// reader sets exactly the fields (and __isset flags) the vector has, and writing then reading keeps them.
/// </summary>
public class WireVectorTests
{
    private static readonly string Vectors = Path.Combine(RepositoryPaths.TestData, "wire-vectors");

    public static TheoryData<string> StructVectors()
    {
        var data = new TheoryData<string>();
        foreach (var file in Directory.GetFiles(Vectors, "*.json").Select(Path.GetFileName).Order(StringComparer.Ordinal))
        {
            if (!file!.StartsWith("msg_", StringComparison.Ordinal))
            {
                data.Add(file);
            }
        }

        return data;
    }

    [Theory]
    [MemberData(nameof(StructVectors))]
    public async Task MOSIM_style_JSON_reads_to_the_vector_bytes(string file)
    {
        var (type, mosimJson, expected) = Load(file);

        var value = (TBase)typeof(Manifest).GetMethod(nameof(Manifest.Parse))!.MakeGenericMethod(type).Invoke(null, [mosimJson, file])!;

        Assert.Equal(expected, await EncodeCompact(value));
    }

    [Theory]
    [MemberData(nameof(StructVectors))]
    public async Task Written_JSON_reads_back_to_the_vector_bytes(string file)
    {
        var (type, mosimJson, expected) = Load(file);
        var parse = typeof(Manifest).GetMethod(nameof(Manifest.Parse))!.MakeGenericMethod(type);
        var write = typeof(Manifest).GetMethods().Single(m => string.Equals(m.Name, nameof(Manifest.Write), StringComparison.Ordinal) && m.GetParameters().Length == 1).MakeGenericMethod(type);
        var fromJson = typeof(Serialization).GetMethod(nameof(Serialization.FromJsonString))!.MakeGenericMethod(type);
        var toJson = typeof(Serialization).GetMethod(nameof(Serialization.ToJsonString))!.MakeGenericMethod(type);

        var first = parse.Invoke(null, [mosimJson, file])!;
        var written = (string)write.Invoke(null, [first])!;
        var compact = (string)toJson.Invoke(null, [first])!;

        Assert.DoesNotContain("__isset", written);
        Assert.Equal(expected, await EncodeCompact((TBase)parse.Invoke(null, [written, file])!));
        Assert.Equal(expected, await EncodeCompact((TBase)fromJson.Invoke(null, [compact])!));
    }

    private static (Type Type, string MosimJson, byte[] Compact) Load(string file)
    {
        var vector = JObject.Parse(File.ReadAllText(Path.Combine(Vectors, file)));
        var type = Type.GetType($"MMIStandard.{(string)vector["type"]!}, MMIStandard", throwOnError: true)!;
        var counter = 0;
        var mosim = ToMosimStyle(vector["value"]!, type, ref counter);
        var compact = File.ReadAllBytes(Path.Combine(Vectors, (string)vector["encodings"]!["compact"]!));
        return (type, mosim.ToString(), compact);
    }

    /// <summary>Rewrites the vector notation into what Utf8Json writes, walking the C# type so maps stay maps.</summary>
    private static JToken ToMosimStyle(JToken token, Type type, ref int counter)
    {
        if (token is JObject { Count: 3 } e && e.ContainsKey("enum"))
        {
            // Alternate names and numbers: MOSIM's files contain both.
            return counter++ % 2 == 0 ? e["name"]! : e["value"]!;
        }

        if (token is JObject d && d.ContainsKey("double"))
        {
            return d["double"]!;
        }

        if (token is JArray array)
        {
            var item = type.GetGenericArguments()[0];
            var result = new JArray();
            foreach (var element in array)
            {
                result.Add(ToMosimStyle(element, item, ref counter));
            }

            return result;
        }

        if (token is JObject obj && type.IsGenericType && type.GetGenericTypeDefinition() == typeof(Dictionary<,>))
        {
            var valueType = type.GetGenericArguments()[1];
            var map = new JObject();
            foreach (var p in obj.Properties())
            {
                map[p.Name] = ToMosimStyle(p.Value, valueType, ref counter);
            }

            return map;
        }

        if (token is JObject structure)
        {
            var result = new JObject();
            var isset = new JObject();
            foreach (var p in structure.Properties())
            {
                // Vectors use IDL names ("posture"); MOSIM's files use the C# property names ("Posture").
                var property = type.GetProperties().SingleOrDefault(x => string.Equals(x.Name, p.Name, StringComparison.OrdinalIgnoreCase))
                    ?? throw new InvalidOperationException($"{type.Name} has no {p.Name}");
                result[property.Name] = ToMosimStyle(p.Value, property.PropertyType, ref counter);
            }

            var flags = type.GetField("__isset")?.FieldType.GetFields() ?? [];
            foreach (var flag in flags)
            {
                isset[flag.Name] = result.ContainsKey(flag.Name);
                if (!result.ContainsKey(flag.Name))
                {
                    // Utf8Json writes unset optionals as null.
                    result[flag.Name] = JValue.CreateNull();
                }
            }

            result["__isset"] = isset;
            result["KeyFromANewerMosim"] = new JObject { ["x"] = new JArray(1, "two") };
            return result;
        }

        return token;
    }

    // The SDK's own encoder, so the test checks the bytes MMICSharp actually produces.
    private static Task<byte[]> EncodeCompact(TBase value) => Task.FromResult(ThriftSerialization.ToBytes(value));
}
