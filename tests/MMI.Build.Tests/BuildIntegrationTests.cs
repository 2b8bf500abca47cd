using System.Diagnostics;
using System.IO.Compression;
using MMI.Tests;
using MMICSharp.Manifests;
using MMIPackaging;

namespace MMI.Build.Tests;

/// <summary>
/// Builds small MMU projects outside the repository with <c>dotnet build</c>, importing MMI.Build.targets from source
/// exactly as the NuGet package's build folder is imported, and checks what lands in the package.
/// </summary>
public sealed class BuildIntegrationTests : IDisposable
{
    private const string MmuSource = """
        using MMICSharp.Common;
        using MMICSharp.Common.Attributes;

        namespace Example;

        [MMUDescription("Jane Doe <jane@example.com>", "1.2", "TurnHead", "Pose/TurnHead", "Head", "Turns the head.", "Turns the head to an angle.", VendorDomain = "example.com")]
        public sealed class TurnHeadMMU : MMUBase
        {
            [MParameter("Angle", "float", "Degrees to turn; default 30.", false)]
            [MSimulationEvent("end", "end")]
            public override MMIStandard.MBoolResponse AssignInstruction(MMIStandard.MInstruction instruction, MMIStandard.MSimulationState simulationState) =>
                base.AssignInstruction(instruction, simulationState);
        }
        """;

    private readonly string _folder = Path.Combine(Path.GetTempPath(), "mmi-build-tests", Guid.NewGuid().ToString("N"));

    public void Dispose()
    {
        try
        {
            Directory.Delete(_folder, recursive: true);
        }
        catch (DirectoryNotFoundException)
        {
        }
    }

    [Fact]
    public void A_build_writes_the_description_from_the_attributes_and_lays_out_the_package_and_a_deterministic_zip()
    {
        var project = CreateProject("TurnHead", MmuSource);
        var first = Build(project);
        Assert.True(first.ExitCode == 0, first.Output);

        var packageFolder = Path.Combine(project, "bin", "Debug", "mmus", "TurnHead");
        var description = Manifest.ReadMmuDescription(Path.Combine(packageFolder, Manifest.FileName));
        Assert.Equal("example.com:TurnHead/1.2", description.ID);
        Assert.Equal("TurnHead.dll", description.AssemblyName);
        Assert.Equal("Pose/TurnHead", description.MotionType);
        Assert.Equal("Angle", Assert.Single(description.Parameters).Name);
        Assert.Equal(["end"], description.Events);

        var files = Directory.EnumerateFiles(packageFolder).Select(Path.GetFileName).ToArray();
        Assert.Contains("TurnHead.dll", files, StringComparer.Ordinal);
        Assert.DoesNotContain(files, f => ContractAssemblies.IsContractAssembly(f!) || f!.StartsWith("Newtonsoft", StringComparison.Ordinal));

        var zip = Path.Combine(project, "bin", "Debug", "TurnHead.zip");
        var package = MmuPackage.Open(zip);
        Assert.Equal("example.com:TurnHead/1.2", package.Description.ID);
        Assert.Equal(files.Order(StringComparer.Ordinal), package.Files.Select(f => f.RelativePath).Order(StringComparer.Ordinal));
        var bytes = File.ReadAllBytes(zip);

        // Same input, same bytes: touching every file and building again changes nothing in the zip.
        foreach (var file in Directory.EnumerateFiles(project, "*.cs"))
        {
            File.SetLastWriteTimeUtc(file, DateTime.UtcNow);
        }

        var second = Build(project);
        Assert.True(second.ExitCode == 0, second.Output);
        Assert.Equal(bytes, File.ReadAllBytes(zip));
        using var archive = ZipFile.OpenRead(zip);
        Assert.All(archive.Entries, e => Assert.Equal(MmuPackageWriter.EntryTimestamp, e.LastWriteTime));
    }

    [Fact]
    public void A_hand_written_description_is_used_as_it_is()
    {
        var project = CreateProject("TurnHead", MmuSource);
        var handWritten = """
            {
              "Name": "TurnHead",
              "ID": "example.com:TurnHead/1.2",
              "AssemblyName": "TurnHead.dll",
              "MotionType": "Pose/TurnHead",
              "Language": "C#",
              "Author": "Jane Doe",
              "Version": "1.2",
              "LongDescription": "Written by hand, kept by the build."
            }

            """;
        File.WriteAllText(Path.Combine(project, "description.json"), handWritten);

        var result = Build(project);
        Assert.True(result.ExitCode == 0, result.Output);
        Assert.Equal(handWritten, File.ReadAllText(Path.Combine(project, "bin", "Debug", "mmus", "TurnHead", "description.json")));
    }

    [Fact]
    public void A_broken_hand_written_description_fails_the_build_with_the_field_named()
    {
        var project = CreateProject("TurnHead", MmuSource);
        File.WriteAllText(Path.Combine(project, "description.json"), """
            { "Name": "TurnHead", "ID": "example.com:TurnHead/1.2", "AssemblyName": "Other.dll", "Language": "C#", "Author": "a", "Version": "1.2" }
            """);

        var result = Build(project);
        Assert.NotEqual(0, result.ExitCode);
        Assert.Contains("error MMI0201: MotionType: MotionType is required", result.Output, StringComparison.Ordinal);
        Assert.Contains("error MMI0203: AssemblyName: \"Other.dll\" is not the assembly this project builds (\"TurnHead.dll\")", result.Output, StringComparison.Ordinal);
        Assert.False(File.Exists(Path.Combine(project, "bin", "Debug", "TurnHead.zip")));
    }

    [Fact]
    public void A_project_without_an_MMU_description_fails_the_build_saying_what_to_add()
    {
        var project = CreateProject("Plain", """
            namespace Example;

            public sealed class PlainMMU : MMICSharp.Common.MMUBase
            {
            }
            """);

        var result = Build(project);
        Assert.NotEqual(0, result.ExitCode);
        Assert.Contains("error MMI0101: no class of Plain carries [MMUDescription] (Example.PlainMMU implements IMotionModelUnitDev)", result.Output, StringComparison.Ordinal);
    }

    private string CreateProject(string name, string source)
    {
        var project = Path.Combine(_folder, name);
        Directory.CreateDirectory(project);
        var contract = AppContext.BaseDirectory;
        var targets = Path.Combine(RepositoryPaths.Root, "src", "MMI.Build", "build", "MMI.Build.targets");
        var tool = RepositoryPaths.BuiltExecutable("src/MMI.Build", "MMI.Build");
        File.WriteAllText(Path.Combine(project, name + ".csproj"), $"""
            <Project Sdk="Microsoft.NET.Sdk">
              <PropertyGroup>
                <TargetFramework>net10.0</TargetFramework>
                <Nullable>enable</Nullable>
                <MmiBuildToolPath>{tool}</MmiBuildToolPath>
              </PropertyGroup>
              <ItemGroup>
                <!-- The contract as the test built it; a vendor gets it from the MMICSharp package instead. -->
                <Reference Include="MMICSharp" HintPath="{Path.Combine(contract, "MMICSharp.dll")}" />
                <Reference Include="MMIStandard" HintPath="{Path.Combine(contract, "MMIStandard.dll")}" />
                <Reference Include="Thrift" HintPath="{Path.Combine(contract, "Thrift.dll")}" />
              </ItemGroup>
              <Import Project="{targets}" />
            </Project>
            """);
        File.WriteAllText(Path.Combine(project, name + "MMU.cs"), source);
        return project;
    }

    private static (int ExitCode, string Output) Build(string project)
    {
        var start = new ProcessStartInfo("dotnet", ["build", project, "-nologo", "-v:minimal", "-nodeReuse:false", "-p:UseSharedCompilation=false"])
        {
            UseShellExecute = false,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            WorkingDirectory = project,
        };

        // The test host's MSBuild settings belong to the repository's build, not to this unrelated project.
        foreach (var key in start.Environment.Keys.Where(k => k.StartsWith("MSBuild", StringComparison.OrdinalIgnoreCase)).ToArray())
        {
            start.Environment.Remove(key);
        }

        using var process = Process.Start(start)!;
        var output = process.StandardOutput.ReadToEndAsync();
        var error = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(TimeSpan.FromMinutes(3)))
        {
            process.Kill(entireProcessTree: true);
            throw new TimeoutException($"dotnet build {project} did not finish in 3 minutes:\n{output.Result}");
        }

        return (process.ExitCode, output.Result + error.Result);
    }
}
