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

    /// <summary>The configuration these tests were built in (Debug or Release), which picks the build outputs they use.</summary>
    public static string Configuration { get; } =
        typeof(RepositoryPaths).Assembly.GetCustomAttributes(typeof(System.Reflection.AssemblyConfigurationAttribute), false)
            .OfType<System.Reflection.AssemblyConfigurationAttribute>().FirstOrDefault()?.Configuration ?? "Debug";

    /// <summary>artifacts/&lt;configuration&gt;: the MMU packages, zips and the bundled environment the build lays out.</summary>
    public static string Artifacts => Path.Combine(Root, "artifacts", Configuration);

    /// <summary>
    /// The built dll of an executable project of the repository, for tests that run it as a process (a test project
    /// only references it for build order, never its code).
    /// </summary>
    /// <param name="projectFolder">The project folder relative to the repository root, e.g. <c>src/Adapter.CSharp</c>.</param>
    /// <param name="assemblyName">The project's assembly name, e.g. <c>MMIAdapterCSharp</c>.</param>
    public static string BuiltExecutable(string projectFolder, string assemblyName)
    {
        var framework = new DirectoryInfo(AppContext.BaseDirectory.TrimEnd(Path.DirectorySeparatorChar)).Name;
        var path = Path.Combine(Root, projectFolder, "bin", Configuration, framework, assemblyName + ".dll");
        return File.Exists(path) ? path : throw new FileNotFoundException($"{path} has not been built; the test project builds it first.", path);
    }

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
