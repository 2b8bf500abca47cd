using System.Globalization;

namespace MMI.Tests.Wire;

internal static class Bytes
{
    /// <summary>Fails with the first differing offset and a hex window around it, which is what one needs to find the field.</summary>
    public static void AssertEqual(byte[] expected, byte[] actual, string what)
    {
        if (expected.AsSpan().SequenceEqual(actual))
        {
            return;
        }

        var common = Math.Min(expected.Length, actual.Length);
        var at = 0;
        while (at < common && expected[at] == actual[at])
        {
            at++;
        }

        var from = Math.Max(0, at - 16);
        Assert.Fail(string.Create(CultureInfo.InvariantCulture,
            $"{what}: bytes differ at offset {at} (expected {expected.Length} bytes, got {actual.Length}).\n" +
            $"expected[{from}..]: {Window(expected, from)}\nactual  [{from}..]: {Window(actual, from)}"));
    }

    private static string Window(byte[] bytes, int from) =>
        from >= bytes.Length ? "(end)" : Convert.ToHexString(bytes, from, Math.Min(48, bytes.Length - from));
}
