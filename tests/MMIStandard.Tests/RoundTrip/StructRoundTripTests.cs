using System.Collections;

namespace MMI.Tests.Wire.RoundTrip;

/// <summary>
/// Every generated struct survives write → read → write in both protocols with all its fields, and the
/// optional-field rules hold: unset optionals are not written, an empty optional collection is.
/// </summary>
public sealed class StructRoundTripTests
{
    public static TheoryData<string> StructTypes() => new(ThriftFields.StandardStructs().Select(t => t.Name));

    public static TheoryData<string, string> OptionalCollectionFields()
    {
        var data = new TheoryData<string, string>();
        foreach (var type in ThriftFields.StandardStructs())
        {
            foreach (var field in ThriftFields.Of(type).Where(f => f.HasIssetFlag && typeof(ICollection).IsAssignableFrom(f.Type)))
            {
                data.Add(type.Name, field.Name);
            }
        }

        return data;
    }

    [Fact]
    public void Reflection_finds_every_struct_of_the_standard()
    {
        // MOSIM's IDL has 64 structs (testdata/mosim-idl/mosim-idl.json); fewer means the discovery below tests too little.
        Assert.Equal(64, ThriftFields.StandardStructs().Count);
    }

    [Theory]
    [MemberData(nameof(StructTypes))]
    public async Task A_fully_populated_struct_round_trips(string typeName)
    {
        var type = TypeOf(typeName);
        var original = new SampleFactory().Create(type);
        var fields = ThriftFields.Of(type);
        Assert.All(fields, f => Assert.True(f.IsWritten(original), $"{typeName}.{f.Name} is not set by the factory."));

        foreach (var protocol in Enum.GetValues<WireProtocol>())
        {
            var bytes = await ThriftCodec.EncodeAsync(original, protocol);
            var written = await WireWalker.TopLevelFieldIdsAsync(bytes, protocol);
            Assert.True(written.Count == fields.Count, $"{typeName} ({protocol}): {fields.Count} fields set, {written.Count} written.");
            Assert.True(written.SequenceEqual(written.Order()), $"{typeName} ({protocol}): fields not in id order: {string.Join(",", written)}.");

            var decoded = await ThriftCodec.DecodeAsync(type, bytes, protocol);
            Assert.True(original.Equals(decoded), $"{typeName} ({protocol}): decoded value differs.\n{original}\n{decoded}");
            Bytes.AssertEqual(bytes, await ThriftCodec.EncodeAsync(decoded, protocol), $"{typeName} ({protocol}) re-encoded");
        }
    }

    [Theory]
    [MemberData(nameof(StructTypes))]
    public async Task Unset_optional_fields_are_not_written(string typeName)
    {
        var type = TypeOf(typeName);
        var original = new SampleFactory().Create(type, withOptionalFields: false);
        var fields = ThriftFields.Of(type);
        var required = fields.Count(f => !f.HasIssetFlag);

        foreach (var protocol in Enum.GetValues<WireProtocol>())
        {
            var bytes = await ThriftCodec.EncodeAsync(original, protocol);
            Assert.Equal(required, (await WireWalker.TopLevelFieldIdsAsync(bytes, protocol)).Count);

            var decoded = await ThriftCodec.DecodeAsync(type, bytes, protocol);
            Assert.All(fields.Where(f => f.HasIssetFlag), f => Assert.False(f.IssetFlag(decoded), $"{typeName}.{f.Name} is set after decoding."));
            Assert.True(original.Equals(decoded), $"{typeName} ({protocol}): decoded value differs.\n{original}\n{decoded}");
            Bytes.AssertEqual(bytes, await ThriftCodec.EncodeAsync(decoded, protocol), $"{typeName} ({protocol}) re-encoded");
        }
    }

    [Theory]
    [MemberData(nameof(OptionalCollectionFields))]
    public async Task An_empty_optional_collection_differs_on_the_wire_from_an_unset_one(string typeName, string fieldName)
    {
        var type = TypeOf(typeName);
        var field = ThriftFields.Of(type).Single(f => string.Equals(f.Name, fieldName, StringComparison.Ordinal));
        var unset = new SampleFactory().Create(type, withOptionalFields: false);
        var empty = new SampleFactory().Create(type, withOptionalFields: false);
        field.SetValue(empty, Activator.CreateInstance(field.Type));

        Assert.False(unset.Equals(empty), $"{typeName}: Equals does not tell an empty {fieldName} from an unset one.");
        foreach (var protocol in Enum.GetValues<WireProtocol>())
        {
            var unsetBytes = await ThriftCodec.EncodeAsync(unset, protocol);
            var emptyBytes = await ThriftCodec.EncodeAsync(empty, protocol);
            Assert.False(unsetBytes.AsSpan().SequenceEqual(emptyBytes), $"{typeName}.{fieldName} ({protocol}): empty and unset encode the same.");

            var decodedEmpty = await ThriftCodec.DecodeAsync(type, emptyBytes, protocol);
            Assert.True(field.IssetFlag(decodedEmpty), $"{typeName}.{fieldName} ({protocol}): an empty collection came back unset.");
            Assert.Empty((ICollection)field.GetValue(decodedEmpty)!);
            Assert.False(field.IssetFlag(await ThriftCodec.DecodeAsync(type, unsetBytes, protocol)));
        }
    }

    private static Type TypeOf(string name) => ThriftFields.StandardStructs().Single(t => string.Equals(t.Name, name, StringComparison.Ordinal));
}
