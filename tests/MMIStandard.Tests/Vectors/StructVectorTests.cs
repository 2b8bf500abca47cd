namespace MMI.Tests.Wire.Vectors;

/// <summary>
/// Every vector against the generated C# types: decoding gives exactly the JSON value, and the value
/// built from the JSON encodes to exactly the vector bytes, in compact and strict binary protocol.
/// </summary>
public sealed class StructVectorTests
{
    public static TheoryData<string> StructVectors() => new(WireVector.Names().Where(n => !IsMessage(n)));

    [Fact]
    public void Every_bin_file_belongs_to_a_json_vector()
    {
        // An orphaned .bin would be silently skipped by the discovery, so it is an error of its own.
        var orphans = Directory.EnumerateFiles(WireVector.Directory, "*.bin")
            .Select(Path.GetFileName)
            .Where(file => !File.Exists(Path.Combine(WireVector.Directory, file!.Split('.')[0] + ".json")))
            .ToList();
        Assert.True(orphans.Count == 0, "No JSON for: " + string.Join(", ", orphans));
        Assert.NotEmpty(WireVector.Names());
    }

    [Theory]
    [MemberData(nameof(StructVectors))]
    public async Task Decoding_the_bytes_gives_the_json_value(string vectorName)
    {
        using var vector = WireVector.Load(vectorName);
        var type = StructType(vector);
        foreach (var protocol in Enum.GetValues<WireProtocol>())
        {
            var decoded = await ThriftCodec.DecodeAsync(type, vector.Bytes(protocol), protocol);
            var differences = JsonThriftComparer.Compare(vector.Root.GetProperty("value"), decoded, type);
            Assert.True(differences.Count == 0, $"{vectorName} ({protocol}):\n" + string.Join("\n", differences.Take(20)));
        }
    }

    [Theory]
    [MemberData(nameof(StructVectors))]
    public async Task Encoding_the_json_value_gives_the_bytes(string vectorName)
    {
        using var vector = WireVector.Load(vectorName);
        var type = StructType(vector);
        var value = (Thrift.Protocol.TBase)JsonThrift.Build(vector.Root.GetProperty("value"), type)!;
        foreach (var protocol in Enum.GetValues<WireProtocol>())
        {
            Bytes.AssertEqual(vector.Bytes(protocol), await ThriftCodec.EncodeAsync(value, protocol), $"{vectorName} ({protocol})");
        }
    }

    private static bool IsMessage(string name)
    {
        using var vector = WireVector.Load(name);
        return vector.IsMessage;
    }

    private static Type StructType(WireVector vector)
    {
        var name = vector.Root.GetProperty("type").GetString();
        var type = ThriftFields.StandardAssembly.GetType("MMIStandard." + name);
        Assert.True(type != null && ThriftFields.IsStruct(type), $"{vector.Name}: no generated struct MMIStandard.{name}.");
        return type!;
    }
}
