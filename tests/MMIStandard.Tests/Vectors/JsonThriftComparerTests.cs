using MMIStandard;

namespace MMI.Tests.Wire.Vectors;

/// <summary>The vector comparison must catch what the generated Equals misses, or the vector tests prove nothing.</summary>
public sealed class JsonThriftComparerTests
{
    [Fact]
    public void Negative_zero_and_zero_are_different_doubles()
    {
        using var vector = WireVector.Load("MQuaternion");
        var value = (MQuaternion)JsonThrift.Build(vector.Root.GetProperty("value"), typeof(MQuaternion))!;
        Assert.Empty(JsonThriftComparer.Compare(vector.Root.GetProperty("value"), value, typeof(MQuaternion)));

        var flipped = new MQuaternion(value.X, value.Y, value.Z == 0 && double.IsNegative(value.Z) ? 0.0 : -0.0, value.W);
        var difference = Assert.Single(JsonThriftComparer.Compare(vector.Root.GetProperty("value"), flipped, typeof(MQuaternion)));
        Assert.StartsWith("$.Z:", difference, StringComparison.Ordinal);
    }

    [Fact]
    public void An_unset_optional_field_is_reported_even_if_it_holds_the_value()
    {
        using var vector = WireVector.Load("MBoolResponse_logdata");
        var value = (MBoolResponse)JsonThrift.Build(vector.Root.GetProperty("value"), typeof(MBoolResponse))!;
        value.__isset.LogData = false;
        var difference = Assert.Single(JsonThriftComparer.Compare(vector.Root.GetProperty("value"), value, typeof(MBoolResponse)));
        Assert.StartsWith("$.LogData:", difference, StringComparison.Ordinal);
    }

    [Fact]
    public void Map_order_matters()
    {
        using var vector = WireVector.Load("MInstruction");
        var json = vector.Root.GetProperty("value");
        var value = (MInstruction)JsonThrift.Build(json, typeof(MInstruction))!;
        Assert.True(value.Properties!.Count > 1, "The MInstruction vector is documented with several sorted Properties keys.");
        value.Properties = value.Properties.Reverse().ToDictionary(e => e.Key, e => e.Value, StringComparer.Ordinal);
        Assert.NotEmpty(JsonThriftComparer.Compare(json, value, typeof(MInstruction)));
    }
}
