using System.Runtime.CompilerServices;

namespace MMI.Tests;

/// <summary>
/// Snapshot checks against approved files beside the calling test: on a difference the actual text is written to
/// <c>&lt;name&gt;.received.txt</c> for review, and copying it over <c>&lt;name&gt;.approved.txt</c> accepts it.
/// </summary>
internal static class ApprovedFiles
{
    public static void Verify(string name, string actual, [CallerFilePath] string source = "")
    {
        var folder = Path.GetDirectoryName(source)!;
        var approved = Path.Combine(folder, name + ".approved.txt");
        var received = Path.Combine(folder, name + ".received.txt");
        var expected = File.Exists(approved) ? File.ReadAllText(approved) : null;
        if (expected != actual.Replace("\r\n", "\n"))
        {
            File.WriteAllText(received, actual);
            Assert.Fail($"{name} differs from {approved}; review {received} and copy it over the approved file if the change is intended.");
        }

        File.Delete(received);
    }
}
