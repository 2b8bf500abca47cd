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
        Version = RepositoryVersion();
        Directory.CreateDirectory(Feed);
        Directory.CreateDirectory(Work);

        // Release, like a published package; the tests' own Debug build output is left alone.
        foreach (var project in new[] { "src/MMIStandard", "src/MMICSharp", "src/MMI.Build", "templates/MMI.Templates" })
        {
            Step(DotNet.Succeed(RepositoryPaths.Root, PackTimeout, "pack", project, "-c", "Release", "-o", Feed, "--disable-build-servers"));
        }

        UserPackages = ReadGlobalPackagesFolder();
        Step(DotNet.Succeed(Work, ShortTimeout, "new", "install", TemplatePackage, "--debug:custom-hive", Hive));
        Step(DotNet.Succeed(Work, ShortTimeout, "new", "mmi-mmu", "-n", MmuName, "--motion-type", MotionType,
            "--author-name", Author, "--vendor-domain", VendorDomain, "--debug:custom-hive", Hive));
        File.WriteAllText(Path.Combine(SolutionDirectory, "nuget.config"), NuGetConfig(Feed, Packages, UserPackages));
        Build = DotNet.Succeed(SolutionDirectory, BuildTimeout, "build", $"{MmuName}.sln", "--disable-build-servers");
        Step(Build);
    }

    /// <summary>The temp folder everything lives in.</summary>
    public string Root { get; }

    /// <summary>Our Version (Directory.Build.props): every package is packed with it.</summary>
    public string Version { get; }

    /// <summary>The local folder feed with our packages.</summary>
    public string Feed => Path.Combine(Root, "feed");

    /// <summary>The template hive, so the user's installed templates are not touched.</summary>
    public string Hive => Path.Combine(Root, "hive");

    /// <summary>The restore's own packages folder: no stale copy of our packages is read from or written to the user's.</summary>
    public string Packages => Path.Combine(Root, "packages");

    /// <summary>Where the MMU is created (the user's working folder).</summary>
    public string Work => Path.Combine(Root, "work");

    /// <summary>The user's global packages folder, used as a read-only source of third-party packages.</summary>
    public string UserPackages { get; }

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

    /// <summary>
    /// A nuget.config for the generated solution: our packages only from <paramref name="feed"/> (package source
    /// mapping, so a package of the same name on a public registry is never taken), everything else from the user's
    /// packages folder, restored into <paramref name="packages"/>.
    /// </summary>
    /// <remarks>
    /// The user's folder is a source, not a fallbackPackageFolders entry: NuGet takes a package from a fallback folder
    /// before asking any source, so a stale MMICSharp of the same version left there by an earlier build would win
    /// over the freshly packed one.
    /// </remarks>
    public static string NuGetConfig(string feed, string packages, string userPackages) => $"""
        <?xml version="1.0" encoding="utf-8"?>
        <configuration>
          <config>
            <add key="globalPackagesFolder" value="{packages}" />
          </config>
          <packageSources>
            <clear />
            <add key="mmi-local" value="{feed}" />
            <add key="user-packages" value="{userPackages}" />
          </packageSources>
          <packageSourceMapping>
            <packageSource key="mmi-local">
              <package pattern="MMIStandard" />
              <package pattern="MMICSharp" />
              <package pattern="MMI.Build" />
              <package pattern="MMI.Templates" />
            </packageSource>
            <packageSource key="user-packages">
              <package pattern="*" />
            </packageSource>
          </packageSourceMapping>
        </configuration>
        """;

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
        // A template hive and a packages folder are a few hundred MB; leave nothing behind in the user's temp folder.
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
        // The child processes run without NUGET_PACKAGES (it would override the generated nuget.config), so the
        // folder it names has to be read here.
        var fromEnvironment = Environment.GetEnvironmentVariable("NUGET_PACKAGES");
        if (!string.IsNullOrWhiteSpace(fromEnvironment))
        {
            return fromEnvironment;
        }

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
