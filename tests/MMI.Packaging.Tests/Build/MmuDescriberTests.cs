using MMI.Tests;
using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMICSharp.Manifests;
using MMIPackaging.Build;
using MMIStandard;

namespace MMI.Packaging.Tests.Build;

public class MmuDescriberTests
{
    private static string NodAndShakeDll => Path.Combine(RepositoryPaths.Artifacts, "mmus", "NodAndShake", "NodAndShake.dll");

    [Fact]
    public void Describing_a_built_MMU_gives_the_description_its_attributes_imply_with_the_stable_ID()
    {
        var output = new StringWriter();
        var description = MmuDescriber.Describe(NodAndShakeDll, null, new BuildDiagnostics(output));

        Assert.NotNull(description);
        Assert.Equal("", output.ToString());
        Assert.Equal("mmi.net:NodAndShake/1.0", description.ID);
        Assert.Equal("NodAndShake.dll", description.AssemblyName);
        Assert.Equal(["start", "ready", "end", "abort"], description.Events);

        // The same build gives the same text: the ID is never a fresh GUID.
        var again = MmuDescriber.Describe(NodAndShakeDll, null, new BuildDiagnostics(TextWriter.Null));
        Assert.Equal(Manifest.Write(description), Manifest.Write(again!));
    }

    [Fact]
    public void An_assembly_without_an_MMU_class_is_a_build_error_that_says_what_to_add()
    {
        var output = new StringWriter();
        var path = typeof(MInstruction).Assembly.Location;
        Assert.Null(MmuDescriber.Describe(path, null, new BuildDiagnostics(output)));
        Assert.Contains($"{path}: error MMI0101: no class of MMIStandard carries [MMUDescription]", output.ToString(), StringComparison.Ordinal);
        Assert.Contains("hand-written description.json", output.ToString(), StringComparison.Ordinal);
    }

    [Fact]
    public void Several_described_classes_need_MmuClass_and_MmuClass_picks_one()
    {
        var path = typeof(FirstTestMmu).Assembly.Location;
        var output = new StringWriter();
        Assert.Null(MmuDescriber.Describe(path, null, new BuildDiagnostics(output)));
        Assert.Contains("error MMI0102: several classes carry [MMUDescription]", output.ToString(), StringComparison.Ordinal);
        Assert.Contains(typeof(FirstTestMmu).FullName!, output.ToString(), StringComparison.Ordinal);
        Assert.Contains("<MmuClass>", output.ToString(), StringComparison.Ordinal);

        var picked = MmuDescriber.Describe(path, typeof(SecondTestMmu).FullName, new BuildDiagnostics(TextWriter.Null));
        Assert.Equal("example.org:Second/2.0", picked!.ID);
        Assert.Equal(Path.GetFileName(path), picked.AssemblyName);

        var unknown = new StringWriter();
        Assert.Null(MmuDescriber.Describe(path, "No.Such.Type", new BuildDiagnostics(unknown)));
        Assert.Contains("error MMI0101: MmuClass names 'No.Such.Type'", unknown.ToString(), StringComparison.Ordinal);
    }

    [Fact]
    public void A_missing_assembly_is_an_error_not_a_crash()
    {
        var output = new StringWriter();
        Assert.Null(MmuDescriber.Describe(Path.Combine(Path.GetTempPath(), Guid.NewGuid().ToString("N") + ".dll"), null, new BuildDiagnostics(output)));
        Assert.Contains("error MMI0001: the MMU assembly does not exist", output.ToString(), StringComparison.Ordinal);
    }

    [Fact]
    public void A_hand_written_manifest_must_name_the_built_assembly_and_pass_validation()
    {
        var description = MMUDescriptionGenerator.FromType(typeof(SecondTestMmu), "Other.dll");
        var output = new StringWriter();
        Assert.False(MmuDescriber.Check(description, "description.json", "Built.dll", new BuildDiagnostics(output)));
        Assert.Contains("description.json: error MMI0203: AssemblyName: \"Other.dll\" is not the assembly this project builds (\"Built.dll\")", output.ToString(), StringComparison.Ordinal);

        description.AssemblyName = "Built.dll";
        description.MotionType = " ";
        description.ID = Guid.NewGuid().ToString();
        output = new StringWriter();
        Assert.False(MmuDescriber.Check(description, "description.json", "Built.dll", new BuildDiagnostics(output)));
        var lines = output.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.Contains(lines, l => l.StartsWith("description.json: error MMI0201: MotionType:", StringComparison.Ordinal));
        Assert.Contains(lines, l => l.StartsWith("description.json: warning MMI0202: ID:", StringComparison.Ordinal) && l.Contains("GUID", StringComparison.Ordinal));
    }

    [Fact]
    public void Messages_stay_on_one_line_so_MSBuild_keeps_all_of_them()
    {
        var output = new StringWriter();
        new BuildDiagnostics(output).Error("x.dll", BuildDiagnostics.LoadFailure, "first\nsecond\r\nthird");
        Assert.Equal("x.dll: error MMI0103: first second third" + Environment.NewLine, output.ToString());
    }
}

[MMUDescription("Tests", "1.0", "First", "Pose/Test", "", "first", "first")]
public sealed class FirstTestMmu : MMUBase
{
}

[MMUDescription("Tests", "2.0", "Second", "Pose/Test", "", "second", "second", VendorDomain = "example.org")]
public sealed class SecondTestMmu : MMUBase
{
}
