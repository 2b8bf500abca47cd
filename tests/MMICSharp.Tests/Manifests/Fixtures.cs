namespace MMICSharp.Tests.Manifests;

/// <summary>Locates the MOSIM-style manifest files copied beside the test assembly.</summary>
internal static class Fixtures
{
    public static string Folder => Path.Combine(AppContext.BaseDirectory, "Manifests", "Fixtures");

    public static string PathOf(string name)
    {
        var path = Path.Combine(Folder, name);
        Assert.True(File.Exists(path), $"fixture {name} was not copied to {Folder}");
        return path;
    }

    /// <summary>1-based line of the first line containing <paramref name="marker"/>, read from the file itself.</summary>
    public static int LineOf(string name, string marker)
    {
        var lines = File.ReadAllLines(PathOf(name));
        var index = Array.FindIndex(lines, l => l.Contains(marker, StringComparison.Ordinal));
        Assert.True(index >= 0, $"marker {marker} not in {name}");
        return index + 1;
    }
}
