namespace MMI.Hosting.Tests.Support;

/// <summary>
/// A file name in the temp folder for the Scripted fixture to wait for (its <c>waitForFile</c> function and its
/// <c>WaitForFile</c> instruction property): the MMU writes <see cref="Path"/>.started when it begins to wait, and
/// returns once the test creates <see cref="Path"/>.
/// </summary>
internal sealed class TempFile : IDisposable
{
    public string Path { get; } = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "mmi-lifecycle-" + Guid.NewGuid().ToString("N"));

    /// <summary>Whether the MMU has begun to wait for the file.</summary>
    public bool Reached => File.Exists(Path + ".started");

    /// <summary>Creates the file, which lets the waiting MMU return.</summary>
    public void Release() => File.WriteAllText(Path, "");

    public void Dispose()
    {
        File.Delete(Path);
        File.Delete(Path + ".started");
    }
}
