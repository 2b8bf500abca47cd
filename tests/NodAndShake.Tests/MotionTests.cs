using MMIStandard;
using MMUs.NodAndShake;

namespace NodAndShake.Tests;

public class MotionTests
{
    private const double Fine = 1.0 / 1000;

    private static readonly double[] NodKeys = [0, 10, -30, 0];

    private static double[] ShakeKeys(int shakes) => [0, .. Enumerable.Range(0, shakes).SelectMany(_ => new double[] { -45, 45, 0 })];

    /// <summary>The angle the key points give at time t when every piece runs at <paramref name="speed"/> deg/s.</summary>
    private static double Analytic(double[] keys, double speed, double t)
    {
        for (var i = 1; i < keys.Length; i++)
        {
            var length = Math.Abs(keys[i] - keys[i - 1]) / speed;
            if (t <= length)
            {
                return keys[i - 1] + ((keys[i] - keys[i - 1]) * t / length);
            }

            t -= length;
        }

        return keys[^1];
    }

    private static double AnalyticDuration(double[] keys, double speed) =>
        keys.Zip(keys.Skip(1), (a, b) => Math.Abs(b - a)).Sum() / speed;

    [Fact]
    public void Nod_peaks_at_up_10_and_down_30_about_the_lateral_axis()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        var angles = kit.Run(kit.ZeroPosture, Fine).Select(f => kit.HeadAngles(f.Result.Posture)).ToList();

        var nod = angles.Select(a => a.Nod).ToList();
        var turns = Kit.TurningPoints(nod);
        Assert.Equal(2, turns.Count);
        Assert.InRange(turns[0], 10 - 0.5, 10 + 0.5);
        Assert.InRange(turns[1], -30 - 0.5, -30 + 0.5);
        Assert.InRange(nod.Max(), 9.5, 10.5);
        Assert.InRange(nod.Min(), -30.5, -29.5);
        Assert.All(angles, a => Assert.InRange(a.Shake, -0.5, 0.5));
    }

    [Fact]
    public void Shake_turns_left_45_then_right_45_twice_about_the_vertical_axis()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "0"));
        var angles = kit.Run(kit.ZeroPosture, Fine).Select(f => kit.HeadAngles(f.Result.Posture)).ToList();

        var turns = Kit.TurningPoints(angles.Select(a => a.Shake).ToList());
        Assert.Equal(4, turns.Count);
        for (var i = 0; i < 4; i++)
        {
            var expected = i % 2 == 0 ? -45 : 45;
            Assert.InRange(turns[i], expected - 0.5, expected + 0.5);
        }

        Assert.All(angles, a => Assert.InRange(a.Nod, -0.5, 0.5));
        Assert.InRange(Math.Abs(angles[^1].Shake), 0, 1e-9);
    }

    [Fact]
    public void The_number_of_shakes_is_a_parameter()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "0"), ("Shakes", "3"));
        var frames = kit.Run(kit.ZeroPosture, Fine);
        var turns = Kit.TurningPoints(frames.Select(f => kit.HeadAngles(f.Result.Posture).Shake).ToList());
        Assert.Equal(6, turns.Count);
        Assert.Equal(Kit.EndFrame(3 * 180 / NodAndShakeMMU.DefaultAngularVelocity, Fine), frames.Count);
    }

    [Theory]
    [InlineData("1", 120, 1.0 / 30, 1)]
    [InlineData("1", 100, 0.03, 1)]
    [InlineData("1", 80, 0.01, 1)]
    [InlineData("0", 90, 0.01, 2)]
    [InlineData("0", 200, 1.0 / 60, 3)]
    [InlineData("0", 45, 0.1, 1)]
    public void The_end_frame_is_the_analytic_duration_over_dt(string response, double speed, double dt, int shakes)
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", response), ("AngularVelocity", speed.ToString("R", System.Globalization.CultureInfo.InvariantCulture)), ("Shakes", shakes.ToString(System.Globalization.CultureInfo.InvariantCulture)));
        var frames = kit.Run(kit.ZeroPosture, dt, maxFrames: 10_000);

        var duration = AnalyticDuration(string.Equals(response, "1", StringComparison.Ordinal) ? NodKeys : ShakeKeys(shakes), speed);
        Assert.Equal(Kit.EndFrame(duration, dt), frames.Count);
        Assert.Contains(mmiConstants.MSimulationEvent_End, frames[^1].EventTypes, StringComparer.Ordinal);
    }

    [Fact]
    public void Default_speed_gives_a_two_thirds_second_nod_and_a_three_second_double_shake()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        Assert.Equal(20, kit.Run(kit.ZeroPosture, 1.0 / 30).Count);
        kit.Assign(kit.ZeroPosture, ("Response", "0"));
        Assert.Equal(90, kit.Run(kit.ZeroPosture, 1.0 / 30).Count);
    }

    [Fact]
    public void Uneven_time_steps_follow_the_actual_interval()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "0"), ("AngularVelocity", "150"));
        var random = new Random(5);
        var steps = Enumerable.Range(0, 10_000).Select(_ => 0.001 + (random.NextDouble() * 0.06)).ToArray();
        var frames = kit.Run(kit.ZeroPosture, f => steps[f - 1]);

        var duration = AnalyticDuration(ShakeKeys(2), 150);
        var elapsed = 0.0;
        var expectedEnd = 0;
        while (elapsed < duration - 1e-9)
        {
            elapsed += steps[expectedEnd++];
        }

        Assert.Equal(expectedEnd, frames.Count);
        foreach (var frame in frames)
        {
            var expected = Analytic(ShakeKeys(2), 150, Math.Min(frame.Time, duration));
            Assert.InRange(kit.HeadAngles(frame.Result.Posture).Shake, expected - 1e-6, expected + 1e-6);
        }
    }

    [Fact]
    public void A_step_longer_than_the_whole_motion_ends_it_in_the_final_pose()
    {
        var kit = new Kit();
        var instruction = kit.Assign(kit.ZeroPosture, ("Response", "1"));
        var result = kit.Mmu.DoStep(5, Kit.State(kit.ZeroPosture));

        Assert.Equal([mmiConstants.MSimulationEvent_Start, mmiConstants.MSimulationEvent_Ready, mmiConstants.MSimulationEvent_End], result.Events.Select(e => e.Type), StringComparer.Ordinal);
        Assert.All(result.Events, e => Assert.Equal(instruction.ID, e.Reference));
        Assert.InRange(Kit.DegreesBetween(kit.NeckRotation(result.Posture), MQuaternion.Identity), 0, 1e-9);
    }

    [Fact]
    public void A_step_longer_than_the_rest_of_the_motion_ends_it_cleanly()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "0"));
        for (var i = 0; i < 50; i++)
        {
            Assert.DoesNotContain(mmiConstants.MSimulationEvent_End, kit.Mmu.DoStep(0.02, Kit.State(kit.ZeroPosture)).Events.Select(e => e.Type), StringComparer.Ordinal);
        }

        var last = kit.Mmu.DoStep(100, Kit.State(kit.ZeroPosture));
        Assert.Equal([mmiConstants.MSimulationEvent_End], last.Events.Select(e => e.Type), StringComparer.Ordinal);
        var (nod, shake) = kit.HeadAngles(last.Posture);
        Assert.InRange(Math.Abs(nod) + Math.Abs(shake), 0, 1e-9);
    }

    [Fact]
    public void Inverse_logic_swaps_nod_and_shake()
    {
        static List<double> Turns(Kit kit, string response, Func<(double Nod, double Shake), double> axis)
        {
            kit.Assign(kit.ZeroPosture, ("Response", response));
            return Kit.TurningPoints(kit.Run(kit.ZeroPosture, 0.005).Select(f => axis(kit.HeadAngles(f.Result.Posture))).ToList());
        }

        var normal = new Kit();
        var inverse = new Kit(new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "true" });
        Assert.True(inverse.Mmu.InverseLogic);

        Assert.Equal(2, Turns(normal, "1", a => a.Nod).Count);
        Assert.Empty(Turns(normal, "1", a => a.Shake));
        Assert.Equal(4, Turns(inverse, "1", a => a.Shake).Count);
        Assert.Empty(Turns(inverse, "1", a => a.Nod));

        Assert.Equal(4, Turns(normal, "0", a => a.Shake).Count);
        Assert.Equal(2, Turns(inverse, "0", a => a.Nod).Count);
        Assert.Empty(Turns(inverse, "0", a => a.Shake));
    }

    [Theory]
    [InlineData(25, 0.3, 0.5, 0.8)]
    [InlineData(60, 1, 0, 0)]
    [InlineData(12, 0, 1, 0)]
    public void A_bent_neck_first_turns_to_the_start_pose_and_takes_longer_by_the_transition(double degrees, double ax, double ay, double az)
    {
        const double dt = 0.01;
        var bent = MQuaternionExtensions.AngleAxis(degrees, new MVector3(ax, ay, az));

        var straightKit = new Kit();
        straightKit.Assign(straightKit.ZeroPosture, ("Response", "1"));
        var straightFrames = straightKit.Run(straightKit.ZeroPosture, dt);

        var kit = new Kit();
        var input = kit.WithNeck(bent);
        kit.Assign(input, ("Response", "1"));
        var frames = kit.Run(input, dt);

        var speed = NodAndShakeMMU.DefaultAngularVelocity;
        var transition = degrees / speed;
        Assert.Equal(Kit.EndFrame(80 / speed, dt), straightFrames.Count);
        Assert.Equal(Kit.EndFrame(transition + (80 / speed), dt), frames.Count);
        Assert.True(frames.Count > straightFrames.Count);

        // ready marks the end of the transition; until then the neck moves straight towards identity at full speed.
        var ready = frames.Single(f => f.EventTypes.Contains(mmiConstants.MSimulationEvent_Ready, StringComparer.Ordinal));
        Assert.Equal(Kit.EndFrame(transition, dt), ready.Number);
        var first = kit.NeckRotation(frames[0].Result.Posture);
        Assert.InRange(Kit.DegreesBetween(first, bent), (speed * dt) - 1e-6, (speed * dt) + 1e-6);
        Assert.InRange(Kit.DegreesBetween(first, MQuaternion.Identity), degrees - (speed * dt) - 1e-6, degrees - (speed * dt) + 1e-6);

        // After the transition the nod is the same as from a straight neck, shifted by the transition time.
        var afterReady = frames.Where(f => f.Time > transition + 1e-9).ToList();
        Assert.NotEmpty(afterReady);
        foreach (var frame in afterReady)
        {
            var expected = Analytic(NodKeys, speed, Math.Min(frame.Time - transition, 80 / speed));
            Assert.InRange(kit.HeadAngles(frame.Result.Posture).Nod, expected - 1e-6, expected + 1e-6);
        }
    }

    [Fact]
    public void Every_value_but_the_neck_rotation_is_bit_identical_to_the_input()
    {
        var kit = new Kit();
        var random = new Random(11);
        var values = kit.ZeroPosture.PostureData.Select(_ => (random.NextDouble() * 2) - 1).ToList();

        // Values a skeleton round trip would not keep: not normalised quaternions, float-unfriendly translations, -0.0.
        values[0] = 0.1;
        values[8] = -0.0;
        values[60] = 1e-300;
        var neck = MQuaternionExtensions.AngleAxis(5, new MVector3(0, 1, 0));
        values[38] = neck.W;
        values[39] = neck.X;
        values[40] = neck.Y;
        values[41] = neck.Z;
        var input = new MAvatarPostureValues(Kit.AvatarId, values);
        var before = values.Select(BitConverter.DoubleToInt64Bits).ToArray();

        kit.Assign(input, ("Response", "0"));
        var frames = kit.Run(input, 1.0 / 30);
        Assert.True(frames.Count > 10);
        var neckChanged = false;
        foreach (var frame in frames)
        {
            var output = frame.Result.Posture.PostureData;
            Assert.Equal(values.Count, output.Count);
            for (var i = 0; i < output.Count; i++)
            {
                if (Kit.NeckRotationIndices.Contains(i))
                {
                    neckChanged |= BitConverter.DoubleToInt64Bits(output[i]) != before[i];
                    continue;
                }

                Assert.True(BitConverter.DoubleToInt64Bits(output[i]) == before[i], $"value {i} changed in frame {frame.Number}: {values[i]:R} -> {output[i]:R}");
            }

            Assert.NotSame(values, output);
        }

        Assert.True(neckChanged);
        Assert.Equal(before, input.PostureData.Select(BitConverter.DoubleToInt64Bits));
    }

    [Fact]
    public void The_gesture_turns_about_the_torso_when_the_body_is_turned()
    {
        // A turned pelvis: the nod must still be about the body's own lateral axis, so the head keeps facing the turn.
        var kit = new Kit();
        var values = new List<double>(kit.ZeroPosture.PostureData);
        var turn = MQuaternionExtensions.AngleAxis(70, new MVector3(0, 1, 0));
        (values[3], values[4], values[5], values[6]) = (turn.W, turn.X, turn.Y, turn.Z);
        var input = new MAvatarPostureValues(Kit.AvatarId, values);

        kit.Assign(input, ("Response", "1"));
        var frames = kit.Run(input, Fine);
        kit.Skeleton.SetChannelData(input);
        var straight = kit.Skeleton.GetGlobalJointRotation(Kit.AvatarId, MJointType.HeadJoint);
        var bodyForward = turn.Multiply(new MVector3(0, 0, 1));
        var bodyLeft = turn.Multiply(new MVector3(-1, 0, 0));
        var pitches = new List<double>();
        foreach (var frame in frames)
        {
            kit.Skeleton.SetChannelData(frame.Result.Posture);
            var delta = kit.Skeleton.GetGlobalJointRotation(Kit.AvatarId, MJointType.HeadJoint).Multiply(MQuaternionExtensions.Inverse(straight));
            var facing = delta.Multiply(bodyForward);
            Assert.InRange(facing.Dot(bodyLeft), -1e-6, 1e-6);
            pitches.Add(Math.Asin(facing.Y) * 180 / Math.PI);
        }

        Assert.InRange(pitches.Max(), 9.5, 10.5);
        Assert.InRange(pitches.Min(), -30.5, -29.5);
    }
}
