namespace MMI.Tests;

/// <summary>
/// Finds the repository and the shared specification folder from a test's output directory,
/// so tests run the same in a work tree, a fresh clone and CI (where shared/ sits beside the clone).
/// </summary>
internal static class RepositoryPaths
{
    private static readonly Lazy<string> LazyRoot = new(FindRoot);

    /// <summary>The folder that holds MMI.sln.</summary>
    public static string Root => LazyRoot.Value;

    /// <summary>The shared/ folder beside the repository (the paper, the specs and the wire vectors).</summary>
    public static string Shared
    {
        get
        {
            var candidate = Path.GetFullPath(Path.Combine(Root, "..", "shared"));
            if (!Directory.Exists(candidate))
            {
                throw new DirectoryNotFoundException($"The shared folder was expected beside the repository at {candidate}.");
            }

            return candidate;
        }
    }

    /// <summary>shared/vectors: the byte-level Thrift test vectors.</summary>
    public static string Vectors => Path.Combine(Shared, "vectors");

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
