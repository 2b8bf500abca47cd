using MMIStandard;
using MMUs.NodAndShake;

namespace NodAndShake.Tests;

public class CheckpointTests
{
    private static List<(long[] Values, string[] Events)> Steps(NodAndShakeMMU mmu, MAvatarPostureValues input, double[] dts)
    {
        var steps = new List<(long[], string[])>();
        foreach (var dt in dts)
        {
            var result = mmu.DoStep(dt, Kit.State(input));
            steps.Add((result.Posture.PostureData.Select(BitConverter.DoubleToInt64Bits).ToArray(),
                result.Events.Select(e => $"{e.Name}|{e.Type}|{e.Reference}").ToArray()));
        }

        return steps;
    }

    private static void AssertSame(List<(long[] Values, string[] Events)> expected, List<(long[] Values, string[] Events)> actual)
    {
        Assert.Equal(expected.Count, actual.Count);
        for (var i = 0; i < expected.Count; i++)
        {
            Assert.Equal(expected[i].Values, actual[i].Values);
            Assert.Equal(expected[i].Events, actual[i].Events);
        }
    }

    [Theory]
    [InlineData(0)]
    [InlineData(3)]
    [InlineData(37)]
    [InlineData(80)]
    public void Restoring_a_checkpoint_reproduces_the_following_steps_exactly(int stepsBefore)
    {
        var random = new Random(stepsBefore + 1);
        var dts = Enumerable.Range(0, 400).Select(_ => 0.005 + (random.NextDouble() * 0.03)).ToArray();

        var kit = new Kit();
        var input = kit.WithNeck(MQuaternionExtensions.AngleAxis(33, new MVector3(0.2, 1, -0.4)));
        kit.Assign(input, ("Response", "0"), ("AngularVelocity", "140"), ("Shakes", "3"));
        Steps(kit.Mmu, input, dts[..stepsBefore]);

        var checkpoint = kit.Mmu.CreateCheckpoint();
        var expected = Steps(kit.Mmu, input, dts[stepsBefore..]);
        Assert.Contains(expected, s => s.Events.Any(e => e.Contains("|end|", StringComparison.Ordinal)));

        // Into a fresh instance of the MMU for the same avatar...
        var other = new Kit();
        Assert.True(other.Mmu.RestoreCheckpoint(checkpoint).Successful);
        AssertSame(expected, Steps(other.Mmu, input, dts[stepsBefore..]));

        // ...and back into the instance that made it, after it has finished.
        Assert.True(kit.Mmu.RestoreCheckpoint(checkpoint).Successful);
        AssertSame(expected, Steps(kit.Mmu, input, dts[stepsBefore..]));
    }

    [Fact]
    public void The_checkpoint_differs_as_the_motion_advances()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        var first = kit.Mmu.CreateCheckpoint();
        kit.Mmu.DoStep(0.1, Kit.State(kit.ZeroPosture));
        Assert.NotEqual(first, kit.Mmu.CreateCheckpoint());
    }

    [Fact]
    public void InverseLogic_is_kept_across_checkpoints()
    {
        var kit = new Kit();
        kit.Mmu.ExecuteFunction("Setup", new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "true" });
        var checkpoint = kit.Mmu.CreateCheckpoint();

        var other = new Kit();
        Assert.False(other.Mmu.InverseLogic);
        Assert.True(other.Mmu.RestoreCheckpoint(checkpoint).Successful);
        Assert.True(other.Mmu.InverseLogic);

        // It is the setting that is restored, in both directions.
        other.Mmu.ExecuteFunction("Setup", new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "false" });
        var back = new Kit(new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "true" });
        Assert.True(back.Mmu.RestoreCheckpoint(other.Mmu.CreateCheckpoint()).Successful);
        Assert.False(back.Mmu.InverseLogic);
    }

    [Fact]
    public void An_aborted_instruction_in_a_checkpoint_raises_abort_after_restore()
    {
        var kit = new Kit();
        var instruction = kit.Assign(kit.ZeroPosture, ("Response", "1"));
        kit.Mmu.DoStep(0.1, Kit.State(kit.ZeroPosture));
        kit.Mmu.Abort(instruction.ID);
        var checkpoint = kit.Mmu.CreateCheckpoint();

        var other = new Kit();
        Assert.True(other.Mmu.RestoreCheckpoint(checkpoint).Successful);
        var events = other.Mmu.DoStep(0.1, Kit.State(kit.ZeroPosture)).Events;
        Assert.Equal(mmiConstants.MSimulationEvent_Abort, Assert.Single(events).Type);
        Assert.Equal(instruction.ID, events[0].Reference);
    }

    [Theory]
    [InlineData(new byte[0])]
    [InlineData(new byte[] { 1, 2, 3 })]
    public void Garbage_is_refused_and_changes_nothing(byte[] data)
    {
        var kit = new Kit(new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "true" });
        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        var before = kit.Mmu.CreateCheckpoint();
        Assert.False(kit.Mmu.RestoreCheckpoint(data).Successful);
        Assert.Equal(before, kit.Mmu.CreateCheckpoint());
    }

    [Fact]
    public void Truncated_and_extended_checkpoints_are_refused()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "0"));
        var checkpoint = kit.Mmu.CreateCheckpoint();
        Assert.False(new Kit().Mmu.RestoreCheckpoint(checkpoint[..^3]).Successful);
        Assert.False(new Kit().Mmu.RestoreCheckpoint([.. checkpoint, 0]).Successful);
    }

    [Fact]
    public void A_running_instruction_cannot_be_restored_into_an_uninitialised_MMU()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "0"));
        var response = new NodAndShakeMMU().RestoreCheckpoint(kit.Mmu.CreateCheckpoint());
        Assert.False(response.Successful);
        Assert.Contains("Initialize", string.Join(" ", response.LogData));
    }
}
