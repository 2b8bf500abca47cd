using System.Text;
using MMICSharp.Manifests;
using MMIPackaging;
using static MMI.Packaging.Tests.Packages.PackageScratch;

namespace MMI.Packaging.Tests.Packages;

public sealed class MmuPackageRefusalTests : IDisposable
{
    private readonly PackageScratch scratch = new();

    public void Dispose() => scratch.Dispose();

    private MmuPackageException Refused(string path, string reasonPart)
    {
        var e = Assert.Throws<MmuPackageException>(() => MmuPackage.Open(path));
        Assert.Contains(reasonPart, e.Message);
        Assert.Contains(Path.GetFullPath(path), e.Message);
        Assert.Equal(Path.GetFullPath(path), e.PackagePath);
        return e;
    }

    [Theory]
    [InlineData("../evil.dll", "zip-slip")]
    [InlineData("ReachMMU/../../evil.dll", "zip-slip")]
    [InlineData("..\\evil.dll", "zip-slip")]
    [InlineData("/etc/evil.dll", "absolute path")]
    [InlineData("\\temp\\evil.dll", "absolute path")]
    [InlineData("C:/Windows/evil.dll", "absolute path")]
    [InlineData("ReachMMU/evil.dll:stream", "':'")]
    public void Entries_that_escape_the_target_folder_are_refused(string entry, string reason)
    {
        var zip = scratch.Zip("slip.zip",
            [("ReachMMU/description.json", Json(Description())), ("ReachMMU/ReachMMU.dll", Dll("ReachMMU")), (entry, [1])]);

        var e = Refused(zip, reason);

        Assert.Contains(entry, e.Message);
        Assert.Equal(MmuPackageProblem.InvalidEntryName, e.Problem);
    }

    [Fact]
    public void A_refused_zip_is_never_partly_extracted()
    {
        var zip = scratch.Zip("slip.zip", [("description.json", Json(Description())), ("ReachMMU.dll", Dll("x")), ("../evil.dll", [1])]);

        Refused(zip, "zip-slip");

        Assert.False(File.Exists(Path.Combine(scratch.Folder, "evil.dll")));
        Assert.Single(Directory.GetFileSystemEntries(scratch.Folder));
    }

    [Fact]
    public void No_description_is_refused()
    {
        Assert.Equal(MmuPackageProblem.NoDescription, Refused(scratch.Zip("none.zip", [("ReachMMU/ReachMMU.dll", Dll("x"))]), "contains no description.json").Problem);
        Assert.Equal(MmuPackageProblem.NoDescription, Refused(scratch.Tree("none", [("ReachMMU.dll", Dll("x"))]), "contains no description.json").Problem);
    }

    [Fact]
    public void Several_descriptions_are_refused_and_listed()
    {
        var zip = scratch.Zip("two.zip",
        [
            ("ReachMMU/description.json", Json(Description())),
            ("ReachMMU/ReachMMU.dll", Dll("x")),
            ("ReachMMU/user/Description.JSON", Json(Description())),
        ]);

        var e = Refused(zip, "2 description.json files");
        Assert.Equal(MmuPackageProblem.SeveralDescriptions, e.Problem);

        Assert.Contains("ReachMMU/user/Description.JSON", e.Message);
    }

    [Fact]
    public void Duplicate_entries_are_refused()
    {
        var zip = scratch.Zip("dup.zip", [("description.json", Json(Description())), ("ReachMMU.dll", Dll("a")), ("reachmmu.dll", Dll("b"))]);

        Refused(zip, "occurs more than once");
    }

    [Fact]
    public void A_description_deeper_than_one_root_folder_is_refused()
    {
        Refused(scratch.Zip("deep.zip", [("dist/ReachMMU/description.json", Json(Description())), ("dist/ReachMMU/ReachMMU.dll", Dll("x"))]), "nested too deep");
    }

    [Fact]
    public void Files_outside_the_root_folder_are_refused()
    {
        var zip = scratch.Zip("outside.zip",
            [("ReachMMU/description.json", Json(Description())), ("ReachMMU/ReachMMU.dll", Dll("x")), ("readme.txt", [1])]);

        Refused(zip, "readme.txt lie outside the root folder 'ReachMMU'");
    }

    [Fact]
    public void AssemblyName_not_in_the_package_is_refused_with_the_file_list()
    {
        var zip = scratch.Zip("missing.zip", [("ReachMMU/description.json", Json(Description())), ("ReachMMU/Other.dll", Dll("x"))]);

        var e = Refused(zip, "AssemblyName 'ReachMMU.dll' is not in the package");
        Assert.Equal(MmuPackageProblem.AssemblyMissing, e.Problem);

        Assert.Contains("Other.dll", e.Message);
    }

    [Fact]
    public void An_ambiguous_bare_AssemblyName_is_refused()
    {
        var zip = scratch.Zip("ambiguous.zip",
            [("M/description.json", Json(Description())), ("M/net10/ReachMMU.dll", Dll("a")), ("M/net45/ReachMMU.dll", Dll("b"))]);

        var e = Refused(zip, "matches several files");

        Assert.Contains("net10/ReachMMU.dll", e.Message);
        Assert.Contains("net45/ReachMMU.dll", e.Message);
    }

    [Theory]
    [InlineData("MMIStandard.dll")]
    [InlineData("MMICSharp.dll")]
    [InlineData("Thrift.dll")]
    [InlineData("lib/thrift.DLL")]
    public void Bundled_contract_assemblies_are_refused_with_the_reason(string entry)
    {
        var zip = scratch.Zip("contract.zip",
            [("ReachMMU/description.json", Json(Description())), ("ReachMMU/ReachMMU.dll", Dll("x")), ("ReachMMU/" + entry, Dll(entry))]);
        var folder = scratch.Tree("contract", [("description.json", Json(Description())), ("ReachMMU.dll", Dll("x")), (entry, Dll(entry))]);

        var e = Refused(zip, "carries its own copy of the contract assemblies");
        Refused(folder, entry);

        Assert.Contains("ReachMMU/" + entry, e.Message);
        Assert.Contains("load the MMI types twice", e.Message);
    }

    [Fact]
    public void A_manifest_with_validation_errors_is_refused_with_them()
    {
        var description = Description();
        description.MotionType = " ";
        var zip = scratch.Zip("invalid.zip", [("description.json", Json(description)), ("ReachMMU.dll", Dll("x"))]);

        var e = Refused(zip, "has errors");

        Assert.Contains("MotionType", e.Message);
    }

    [Fact]
    public void Broken_JSON_in_a_zip_names_the_entry_and_line()
    {
        var json = "{\n  \"Name\": \"ReachMMU\",\n  \"Properties\": { \"Priority\": 3 }\n}";
        var zip = scratch.Zip("broken.zip", [("ReachMMU/description.json", Encoding.UTF8.GetBytes(json)), ("ReachMMU/ReachMMU.dll", Dll("x"))]);

        var e = Assert.Throws<ManifestException>(() => MmuPackage.Open(zip));

        Assert.Equal(zip + "!/ReachMMU/description.json", e.SourceName);
        Assert.Equal(3, e.LineNumber);
        Assert.Equal("Properties.Priority", e.FieldPath);
    }

    [Fact]
    public void An_oversized_description_is_refused()
    {
        var big = Encoding.UTF8.GetBytes("{ \"Name\": \"" + new string('x', (int)MmuPackage.MaxDescriptionBytes) + "\" }");

        Refused(scratch.Zip("big.zip", [("description.json", big), ("ReachMMU.dll", Dll("x"))]), "at most");
    }

    [Fact]
    public void Something_that_is_not_a_zip_or_does_not_exist_is_refused()
    {
        var text = Path.Combine(scratch.Folder, "package.zip");
        File.WriteAllText(text, "not a zip");

        Refused(text, "not a readable zip archive");
        Refused(Path.Combine(scratch.Folder, "missing.zip"), "no folder or file exists");
    }

    [Fact]
    public void A_link_out_of_a_folder_package_is_refused()
    {
        var outside = scratch.Tree("elsewhere", [("secret.dll", Dll("secret"))]);
        var folder = scratch.Tree("linked", [("description.json", Json(Description())), ("ReachMMU.dll", Dll("x"))]);
        File.CreateSymbolicLink(Path.Combine(folder, "Helper.dll"), Path.Combine(outside, "secret.dll"));

        Refused(folder, "outside the package");
    }

    [Fact]
    public void Contract_assembly_names_are_in_one_public_place()
    {
        Assert.Equal(["MMIStandard.dll", "MMICSharp.dll", "Thrift.dll"], ContractAssemblies.FileNames);
        Assert.Equal(["MMIStandard", "MMICSharp", "Thrift"], ContractAssemblies.AssemblyNames);
        Assert.True(ContractAssemblies.IsContractAssembly("bin\\MMICSharp.DLL"));
        Assert.False(ContractAssemblies.IsContractAssembly("MMICSharp.Extras.dll"));
        Assert.False(ContractAssemblies.IsContractAssembly("ReachMMU.dll"));
    }
}
