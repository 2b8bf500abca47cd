using MMI.Tests;
using MMICSharp.Common;
using PublicApiGenerator;

namespace MMICSharp.Tests.PublicApi;

/// <summary>
/// MMICSharp and MMIStandard are the contract MMU vendors compile against; their public surface may change only on
/// purpose. On a difference the test writes the new surface beside the approved file as <c>*.received.txt</c>;
/// review it and, if the change is intended, copy it over the <c>*.approved.txt</c> file.
/// </summary>
public class PublicApiTests
{
    [Theory]
    [InlineData("MMICSharp")]
    [InlineData("MMIStandard")]
    public void The_public_api_matches_the_approved_snapshot(string assemblyName)
    {
        var assembly = string.Equals(assemblyName, "MMICSharp", StringComparison.Ordinal) ? typeof(MMUBase).Assembly : typeof(global::MMIStandard.MBoolResponse).Assembly;
        var actual = assembly.GeneratePublicApi(new ApiGeneratorOptions { IncludeAssemblyAttributes = false }).ReplaceLineEndings("\n");

        var folder = Path.Combine(RepositoryPaths.Root, "tests", "MMICSharp.Tests", "PublicApi");
        var approvedPath = Path.Combine(folder, assemblyName + ".approved.txt");
        var receivedPath = Path.Combine(folder, assemblyName + ".received.txt");
        var approved = File.Exists(approvedPath) ? File.ReadAllText(approvedPath).ReplaceLineEndings("\n") : string.Empty;

        if (!string.Equals(approved, actual, StringComparison.Ordinal))
        {
            File.WriteAllText(receivedPath, actual);
            Assert.Fail($"The public API of {assemblyName} changed. Review {receivedPath}; if the change is intended, replace {approvedPath} with it.");
        }

        File.Delete(receivedPath);
    }
}
