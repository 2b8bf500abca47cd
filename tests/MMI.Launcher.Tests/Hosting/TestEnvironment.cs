using MMI.Tests;
using MMILauncher.Environment;

namespace MMI.Launcher.Tests.Hosting;

/// <summary>A throw-away environment laid out from the bundle the build produced (artifacts/Environment).</summary>
internal sealed class TestEnvironment : IDisposable
{
    public TestEnvironment()
    {
        Root = Path.Combine(Path.GetTempPath(), "mmi-launcher-tests", Guid.NewGuid().ToString("N"));
        EnvironmentLayout.InitializeFrom(Path.Combine(RepositoryPaths.Artifacts, "Environment"), Root, overwrite: false);
        Layout = new EnvironmentLayout(Root);
    }

    public string Root { get; }

    public EnvironmentLayout Layout { get; }

    public void Dispose()
    {
        try
        {
            Directory.Delete(Root, recursive: true);
        }
        catch (IOException)
        {
        }
    }
}
