using MMICSharp.Common;
using MMIStandard;
using MMUs.NodAndShake;

namespace NodAndShake.Tests;

/// <summary>
/// Drives the MMU on the default avatar and measures the head through forward kinematics of the output posture,
/// independently of how the MMU computes it.
/// </summary>
internal sealed class Kit
{
    public const string AvatarId = "nod-avatar";

    // From the default joint list (docs/wire.md §7.2): C4C5Joint holds PostureData 35-41, its rotation W,X,Y,Z at 38-41.
    public static readonly int[] NeckRotationIndices = [38, 39, 40, 41];

    public Kit(Dictionary<string, string>? initProperties = null)
    {
        Avatar = DefaultAvatar.Create(AvatarId);
        Mmu = new NodAndShakeMMU();
        var init = Mmu.Initialize(Avatar, initProperties ?? []);
        Assert.True(init.Successful, string.Join("; ", init.LogData ?? []));
        Skeleton = new IntermediateSkeleton();
        Skeleton.InitializeAnthropometry(Avatar);
        ZeroPosture = Skeleton.GetCurrentPostureValues(AvatarId);
        Skeleton.SetChannelData(ZeroPosture);
        StraightHead = Skeleton.GetGlobalJointRotation(AvatarId, MJointType.HeadJoint);
    }

    public MAvatarDescription Avatar { get; }

    public NodAndShakeMMU Mmu { get; }

    public IntermediateSkeleton Skeleton { get; }

    public MAvatarPostureValues ZeroPosture { get; }

    /// <summary>The head's global rotation with every joint in the zero posture.</summary>
    public MQuaternion StraightHead { get; }

    public static MInstruction Instruction(params (string Key, string Value)[] properties)
    {
        var instruction = new MInstruction(MInstructionFactory.GenerateID(), "NodAndShake", "Pose/NodAndShake")
        {
            Properties = properties.ToDictionary(p => p.Key, p => p.Value, StringComparer.Ordinal),
        };
        return instruction;
    }

    public static MSimulationState State(MAvatarPostureValues posture) =>
        new(posture, posture) { Events = [], Constraints = [], SceneManipulations = [] };

    public MInstruction Assign(MAvatarPostureValues posture, params (string Key, string Value)[] properties)
    {
        var instruction = Instruction(properties);
        var assigned = Mmu.AssignInstruction(instruction, State(posture));
        Assert.True(assigned.Successful, string.Join("; ", assigned.LogData ?? []));
        return instruction;
    }

    /// <summary>The zero posture with the neck's local rotation replaced.</summary>
    public MAvatarPostureValues WithNeck(MQuaternion rotation)
    {
        var values = new List<double>(ZeroPosture.PostureData);
        values[38] = rotation.W;
        values[39] = rotation.X;
        values[40] = rotation.Y;
        values[41] = rotation.Z;
        return new MAvatarPostureValues(AvatarId, values);
    }

    /// <summary>Steps with the same input posture every frame until <c>end</c> (or the frame limit); frame 1 is the first step.</summary>
    public List<Frame> Run(MAvatarPostureValues input, Func<int, double> dt, int maxFrames = 100_000)
    {
        var frames = new List<Frame>();
        var time = 0.0;
        for (var frame = 1; frame <= maxFrames; frame++)
        {
            var step = dt(frame);
            time += step;
            var result = Mmu.DoStep(step, State(input));
            frames.Add(new Frame(frame, time, result));
            if (result.Events.Any(e => string.Equals(e.Type, mmiConstants.MSimulationEvent_End, StringComparison.Ordinal)))
            {
                break;
            }
        }

        return frames;
    }

    public List<Frame> Run(MAvatarPostureValues input, double dt, int maxFrames = 100_000) => Run(input, _ => dt, maxFrames);

    /// <summary>
    /// Nod (positive = head up) and shake (positive = head turned to the avatar's right, +X) in degrees, read from the
    /// direction the head faces: the head's rotation relative to the straight pose applied to forward (+Z).
    /// </summary>
    public (double Nod, double Shake) HeadAngles(MAvatarPostureValues posture)
    {
        Skeleton.SetChannelData(posture);
        var head = Skeleton.GetGlobalJointRotation(AvatarId, MJointType.HeadJoint);
        var delta = head.Multiply(MQuaternionExtensions.Inverse(StraightHead));
        var forward = delta.Multiply(new MVector3(0, 0, 1));
        var nod = Math.Asin(Math.Clamp(forward.Y, -1, 1)) * 180 / Math.PI;
        var shake = Math.Atan2(forward.X, forward.Z) * 180 / Math.PI;
        return (nod, shake);
    }

    /// <summary>The neck's local rotation as the skeleton reads it from <paramref name="posture"/>.</summary>
    public MQuaternion NeckRotation(MAvatarPostureValues posture)
    {
        Skeleton.SetChannelData(posture);
        return Skeleton.GetLocalJointRotation(AvatarId, MJointType.C4C5Joint);
    }

    /// <summary>The values of a sampled curve where it turns (local extrema), in order.</summary>
    public static List<double> TurningPoints(IReadOnlyList<double> samples, double minimumSwing = 1)
    {
        // With hysteresis: an extremum counts once the curve has come back from it by minimumSwing, so numerical
        // noise on an axis that does not move gives no turning points at all.
        var turns = new List<double>();
        if (samples.Count == 0)
        {
            return turns;
        }

        var low = samples[0];
        var high = samples[0];
        var direction = 0;
        foreach (var s in samples)
        {
            if (direction >= 0)
            {
                high = Math.Max(high, s);
                if (high - s >= minimumSwing && (direction > 0 || high - samples[0] >= minimumSwing))
                {
                    turns.Add(high);
                    direction = -1;
                    low = s;
                    continue;
                }
            }

            if (direction <= 0)
            {
                low = Math.Min(low, s);
                if (s - low >= minimumSwing && (direction < 0 || samples[0] - low >= minimumSwing))
                {
                    turns.Add(low);
                    direction = 1;
                    high = s;
                }
            }
        }

        return turns;
    }

    public static double DegreesBetween(MQuaternion a, MQuaternion b) => MQuaternionExtensions.Angle(a, b);

    public static int EndFrame(double durationSeconds, double dt) => (int)Math.Ceiling((durationSeconds / dt) - 1e-6);

    internal sealed record Frame(int Number, double Time, MSimulationResult Result)
    {
        public IEnumerable<string> EventTypes => Result.Events.Select(e => e.Type);
    }
}
