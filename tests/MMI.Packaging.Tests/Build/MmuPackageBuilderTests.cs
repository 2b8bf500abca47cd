using MMI.Tests;
using MMICSharp.Manifests;
using MMIPackaging;
using MMIPackaging.Build;

namespace MMI.Packaging.Tests.Build;

public sealed class MmuPackageBuilderTests : IDisposable
{
    private readonly string _root = Path.Combine(Path.GetTempPath(), "mmi-package-builder", Guid.NewGuid().ToString("N"));

    public MmuPackageBuilderTests()
    {
        // A build output: the NodAndShake package's files plus what a build copies that must not be packaged.
        var source = Path.Combine(RepositoryPaths.Artifacts, "mmus", "NodAndShake");
        Directory.CreateDirectory(Output);
        foreach (var file in Directory.EnumerateFiles(source))
        {
            File.Copy(file, Path.Combine(Output, Path.GetFileName(file)));
        }

        File.WriteAllText(Path.Combine(Output, "MMICSharp.dll"), "contract");
        File.WriteAllText(Path.Combine(Output, "MMICSharp.xml"), "contract docs");
        File.WriteAllText(Path.Combine(Output, "Newtonsoft.Json.dll"), "a dependency of the contract");
        Directory.CreateDirectory(Path.Combine(Output, "runtimes", "win", "lib"));
        File.WriteAllText(Path.Combine(Output, "runtimes", "win", "lib", "System.Net.Http.WinHttpHandler.dll"), "host-provided package");
        Directory.CreateDirectory(Path.Combine(Output, "Data"));
        File.WriteAllText(Path.Combine(Output, "Data", "table.csv"), "a,b\n");
    }

    private string Output => Path.Combine(_root, "bin", "net10.0");

    private string Assembly => Path.Combine(Output, "NodAndShake.dll");

    public void Dispose()
    {
        try
        {
            Directory.Delete(_root, recursive: true);
        }
        catch (DirectoryNotFoundException)
        {
        }
    }

    [Fact]
    public void The_package_holds_the_MMU_its_data_and_description_but_nothing_the_host_provides()
    {
        var packageDir = Path.Combine(_root, "mmus", "NodAndShake");
        Directory.CreateDirectory(packageDir);
        File.WriteAllText(Path.Combine(packageDir, "stale.txt"), "from an earlier build");
        var zip = Path.Combine(_root, "NodAndShake.zip");
        var output = new StringWriter();

        var request = new PackageRequest(Assembly, packageDir, null, null, zip, false, ["runtimes/win/lib/System.Net.Http.WinHttpHandler.dll"]);
        Assert.True(MmuPackageBuilder.Build(request, new BuildDiagnostics(output)), output.ToString());

        var files = Directory.EnumerateFiles(packageDir, "*", SearchOption.AllDirectories).Select(f => Path.GetRelativePath(packageDir, f).Replace('\\', '/')).Order(StringComparer.Ordinal);
        Assert.Equal(["Data/table.csv", "NodAndShake.deps.json", "NodAndShake.dll", "NodAndShake.pdb", "NodAndShake.xml", "description.json"], files, StringComparer.Ordinal);
        Assert.Equal("mmi.net:NodAndShake/1.0", MmuPackage.Open(zip).Description.ID);
        Assert.Equal(File.ReadAllText(Path.Combine(packageDir, Manifest.FileName)), File.ReadAllText(Path.Combine(Output, Manifest.FileName)));
    }

    [Fact]
    public void A_fixture_may_keep_the_contract_so_the_adapter_can_be_tested_refusing_it()
    {
        var packageDir = Path.Combine(_root, "mmus", "Bundles");
        var request = new PackageRequest(Assembly, packageDir, null, null, null, true, []);
        Assert.True(MmuPackageBuilder.Build(request, new BuildDiagnostics(TextWriter.Null)));
        Assert.True(File.Exists(Path.Combine(packageDir, "MMICSharp.dll")));
        Assert.False(File.Exists(Path.Combine(_root, "Bundles.zip")));
    }

    [Theory]
    [InlineData("bin/net10.0")]
    [InlineData("bin")]
    public void A_package_folder_that_is_or_holds_the_output_folder_is_refused_before_anything_is_deleted(string relative)
    {
        var output = new StringWriter();
        var request = new PackageRequest(Assembly, Path.Combine(_root, relative), null, null, null, false, []);
        Assert.False(MmuPackageBuilder.Build(request, new BuildDiagnostics(output)));
        Assert.Contains("error MMI0001: the package folder must not be the build output folder", output.ToString(), StringComparison.Ordinal);
        Assert.True(File.Exists(Assembly));
    }

    [Fact]
    public void A_hand_written_description_that_is_not_JSON_names_the_line()
    {
        var handWritten = Path.Combine(_root, "description.json");
        File.WriteAllText(handWritten, "{\n  \"Name\": \"NodAndShake\",\n  \"ID\": \n}");
        var output = new StringWriter();
        var request = new PackageRequest(Assembly, Path.Combine(_root, "mmus", "X"), handWritten, null, null, false, []);
        Assert.False(MmuPackageBuilder.Build(request, new BuildDiagnostics(output)));
        Assert.Matches(@"description\.json\(\d+,\d+\): error MMI0201: ", output.ToString());
        Assert.False(Directory.Exists(Path.Combine(_root, "mmus", "X")));
    }
}
