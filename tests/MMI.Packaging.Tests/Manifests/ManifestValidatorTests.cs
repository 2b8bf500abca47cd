using MMICSharp.Manifests;
using MMICSharp.Tests.Manifests;
using MMIPackaging.Manifests;
using MMIStandard;

namespace MMI.Packaging.Tests.Manifests;

public class ManifestValidatorTests
{
    private static MMUDescription Valid() =>
        new("ReachMMU", "mueller-robotik.example:ReachMMU/1.2.0", "ReachMMU.dll", "Pose/Reach", "C#", "Jan", "1.2.0");

    private static ManifestDiagnostic Single(ManifestValidationResult result, string field, ManifestSeverity severity) =>
        Assert.Single(result.Diagnostics, d => string.Equals(d.Field, field, StringComparison.Ordinal) && d.Severity == severity);

    [Fact]
    public void A_manifest_in_the_recommended_form_has_no_findings()
    {
        var result = ManifestValidator.Validate(Valid());

        Assert.Empty(result.Diagnostics);
        Assert.True(result.IsValid);
        Assert.Equal("mueller-robotik.example:ReachMMU/1.2.0", result.Id);
    }

    [Theory]
    [InlineData("Name")]
    [InlineData("ID")]
    [InlineData("AssemblyName")]
    [InlineData("Language")]
    [InlineData("MotionType")]
    public void Each_required_field_blank_is_an_error(string field)
    {
        foreach (var blank in new[] { "", "   ", "\t" })
        {
            var d = Valid();
            typeof(MMUDescription).GetProperty(field)!.SetValue(d, blank);

            var result = ManifestValidator.Validate(d);

            Assert.False(result.IsValid);
            var error = Assert.Single(result.Errors);
            Assert.Equal(field, error.Field);
            Assert.Contains("required", error.Message);
        }
    }

    [Fact]
    public void The_MOSIM_generated_fixture_is_valid_with_a_GUID_warning()
    {
        var result = ManifestValidator.Validate(Manifest.ReadMmuDescription(Fixtures.PathOf("mosim-generated.json")));

        Assert.True(result.IsValid);
        var warning = Assert.Single(result.Warnings);
        Assert.Equal("ID", warning.Field);
        Assert.Contains("GUID", warning.Message);
        Assert.Contains("example.com:ReachMMU/1.2.0", warning.Message);
    }

    [Fact]
    public void Fixture_with_only_warnings_is_valid_and_uses_the_trimmed_ID()
    {
        var result = ManifestValidator.Validate(Manifest.ReadMmuDescription(Fixtures.PathOf("warnings-only.json")));

        Assert.True(result.IsValid);
        Assert.Equal("mueller-robotik.example:ReachMMU/1.2.0", result.Id);
        Assert.Contains("white space", Single(result, "ID", ManifestSeverity.Warning).Message);
        Single(result, "Author", ManifestSeverity.Warning);
        Assert.Equal(2, result.Diagnostics.Count);
    }

    [Fact]
    public void Fixture_with_errors_reports_every_one_with_its_field()
    {
        var result = ManifestValidator.Validate(Manifest.ReadMmuDescription(Fixtures.PathOf("errors-missing-required.json")));

        Assert.False(result.IsValid);
        Assert.Equal(
            new[] { "Name", "ID", "AssemblyName", "MotionType", "Dependencies[0].ID", "Dependencies[0].MaxVersion", "Parameters[0].Name" },
            result.Errors.Select(e => e.Field), StringComparer.Ordinal);
        Assert.Contains("extension", Single(result, "AssemblyName", ManifestSeverity.Error).Message);
    }

    [Theory]
    [InlineData("jan.kowalski@lut.example:NodShakeMMU/1.0", "NodShakeMMU", "1.0")]
    [InlineData("lut.example:Nod Shake MMU/2", "Nod Shake MMU", "2")]
    [InlineData("sub.vendor-x.example:M/1.2.3-beta", "M", "1.2.3-beta")]
    public void Recommended_IDs_are_accepted(string id, string name, string version)
    {
        var d = Valid();
        d.ID = id;
        d.Name = name;
        d.Version = version;

        Assert.True(ManifestValidator.HasRecommendedIdForm(id));
        Assert.Empty(ManifestValidator.Validate(d).Diagnostics);
    }

    [Theory]
    [InlineData("ReachMMU")]
    [InlineData("localhost:ReachMMU/1.0")]
    [InlineData("example.com:ReachMMU")]
    [InlineData("example.com:/1.0")]
    [InlineData("example.com: ReachMMU/1.0")]
    [InlineData("example.com:Reach/MMU/1.0")]
    public void Other_IDs_are_a_warning_not_an_error(string id)
    {
        var d = Valid();
        d.ID = id;

        var result = ManifestValidator.Validate(d);

        Assert.False(ManifestValidator.HasRecommendedIdForm(id));
        Assert.True(result.IsValid);
        Assert.Contains("recommended form", Single(result, "ID", ManifestSeverity.Warning).Message);
    }

    [Fact]
    public void ID_parts_that_differ_from_Name_and_Version_are_warnings()
    {
        var d = Valid();
        d.ID = "example.com:GraspMMU/0.9";

        var result = ManifestValidator.Validate(d);

        Assert.True(result.IsValid);
        Assert.Equal(2, result.Warnings.Count(w => string.Equals(w.Field, "ID", StringComparison.Ordinal)));
        Assert.Contains(result.Warnings, w => w.Message.Contains("GraspMMU"));
        Assert.Contains(result.Warnings, w => w.Message.Contains("0.9"));
    }

    [Theory]
    [InlineData("C#", MmuLanguages.CSharp)]
    [InlineData("csharp", MmuLanguages.CSharp)]
    [InlineData("CS", MmuLanguages.CSharp)]
    [InlineData(" c# ", MmuLanguages.CSharp)]
    [InlineData("Unity", MmuLanguages.UnityCSharp)]
    [InlineData("UnityC#", MmuLanguages.UnityCSharp)]
    [InlineData("Python", MmuLanguages.Python)]
    [InlineData("C++", MmuLanguages.Cpp)]
    [InlineData("cpp", MmuLanguages.Cpp)]
    [InlineData("Java", MmuLanguages.Java)]
    public void Known_languages_have_no_finding(string language, string canonical)
    {
        var d = Valid();
        d.Language = language;
        d.AssemblyName = "mmu.zip"; // Python and Java MMUs are not dlls; only C# expects one.

        Assert.Equal(canonical, MmuLanguages.Canonicalize(language));
        Assert.DoesNotContain(ManifestValidator.Validate(d).Diagnostics, x => string.Equals(x.Field, "Language", StringComparison.Ordinal));
    }

    [Fact]
    public void A_CSharp_MMU_that_is_not_a_dll_gets_a_warning()
    {
        var d = Valid();
        d.AssemblyName = "ReachMMU.py";

        Assert.Contains(".py", Single(ManifestValidator.Validate(d), "AssemblyName", ManifestSeverity.Warning).Message);
        Assert.False(MmuLanguages.IsCSharp("UnityC#"));
    }

    [Theory]
    [InlineData("/opt/mmus/ReachMMU.dll", "absolute")]
    [InlineData("C:\\MMUs\\ReachMMU.dll", "absolute")]
    [InlineData("../ReachMMU.dll", "outside")]
    [InlineData("bin\\..\\..\\ReachMMU.dll", "outside")]
    [InlineData("ReachMMU.dll:stream", "':'")]
    public void AssemblyName_outside_the_package_is_an_error(string assemblyName, string reason)
    {
        var d = Valid();
        d.AssemblyName = assemblyName;

        Assert.Contains(reason, Single(ManifestValidator.Validate(d), "AssemblyName", ManifestSeverity.Error).Message);
    }

    [Fact]
    public void Optional_parts_are_checked()
    {
        var d = Valid();
        d.Dependencies = [new MDependency("ik", MDependencyType.Service, new MVersion(3), new MVersion(2))];
        d.Parameters = [new MParameter("Hand", "Hand", "", false), new MParameter("Side", "{Left,Right}", "", false)];
        d.Events = ["start", " "];
        d.MmuUrl = "mmu.example/reach";
        d.UpdateUrl = "https://mmu.example/update";
        d.Prerequisites = [new MConstraint("")];

        var result = ManifestValidator.Validate(d);

        Assert.True(result.IsValid);
        Assert.Equal(
            new[] { "Prerequisites[0].ID", "Dependencies[0]", "Events[1]", "Parameters[0].Type", "MmuUrl" },
            result.Warnings.Select(w => w.Field), StringComparer.Ordinal);
    }

    [Fact]
    public void An_unknown_MMU_language_is_an_error()
    {
        var d = Valid();
        d.Language = "Fortran";

        var result = ManifestValidator.Validate(d);

        Assert.False(result.IsValid);
        Assert.Contains("Fortran", Single(result, "Language", ManifestSeverity.Error).Message);
    }

    [Theory]
    [InlineData("", "needs a Type")]
    [InlineData("   ", "needs a Type")]
    [InlineData("{Left,Right", "not a well-formed enumeration")]
    [InlineData("Left,Right}", "not a well-formed enumeration")]
    [InlineData("{Left,{Right}}", "not a well-formed enumeration")]
    [InlineData("{}", "blank option")]
    [InlineData("{Left,,Right}", "blank option")]
    [InlineData("{Left, }", "blank option")]
    [InlineData("{Left,Right,Left}", "\"Left\" more than once")]
    public void A_malformed_parameter_type_is_an_error(string type, string reason)
    {
        var d = Valid();
        d.Parameters = [new MParameter("Hand", type, "", false)];

        Assert.Contains(reason, Single(ManifestValidator.Validate(d), "Parameters[0].Type", ManifestSeverity.Error).Message);
    }

    [Theory]
    [InlineData("ID")]
    [InlineData("bool")]
    [InlineData("int")]
    [InlineData("float")]
    [InlineData("string")]
    [InlineData("MVector3")]
    [InlineData("Vector3")]
    [InlineData("MTransform")]
    [InlineData("MGeometryConstraint")]
    [InlineData("MSceneObject")]
    [InlineData(" {Left, Right} ")]
    [InlineData("{Single}")]
    public void Known_parameter_types_and_enumerations_have_no_finding(string type)
    {
        var d = Valid();
        d.Parameters = [new MParameter("Hand", type, "", false)];

        Assert.Empty(ManifestValidator.Validate(d).Diagnostics);
    }

    [Fact]
    public void An_unknown_parameter_type_is_a_warning()
    {
        var d = Valid();
        d.Parameters = [new MParameter("Hand", "Colour", "", false)];

        var result = ManifestValidator.Validate(d);

        Assert.True(result.IsValid);
        Assert.Contains("Colour", Single(result, "Parameters[0].Type", ManifestSeverity.Warning).Message);
    }

    [Theory]
    [InlineData(" Hand", "white space")]
    [InlineData("Hand ", "white space")]
    [InlineData("", "needs a Name")]
    public void A_malformed_parameter_name_is_an_error(string name, string reason)
    {
        var d = Valid();
        d.Parameters = [new MParameter(name, "bool", "", false)];

        Assert.Contains(reason, Single(ManifestValidator.Validate(d), "Parameters[0].Name", ManifestSeverity.Error).Message);
    }

    [Fact]
    public void Duplicate_parameter_names_are_errors_per_list()
    {
        var d = Valid();
        d.Parameters = [new MParameter("Hand", "bool", "", false), new MParameter("hand", "bool", "", false), new MParameter("Hand", "int", "", false)];
        d.SceneParameters = [new MParameter("Hand", "ID", "", false)];

        var result = ManifestValidator.Validate(d);

        Assert.Contains("more than once", Assert.Single(result.Diagnostics).Message);
        Assert.Equal("Parameters[2].Name", Assert.Single(result.Errors).Field);
    }

    [Fact]
    public void Null_list_entries_are_errors()
    {
        var d = Manifest.ParseMmuDescription("{ \"Parameters\": [ null ], \"Dependencies\": [ null ] }");

        var result = ManifestValidator.Validate(d);

        Assert.Contains(result.Errors, e => string.Equals(e.Field, "Parameters[0]", StringComparison.Ordinal));
        Assert.Contains(result.Errors, e => string.Equals(e.Field, "Dependencies[0]", StringComparison.Ordinal));
    }

    [Fact]
    public void Executable_description_rules()
    {
        var ok = Manifest.ReadExecutableDescription(Fixtures.PathOf("adapter-description.json"));
        Assert.Empty(ManifestValidator.Validate(ok).Diagnostics); // GUID IDs are normal for adapters

        var bad = new MExecutableDescription("", " id ", "Cobol", "adapter", "", "1");
        var result = ManifestValidator.Validate(bad);

        Assert.Equal(new[] { "Name", "ExecutableName" }, result.Errors.Select(e => e.Field), StringComparer.Ordinal);
        Assert.Equal(new[] { "ID", "Language", "Author" }, result.Warnings.Select(w => w.Field), StringComparer.Ordinal);
        Assert.Equal("id", result.Id);
    }

    [Fact]
    public void Validation_does_not_change_the_description()
    {
        var d = Valid();
        d.ID = "  padded  ";
        var before = Manifest.Write(d);

        ManifestValidator.Validate(d);

        Assert.Equal(before, Manifest.Write(d));
    }

    [Fact]
    public void Diagnostics_print_severity_field_and_message()
    {
        Assert.Equal("error Name: x", new ManifestDiagnostic(ManifestSeverity.Error, ManifestRule.RequiredFieldMissing, "Name", "x").ToString());
        Assert.Equal("warning ID: y", new ManifestDiagnostic(ManifestSeverity.Warning, ManifestRule.IdIsGuid, "ID", "y").ToString());
    }

    [Theory]
    [InlineData("""{ "Name": "R", "ID": "", "AssemblyName": "R.dll", "Language": "C#", "MotionType": "Pose/Reach", "Author": "a", "Version": "1" }""", "ID", ManifestRule.RequiredFieldMissing)]
    [InlineData("""{ "Name": "R", "ID": "0b4bde0b-8a61-4bb7-b6b9-3e2e0b2ab2d2", "AssemblyName": "R.dll", "Language": "C#", "MotionType": "Pose/Reach", "Author": "a", "Version": "1" }""", "ID", ManifestRule.IdIsGuid)]
    [InlineData("""{ "Name": "R", "ID": "example.com:R/1", "AssemblyName": "R", "Language": "C#", "MotionType": "Pose/Reach", "Author": "a", "Version": "1" }""", "AssemblyName", ManifestRule.FileNameWithoutExtension)]
    [InlineData("""{ "Name": "R", "ID": "example.com:R/1", "AssemblyName": "../R.dll", "Language": "C#", "MotionType": "Pose/Reach", "Author": "a", "Version": "1" }""", "AssemblyName", ManifestRule.InvalidFilePath)]
    [InlineData("""{ "Name": "R", "ID": "example.com:R/1", "AssemblyName": "R.dll", "Language": "Fortran", "MotionType": "Pose/Reach", "Author": "a", "Version": "1" }""", "Language", ManifestRule.UnknownLanguage)]
    [InlineData("""{ "Name": "R", "ID": "example.com:R/1", "AssemblyName": "R.dll", "Language": "C#", "MotionType": "Pose/Reach", "Author": "a", "Version": "1", "Parameters": [ { "Name": "Hand", "Type": "{Left,Left}", "Required": true } ] }""", "Parameters[0].Type", ManifestRule.MalformedEnumeration)]
    public void Every_finding_names_its_rule_and_field_so_programs_need_not_read_the_message(string json, string field, ManifestRule rule)
    {
        var result = ManifestValidator.Validate(Manifest.ParseMmuDescription(json));

        Assert.Contains(result.Diagnostics, d => d.Rule == rule && string.Equals(d.Field, field, StringComparison.Ordinal));
    }

    [Fact]
    public void Fields_the_reader_left_unset_are_all_reported()
    {
        var result = ManifestValidator.Validate(Manifest.ParseMmuDescription("{ \"Name\": \"X\" }"));

        Assert.Contains(result.Diagnostics, diagnostic => string.Equals(diagnostic.Field, "ID", StringComparison.Ordinal));
        Assert.Contains(result.Diagnostics, diagnostic => string.Equals(diagnostic.Field, "MotionType", StringComparison.Ordinal));
    }
}
