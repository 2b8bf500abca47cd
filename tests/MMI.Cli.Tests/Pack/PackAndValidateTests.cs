using System.IO.Compression;
using MMICli.Commands;
using MMIHosting.Inspection;
using MMIPackaging;
using Newtonsoft.Json.Linq;
using static MMI.Cli.Tests.Snapshots.SnapshotTests;

namespace MMI.Cli.Tests.Pack;

/// <summary><c>mmi pack</c> and the checks <c>mmi validate</c> adds beyond the manifest: media files and the load test.</summary>
public sealed class PackAndValidateTests : IDisposable
{
    private static readonly byte[] Png = [0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13];
    private static readonly byte[] Jpeg = [0xFF, 0xD8, 0xFF, 0xE0, 0, 16, (byte)'J', (byte)'F', (byte)'I', (byte)'F', 0, 1];
    private static readonly byte[] Gif = "GIF89a\u0001\0\u0001\0\0\0"u8.ToArray();
    private static readonly byte[] Mp4 = [0, 0, 0, 24, (byte)'f', (byte)'t', (byte)'y', (byte)'p', (byte)'i', (byte)'s', (byte)'o', (byte)'m'];

    private readonly TempFolder temp = new();

    public void Dispose() => temp.Dispose();

    private static void EditManifest(string package, Action<JObject> edit)
    {
        var file = Path.Combine(package, "description.json");
        var json = JObject.Parse(File.ReadAllText(file));
        edit(json);
        File.WriteAllText(file, json.ToString());
    }

    /// <summary>The FailingLifecycle fixture serving the MMU class named <paramref name="mmu"/>.</summary>
    private string Failing(string mmu)
    {
        var package = temp.CopyFixture("FailingLifecycle", mmu);
        EditManifest(package, json =>
        {
            json["Name"] = mmu;
            json["ID"] = $"fixtures.mmi.net:{mmu}/1.0";
        });
        return package;
    }

    [Fact]
    public void Pack_writes_a_zip_that_opens_validates_and_is_byte_identical_on_repack()
    {
        var package = temp.CopyNodAndShake();
        var first = temp.Combine("out", "first.zip");

        var (exit, output) = Invoke(["pack", package, "--out", first]);

        Assert.Equal(0, exit);
        Assert.Matches(@"Packed .*first\.zip: \d+ entries, \d+ bytes\.", output);
        var opened = MmuPackage.Open(first);
        Assert.Equal("NodAndShake", opened.Description.Name);
        Assert.Equal(MmuPackageLayout.Flat, opened.Layout);

        // Other mtimes and a copy made in another order do not change a byte.
        var copy = temp.Combine("copy");
        Directory.CreateDirectory(copy);
        foreach (var file in Directory.GetFiles(package).OrderDescending(StringComparer.Ordinal))
        {
            File.Copy(file, Path.Combine(copy, Path.GetFileName(file)));
            File.SetLastWriteTimeUtc(Path.Combine(copy, Path.GetFileName(file)), new DateTime(2030, 1, 2, 3, 4, 5, DateTimeKind.Utc));
        }

        var second = temp.Combine("out", "second.zip");
        Assert.Equal(0, Invoke(["pack", copy, "--out", second, "--no-load"]).Exit);
        Assert.Equal(File.ReadAllBytes(first), File.ReadAllBytes(second));

        var (validateExit, validateOutput) = Invoke(["validate", first]);
        Assert.Equal(0, validateExit);
        Assert.Contains("valid (0 errors, 0 warnings)", validateOutput);
    }

    [Fact]
    public void Pack_keeps_a_root_folder_layout()
    {
        var wrapper = temp.Combine("wrapper");
        temp.CopyNodAndShake(Path.Combine("wrapper", "NodAndShake"));
        var zip = temp.Combine("wrapped.zip");

        Assert.Equal(0, Invoke(["pack", wrapper, "--out", zip]).Exit);

        var opened = MmuPackage.Open(zip);
        Assert.Equal(MmuPackageLayout.RootFolder, opened.Layout);
        Assert.Equal("NodAndShake", opened.RootFolderName);
        using var archive = ZipFile.OpenRead(zip);
        Assert.All(archive.Entries, e => Assert.StartsWith("NodAndShake/", e.FullName));
        Assert.True(Directory.Exists(wrapper));
    }

    [Fact]
    public void Pack_refuses_an_invalid_folder_and_writes_nothing()
    {
        var package = temp.CopyNodAndShake();
        EditManifest(package, json => json["Language"] = "Cobol");
        var zip = temp.Combine("out.zip");

        var (exit, output) = Invoke(["pack", package, "--out", zip]);

        Assert.Equal(1, exit);
        Assert.Contains("error Language:", output);
        Assert.Contains("nothing was written", output);
        Assert.False(File.Exists(zip));
        Assert.Empty(Directory.EnumerateFiles(temp.Path));
    }

    [Fact]
    public void Pack_refuses_a_package_whose_load_test_fails()
    {
        var package = temp.CopyFixture("FailingLifecycle");
        var zip = temp.Combine("out.zip");

        var (exit, output) = Invoke(["pack", package, "--out", zip]);

        Assert.Equal(1, exit);
        Assert.Contains("load test, Initialize:", output);
        Assert.False(File.Exists(zip));
    }

    [Fact]
    public void Pack_does_not_overwrite_without_force()
    {
        var package = temp.CopyNodAndShake();
        var zip = temp.Combine("out.zip");
        File.WriteAllBytes(zip, [1, 2, 3]);

        var (exit, output) = Invoke(["pack", package, "--out", zip, "--no-load"]);

        Assert.Equal(1, exit);
        Assert.Contains("--force", output);
        Assert.Equal(new byte[] { 1, 2, 3 }, File.ReadAllBytes(zip));

        Assert.Equal(0, Invoke(["pack", package, "--out", zip, "--no-load", "--force"]).Exit);
        Assert.Equal("NodAndShake", MmuPackage.Open(zip).Description.Name);
    }

    [Fact]
    public void Pack_refuses_a_zip_inside_the_folder()
    {
        var package = temp.CopyNodAndShake();

        var (exit, output) = Invoke(["pack", package, "--out", Path.Combine(package, "self.zip"), "--no-load"]);

        Assert.Equal(1, exit);
        Assert.Contains("inside the package folder", output);
        Assert.False(File.Exists(Path.Combine(package, "self.zip")));
    }

    [Theory]
    [InlineData("NodAndShake", "1.0", "NodAndShake-1.0.zip")]
    [InlineData("Nod And/Shake", "1.0 beta", "Nod_And_Shake-1.0_beta.zip")]
    [InlineData("Reach:MMU", "", "Reach_MMU.zip")]
    [InlineData("..", "2", "mmu-2.zip")]
    public void The_default_zip_name_is_name_and_version_made_safe(string name, string version, string expected)
    {
        var description = new MMIStandard.MMUDescription { Name = name, Version = version };

        Assert.Equal(expected, PackCommand.DefaultName(description));
    }

    [Fact]
    public void Validate_checks_media_content_against_the_extension()
    {
        var package = temp.CopyNodAndShake();
        Directory.CreateDirectory(Path.Combine(package, "media"));
        File.WriteAllBytes(Path.Combine(package, "media", "good.png"), Png);
        File.WriteAllBytes(Path.Combine(package, "media", "photo.jpg"), Jpeg);
        File.WriteAllBytes(Path.Combine(package, "media", "wrong.png"), Jpeg);
        File.WriteAllBytes(Path.Combine(package, "media", "thumb.gif"), Gif);
        File.WriteAllBytes(Path.Combine(package, "media", "fake.gif"), Png);
        File.WriteAllBytes(Path.Combine(package, "media", "demo.mp4"), Mp4);

        var (exit, output) = Invoke(["validate", package]);

        Assert.Equal(2, exit);
        Assert.Contains($"{Path.Combine(package, "media", "wrong.png")}: error the content is not a PNG image", output);
        Assert.Contains($"{Path.Combine(package, "media", "fake.gif")}: error the content is not a GIF image", output);
        Assert.Contains("warning the package holds 2 gif thumbnails (media/fake.gif, media/thumb.gif)", output);
        Assert.DoesNotContain("load test", output);
    }

    [Fact]
    public void Validate_checks_media_inside_a_zip_and_warns_about_two_videos()
    {
        var package = temp.CopyNodAndShake();
        File.WriteAllBytes(Path.Combine(package, "a.mp4"), Mp4);
        File.WriteAllBytes(Path.Combine(package, "b.mp4"), Mp4);
        File.WriteAllBytes(Path.Combine(package, "c.webp"), Png);
        var zip = temp.Combine("media.zip");
        MmuPackageWriter.WriteZip(package, zip);

        var (exit, output) = Invoke(["validate", zip, "--no-load"]);

        Assert.Equal(1, exit);
        Assert.Contains($"{zip}!/c.webp: error the content is not a WebP image", output);
        Assert.Contains("warning the package holds 2 mp4 videos (a.mp4, b.mp4)", output);
    }

    [Fact]
    public void Validate_reports_an_unknown_language_as_an_error()
    {
        var package = temp.CopyNodAndShake();
        EditManifest(package, json => json["Language"] = "Klingon");

        var (exit, output) = Invoke(["validate", package]);

        Assert.Equal(1, exit);
        Assert.Contains("error Language: \"Klingon\" is not a known language", output);
    }

    [Fact]
    public void Validate_reports_a_duplicate_parameter_as_an_error()
    {
        var package = temp.CopyNodAndShake();
        EditManifest(package, json => ((JArray)json["Parameters"]!).Add(json["Parameters"]![0]!.DeepClone()));

        var (exit, output) = Invoke(["validate", package]);

        Assert.Equal(1, exit);
        Assert.Matches(@"description\.json:\d+: error Parameters\[\d+\]\.Name: the parameter ""\w+"" is declared more than once", output);
    }

    [Theory]
    [InlineData("ThrowingInitialize", "load test, Initialize: threw InvalidOperationException: fixture Initialize always throws")]
    [InlineData("ThrowingStep", "load test, DoStep: threw InvalidOperationException: fixture DoStep always throws")]
    public void Validate_load_test_names_the_failing_step(string mmu, string expected)
    {
        var package = Failing(mmu);

        var (exit, output) = Invoke(["validate", package]);

        Assert.Equal(1, exit);
        Assert.Contains($"{package}: error {expected}", output);
    }

    [Fact]
    public void Validate_load_test_reports_a_throwing_constructor()
    {
        var package = temp.CopyFixture("ThrowingConstructor");

        var (exit, output) = Invoke(["validate", package]);

        Assert.Equal(1, exit);
        Assert.Contains("load test, constructor: the MMU's constructor threw InvalidOperationException: fixture constructor always throws", output);
    }

    [Fact]
    public void Validate_load_test_reports_an_assembly_without_MMU_class()
    {
        // UsesLibV1 carries its library: pointed at that, the package has no MMU class.
        var package = temp.CopyFixture("UsesLibV1");
        EditManifest(package, json => json["AssemblyName"] = "MmiFixture.SharedLib.dll");

        var (exit, output) = Invoke(["validate", package]);

        Assert.Equal(1, exit);
        Assert.Contains("load test, load: MmiFixture.SharedLib has no MMU class", output);
    }

    [Fact]
    public async Task Validate_load_test_stops_waiting_for_a_hanging_MMU()
    {
        var package = Failing("HangingStep");
        // The MMU's DoStep returns only once this file exists (and then writes <gate>.returned).
        var gate = temp.Combine("step-gate");
        Environment.SetEnvironmentVariable("MMI_FIXTURE_STEP_GATE", gate);

        var (exit, output) = Invoke(["validate", package, "--timeout", "1"]);

        Assert.Equal(1, exit);
        Assert.Contains("load test, DoStep: did not finish within 1 s", output);
        // validate has answered while the MMU is still in DoStep: it stopped waiting instead of waiting for the MMU.
        Assert.False(File.Exists(gate + ".returned"), "the MMU returned from DoStep before validate answered");

        File.WriteAllText(gate, "");
        await MMI.Tests.Eventually.HoldsAsync(() => File.Exists(gate + ".returned"), TimeSpan.FromSeconds(20), "the released MMU returns from DoStep");
        Environment.SetEnvironmentVariable("MMI_FIXTURE_STEP_GATE", null);
    }

    [Fact]
    public async Task The_load_test_removes_its_copies()
    {
        var work = temp.Combine("work");

        var problems = await LoadTest.RunAsync(temp.CopyFixture("FailingLifecycle", "ThrowingInitialize"), TimeSpan.FromSeconds(10), work);

        Assert.Contains("load test, Initialize:", Assert.Single(problems).Message);
        Assert.False(Directory.Exists(work));
    }

    [Fact]
    public void The_load_test_skips_an_MMU_for_another_adapter_with_a_warning()
    {
        var package = temp.CopyNodAndShake();
        EditManifest(package, json => json["Language"] = "Python");

        var (exit, output) = Invoke(["validate", package]);

        Assert.Equal(0, exit);
        Assert.Contains("warning load test skipped: Language 'Python' is not served by the C# adapter.", output);
    }

    [Theory]
    [InlineData("0")]
    [InlineData("-1")]
    [InlineData("5000")]
    public void A_timeout_out_of_range_is_refused(string timeout)
    {
        var (exit, output) = Invoke(["validate", temp.CopyNodAndShake(), "--timeout", timeout]);

        Assert.NotEqual(0, exit);
        Assert.Contains("--timeout must be more than 0", output);
    }

    [Fact]
    public void Validate_with_no_load_skips_the_load_test()
    {
        var package = temp.CopyFixture("FailingLifecycle");

        var (exit, output) = Invoke(["validate", package, "--no-load"]);

        Assert.Equal(0, exit);
        Assert.Contains("valid (0 errors, 0 warnings)", output);
    }

    [Fact]
    public void Validate_json_lists_load_test_failures_with_the_others()
    {
        var package = Failing("ThrowingStep");
        Directory.CreateDirectory(Path.Combine(package, "media"));
        File.WriteAllBytes(Path.Combine(package, "media", "a.gif"), Gif);
        File.WriteAllBytes(Path.Combine(package, "media", "b.gif"), Gif);

        var (exit, output) = Invoke(["validate", package, "--format", "json"]);

        Assert.Equal(1, exit);
        var json = JObject.Parse(output);
        Assert.False((bool)json["valid"]!);
        Assert.Equal(1, (int)json["errors"]!);
        Assert.Equal(1, (int)json["warnings"]!);
        var problems = (JArray)json["problems"]!;
        Assert.Equal("warning", (string)problems[0]["severity"]!);
        Assert.Equal("error", (string)problems[1]["severity"]!);
        Assert.Equal(package, (string)problems[1]["file"]!);
        Assert.StartsWith("load test, DoStep: threw InvalidOperationException", (string)problems[1]["message"]!);
    }

    [Fact]
    public void Validate_the_nodandshake_zip_passes_the_load_test()
    {
        var package = temp.CopyNodAndShake();
        var zip = temp.Combine("NodAndShake.ZIP");
        MmuPackageWriter.WriteZip(package, zip);

        var (exit, output) = Invoke(["validate", zip]);

        Assert.Equal(0, exit);
        Assert.Contains("valid (0 errors, 0 warnings)", output);
    }

    [Fact]
    public void Pack_of_a_built_package_folder_gives_the_bytes_of_the_zip_the_build_wrote()
    {
        // The build (MMI.Build.targets) and `mmi pack` share one writer, so a vendor can rebuild a shipped zip and compare.
        var built = Path.Combine(MMI.Tests.RepositoryPaths.Artifacts, "mmu-zips", "NodAndShake.zip");
        var packed = temp.Combine("NodAndShake-1.0.zip");

        var (exit, output) = Invoke(["pack", Path.Combine(MMI.Tests.RepositoryPaths.Artifacts, "mmus", "NodAndShake"), "--out", packed]);

        Assert.True(exit == 0, output);
        Assert.Equal(File.ReadAllBytes(built), File.ReadAllBytes(packed));
    }
}
