namespace MMI.Tests;

/// <summary>
/// Finds the repository from a test's output directory, so tests run the same in a work tree, a fresh clone and CI.
/// Everything a test reads lives inside the repository.
/// </summary>
internal static class RepositoryPaths
{
    private static readonly Lazy<string> LazyRoot = new(FindRoot);

    /// <summary>The folder that holds MMI.sln.</summary>
    public static string Root => LazyRoot.Value;

    /// <summary>testdata/: the wire vectors, the skeleton forward-kinematics vectors and MOSIM's IDL tables.</summary>
    public static string TestData => Path.Combine(Root, "testdata");

    private static string FindRoot()
    {
        for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
        {
            if (File.Exists(Path.Combine(dir.FullName, "MMI.sln")))
            {
                return dir.FullName;
            }
        }

        throw new DirectoryNotFoundException($"No MMI.sln above {AppContext.BaseDirectory}.");
    }
}
