using System.Text.Json;
using MMI.Templates.Tests.Support;
using MMI.Tests;
using MMICSharp.Clients;
using MMICSharp.Common;
using MMIHosting.Adapter;
using MMIStandard;

namespace MMI.Templates.Tests;

/// <summary>
/// docs/writing-an-mmu.md step by step, after the steps the kit fixture already did (pack, install the template,
/// create, build): validate, load the package in an adapter and drive it, then run a scenario in an environment.
/// </summary>
[Collection(AuthoringKitCollection.Name)]
public sealed class WalkThroughTests(AuthoringKit kit)
{
    [Fact]
    public async Task Mmi_pack_makes_the_zip_the_build_made()
    {
        var (exit, output) = await MmiCli.InvokeAsync("validate", kit.PackageFolder);
        Assert.True(exit == 0, output);

        // $M pack MyReach/MyReach/bin/Debug/mmus/MyReach --out MyReach-1.0.zip, from the working folder.
        var packed = Path.Combine(kit.Work, $"{AuthoringKit.MmuName}-{AuthoringKit.MmuVersion}.zip");
        (exit, output) = await MmiCli.InvokeAsync("pack", kit.PackageFolder, "--out", packed);
        Assert.True(exit == 0, output);

        // One writer for the build and for mmi pack: a vendor can rebuild a shipped zip and compare the bytes.
        Assert.Equal(File.ReadAllBytes(kit.PackageZip), File.ReadAllBytes(packed));
        (exit, output) = await MmiCli.InvokeAsync("validate", packed);
        Assert.True(exit == 0, output);
    }

    [Fact]
    public async Task An_adapter_loads_the_package_and_the_neck_turns_until_end()
    {

        await using var host = AdapterHost.Start(new AdapterOptions
        {
            Address = new MIPAddress("127.0.0.1", 0),
            MmuRoots = [kit.PackageRoot],
            RescanInterval = TimeSpan.Zero,
        });
        await using var client = new MMIAdapterClient(host.Address);
        var loadable = await client.GetLoadableMMUs();
        var description = Assert.Single(loadable, d => string.Equals(d.ID, AuthoringKit.MmuId, StringComparison.Ordinal));
        Assert.Equal(AuthoringKit.MotionType, description.MotionType);

        const string Session = "walk-through:avatar";
        Assert.True((await client.CreateSession(Session)).Successful);
        var loaded = await client.LoadMMUs([AuthoringKit.MmuId], Session);
        Assert.True(loaded.ContainsKey(AuthoringKit.MmuId), string.Join(", ", loaded.Keys));
        var avatar = DefaultAvatar.Create("avatar");
        var init = await client.Initialize(avatar, [], AuthoringKit.MmuId, Session);
        Assert.True(init.Successful, string.Join("; ", init.LogData ?? []));

        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var zero = skeleton.GetCurrentPostureValues("avatar");
        var state = new MSimulationState(zero, zero) { Events = [], Constraints = [], SceneManipulations = [] };
        var instruction = new MInstruction("turn-1", "turn", AuthoringKit.MotionType) { Properties = new(StringComparer.Ordinal) { ["Angle"] = "40" } };
        Assert.True((await client.CheckPrerequisites(instruction, AuthoringKit.MmuId, Session)).Successful);
        var assigned = await client.AssignInstruction(instruction, state, AuthoringKit.MmuId, Session);
        Assert.True(assigned.Successful, string.Join("; ", assigned.LogData ?? []));

        var events = new List<string>();
        MAvatarPostureValues last = zero;
        for (var frame = 0; frame < 300 && !events.Contains(mmiConstants.MSimulationEvent_End); frame++)
        {
            var result = await client.DoStep(1.0 / 30, state, AuthoringKit.MmuId, Session);
            events.AddRange(result.Events.Select(e => e.Type));
            last = result.Posture;
        }

        Assert.Equal(["start", "end"], events);
        skeleton.SetChannelData(last);
        var neck = skeleton.GetLocalJointRotation("avatar", MJointType.C4C5Joint);
        Assert.True(MQuaternionExtensions.Angle(neck, MQuaternionExtensions.AngleAxis(40, new MVector3(0, 1, 0))) < 1e-3);
        Assert.True((await client.CloseSession(Session)).Successful);
    }

    [Fact]
    public async Task Mmi_run_drives_the_package_in_an_environment()
    {
        // dotnet $L env init Environment: the bundled adapter and MMUs, then the new package in its MMUs folder.
        var environment = Path.Combine(kit.Work, "Environment");
        kit.Step(DotNet.Succeed(kit.Work, TimeSpan.FromMinutes(2), LauncherAssembly(), "env", "init", environment));
        CopyFolder(kit.PackageFolder, Path.Combine(environment, "MMUs", AuthoringKit.MmuName));

        var scenario = Path.Combine(kit.Work, "my-reach.json");
        File.WriteAllText(scenario, Scenario);
        var output = Path.Combine(kit.Work, "out");
        var (exit, text) = await MmiCli.InvokeAsync("run", scenario, "--env", environment, "--out", output);
        Assert.True(exit == 0, text);
        Assert.Contains("Scenario my-reach: succeeded", text);

        var events = File.ReadAllLines(Path.Combine(output, "my-reach.events.jsonl"))
            .Select(l => JsonDocument.Parse(l).RootElement)
            .Select(e => $"{e.GetProperty("instruction").GetString()}:{e.GetProperty("event").GetString()}")
            .ToArray();
        Assert.Equal(["turn-1:start", "turn-1:end"], events);
    }

    /// <summary>The scenario of docs/writing-an-mmu.md: routed by MMU ID, since the environment's BlendReach is a Pose/Reach too.</summary>
    public const string Scenario = """
        {
          "name": "my-reach",
          "frameRate": 30,
          "maxDuration": 5,
          "instructions": [
            { "id": "turn-1", "mmu": "example.com:MyReach/1.0", "properties": { "Angle": "40" } }
          ]
        }
        """;

    // The launcher built with these tests, next to which the build laid out the bundled environment env init copies.
    private static string LauncherAssembly()
    {
        var output = new DirectoryInfo(AppContext.BaseDirectory.TrimEnd(Path.DirectorySeparatorChar));
        var configuration = output.Parent!.Name;
        var launcher = Path.Combine(RepositoryPaths.Root, "src", "Launcher", "bin", configuration, output.Name, "mmi-launcher.dll");
        Assert.True(File.Exists(launcher), $"no launcher at {launcher}");
        return launcher;
    }

    private static void CopyFolder(string source, string target)
    {
        foreach (var file in Directory.EnumerateFiles(source, "*", SearchOption.AllDirectories))
        {
            var destination = Path.Combine(target, Path.GetRelativePath(source, file));
            Directory.CreateDirectory(Path.GetDirectoryName(destination)!);
            File.Copy(file, destination, overwrite: true);
        }
    }
}
