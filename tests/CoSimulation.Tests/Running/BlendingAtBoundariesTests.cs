using MMICoSimulation.Recording;
using MMICoSimulation.Running;

namespace CoSimulation.Tests.Running;

/// <summary>No joint jumps at an instruction boundary (start, end) when real MMUs are layered and sequenced.</summary>
public sealed class BlendingAtBoundariesTests(BlendingFixture environment) : IClassFixture<BlendingFixture>
{
    private static (int Frame, string Joint, double Degrees) WorstTurnAtBoundaries(MotionRecording recording)
    {
        var layout = new PostureLayout(recording.Avatar);
        var boundaries = recording.Events.Where(e => e.Type is "start" or "end" or "abort").Select(e => e.Frame).ToHashSet();
        Assert.NotEmpty(boundaries);
        var worst = (Frame: 0, Joint: string.Empty, Degrees: 0.0);
        foreach (var boundary in boundaries)
        {
            // The frames around the boundary: the step into it and a few after it.
            for (var f = Math.Max(1, boundary - 2); f <= Math.Min(recording.Frames.Count - 1, boundary + 8); f++)
            {
                var (joint, degrees) = layout.MaxJointTurn(recording.Frames[f - 1].PostureData, recording.Frames[f].PostureData);
                if (degrees > worst.Degrees)
                {
                    worst = (f, joint, degrees);
                }
            }
        }

        return worst;
    }

    [Theory]
    [InlineData("reach-then-nod")]
    [InlineData("nod-while-reaching")]
    [InlineData("demo")]
    public async Task No_joint_turns_more_than_10_degrees_per_frame_at_30_hz_at_a_boundary(string sample)
    {
        var result = await ScenarioRunner.RunAsync(Samples.Load(sample), environment.Register);
        Assert.True(result.Succeeded, result.Error);
        var worst = WorstTurnAtBoundaries(result.Recordings[0]);
        Assert.True(worst.Degrees <= 10, $"{worst.Joint} turned {worst.Degrees:0.0}° in frame {worst.Frame}");
        Assert.True(worst.Degrees > 0.5, "the check saw motion at all");
    }

    [Fact]
    public async Task A_nod_started_over_a_reach_keeps_the_reach_when_the_nod_ends()
    {
        var result = await ScenarioRunner.RunAsync(Samples.Load("nod-while-reaching"), environment.Register);
        Assert.True(result.Succeeded, result.Error);
        var recording = result.Recordings[0];
        var layout = new PostureLayout(recording.Avatar);
        var nodEnd = recording.Events.Single(e => string.Equals(e.InstructionId, "nod-1", StringComparison.Ordinal) && string.Equals(e.Type, "end", StringComparison.Ordinal)).Frame;
        var reachEnd = recording.Events.Single(e => string.Equals(e.InstructionId, "reach-1", StringComparison.Ordinal) && string.Equals(e.Type, "end", StringComparison.Ordinal)).Frame;
        Assert.True(nodEnd < reachEnd);
        var shoulder = layout.Joints.Single(j => j.Type == MMIStandard.MJointType.RightShoulder);
        // The arm is still moving or holding by the reach after the nod ended: not back at the zero posture.
        var at = recording.Frames[nodEnd + 1].PostureData.Skip(shoulder.Start).Take(shoulder.Count);
        Assert.NotEqual(recording.Frames[0].PostureData.Skip(shoulder.Start).Take(shoulder.Count), at);
    }
}
