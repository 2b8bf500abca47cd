using System.CommandLine;
using MMICli;

namespace MMI.Cli.Tests.Snapshots;

/// <summary>What people read is reviewed like code: the help of every verb, info and validate against approved files.</summary>
public sealed class SnapshotTests
{
    private const string GoodManifest = """
        {
          "Name": "WaveHand",
          "ID": "example.org:WaveHand/2.1",
          "AssemblyName": "WaveHand.dll",
          "MotionType": "Pose/Wave",
          "Language": "C#",
          "Author": "Example Org",
          "Version": "2.1",
          "VendorDomain": "example.org",
          "ShortDescription": "Waves the right hand.",
          "LongDescription": "Raises the right hand and waves it a number of times.",
          "Events": ["start", "end"],
          "Parameters": [
            { "Name": "Waves", "Type": "int", "Description": "How many waves, 1 to 10. Default 3.", "Required": false },
            { "Name": "Hand", "Type": "string", "Description": "Left or Right.", "Required": true }
          ]
        }
        """;

    private const string BrokenManifest = """
        {
          "Name": "",
          "ID": "  8c9b2d3e-1111-2222-3333-444455556666",
          "AssemblyName": "WaveHand.exe",
          "MotionType": "Pose/Wave",
          "Language": "Cobol",
          "Events": ["start", " "],
          "Parameters": [
            { "Name": "", "Type": "int", "Description": "x", "Required": false }
          ]
        }
        """;

    [Theory]
    [InlineData("root", new[] { "--help" })]
    [InlineData("run", new[] { "run", "--help" })]
    [InlineData("simulate", new[] { "simulate", "--help" })]
    [InlineData("info", new[] { "info", "--help" })]
    [InlineData("validate", new[] { "validate", "--help" })]
    [InlineData("pack", new[] { "pack", "--help" })]
    public void Help(string name, string[] args)
    {
        var (exit, output) = Invoke(args);
        Assert.Equal(0, exit);
        // The root command is named after the running executable: mmi for users, the test host here.
        Verify("help-" + name, output.Replace("testhost", "mmi"));
    }

    [Fact]
    public void Info_of_a_package_with_a_root_folder_and_media()
    {
        using var temp = new TempFolder();
        var root = temp.Combine("WaveHand-2.1", "WaveHand");
        Directory.CreateDirectory(Path.Combine(root, "media"));
        File.WriteAllText(Path.Combine(root, "description.json"), GoodManifest.Replace("\r\n", "\n"));
        File.WriteAllBytes(Path.Combine(root, "WaveHand.dll"), new byte[1234]);
        File.WriteAllBytes(Path.Combine(root, "media", "preview.png"), new byte[56]);
        File.WriteAllBytes(Path.Combine(root, "media", "demo.mp4"), new byte[789]);
        var (exit, output) = Invoke(["info", temp.Combine("WaveHand-2.1")]);
        Assert.Equal(0, exit);
        Verify("info-wavehand", output);
    }

    [Fact]
    public void Info_of_a_broken_package_says_why_and_points_to_validate()
    {
        using var temp = new TempFolder();
        File.WriteAllText(temp.Combine("description.json"), BrokenManifest);
        var (exit, output) = Invoke(["info", temp.Path]);
        Assert.Equal(1, exit);
        Assert.Contains("mmi validate", output);
    }

    [Fact]
    public void Validate_a_good_manifest()
    {
        using var temp = new TempFolder();
        File.WriteAllText(temp.Combine("description.json"), GoodManifest);
        var (exit, output) = Invoke(["validate", temp.Combine("description.json")]);
        Assert.Equal(0, exit);
        Verify("validate-good", Anonymise(output, temp));
    }

    [Theory]
    [InlineData("text")]
    [InlineData("json")]
    public void Validate_a_broken_manifest_lists_every_problem_with_line_and_field(string format)
    {
        using var temp = new TempFolder();
        File.WriteAllText(temp.Combine("description.json"), BrokenManifest.Replace("\r\n", "\n"));
        var (exit, output) = Invoke(["validate", temp.Combine("description.json"), "--format", format]);
        Verify("validate-broken-" + format, Anonymise(output, temp));
        Assert.Equal(output.Split('\n').Count(l => l.Contains(string.Equals(format, "json", StringComparison.Ordinal) ? "\"severity\": \"error\"" : ": error ")), exit);
        Assert.Equal(3, exit); // Name, Parameters[0].Name and the unknown Language Cobol
    }

    [Fact]
    public void Validate_malformed_json_gives_line_column_and_field()
    {
        using var temp = new TempFolder();
        File.WriteAllText(temp.Combine("description.json"), "{\n  \"Name\": \"A\",\n  \"Parameters\": [ { \"Required\": \"maybe\" } ]\n}\n");
        var (exit, output) = Invoke(["validate", temp.Combine("description.json")]);
        Assert.Equal(1, exit);
        Verify("validate-malformed", Anonymise(output, temp));
    }

    [Fact]
    public void Validate_a_package_folder_reports_package_refusals()
    {
        using var temp = new TempFolder();
        // A valid manifest whose assembly is missing: the manifest passes, the package is refused.
        File.WriteAllText(temp.Combine("description.json"), GoodManifest);
        var (exit, output) = Invoke(["validate", temp.Path]);
        Assert.Equal(1, exit);
        Assert.Contains("AssemblyName 'WaveHand.dll' is not in the package", output);
    }

    [Fact]
    public void Validate_a_zip_names_the_manifest_inside_it_and_finds_every_error()
    {
        using var temp = new TempFolder();
        var zip = temp.Combine("Broken.zip");
        using (var archive = System.IO.Compression.ZipFile.Open(zip, System.IO.Compression.ZipArchiveMode.Create))
        {
            using var writer = new StreamWriter(archive.CreateEntry("Broken/description.json").Open());
            writer.Write(BrokenManifest.Replace("\r\n", "\n"));
        }

        var (exit, output) = Invoke(["validate", zip]);
        Assert.Equal(3, exit);
        Assert.Contains($"{zip}!Broken/description.json:9: error Parameters[0].Name:", output);
    }

    [Fact]
    public void Info_of_a_zip_package()
    {
        using var temp = new TempFolder();
        var package = temp.CopyNodAndShake();
        var zip = temp.Combine("NodAndShake.zip");
        System.IO.Compression.ZipFile.CreateFromDirectory(package, zip);
        var (exit, output) = Invoke(["info", zip]);
        Assert.Equal(0, exit);
        Assert.Contains("NodAndShake (mmi.net:NodAndShake/1.0)", output);
        Assert.Contains("Package:      zip, flat", output);
        Assert.Contains("Response         bool   no", output);
        Assert.Contains("start, ready, end, abort", output);
    }

    [Fact]
    public void Validate_the_bundled_nodandshake_package_is_clean()
    {
        using var temp = new TempFolder();
        var package = temp.CopyNodAndShake();
        var (exit, output) = Invoke(["validate", package]);
        Assert.Equal(0, exit);
        Assert.Contains("valid (0 errors, 0 warnings)", output);
    }

    [Fact]
    public void Run_refuses_register_and_env_together()
    {
        var (exit, output) = Invoke(["run", "x.json", "--register", "127.0.0.1:9009", "--env", "Environment"]);
        Assert.NotEqual(0, exit);
        Assert.Contains("either --register or --env", output);
    }

    internal static (int Exit, string Output) Invoke(string[] args)
    {
        var output = new StringWriter();
        var exit = CliCommandLine.Build().Parse(args).Invoke(new InvocationConfiguration { Output = output, Error = output });
        return (exit, output.ToString().Replace("\r\n", "\n"));
    }

    private static string Anonymise(string text, TempFolder temp) =>
        text.Replace(temp.Path.Replace("\\", "\\\\"), "<dir>").Replace(temp.Path, "<dir>");

    private static void Verify(string name, string actual) => MMI.Tests.ApprovedFiles.Verify("tests/MMI.Cli.Tests/Snapshots", name, actual);
}
