using System.Text;
using MMICSharp.Common.Communication;
using MMICSharp.Manifests;
using MMIStandard;
using Newtonsoft.Json.Linq;

namespace MMICSharp.Tests.Manifests;

public class ManifestWriteTests
{
    [Fact]
    public void Write_then_read_gives_an_equal_description()
    {
        var original = Manifest.ReadMmuDescription(Fixtures.PathOf("mosim-generated.json"));

        var again = Manifest.ParseMmuDescription(Manifest.Write(original));

        // The generated Equals compares every field and the __isset flags of optional ones.
        Assert.Equal(original, again);
        Assert.Equal(original.Dependencies![0].ExcludedVersions![1], again.Dependencies![0].ExcludedVersions![1]);
        Assert.Equal(original.Prerequisites![0].GeometryConstraint, again.Prerequisites![0].GeometryConstraint);
    }

    [Fact]
    public void Written_JSON_has_no_isset_and_enums_as_names()
    {
        var text = Manifest.Write(Manifest.ReadMmuDescription(Fixtures.PathOf("mosim-generated.json")));
        var json = JObject.Parse(text);

        Assert.DoesNotContain("__isset", text);
        Assert.Equal("Service", (string?)json["Dependencies"]![0]!["Type"]);
        Assert.Equal("MMIFramework", (string?)json["Dependencies"]![1]!["Type"]);
        Assert.Equal("ELLIPSOID", (string?)json["Prerequisites"]![0]!["GeometryConstraint"]!["TranslationConstraint"]!["Type"]);
        Assert.Equal(JTokenType.Integer, json["Dependencies"]![0]!["MinVersion"]!["Major"]!.Type);
    }

    [Fact]
    public void Unset_optional_fields_are_left_out_and_set_ones_written()
    {
        var d = new MMUDescription("Reach", "example.com:Reach/1.0", "Reach.dll", "Pose/Reach", "C#", "Jan", "1.0")
        {
            Dependencies = [new MDependency("ikService", MDependencyType.Service, new MVersion(1), new MVersion(2) { Minor = 0 })],
        };

        var json = JObject.Parse(Manifest.Write(d));

        Assert.Equal(
            ["Name", "ID", "AssemblyName", "MotionType", "Language", "Author", "Version", "Dependencies"],
            json.Properties().Select(p => p.Name), StringComparer.Ordinal);
        var dependency = (JObject)json["Dependencies"]![0]!;
        Assert.Null(dependency["ExcludedVersions"]);
        Assert.Null(dependency["MinVersion"]!["Minor"]);
        // Minor = 0 was set explicitly, so it is written although it equals the default.
        Assert.Equal(0, (int)dependency["MaxVersion"]!["Minor"]!);
    }

    [Fact]
    public void Written_text_is_indented_with_newline_line_ends()
    {
        var text = Manifest.Write(new MExecutableDescription("A", "id", "C#", "A.exe", "Jan", "1"));

        Assert.Contains("\n  \"Name\": \"A\",", text);
        Assert.DoesNotContain("\r", text);
        Assert.EndsWith("}\n", text);
    }

    [Fact]
    public void WriteFile_writes_UTF8_without_BOM_and_reads_back()
    {
        var folder = Directory.CreateTempSubdirectory("mmi-manifest-").FullName;
        try
        {
            var path = Path.Combine(folder, Manifest.FileName);
            var d = new MMUDescription("Über", "ü.example:Über/1", "U.dll", "Pose/Idle", "C#", "Zoë", "1") { Events = ["start"] };

            Manifest.WriteFile(d, path);

            var bytes = File.ReadAllBytes(path);
            Assert.NotEqual(0xEF, bytes[0]);
            Assert.Contains("Über", Encoding.UTF8.GetString(bytes));
            Assert.Equal(d, Manifest.ReadMmuDescription(path));
            Assert.Single(Directory.GetFiles(folder));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void A_failed_write_keeps_the_existing_file()
    {
        var folder = Directory.CreateTempSubdirectory("mmi-manifest-").FullName;
        try
        {
            var path = Path.Combine(folder, Manifest.FileName);
            File.WriteAllText(path, "{ \"Name\": \"old\" }");
            var d = new MMUDescription { Dependencies = [new MDependency { Type = (MDependencyType)42 }] };

            var e = Assert.Throws<ManifestException>(() => Manifest.WriteFile(d, path));

            Assert.Contains("42 is not a value of MDependencyType", e.Message);
            Assert.Equal(path, e.SourceName);
            Assert.Equal("Dependencies[0].Type", e.FieldPath);
            Assert.Equal("{ \"Name\": \"old\" }", File.ReadAllText(path));
            Assert.Single(Directory.GetFiles(folder));
        }
        finally
        {
            Directory.Delete(folder, recursive: true);
        }
    }

    [Fact]
    public void Infinite_limits_round_trip()
    {
        var interval = new MInterval(double.NegativeInfinity, double.PositiveInfinity);

        var again = Manifest.Parse<MInterval>(Manifest.Write(interval));

        Assert.Equal(double.NegativeInfinity, again.Min);
        Assert.Equal(double.PositiveInfinity, again.Max);
    }

    [Fact]
    public void Serialization_uses_the_same_rules_compact()
    {
        var d = Manifest.ReadMmuDescription(Fixtures.PathOf("mosim-generated.json"));

        var compact = Serialization.ToJsonString(d);

        Assert.DoesNotContain("\n", compact);
        Assert.DoesNotContain("__isset", compact);
        Assert.Equal(JObject.Parse(Manifest.Write(d)).ToString(), JObject.Parse(compact).ToString());
        Assert.Equal(d, Serialization.FromJsonString<MMUDescription>(compact));
    }

    [Fact]
    public void Serialization_reads_a_hand_pose_with_joint_type_numbers_and_names()
    {
        var json = "{\"Joints\":[{\"ID\":\"a\",\"Type\":65,\"Position\":{\"X\":1,\"Y\":2,\"Z\":3},\"Rotation\":{\"X\":0,\"Y\":0,\"Z\":0,\"W\":1},\"Parent\":null}," +
                   "{\"ID\":\"b\",\"Type\":\"LeftWrist\",\"Position\":{\"X\":0,\"Y\":0,\"Z\":0},\"Rotation\":{\"X\":0,\"Y\":0,\"Z\":0,\"W\":1}}],\"Type\":\"Left\",\"__isset\":{}}";

        var pose = Serialization.FromJsonString<MHandPose>(json);

        Assert.Equal(MJointType.Root, pose.Joints![0].Type);
        Assert.Equal(MJointType.LeftWrist, pose.Joints[1].Type);
        Assert.Equal(3, pose.Joints[0].Position!.Z);
    }

    [Fact]
    public void Serialization_handles_primitives_and_reports_errors_as_ManifestException()
    {
        Assert.Equal("1.0", Serialization.ToJsonString(1.0));
        Assert.Equal(0.3, Serialization.FromJsonString<double>("0.3"));
        Assert.Equal(new Dictionary<string, string>(StringComparer.Ordinal) { ["a"] = "1" }, Serialization.FromJsonString<Dictionary<string, string>>("{\"a\":\"1\"}"));

        var e = Assert.Throws<ManifestException>(() => Serialization.FromJsonString<MVersion>("{\"Major\":\"1\"}"));
        Assert.Equal("Major", e.FieldPath);
        Assert.Null(Serialization.FromJsonString<MVersion>("null"));
        Assert.Contains("null is not allowed here", Assert.Throws<ManifestException>(() => Serialization.FromJsonString<double>("null")).Message);
    }
}
