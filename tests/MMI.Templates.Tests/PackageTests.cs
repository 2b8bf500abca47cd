using System.IO.Compression;
using System.Xml.Linq;
using MMI.Templates.Tests.Support;

namespace MMI.Templates.Tests;

/// <summary>What <c>dotnet pack</c> puts into our packages.</summary>
[Collection(AuthoringKitCollection.Name)]
public sealed class PackageTests(AuthoringKit kit)
{
    [Theory]
    [InlineData("MMIStandard")]
    [InlineData("MMICSharp")]
    public void A_library_package_has_the_assembly_its_docs_a_readme_a_license_and_symbols(string id)
    {
        var package = Path.Combine(kit.Feed, $"{id}.{kit.Version}.nupkg");
        using (var zip = ZipFile.OpenRead(package))
        {
            var entries = zip.Entries.Select(e => e.FullName).ToHashSet(StringComparer.Ordinal);
            Assert.Contains($"lib/net10.0/{id}.dll", entries);
            Assert.Contains($"lib/net10.0/{id}.xml", entries);
            Assert.Contains("README.md", entries);

            var nuspec = Nuspec(zip, id);
            Assert.Equal(id, nuspec.Element(nuspec.Name.Namespace + "id")!.Value);
            Assert.Equal(kit.Version, nuspec.Element(nuspec.Name.Namespace + "version")!.Value);
            Assert.Equal("Apache-2.0", nuspec.Element(nuspec.Name.Namespace + "license")!.Value);
            Assert.Equal("README.md", nuspec.Element(nuspec.Name.Namespace + "readme")!.Value);
            Assert.False(string.IsNullOrWhiteSpace(nuspec.Element(nuspec.Name.Namespace + "description")?.Value));
            Assert.Contains("MMI", nuspec.Element(nuspec.Name.Namespace + "tags")!.Value.Split(' '), StringComparer.Ordinal);
        }

        using var symbols = ZipFile.OpenRead(Path.Combine(kit.Feed, $"{id}.{kit.Version}.snupkg"));
        Assert.Contains(symbols.Entries, e => string.Equals(e.FullName, $"lib/net10.0/{id}.pdb", StringComparison.Ordinal));
    }

    [Fact]
    public void MMICSharp_depends_on_MMIStandard_of_the_same_version()
    {
        using var zip = ZipFile.OpenRead(Path.Combine(kit.Feed, $"MMICSharp.{kit.Version}.nupkg"));
        var nuspec = Nuspec(zip, "MMICSharp");
        var dependency = nuspec.Descendants(nuspec.Name.Namespace + "dependency").Single(d => string.Equals((string?)d.Attribute("id"), "MMIStandard", StringComparison.Ordinal));
        Assert.Equal(kit.Version, (string?)dependency.Attribute("version"));
    }

    [Fact]
    public void The_template_package_holds_the_template_and_no_build_output()
    {
        using var zip = ZipFile.OpenRead(kit.TemplatePackage);
        var entries = zip.Entries.Select(e => e.FullName).ToList();
        Assert.Contains("content/mmi-mmu/.template.config/template.json", entries, StringComparer.Ordinal);
        Assert.Contains("content/mmi-mmu/MyMmu.sln", entries, StringComparer.Ordinal);
        Assert.DoesNotContain(entries, e => e.StartsWith("lib/", StringComparison.Ordinal) || e.Contains("/bin/", StringComparison.Ordinal) || e.Contains("/obj/", StringComparison.Ordinal));
        var nuspec = Nuspec(zip, "MMI.Templates");
        Assert.Equal("Template", (string?)nuspec.Descendants(nuspec.Name.Namespace + "packageType").Single().Attribute("name"));
    }

    private static XElement Nuspec(ZipArchive zip, string id)
    {
        using var stream = zip.GetEntry($"{id}.nuspec")!.Open();
        return XDocument.Load(stream).Root!.Elements().First(e => string.Equals(e.Name.LocalName, "metadata", StringComparison.Ordinal));
    }
}
