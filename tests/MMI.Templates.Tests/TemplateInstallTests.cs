using MMI.Templates.Tests.Support;
using MMI.Tests;

namespace MMI.Templates.Tests;

/// <summary>The template installed from the repository folder, as its authors use it, makes what the package makes.</summary>
[Collection(AuthoringKitCollection.Name)]
public sealed class TemplateInstallTests(AuthoringKit kit)
{
    [Fact]
    public void The_folder_and_the_package_create_the_same_files()
    {
        var folder = Path.Combine(RepositoryPaths.Root, "templates", "MMI.Templates", "content", "mmi-mmu");
        var hive = Path.Combine(kit.Root, "folder-hive");
        var work = Path.Combine(kit.Root, "from-folder");
        Directory.CreateDirectory(work);
        kit.Step(DotNet.Succeed(work, TimeSpan.FromMinutes(2), "new", "install", folder, "--debug:custom-hive", hive));
        kit.Step(DotNet.Succeed(work, TimeSpan.FromMinutes(2), "new", "mmi-mmu", "-n", AuthoringKit.MmuName, "--motion-type", AuthoringKit.MotionType,
            "--author-name", AuthoringKit.Author, "--vendor-domain", AuthoringKit.VendorDomain, "--mmi-version", kit.Version, "--feed", kit.Feed, "--debug:custom-hive", hive));

        var fromFolder = Files(Path.Combine(work, AuthoringKit.MmuName));
        var fromPackage = Files(kit.SolutionDirectory);
        Assert.Equal(fromPackage.Keys.Order(StringComparer.Ordinal), fromFolder.Keys.Order(StringComparer.Ordinal));
        foreach (var (file, text) in fromPackage)
        {
            // The solution's project GUIDs are made fresh for every new solution.
            if (!file.EndsWith(".sln", StringComparison.Ordinal))
            {
                Assert.True(string.Equals(text, fromFolder[file], StringComparison.Ordinal), $"{file} differs");
            }
        }
    }

    [Fact]
    public void Without_a_feed_no_nuget_config_is_written()
    {
        var work = Path.Combine(kit.Root, "without-feed");
        Directory.CreateDirectory(work);
        kit.Step(DotNet.Succeed(work, TimeSpan.FromMinutes(2), "new", "mmi-mmu", "-n", AuthoringKit.MmuName, "--debug:custom-hive", kit.Hive));

        Assert.True(File.Exists(Path.Combine(work, AuthoringKit.MmuName, $"{AuthoringKit.MmuName}.sln")));
        Assert.False(File.Exists(Path.Combine(work, AuthoringKit.MmuName, "nuget.config")));
    }

    // What the template wrote: everything but the build's output.
    private static Dictionary<string, string> Files(string root) => Directory.EnumerateFiles(root, "*", SearchOption.AllDirectories)
        .Select(f => Path.GetRelativePath(root, f).Replace('\\', '/'))
        .Where(f => !f.Split('/').Any(part => part is "bin" or "obj" or "TestResults"))
        .ToDictionary(f => f, f => File.ReadAllText(Path.Combine(root, f)), StringComparer.Ordinal);
}
