using System.Diagnostics;
using System.Xml.Linq;
using MMI.Tests;

namespace MMI.Templates.Tests.Support;

/// <summary>
/// The MMU authoring kit as a user gets it, made once per test run: our four NuGet packages packed into a local
/// folder feed, the template installed into a throw-away template hive, and an MMU created from it in a temp folder
/// outside the repository (so our Directory.Build.props does not apply) and built there.
/// </summary>
public sealed class AuthoringKit : IDisposable
{
    public const string MmuName = "MyReach";
    public const string MotionType = "Pose/Reach";
    public const string VendorDomain = "example.com";
    public const string Author = "Ada Lovelace <ada@example.com>";

    /// <summary>The MMU version the template writes into <c>[MMUDescription]</c>.</summary>
    public const string MmuVersion = "1.0";

    public const string MmuId = $"{VendorDomain}:{MmuName}/{MmuVersion}";

    private static readonly TimeSpan PackTimeout = TimeSpan.FromMinutes(5);
    private static readonly TimeSpan ShortTimeout = TimeSpan.FromMinutes(2);
    private static readonly TimeSpan BuildTimeout = TimeSpan.FromMinutes(5);

    private readonly Stopwatch _clock = Stopwatch.StartNew();
    private readonly List<string> _log = [];

    public AuthoringKit()
    {
        Root = Path.Combine(Path.GetTempPath(), "mmi-templates-tests", Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(Root);
        // A version of this run's own, as the guide suggests for repacking: NuGet never reads a feed again for a version
        // its packages folder holds, so a plain 0.1.0 could be a stale copy from an earlier build.
        Version = $"{RepositoryVersion()}-kit.{Guid.NewGuid().ToString("N")[..8]}";
        Directory.CreateDirectory(Feed);
        Directory.CreateDirectory(Work);

        // The guide's one command: every package of the kit into the folder feed, in Release like a published package.
        Step(DotNet.Succeed(RepositoryPaths.Root, PackTimeout, "pack", "MMI.sln", "-c", "Release", "-o", Feed, $"-p:Version={Version}", "--disable-build-servers"));
        Packages = ReadGlobalPackagesFolder();
        Step(DotNet.Succeed(Work, ShortTimeout, "new", "install", TemplatePackage, "--debug:custom-hive", Hive));
        Step(DotNet.Succeed(Work, ShortTimeout, "new", "mmi-mmu", "-n", MmuName, "--motion-type", MotionType,
            "--author-name", Author, "--vendor-domain", VendorDomain, "--mmi-version", Version, "--feed", Feed, "--debug:custom-hive", Hive));
        Build = DotNet.Succeed(SolutionDirectory, BuildTimeout, "build", $"{MmuName}.sln", "--disable-build-servers");
        Step(Build);
    }

    /// <summary>The temp folder everything lives in.</summary>
    public string Root { get; }

    /// <summary>The version every package of this run is packed with: our Version (Directory.Build.props) with a prerelease label of the run.</summary>
    public string Version { get; }

    /// <summary>The local folder feed with our packages.</summary>
    public string Feed => Path.Combine(Root, "feed");

    /// <summary>The template hive, so the user's installed templates are not touched.</summary>
    public string Hive => Path.Combine(Root, "hive");

    /// <summary>The user's global packages folder, where the restore puts our packages (under this run's version).</summary>
    public string Packages { get; }

    /// <summary>Where the MMU is created (the user's working folder).</summary>
    public string Work => Path.Combine(Root, "work");

    public string TemplatePackage => Path.Combine(Feed, $"MMI.Templates.{Version}.nupkg");

    public string SolutionDirectory => Path.Combine(Work, MmuName);

    public string ProjectDirectory => Path.Combine(SolutionDirectory, MmuName);

    /// <summary>The MMU package folder MMI.Build lays out (paper Fig. 1).</summary>
    public string PackageFolder => Path.Combine(ProjectDirectory, "bin", "Debug", "mmus", MmuName);

    /// <summary>The folder holding <see cref="PackageFolder"/>: an adapter's MMU root.</summary>
    public string PackageRoot => Path.Combine(ProjectDirectory, "bin", "Debug", "mmus");

    public string PackageZip => Path.Combine(ProjectDirectory, "bin", "Debug", $"{MmuName}.zip");

    /// <summary>The <c>dotnet build</c> of the generated solution.</summary>
    public ProcessResult Build { get; }

    /// <summary>What the fixture ran and how long each step took, for failure messages.</summary>
    public string Log => string.Join('\n', _log);

    /// <summary>The <c>&lt;Version&gt;</c> of Directory.Build.props.</summary>
    public static string RepositoryVersion()
    {
        var props = XDocument.Load(Path.Combine(RepositoryPaths.Root, "Directory.Build.props"));
        var versions = props.Descendants("Version").Select(v => v.Value.Trim()).ToList();
        Assert.True(versions.Count == 1, "Directory.Build.props should set <Version> exactly once.");
        return versions[0];
    }

    public void Step(ProcessResult result) => _log.Add($"[{_clock.Elapsed.TotalSeconds:0.0} s] {result.Command}");

    public void Dispose()
    {
        // A template hive is a few hundred MB; leave nothing behind in the user's temp folder, nor this run's versions of
        // our packages in the user's packages folder.
        foreach (var id in new[] { "mmistandard", "mmicsharp", "mmi.build", "mmi.templates" })
        {
            var restored = Path.Combine(Packages, id, Version.ToLowerInvariant());
            if (Directory.Exists(restored))
            {
                Directory.Delete(restored, recursive: true);
            }
        }

        try
        {
            Directory.Delete(Root, recursive: true);
        }
        catch (IOException)
        {
        }
        catch (UnauthorizedAccessException)
        {
        }
    }

    private string ReadGlobalPackagesFolder()
    {
        // Asked the way the child processes see it (they run without the test host's NUGET_PACKAGES).
        var result = DotNet.Succeed(Root, ShortTimeout, "nuget", "locals", "global-packages", "--list");
        Step(result);
        const string Prefix = "global-packages:";
        var line = result.Output.Split('\n').Select(l => l.Trim()).FirstOrDefault(l => l.StartsWith(Prefix, StringComparison.Ordinal));
        Assert.True(line != null, result.ToString());
        return line[Prefix.Length..].Trim();
    }
}

/// <summary>The tests that share one <see cref="AuthoringKit"/>; they run one after the other.</summary>
[CollectionDefinition(Name)]
public sealed class AuthoringKitCollection : ICollectionFixture<AuthoringKit>
{
    public const string Name = "authoring kit";
}
