using MMI.Tests;

namespace MMI.Hosting.Tests.Support;

/// <summary>The fixture MMU packages the test build lays out, and throw-away MMU roots made from them.</summary>
internal static class FixturePackages
{
    public const string Scripted = "Scripted";
    public const string UsesLibV1 = "UsesLibV1";
    public const string UsesLibV2 = "UsesLibV2";
    public const string PrivateDependency = "PrivateDependency";
    public const string ThrowingConstructor = "ThrowingConstructor";
    public const string BundlesContract = "BundlesContract";
    public const string HangingConstructor = "HangingConstructor";

    public static string ScriptedId => IdOf(Scripted);

    public static string HangingConstructorId => IdOf(HangingConstructor);

    public static string Built => Path.Combine(RepositoryPaths.Artifacts, "fixtures", "mmus");

    public static string IdOf(string name) => $"fixtures.mmi.net:{name}/1.0";

    /// <summary>A fresh folder under the temp directory holding copies of the named packages.</summary>
    public static TempRoot CreateRoot(params string[] packages)
    {
        var root = new TempRoot();
        foreach (var package in packages)
        {
            root.AddPackage(package);
        }

        return root;
    }
}

/// <summary>A temporary MMU root, deleted on dispose.</summary>
internal sealed class TempRoot : IDisposable
{
    public TempRoot()
    {
        Path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "mmi-adapter-tests", Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(Path);
    }

    public string Path { get; }

    public string AddPackage(string fixture, string? asName = null)
    {
        var target = System.IO.Path.Combine(Path, asName ?? fixture);
        CopyFolder(System.IO.Path.Combine(FixturePackages.Built, fixture), target);
        return target;
    }

    public string AddZip(string fixture, string? asName = null)
    {
        var zip = System.IO.Path.Combine(Path, (asName ?? fixture) + ".zip");
        System.IO.Compression.ZipFile.CreateFromDirectory(System.IO.Path.Combine(FixturePackages.Built, fixture), zip);
        return zip;
    }

    public string AddFolder(string name, IDictionary<string, string> files)
    {
        var folder = System.IO.Path.Combine(Path, name);
        Directory.CreateDirectory(folder);
        foreach (var (file, content) in files)
        {
            File.WriteAllText(System.IO.Path.Combine(folder, file), content);
        }

        return folder;
    }

    public static void CopyFolder(string source, string target)
    {
        if (!Directory.Exists(source))
        {
            throw new DirectoryNotFoundException($"Fixture package {source} is missing; the test build should have laid it out.");
        }

        foreach (var directory in Directory.EnumerateDirectories(source, "*", SearchOption.AllDirectories))
        {
            Directory.CreateDirectory(directory.Replace(source, target));
        }

        Directory.CreateDirectory(target);
        foreach (var file in Directory.EnumerateFiles(source, "*", SearchOption.AllDirectories))
        {
            File.Copy(file, file.Replace(source, target), overwrite: true);
        }
    }

    public void Dispose()
    {
        try
        {
            Directory.Delete(Path, recursive: true);
        }
        catch (IOException)
        {
        }
    }
}
