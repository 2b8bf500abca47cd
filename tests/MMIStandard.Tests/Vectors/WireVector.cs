using System.Text.Json;

namespace MMI.Tests.Wire.Vectors;

/// <summary>One vector of testdata/wire-vectors: its JSON description and its bytes in both protocols.</summary>
internal sealed class WireVector : IDisposable
{
    private WireVector(string name, JsonDocument document)
    {
        Name = name;
        Document = document;
    }

    public string Name { get; }

    public JsonDocument Document { get; }

    public JsonElement Root => Document.RootElement;

    /// <summary>RPC message vectors carry a service and method instead of a struct type.</summary>
    public bool IsMessage => Root.TryGetProperty("service", out _);

    public static string Directory => Path.Combine(RepositoryPaths.TestData, "wire-vectors");

    /// <summary>
    /// Every JSON file of the folder is a wire vector (the folder holds nothing else), so a vector whose .bin files are
    /// missing fails in <see cref="Bytes"/> instead of being skipped. New vectors are picked up without touching the tests.
    /// </summary>
    public static IEnumerable<string> Names() => System.IO.Directory.EnumerateFiles(Directory, "*.json")
        .Select(path => Path.GetFileNameWithoutExtension(path))
        .OrderBy(name => name, StringComparer.Ordinal);

    public static string BinPath(string name, WireProtocol protocol) =>
        Path.Combine(Directory, $"{name}.{ThriftCodec.FileTag(protocol)}.bin");

    public static WireVector Load(string name) =>
        new(name, JsonDocument.Parse(File.ReadAllBytes(Path.Combine(Directory, name + ".json"))));

    public byte[] Bytes(WireProtocol protocol)
    {
        var path = BinPath(Name, protocol);
        Assert.True(File.Exists(path), $"{Name}: {Path.GetFileName(path)} is missing.");
        return File.ReadAllBytes(path);
    }

    public void Dispose() => Document.Dispose();
}
