using MMI.Tests;

namespace MMI.Cli.Tests;

/// <summary>Throw-away folders for the tests, removed on dispose.</summary>
internal sealed class TempFolder : IDisposable
{
    public TempFolder()
    {
        Path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "mmi-cli-tests", Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(Path);
    }

    public string Path { get; }

    public string Combine(params string[] parts) => System.IO.Path.Combine([Path, .. parts]);

    /// <summary>Copies the NodAndShake package the build produced (artifacts/mmus/NodAndShake) into this folder.</summary>
    public string CopyNodAndShake(string name = "NodAndShake")
    {
        var source = System.IO.Path.Combine(RepositoryPaths.Artifacts, "mmus", "NodAndShake");
        var target = Combine(name);
        CopyFolder(source, target);
        return target;
    }

    /// <summary>Copies a fixture package the test build produced (artifacts/fixtures/mmus/NAME) into this folder.</summary>
    public string CopyFixture(string fixture, string? name = null)
    {
        var target = Combine(name ?? fixture);
        CopyFolder(System.IO.Path.Combine(RepositoryPaths.Artifacts, "fixtures", "mmus", fixture), target);
        return target;
    }

    public static void CopyFolder(string source, string target)
    {
        Directory.CreateDirectory(target);
        foreach (var file in Directory.EnumerateFiles(source, "*", SearchOption.AllDirectories))
        {
            var destination = System.IO.Path.Combine(target, System.IO.Path.GetRelativePath(source, file));
            Directory.CreateDirectory(System.IO.Path.GetDirectoryName(destination)!);
            File.Copy(file, destination);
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
        catch (UnauthorizedAccessException)
        {
        }
    }
}
