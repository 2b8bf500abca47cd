using System.Text;
using MMICSharp.Manifests;
using MMIStandard;

namespace MMICSharp.Tests.Manifests;

public class ManifestReadTests
{
    [Fact]
    public void Reads_a_MOSIM_generated_file_with_isset_extra_keys_and_nulls()
    {
        var d = Manifest.ReadMmuDescription(Fixtures.PathOf("mosim-generated.json"));

        Assert.Equal("ReachMMU", d.Name);
        Assert.Equal("7c9e6679-7425-40de-944b-e07fc1f90ae7", d.ID);
        Assert.Equal("Jan Kłodowski", d.Author);
        Assert.Equal("Reaches for a target object with one hand; über 🤖. Path: C:\\MMUs\\Reach, \"quoted\".", d.LongDescription);
        Assert.Equal(["start", "PositioningFinished", "end"], d.Events!);
        Assert.Equal("3", d.Properties!["Priority"]);

        // null in the file means "not set", exactly as the __isset object says.
        Assert.Null(d.UpdateUrl);
        Assert.False(d.__isset.UpdateUrl);
        Assert.True(d.__isset.MmuUrl);

        var geometry = d.Prerequisites![0].GeometryConstraint!;
        Assert.Equal(MTranslationConstraintType.ELLIPSOID, geometry.TranslationConstraint!.Type);
        Assert.Equal(-0.8, geometry.TranslationConstraint.Limits!.X!.Min);
        Assert.Equal(0.5, geometry.WeightingFactor);
        Assert.False(geometry.__isset.ParentToConstraint);
        Assert.False(d.Prerequisites[0].__isset.VelocityConstraint);
    }

    [Fact]
    public void Reads_enums_as_names_and_as_numbers()
    {
        var d = Manifest.ReadMmuDescription(Fixtures.PathOf("mosim-generated.json"));

        Assert.Equal(MDependencyType.Service, d.Dependencies![0].Type);
        Assert.Equal(MDependencyType.MMIFramework, d.Dependencies[1].Type); // written as 3 in the file
    }

    [Fact]
    public void Optional_version_parts_are_set_only_when_present()
    {
        var d = Manifest.ReadMmuDescription(Fixtures.PathOf("mosim-generated.json"));
        var excluded = d.Dependencies![0].ExcludedVersions!;

        Assert.Equal(32767, d.Dependencies[0].MaxVersion!.Minor);
        Assert.Equal(-1, excluded[1].Subsub);
        Assert.True(excluded[1].__isset.Subsub);
        Assert.False(excluded[0].__isset.Subsub);
        Assert.False(d.Dependencies[1].MinVersion!.__isset.Minor);
        Assert.True(d.Dependencies[1].MaxVersion!.__isset.Minor);
    }

    [Fact]
    public void Reads_single_quoted_strings_and_skips_a_UTF8_BOM()
    {
        var path = Fixtures.PathOf("single-quoted-bom.json");
        Assert.Equal(new byte[] { 0xEF, 0xBB, 0xBF }, File.ReadAllBytes(path)[..3]);

        var d = Manifest.ReadMmuDescription(path);

        Assert.Equal("Nod \"yes\" MMU", d.Name);
        Assert.Equal("It's a nod; path C:\\MMUs", d.LongDescription);
        Assert.Equal("0 = 'no', 1 = 'yes'", d.Parameters![0].Description);
        Assert.True(d.Parameters[0].Required);
    }

    [Fact]
    public void A_BOM_kept_as_character_in_a_string_is_skipped()
    {
        var json = "\uFEFF" + File.ReadAllText(Fixtures.PathOf("single-quoted-bom.json"), new UTF8Encoding(false)).TrimStart('\uFEFF');

        Assert.Equal("NodShakeMMU.dll", Manifest.ParseMmuDescription(json).AssemblyName);
    }

    [Fact]
    public void Reads_from_a_stream_and_leaves_it_open()
    {
        using var stream = File.OpenRead(Fixtures.PathOf("mosim-generated.json"));

        var d = Manifest.ReadMmuDescription(stream, "entry.json");

        Assert.Equal("Pose/Reach", d.MotionType);
        Assert.True(stream.CanRead);
    }

    [Fact]
    public void Reads_an_adapter_description()
    {
        var d = Manifest.ReadExecutableDescription(Fixtures.PathOf("adapter-description.json"));

        Assert.Equal("MMIAdapterCSharp.exe", d.ExecutableName);
        Assert.Equal(["Thrift.dll", "MMIStandard.dll"], d.Dependencies!);
        Assert.Null(d.Vendor);
        Assert.False(d.__isset.Vendor);
    }

    [Fact]
    public void Reads_UTF16_with_BOM()
    {
        var text = File.ReadAllText(Fixtures.PathOf("adapter-description.json"));
        using var stream = new MemoryStream(Encoding.Unicode.GetPreamble().Concat(Encoding.Unicode.GetBytes(text)).ToArray());

        Assert.Equal("Zoë Kłodowski", Manifest.ReadExecutableDescription(stream, "utf16.json").Author);
    }

    [Fact]
    public void Missing_required_fields_read_as_unset_so_validation_can_report_them_all()
    {
        var d = Manifest.ParseMmuDescription("{ \"Name\": \"X\" }");

        Assert.Null(d.ID);
        Assert.Null(d.MotionType);
    }

    [Fact]
    public void A_missing_file_is_a_ManifestException_naming_the_file()
    {
        var path = Path.Combine(Path.GetTempPath(), "mmi-" + Guid.NewGuid().ToString("N"), Manifest.FileName);

        var e = Assert.Throws<ManifestException>(() => Manifest.ReadMmuDescription(path));

        Assert.Contains(path, e.Message);
        Assert.Contains("does not exist", e.Message);
        Assert.Null(e.LineNumber);
    }

    [Fact]
    public void Invalid_UTF8_is_refused()
    {
        var bytes = Encoding.UTF8.GetBytes("{ \"Name\": \"A\u00e9\" }");
        var broken = bytes.Select(b => b == 0xC3 ? (byte)0xFF : b).ToArray();

        var e = Assert.Throws<ManifestException>(() => Manifest.ReadMmuDescription(new MemoryStream(broken), "latin.json"));

        Assert.Contains("UTF-8", e.Message);
        Assert.Contains("latin.json", e.Message);
    }
}
