using Microsoft.Extensions.Logging.Abstractions;
using MMICli.Commands;
using MMICSharp.Clients;
using MMICSharp.Common;
using MMIHosting.Adapter;
using MMIStandard;

namespace MMI.Cli.Tests.Simulate;

/// <summary><c>mmi simulate</c>: one MMU in-process, and the same motion as through the adapter.</summary>
public sealed class SimulateTests
{
    private static readonly Dictionary<string, string> Nod = new(StringComparer.Ordinal) { ["Response"] = "1" };

    [Theory]
    [InlineData("1")]
    [InlineData("0")]
    public async Task Postures_are_bit_identical_to_a_run_through_the_adapter(string response)
    {
        using var temp = new TempFolder();
        var root = temp.Combine("root");
        temp.CopyNodAndShake(Path.Combine("root", "NodAndShake"));
        const double dt = 1.0 / 30;
        var properties = new Dictionary<string, string>(StringComparer.Ordinal) { ["Response"] = response };

        var local = await InProcessSimulator.RunAsync(new SimulateOptions(root, properties, 20, dt), NullLogger.Instance);
        Assert.True(local.Ended, local.Error);

        await using var host = AdapterHost.Start(new AdapterOptions { Address = new("127.0.0.1", 0), MmuRoots = [root], RescanInterval = TimeSpan.Zero, Register = false });
        var remote = await ThroughAdapterAsync(host.Address, local.Mmu.ID, properties, dt, local.Recording.Frames.Count - 1);

        Assert.Equal(remote.Count, local.Recording.Frames.Count);
        for (var frame = 0; frame < remote.Count; frame++)
        {
            var expected = remote[frame].PostureData;
            var actual = local.Recording.Frames[frame].PostureData;
            Assert.Equal(expected.Count, actual.Count);
            for (var i = 0; i < expected.Count; i++)
            {
                if (BitConverter.DoubleToInt64Bits(expected[i]) != BitConverter.DoubleToInt64Bits(actual[i]))
                {
                    Assert.Fail($"frame {frame}, value {i}: adapter {expected[i]:R}, in-process {actual[i]:R}");
                }
            }
        }

        // The motion really moved the neck, so the comparison is not between two zero postures.
        Assert.NotEqual(local.Recording.Frames[0].PostureData, local.Recording.Frames[local.Recording.Frames.Count / 2].PostureData);
    }

    /// <summary>The co-simulator's side of the same run, over Thrift: initial posture from the avatar's skeleton, then each result fed back.</summary>
    private static async Task<List<MAvatarPostureValues>> ThroughAdapterAsync(MIPAddress address, string mmuId, Dictionary<string, string> properties, double dt, int steps)
    {
        await using var adapter = new MMIAdapterClient(address);
        var avatar = DefaultAvatar.Create(InProcessSimulator.AvatarId);
        var session = "scene:" + avatar.AvatarID;
        Assert.True((await adapter.CreateSession(session)).Successful);
        Assert.Contains(mmuId, (await adapter.LoadMMUs([mmuId], session)).Keys, StringComparer.Ordinal);
        Assert.True((await adapter.Initialize(avatar, [], mmuId, session)).Successful);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var posture = skeleton.GetCurrentPostureValues(avatar.AvatarID);
        var frames = new List<MAvatarPostureValues> { posture };
        var instruction = new MInstruction(InProcessSimulator.InstructionId, "NodAndShake", "Pose/NodAndShake") { Properties = new(properties, StringComparer.Ordinal) };
        Assert.True((await adapter.AssignInstruction(instruction, new MSimulationState(posture, posture), mmuId, session)).Successful);
        for (var step = 0; step < steps; step++)
        {
            var result = await adapter.DoStep(dt, new MSimulationState(posture, posture), mmuId, session);
            posture = result.Posture;
            frames.Add(posture);
        }

        await adapter.CloseSession(session);
        return frames;
    }

    [Fact]
    public void Simulate_command_writes_the_outputs_and_ends_with_the_events()
    {
        using var temp = new TempFolder();
        var package = temp.CopyNodAndShake();
        var output = temp.Combine("out");
        var (exit, text) = Snapshots.SnapshotTests.Invoke(["simulate", package, "--set", "Response=1", "--out", output]);
        Assert.True(exit == 0, text);
        Assert.Contains("ended after", text);
        foreach (var extension in new[] { ".bvh", ".csv", ".events.jsonl", ".html" })
        {
            Assert.True(File.Exists(Path.Combine(output, "NodAndShake" + extension)), extension);
        }

        var events = File.ReadAllLines(Path.Combine(output, "NodAndShake.events.jsonl"));
        Assert.Contains("\"start\"", events[0]);
        Assert.Contains("\"end\"", events[^1]);
    }

    [Fact]
    public async Task A_zip_package_is_simulated_too_and_frame_zero_is_the_initial_posture()
    {
        using var temp = new TempFolder();
        var folder = temp.CopyNodAndShake();
        var zip = temp.Combine("NodAndShake.zip");
        System.IO.Compression.ZipFile.CreateFromDirectory(folder, zip);
        var outcome = await InProcessSimulator.RunAsync(new SimulateOptions(zip, Nod, 20, 1.0 / 30), NullLogger.Instance);
        Assert.True(outcome.Ended, outcome.Error);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(DefaultAvatar.Create(InProcessSimulator.AvatarId));
        Assert.Equal(skeleton.GetCurrentPostureValues(InProcessSimulator.AvatarId).PostureData, outcome.Recording.Frames[0].PostureData);
        Assert.Equal(outcome.Recording.Events.Max(e => e.Frame) + 1, outcome.Recording.Frames.Count);
    }

    [Fact]
    public void A_duration_too_short_stops_without_end_and_exits_2()
    {
        using var temp = new TempFolder();
        var package = temp.CopyNodAndShake();
        var (exit, text) = Snapshots.SnapshotTests.Invoke(["simulate", package, "--set", "Response=1", "--duration", "0.1", "--out", temp.Combine("out")]);
        Assert.Equal(2, exit);
        Assert.Contains("did not raise 'end'", text);
        Assert.Contains("after 3 steps", text);
    }

    [Fact]
    public async Task Init_properties_reach_initialize_inverse_logic_turns_the_nod_into_a_shake()
    {
        using var temp = new TempFolder();
        var package = temp.CopyNodAndShake();
        var inverted = await InProcessSimulator.RunAsync(new SimulateOptions(package, Nod, 20, 1.0 / 30, InitializeProperties: new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "true" }), NullLogger.Instance);
        var shake = await InProcessSimulator.RunAsync(new SimulateOptions(package, new Dictionary<string, string>(StringComparer.Ordinal) { ["Response"] = "0" }, 20, 1.0 / 30), NullLogger.Instance);
        Assert.True(inverted.Ended, inverted.Error);
        Assert.Equal(shake.Recording.Frames.Select(f => f.PostureData), inverted.Recording.Frames.Select(f => f.PostureData));
    }

    [Fact]
    public void A_set_without_equals_sign_is_refused()
    {
        var (exit, text) = Snapshots.SnapshotTests.Invoke(["simulate", "x", "--set", "Response"]);
        Assert.NotEqual(0, exit);
        Assert.Contains("--set expects key=value", text);
    }

    [Fact]
    public void A_folder_without_mmus_is_a_clear_error()
    {
        using var temp = new TempFolder();
        var (exit, text) = Snapshots.SnapshotTests.Invoke(["simulate", temp.Path]);
        Assert.Equal(1, exit);
        Assert.Contains("No MMU could be loaded", text);
    }

    [Fact]
    public void Later_sets_of_a_key_win()
    {
        Assert.Equal(new Dictionary<string, string>(StringComparer.Ordinal) { ["a"] = "2", ["b"] = "x=y" }, MMICli.CliCommandLine.ParseProperties(["a=1", "b=x=y", "a=2"]));
    }
}
