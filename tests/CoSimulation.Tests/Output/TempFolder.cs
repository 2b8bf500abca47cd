namespace CoSimulation.Tests.Output;

internal static class TempFolder
{
    /// <summary>A new empty folder under the system temp folder (left behind for inspection when a test fails).</summary>
    public static string Create()
    {
        var path = Path.Combine(Path.GetTempPath(), "mmi-output-tests", Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(path);
        return path;
    }
}
