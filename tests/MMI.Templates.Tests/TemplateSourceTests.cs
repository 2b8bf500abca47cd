using System.Text.Json;
using System.Xml.Linq;
using MMI.Templates.Tests.Support;
using MMI.Tests;

namespace MMI.Templates.Tests;

/// <summary>
/// The template's literal versions against the repository's. The template is installable from the folder, so it
/// cannot read our build properties: whatever it writes has to be kept equal by hand, and these tests say when not.
/// </summary>
public sealed class TemplateSourceTests
{
    private static string Content => Path.Combine(RepositoryPaths.Root, "templates", "MMI.Templates", "content", "mmi-mmu");

    [Fact]
    public void The_default_mmi_version_is_the_repository_version()
    {
        using var template = JsonDocument.Parse(File.ReadAllText(Path.Combine(Content, ".template.config", "template.json")));
        var version = template.RootElement.GetProperty("symbols").GetProperty("mmi-version").GetProperty("defaultValue").GetString();
        Assert.Equal(AuthoringKit.RepositoryVersion(), version);
    }

    [Fact]
    public void The_generated_projects_pin_the_versions_of_Directory_Packages_props()
    {
        var pinned = XDocument.Load(Path.Combine(RepositoryPaths.Root, "Directory.Packages.props"))
            .Descendants("PackageVersion")
            .ToDictionary(p => (string)p.Attribute("Include")!, p => (string)p.Attribute("Version")!, StringComparer.Ordinal);
        var references = Directory.EnumerateFiles(Content, "*.csproj", SearchOption.AllDirectories)
            .SelectMany(f => XDocument.Load(f).Descendants("PackageReference"))
            .Select(r => ((string)r.Attribute("Include")!, (string)r.Attribute("Version")!))
            .ToList();
        Assert.NotEmpty(references);
        foreach (var (id, version) in references)
        {
            if (id is "MMICSharp" or "MMI.Build")
            {
                Assert.Equal("MMI_PACKAGE_VERSION", version);
            }
            else
            {
                Assert.True(pinned.TryGetValue(id, out var expected), $"{id} is not pinned in Directory.Packages.props");
                Assert.Equal((id, expected), (id, version));
            }
        }
    }

    [Fact]
    public void The_template_has_no_hand_written_description()
    {
        // MMI.Build generates description.json; one in the template would silently win over the attributes.
        Assert.Empty(Directory.EnumerateFiles(Content, "description.json", SearchOption.AllDirectories));
    }

    [Fact]
    public void Only_the_libraries_and_the_kit_are_packable()
    {
        var packable = new[] { "src/MMIStandard/MMIStandard.csproj", "src/MMICSharp/MMICSharp.csproj", "templates/MMI.Templates/MMI.Templates.csproj" };
        var root = RepositoryPaths.Root;
        var unmarked = new List<string>();
        foreach (var project in Directory.EnumerateFiles(root, "*.csproj", SearchOption.AllDirectories))
        {
            var relative = Path.GetRelativePath(root, project).Replace('\\', '/');
            if (relative.Split('/').Any(part => part is "bin" or "obj" or "content") || relative.StartsWith("tests/", StringComparison.Ordinal)
                || relative.StartsWith("src/MMI.Build/", StringComparison.Ordinal))
            {
                // Tests are not packable by Directory.Build.props; the build package decides its own layout.
                continue;
            }

            var declared = XDocument.Load(project).Descendants("IsPackable").Select(e => e.Value.Trim()).LastOrDefault();
            var expected = packable.Contains(relative) ? "true" : "false";
            if (!string.Equals(declared, expected, StringComparison.Ordinal))
            {
                unmarked.Add($"{relative}: IsPackable {declared ?? "(not set)"}, expected {expected}");
            }
        }

        Assert.Empty(unmarked);
    }
}
