using MMICSharp.Manifests;

namespace MMICSharp.Tests.Manifests;

public class ManifestErrorTests
{
    [Theory]
    [InlineData("broken-major-as-string.json", "\"Major\": \"1\"", "Dependencies[0].MinVersion.Major", "must not be quoted")]
    [InlineData("broken-property-as-number.json", "\"Priority\": 3", "Properties.Priority", "expected a string")]
    [InlineData("broken-bad-escape.json", "C:\\MMUs", "LongDescription", "escape")]
    [InlineData("broken-unescaped-quote.json", "\"fast\"", "ShortDescription", "unexpected character")]
    [InlineData("broken-bool-as-string.json", "\"Required\": \"true\"", "Parameters[0].Required", "true or false")]
    [InlineData("broken-unknown-enum.json", "Servise", "Dependencies[0].Type", "Service, MMU, ProgramLibrary")]
    [InlineData("broken-enum-number-out-of-range.json", "\"Type\": 9", "Dependencies[0].Type", "9 is not a value of MDependencyType")]
    [InlineData("broken-events-not-array.json", "\"Events\"", "Events", "expected an array")]
    [InlineData("broken-missing-comma.json", "\"AssemblyName\"", "ID", "unexpected character")]
    [InlineData("broken-major-out-of-range.json", "70000", "Dependencies[0].MaxVersion.Major", "out of range")]
    [InlineData("broken-weight-as-string.json", "\"0,5\"", "Prerequisites[0].GeometryConstraint.WeightingFactor", "decimal separator")]
    public void Broken_file_names_file_line_column_and_field(string file, string marker, string field, string reasonPart)
    {
        var path = Fixtures.PathOf(file);
        var line = Fixtures.LineOf(file, marker);

        var e = Assert.Throws<ManifestException>(() => Manifest.ReadMmuDescription(path));

        Assert.Equal(path, e.SourceName);
        Assert.Equal(line, e.LineNumber);
        Assert.NotNull(e.Column);
        Assert.Equal(field, e.FieldPath);
        Assert.Contains(path, e.Message);
        Assert.Contains($"line {line}, column {e.Column}", e.Message);
        Assert.Contains($"field '{field}'", e.Message);
        Assert.Contains(reasonPart, e.Message, StringComparison.OrdinalIgnoreCase);
    }

    [Fact]
    public void Column_points_into_the_offending_line()
    {
        var file = "broken-major-as-string.json";
        var line = File.ReadAllLines(Fixtures.PathOf(file))[Fixtures.LineOf(file, "\"Major\": \"1\"") - 1];

        var e = Assert.Throws<ManifestException>(() => Manifest.ReadMmuDescription(Fixtures.PathOf(file)));

        // The reader reports the position just after the value; it must lie after the key and within the line.
        Assert.InRange(e.Column!.Value, line.IndexOf("\"1\"", StringComparison.Ordinal) + 1, line.Length);
    }

    [Fact]
    public void A_root_that_is_not_an_object_is_refused_at_the_root()
    {
        var e = Assert.Throws<ManifestException>(() => Manifest.ReadMmuDescription(Fixtures.PathOf("broken-root-array.json")));

        Assert.Equal(1, e.LineNumber);
        Assert.Equal(string.Empty, e.FieldPath);
        Assert.Contains("field (root)", e.Message);
        Assert.Contains("an array", e.Message);
    }

    [Fact]
    public void Content_after_the_object_is_refused()
    {
        var file = "broken-trailing-content.json";
        var e = Assert.Throws<ManifestException>(() => Manifest.ReadMmuDescription(Fixtures.PathOf(file)));

        Assert.Equal(File.ReadAllLines(Fixtures.PathOf(file)).Length, e.LineNumber);
        Assert.Equal(1, e.Column);
        Assert.Contains("Additional text", e.Message);
    }

    [Fact]
    public void A_truncated_file_is_refused_with_its_position()
    {
        var e = Assert.Throws<ManifestException>(() => Manifest.ReadMmuDescription(Fixtures.PathOf("broken-truncated.json")));

        Assert.NotNull(e.LineNumber);
        Assert.NotNull(e.FieldPath);
        Assert.NotNull(e.Column);
        Assert.Contains("broken-truncated.json", e.Message);
        Assert.Contains("ends too early", e.Message);
    }

    [Fact]
    public void An_empty_file_is_refused()
    {
        var e = Assert.Throws<ManifestException>(() => Manifest.ReadMmuDescription(Fixtures.PathOf("broken-empty.json")));

        Assert.Contains("empty", e.Message);
        Assert.Contains("broken-empty.json", e.Message);
    }

    [Theory]
    [InlineData("{ \"Name\": 5 }", "Name", "Put the value in quotes")]
    [InlineData("{ \"Name\": { } }", "Name", "an object")]
    [InlineData("{ \"Events\": [ \"start\", null ] }", "Events[1]", "null is not allowed")]
    [InlineData("{ \"Events\": [ \"start\", 2 ] }", "Events[1]", "expected a string")]
    [InlineData("{ \"Dependencies\": [ { \"MinVersion\": { \"Major\": 1.5 } } ] }", "Dependencies[0].MinVersion.Major", "whole numbers")]
    [InlineData("{ \"Parameters\": [ { \"Required\": 1 } ] }", "Parameters[0].Required", "true or false")]
    [InlineData("{ \"Parameters\": { } }", "Parameters", "expected an array")]
    public void Wrong_JSON_types_in_a_string_are_refused_with_the_field(string json, string field, string reasonPart)
    {
        var e = Assert.Throws<ManifestException>(() => Manifest.ParseMmuDescription(json, "inline.json"));

        Assert.Equal(field, e.FieldPath);
        Assert.Equal(1, e.LineNumber);
        Assert.NotNull(e.Column);
        Assert.Contains("inline.json, line 1, column", e.Message);
        Assert.Contains(reasonPart, e.Message, StringComparison.OrdinalIgnoreCase);
    }

    [Fact]
    public void Absurd_nesting_in_an_unknown_key_is_refused_not_followed()
    {
        var json = "{ \"Extra\": " + new string('[', 200) + new string(']', 200) + " }";

        var e = Assert.Throws<ManifestException>(() => Manifest.ParseMmuDescription(json));

        Assert.Contains("depth", e.Message, StringComparison.OrdinalIgnoreCase);
        Assert.Equal(1, e.LineNumber);
    }

    [Fact]
    public void Metadata_keys_do_not_steer_object_creation()
    {
        var d = Manifest.ParseMmuDescription("{ \"$type\": \"System.IO.FileInfo, System.IO\", \"$id\": \"1\", \"Name\": \"X\" }");

        Assert.Equal("X", d.Name);
    }

    [Fact]
    public void A_date_like_version_stays_a_string()
    {
        Assert.Equal("2021-11-29", Manifest.ParseMmuDescription("{ \"Version\": \"2021-11-29\" }").Version);
    }
}
