namespace MMILauncher.Environment;

/// <summary>
/// The folders of an MMI environment: <c>Adapters/</c> and <c>Services/</c> (one executable per subfolder, described by
/// its <c>description.json</c>), <c>MMUs/</c> (MMU packages, passed to every adapter) and <c>Logs/</c> (one log file per
/// child process, written by the launcher).
/// </summary>
internal sealed class EnvironmentLayout
{
    public EnvironmentLayout(string root)
    {
        Root = Path.GetFullPath(root);
    }

    public string Root { get; }

    public string Adapters => Path.Combine(Root, "Adapters");

    public string Services => Path.Combine(Root, "Services");

    /// <summary>With a trailing separator, as MOSIM's launcher passes it to adapters (<c>-m "&lt;env&gt;/MMUs/"</c>).</summary>
    public string Mmus => Path.Combine(Root, "MMUs") + Path.DirectorySeparatorChar;

    public string Logs => Path.Combine(Root, "Logs");

    /// <summary>Creates the folders that are missing; existing content is left alone.</summary>
    public EnvironmentLayout EnsureCreated()
    {
        foreach (var folder in new[] { Root, Adapters, Services, Mmus, Logs })
        {
            Directory.CreateDirectory(folder);
        }

        return this;
    }

    /// <summary>The environment bundled with this build of the launcher (laid out next to it by the build).</summary>
    public static string BundledRoot => Path.Combine(AppContext.BaseDirectory, "Environment");

    /// <summary>
    /// Copies the bundled environment (the C# adapter and the bundled MMUs) into <paramref name="target"/>, leaving files
    /// that exist alone unless <paramref name="overwrite"/>; returns the number of files written.
    /// </summary>
    public static int InitializeFromBundle(string target, bool overwrite) => InitializeFrom(BundledRoot, target, overwrite);

    /// <summary>Copies the environment at <paramref name="source"/> into <paramref name="target"/> (see <see cref="InitializeFromBundle"/>).</summary>
    public static int InitializeFrom(string source, string target, bool overwrite)
    {
        if (!Directory.Exists(source))
        {
            throw new DirectoryNotFoundException($"There is no bundled environment at {source}; build the solution (dotnet build MMI.sln) to lay it out.");
        }

        var layout = new EnvironmentLayout(target).EnsureCreated();
        var written = 0;
        foreach (var file in Directory.EnumerateFiles(source, "*", SearchOption.AllDirectories))
        {
            var relative = Path.GetRelativePath(source, file);
            if (relative.StartsWith("Logs" + Path.DirectorySeparatorChar, StringComparison.Ordinal))
            {
                continue;
            }

            var destination = Path.Combine(layout.Root, relative);
            if (File.Exists(destination) && !overwrite)
            {
                continue;
            }

            Directory.CreateDirectory(Path.GetDirectoryName(destination)!);
            File.Copy(file, destination, overwrite: true);
            written++;
        }

        return written;
    }
}
