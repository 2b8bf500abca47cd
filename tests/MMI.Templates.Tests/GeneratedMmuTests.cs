using System.IO.Compression;
using System.Text.Json;
using System.Xml.Linq;
using MMI.Templates.Tests.Support;
using MMIPackaging;
using Xunit.Abstractions;

namespace MMI.Templates.Tests;

/// <summary>The MMU the template creates: it builds, its tests pass and the build lays out a valid MMU package, with no edit.</summary>
[Collection(AuthoringKitCollection.Name)]
public sealed class GeneratedMmuTests(AuthoringKit kit, ITestOutputHelper output)
{
    [Fact]
    public void The_projects_reference_the_packages_of_our_version()
    {
        var project = File.ReadAllText(Path.Combine(kit.ProjectDirectory, $"{AuthoringKit.MmuName}.csproj"));
        Assert.Contains($"<PackageReference Include=\"MMICSharp\" Version=\"{kit.Version}\" />", project);
        Assert.Contains($"<PackageReference Include=\"MMI.Build\" Version=\"{kit.Version}\" PrivateAssets=\"all\" />", project);
        Assert.False(File.Exists(Path.Combine(kit.ProjectDirectory, "description.json")), "the template must not ship a description.json");

        // Restored from the local feed: this run's version exists nowhere else.
        Assert.True(Directory.Exists(Path.Combine(kit.Packages, "mmicsharp", kit.Version)), kit.Log);
        Assert.True(Directory.Exists(Path.Combine(kit.Packages, "mmi.build", kit.Version)), kit.Log);
    }

    [Fact]
    public void The_feed_option_writes_a_nuget_config_that_takes_our_packages_from_the_feed_only()
    {
        var config = XDocument.Load(Path.Combine(kit.SolutionDirectory, "nuget.config"));
        var sources = config.Descendants("packageSources").Elements("add").ToDictionary(a => (string)a.Attribute("key")!, a => (string)a.Attribute("value")!, StringComparer.Ordinal);
        Assert.Equal(kit.Feed, sources["mmi-kit"]);
        var mapped = config.Descendants("packageSource").Single(p => string.Equals((string?)p.Attribute("key"), "mmi-kit", StringComparison.Ordinal)).Elements("package").Select(p => (string)p.Attribute("pattern")!);
        Assert.Equal(["MMIStandard", "MMICSharp", "MMI.Build", "MMI.Templates"], mapped, StringComparer.Ordinal);
    }

    [Fact]
    public void The_build_lays_out_the_package_folder_with_the_generated_description_and_no_contract_assembly()
    {
        Assert.True(File.Exists(Path.Combine(kit.PackageFolder, "description.json")), $"no {kit.PackageFolder}/description.json\n{kit.Build}");
        Assert.True(File.Exists(Path.Combine(kit.PackageFolder, $"{AuthoringKit.MmuName}.dll")), kit.Build.ToString());
        AssertDescription(File.ReadAllText(Path.Combine(kit.PackageFolder, "description.json")));
        var files = Directory.EnumerateFiles(kit.PackageFolder, "*", SearchOption.AllDirectories).Select(Path.GetFileName).ToList();
        Assert.DoesNotContain(files, f => ContractAssemblies.IsContractAssembly(f!));
    }

    [Fact]
    public void The_build_makes_the_zip_with_the_same_content()
    {
        Assert.True(File.Exists(kit.PackageZip), $"no {kit.PackageZip}\n{kit.Build}");
        using var zip = ZipFile.OpenRead(kit.PackageZip);
        var entries = zip.Entries.Where(e => e.Name.Length > 0).ToList();
        var manifest = entries.Single(e => string.Equals(e.Name, "description.json", StringComparison.Ordinal));
        using (var reader = new StreamReader(manifest.Open()))
        {
            AssertDescription(reader.ReadToEnd());
        }

        Assert.Contains(entries, e => string.Equals(e.Name, $"{AuthoringKit.MmuName}.dll", StringComparison.Ordinal));
        Assert.DoesNotContain(entries, e => ContractAssemblies.IsContractAssembly(e.Name));
    }

    [Fact]
    public void The_generated_tests_pass()
    {
        var result = DotNet.Succeed(kit.SolutionDirectory, TimeSpan.FromMinutes(5), "test", $"{AuthoringKit.MmuName}.sln", "--disable-build-servers");
        kit.Step(result);
        // The kit's steps with their times: what to look at when the class gets slow.
        output.WriteLine(kit.Log);
        Assert.Contains("Passed!", result.Output);
    }

    [Fact]
    public async Task Mmi_validate_accepts_the_package_folder_and_the_zip()
    {
        foreach (var package in new[] { kit.PackageFolder, kit.PackageZip })
        {
            var (exit, output) = await MmiCli.InvokeAsync("validate", package);
            Assert.True(exit == 0, output);
            Assert.Contains("valid (0 errors, 0 warnings)", output);
        }
    }

    private static void AssertDescription(string json)
    {
        using var description = JsonDocument.Parse(json);
        var root = description.RootElement;
        Assert.Equal(AuthoringKit.MmuId, root.GetProperty("ID").GetString());
        Assert.Equal(AuthoringKit.MmuName, root.GetProperty("Name").GetString());
        Assert.Equal(AuthoringKit.MotionType, root.GetProperty("MotionType").GetString());
        Assert.Equal(AuthoringKit.Author, root.GetProperty("Author").GetString());
        Assert.Equal($"{AuthoringKit.MmuName}.dll", root.GetProperty("AssemblyName").GetString());
        Assert.Equal(["abort", "end", "start"], root.GetProperty("Events").EnumerateArray().Select(e => e.GetString()).Order(StringComparer.Ordinal), StringComparer.Ordinal);
        Assert.Contains("Angle", root.GetProperty("Parameters").EnumerateArray().Select(p => p.GetProperty("Name").GetString()), StringComparer.Ordinal);
    }
}
