namespace MMI.Tests;

/// <summary>
/// Snapshot checks against approved files in a folder of the repository: on a difference the actual text is written to
/// <c>&lt;name&gt;.received.txt</c> for review, and copying it over <c>&lt;name&gt;.approved.txt</c> accepts it.
/// </summary>
/// <remarks>
/// The folder is named relative to the repository root rather than taken from <c>[CallerFilePath]</c>: a CI build
/// with <c>ContinuousIntegrationBuild=true</c> maps source paths to <c>/_/</c>, where no approved file exists.
/// </remarks>
internal static class ApprovedFiles
{
    public static void Verify(string folderInRepository, string name, string actual)
    {
        var folder = Path.Combine(RepositoryPaths.Root, folderInRepository);
        var approved = Path.Combine(folder, name + ".approved.txt");
        var received = Path.Combine(folder, name + ".received.txt");
        var expected = File.Exists(approved) ? File.ReadAllText(approved) : null;
        if (!string.Equals(expected, actual.Replace("\r\n", "\n"), StringComparison.Ordinal))
        {
            File.WriteAllText(received, actual);
            Assert.Fail($"{name} differs from {approved}; review {received} and copy it over the approved file if the change is intended.");
        }

        File.Delete(received);
    }
}
