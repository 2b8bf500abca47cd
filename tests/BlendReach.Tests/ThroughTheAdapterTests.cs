using System.Diagnostics;
using System.Text.RegularExpressions;
using BlendReach.Testing;
using MMI.Tests;
using MMICSharp.Clients;
using MMICSharp.Common.Numerics;
using MMIStandard;

namespace BlendReach.Tests;

/// <summary>The built BlendReach package served by the C# adapter, started as its own process the way MOSIM's launcher
/// starts it, and driven over Thrift (buffered transport, compact protocol) the way a co-simulator drives it.</summary>
public sealed class ThroughTheAdapterTests(AdapterProcess adapter) : IClassFixture<AdapterProcess>
{
    private const string Id = "mmi.net:BlendReach/1.0";

    // The first Initialize of an avatar shape loads 75 clips and samples a table; on a loaded two-core CI machine, with
    // the other test classes running, that can take longer than a client's default 30 s, so these tests wait longer.
    private static readonly ThriftClientOptions Patient = new() { CallTimeout = TimeSpan.FromMinutes(5) };

    private async Task<(MMIAdapterClient Client, string Session)> OpenAsync(MAvatarDescription avatar, string scene)
    {
        var client = new MMIAdapterClient(adapter.Address, Patient);
        var session = $"{scene}:{avatar.AvatarID}";
        Assert.True((await client.CreateSession(session)).Successful);
        Assert.Contains(Id, (await client.LoadMMUs([Id], session)).Keys, StringComparer.Ordinal);
        var init = await client.Initialize(avatar, [], Id, session);
        Assert.True(init.Successful, string.Join(" ", init.LogData ?? []));
        return (client, session);
    }

    private static Task<ReachOutcome> Reach(MMIAdapterClient client, string session, MAvatarDescription avatar, List<double> start, Vector3D target, bool left, Dictionary<string, string>? properties = null) =>
        ReachDriver.RunAsync((i, s) => client.AssignInstruction(i, s, Id, session), (t, s) => client.DoStep(t, s, Id, session), avatar, start, target, left, properties);

    [Fact]
    public async Task A_co_simulator_reaches_the_issues_targets_on_the_issues_description()
    {
        var avatar = IssueAvatars.IssueDefault("worker-1");
        var (client, session) = await OpenAsync(avatar, "reach-scene");
        using var _ = client;
        var start = ReachDriver.ZeroPosture(avatar);
        var region = new ReachRegion(avatar, start, left: false);
        var errors = new List<double>();
        foreach (var target in region.IssueTargets().Where((_, n) => n % 3 == 0))
        {
            var outcome = await Reach(client, session, avatar, start, target, left: false);
            Assert.True(outcome.Accepted, $"{region.Describe(target)} refused: {outcome.Message}");
            Assert.Equal(["start", "stroke_end", "end"], outcome.Events);
            Assert.True(outcome.Error <= 0.025, $"{region.Describe(target)}: {outcome.Error * 1000:F1} mm");
            Assert.True(outcome.MaxTurnDegrees <= 10, $"{region.Describe(target)}: a joint turned {outcome.MaxTurnDegrees:F1} degrees in one frame");
            errors.Add(outcome.Error);
        }

        Assert.True(errors.Average() <= 0.010, $"mean {errors.Average() * 1000:F1} mm");

        // The left hand, and the IK refinement.
        var leftRegion = new ReachRegion(avatar, start, left: true);
        var left = await Reach(client, session, avatar, start, leftRegion.At(0.7, 10, 20), left: true);
        Assert.True(left.Accepted && left.Error <= 0.025, $"left hand: {left.Message} {left.Error * 1000:F1} mm");
        var refined = await Reach(client, session, avatar, start, region.At(0.5, -30, 45), left: false, new(StringComparer.Ordinal) { ["Refine"] = "true" });
        Assert.True(refined.Accepted && refined.Error <= 0.001, $"refined: {refined.Message} {refined.Error * 1000:F2} mm");

        // A target out of any arm's reach is refused with the distance.
        var refused = await Reach(client, session, avatar, start, region.At(2.0, 0, 0), left: false);
        Assert.False(refused.Accepted);
        Assert.Contains("not within reach", refused.Message, StringComparison.Ordinal);
    }

    [Fact]
    public async Task A_second_avatar_of_the_same_proportions_shares_the_model_in_the_adapter()
    {
        var first = IssueAvatars.IssueDefault("twin-1");
        var (a, _) = await OpenAsync(first, "twins");
        a.Dispose();
        var second = IssueAvatars.IssueDefault("twin-2");
        using var client = new MMIAdapterClient(adapter.Address, Patient);
        var session = "twins:twin-2";
        Assert.True((await client.CreateSession(session)).Successful);
        await client.LoadMMUs([Id], session);
        var init = await client.Initialize(second, [], Id, session);
        Assert.True(init.Successful);
        Assert.Contains("shared with an avatar of the same proportions", string.Join(" ", init.LogData), StringComparison.Ordinal);
        var start = ReachDriver.ZeroPosture(second);
        var outcome = await Reach(client, session, second, start, new ReachRegion(second, start, left: false).At(0.6, 0, 30), left: false);
        Assert.True(outcome.Accepted && outcome.Error <= 0.025, $"{outcome.Message} {outcome.Error * 1000:F1} mm");
    }

    [Fact]
    public async Task MMICSharps_own_default_description_reaches_its_region_too()
    {
        // IntermediateSkeleton.GenerateFromDescriptionFile: unit offsets, arms 2 m long; the region scales with the arm.
        var avatar = IssueAvatars.UnitDefault("unit");
        var (client, session) = await OpenAsync(avatar, "unit-scene");
        using var _ = client;
        var start = ReachDriver.ZeroPosture(avatar);
        var region = new ReachRegion(avatar, start, left: false);
        var random = new Random(41);
        for (var n = 0; n < 3; n++)
        {
            var target = region.Sample(random);
            var outcome = await Reach(client, session, avatar, start, target, left: false);
            Assert.True(outcome.Accepted, $"{region.Describe(target)} refused: {outcome.Message}");
            Assert.True(outcome.Error <= 0.025, $"{region.Describe(target)}: {outcome.Error * 1000:F1} mm");
        }
    }
}

/// <summary>The C# adapter as a child process serving a copy of the built BlendReach package on a free port.</summary>
public sealed partial class AdapterProcess : IAsyncLifetime
{
    private readonly string _root = Path.Combine(Path.GetTempPath(), "blendreach-adapter-" + Guid.NewGuid().ToString("N"));
    private readonly TaskCompletionSource<int> _port = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private readonly List<string> _output = [];
    private Process? _process;

    public MIPAddress Address { get; private set; } = new("127.0.0.1", 0);

    public async Task InitializeAsync()
    {
        var package = Path.Combine(RepositoryPaths.Artifacts, "mmus", "BlendReach");
        Copy(package, Path.Combine(_root, "BlendReach"));

        // The adapter of the same configuration as this test (its project is built with the tests).
        var adapter = RepositoryPaths.BuiltExecutable("src/Adapter.CSharp", "MMIAdapterCSharp");
        var dotnet = Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") is { Length: > 0 } host ? host : "dotnet";
        var start = new ProcessStartInfo(dotnet) { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        foreach (var argument in new[] { adapter, "-a", "127.0.0.1:0", "-m", _root, "--no-register", "--call-budget", "0" })
        {
            start.ArgumentList.Add(argument);
        }

        _process = new Process { StartInfo = start };
        _process.OutputDataReceived += (_, e) => Seen(e.Data);
        _process.ErrorDataReceived += (_, e) => Seen(e.Data);
        _process.Start();
        _process.BeginOutputReadLine();
        _process.BeginErrorReadLine();
        var ready = await Task.WhenAny(_port.Task, Task.Delay(TimeSpan.FromSeconds(90)));
        if (ready != _port.Task)
        {
            throw new TimeoutException($"The adapter did not report its port within 90 s. Its output:\n{string.Join("\n", Output())}");
        }

        Address = new MIPAddress("127.0.0.1", await _port.Task);
    }

    public async Task DisposeAsync()
    {
        if (_process is { HasExited: false })
        {
            _process.Kill(entireProcessTree: true);
            await _process.WaitForExitAsync();
        }

        _process?.Dispose();
        try
        {
            Directory.Delete(_root, recursive: true);
        }
        catch (IOException)
        {
        }
    }

    private List<string> Output()
    {
        lock (_output)
        {
            return [.. _output];
        }
    }

    private void Seen(string? line)
    {
        if (line is null)
        {
            return;
        }

        lock (_output)
        {
            _output.Add(line);
        }

        if (ServesLine().Match(line) is { Success: true } match)
        {
            _port.TrySetResult(int.Parse(match.Groups[1].Value, System.Globalization.CultureInfo.InvariantCulture));
        }
    }

    private static void Copy(string source, string target)
    {
        if (!Directory.Exists(source))
        {
            throw new DirectoryNotFoundException($"The BlendReach package {source} is missing; building this test project builds it.");
        }

        foreach (var file in Directory.EnumerateFiles(source, "*", SearchOption.AllDirectories))
        {
            var to = Path.Combine(target, Path.GetRelativePath(source, file));
            Directory.CreateDirectory(Path.GetDirectoryName(to)!);
            File.Copy(file, to);
        }
    }

    [GeneratedRegex(@"serves \d+ MMUs on [\d.]+:(\d+)")]
    private static partial Regex ServesLine();
}
