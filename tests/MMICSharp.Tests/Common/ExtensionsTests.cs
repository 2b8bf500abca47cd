using System.Globalization;
using MMICSharp.Common;

namespace MMICSharp.Tests.Common;

public class ExtensionsTests
{
    private static readonly Dictionary<string, string> Properties = new(StringComparer.Ordinal)
    {
        ["Velocity"] = "1.5",
        ["Count"] = "3",
        ["Response"] = "1",
        ["Flag"] = "False",
        ["Name"] = "neck",
        ["Broken"] = "1,5",
    };

    [Fact]
    public void Numbers_are_parsed_with_the_invariant_culture_whatever_the_host_culture()
    {
        var previous = CultureInfo.CurrentCulture;
        try
        {
            CultureInfo.CurrentCulture = CultureInfo.GetCultureInfo("de-DE");
            Assert.True(Properties.GetValue(out float f, "Velocity"));
            Assert.Equal(1.5f, f);
            Assert.True(Properties.GetValue(out double d, "Velocity"));
            Assert.Equal(1.5, d);
        }
        finally
        {
            CultureInfo.CurrentCulture = previous;
        }
    }

    [Fact]
    public void Keys_are_tried_in_order_and_unparsable_values_are_skipped()
    {
        Assert.True(Properties.GetValue(out double value, "Missing", "Broken", "Velocity"));
        Assert.Equal(1.5, value);
        Assert.True(Properties.GetValue(out int count, "Count"));
        Assert.Equal(3, count);
        Assert.True(Properties.GetValue(out string name, "Name"));
        Assert.Equal("neck", name);
    }

    [Fact]
    public void Booleans_accept_words_and_digits()
    {
        Assert.True(Properties.GetValue(out bool response, "Response"));
        Assert.True(response);
        Assert.True(Properties.GetValue(out bool flag, "Flag"));
        Assert.False(flag);
        Assert.False(Properties.GetValue(out bool _, "Name"));
    }

    [Fact]
    public void Missing_keys_return_false_and_a_default()
    {
        Assert.False(Properties.GetValue(out float f, "Nope"));
        Assert.Equal(0f, f);
        Assert.False(Properties.GetValue(out string s, "Nope"));
        Assert.Equal(string.Empty, s);
    }
}
