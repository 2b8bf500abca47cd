using System.Runtime.InteropServices;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;

namespace InverseKinematics.Tests.Support;

/// <summary>
/// Draws hand targets where a person can put a hand, with a wrist rotation a person can take there, from the avatar's
/// zero-posture measurements alone (never from the solver). Shared by the tests and bench/InverseKinematics.Bench.
/// </summary>
/// <remarks>
/// Position: uniform in the part of the ball of radius 0.9 × arm length (shoulder to wrist) around the shoulder that lies
/// between hip height and 10 cm above the top of the head, in front of the body or out to the side but not behind the
/// shoulder (at most a quarter arm length across the midline, never inside the chest) and at least 0.3 arm lengths from
/// the shoulder.
/// Rotation: the sampler places its own elbow — off the shoulder–target line towards "down, out and a little back",
/// turned by up to ±25° about that line — and builds the hand rotation of that forearm with neutral forearm and wrist (the zero
/// posture's hand carried along with the forearm), then turns the forearm by up to ±60° (pronation/supination), flexes
/// or extends the wrist by up to ±45° and deviates it by up to ±12°: well inside a person's ranges (85°, 80°/70°, 20°/35°).
/// </remarks>
internal sealed class HumanReach
{
    private readonly string _avatarId;

    public HumanReach(MAvatarDescription description)
    {
        Description = description;
        _avatarId = description.AvatarID;
        Skeleton = new IntermediateSkeleton();
        Skeleton.InitializeAnthropometry(description);
        Zero = Skeleton.GetCurrentPostureValues(_avatarId);
        HipHeight = Position(MJointType.RightHip).Y;
        HeadTop = Position(MJointType.HeadTip).Y;
    }

    public MAvatarDescription Description { get; }

    public IntermediateSkeleton Skeleton { get; }

    /// <summary>The zero posture's values (T-pose).</summary>
    public MAvatarPostureValues Zero { get; }

    public double HipHeight { get; }

    public double HeadTop { get; }

    public static MJointType Wrist(bool left) => left ? MJointType.LeftWrist : MJointType.RightWrist;

    public Vector3D Position(MJointType joint) => Vector3D.From(ZeroSkeleton().GetGlobalJointPosition(_avatarId, joint));

    public QuaternionD Rotation(MJointType joint) => QuaternionD.From(ZeroSkeleton().GetGlobalJointRotation(_avatarId, joint));

    /// <summary>Shoulder-to-wrist length of one arm in the zero posture (metres).</summary>
    public double ArmLength(bool left)
    {
        var s = Position(left ? MJointType.LeftShoulder : MJointType.RightShoulder);
        var e = Position(left ? MJointType.LeftElbow : MJointType.RightElbow);
        var w = Position(Wrist(left));
        return Vector3D.Distance(s, e) + Vector3D.Distance(e, w);
    }

    /// <summary>A reachable target position for one hand (metres, world).</summary>
    public Vector3D DrawPosition(Random random, bool left) => DrawPosition(random, left, 0.3, 0.9);

    /// <summary>A target position for one hand between <paramref name="minFraction"/> and <paramref name="maxFraction"/>
    /// arm lengths from the shoulder, in the region described above (metres, world).</summary>
    public Vector3D DrawPosition(Random random, bool left, double minFraction, double maxFraction)
    {
        var shoulder = Position(left ? MJointType.LeftShoulder : MJointType.RightShoulder);
        var length = ArmLength(left);
        var side = left ? -1.0 : 1.0;
        while (true)
        {
            var offset = new Vector3D((random.NextDouble() * 2) - 1, (random.NextDouble() * 2) - 1, (random.NextDouble() * 2) - 1) * (maxFraction * length);
            var r = offset.Length;
            var target = shoulder + offset;
            var lateral = offset.X * side;
            var forward = offset.Z;
            if (r > maxFraction * length || r < minFraction * length || target.Y < HipHeight || target.Y > HeadTop + 0.1)
            {
                continue;
            }

            var inFrontOrSide = forward >= 0.1 * length || (lateral >= 0.3 * length && forward >= 0);
            var notAcrossTooFar = lateral >= -0.25 * length;
            var notInChest = lateral >= 0.1 * length || forward >= 0.35 * length;
            if (inFrontOrSide && notAcrossTooFar && notInChest)
            {
                return target;
            }
        }
    }

    /// <summary>Corners of a path through one hand's reach space, in arm lengths from the shoulder: low in front, across
    /// the chest, up beside the head, out to the side, down by the hip (metres, world).</summary>
    public Vector3D[] PathWaypoints(bool left)
    {
        var shoulder = Position(left ? MJointType.LeftShoulder : MJointType.RightShoulder);
        var length = ArmLength(left);
        var side = left ? -1.0 : 1.0;
        return
        [
            shoulder + (new Vector3D(0.1 * side, -0.5, 0.45) * length),
            shoulder + (new Vector3D(-0.2 * side, -0.2, 0.7) * length),
            shoulder + (new Vector3D(0.1 * side, 0.6, 0.4) * length),
            shoulder + (new Vector3D(0.75 * side, 0.1, 0.2) * length),
            shoulder + (new Vector3D(0.45 * side, -0.7, 0.15) * length),
        ];
    }

    /// <summary>The sampler's four choices for a wrist rotation (degrees): how far its elbow is turned about the
    /// shoulder–target line from down-and-out, the forearm's pronation, the wrist's flexion and its deviation.</summary>
    [StructLayout(LayoutKind.Auto)]
    public readonly record struct Hand(double Swivel, double Twist, double Flexion, double Deviation)
    {
        public static Hand Lerp(Hand a, Hand b, double t) =>
            new(a.Swivel + ((b.Swivel - a.Swivel) * t), a.Twist + ((b.Twist - a.Twist) * t), a.Flexion + ((b.Flexion - a.Flexion) * t), a.Deviation + ((b.Deviation - a.Deviation) * t));
    }

    /// <summary>Random choices within the ranges of the remarks.</summary>
    public static Hand DrawHand(Random random) =>
        new(Uniform(random, -25, 25), Uniform(random, -60, 60), Uniform(random, -45, 45), Uniform(random, -12, 12));

    /// <summary>A wrist rotation a person can take with the hand at <paramref name="target"/>.</summary>
    public QuaternionD DrawRotation(Random random, bool left, Vector3D target) => Rotation(left, target, DrawHand(random));

    /// <summary>The wrist rotation of the sampler's choices <paramref name="hand"/> with the hand at <paramref name="target"/>;
    /// continuous in both, so a path of targets and choices gives a smooth path of rotations a person can take.</summary>
    public QuaternionD Rotation(bool left, Vector3D target, Hand hand)
    {
        var shoulder = Position(left ? MJointType.LeftShoulder : MJointType.RightShoulder);
        var elbow0 = Position(left ? MJointType.LeftElbow : MJointType.RightElbow);
        var wrist0 = Position(Wrist(left));
        var a = Vector3D.Distance(shoulder, elbow0);
        var b = Vector3D.Distance(elbow0, wrist0);
        var side = left ? -1.0 : 1.0;
        var toTarget = target - shoulder;
        var d = Math.Min(toTarget.Length, (a + b) * 0.999999);
        var u = toTarget.Normalized();

        // The elbow: down, out and back from the shoulder–target line, turned by the chosen angle about it.
        var pole = new Vector3D(0.4 * side, -1, -0.4);
        var v = pole - (u * Vector3D.Dot(pole, u));
        if (v.LengthSquared < 1e-6)
        {
            v = new Vector3D(0, 0, -1) - (u * -u.Z);
        }

        v = QuaternionD.FromAxisAngleRadians(u, Rad(hand.Swivel)) * v.Normalized();
        var cosAlpha = ((a * a) + (d * d) - (b * b)) / (2 * a * d);
        var elbow = shoulder + (((u * cosAlpha) + (v * Math.Sqrt(Math.Max(0, 1 - (cosAlpha * cosAlpha))))) * a);
        var forearm = ((shoulder + (u * d)) - elbow).Normalized();

        // The elbow's hinge: flexion turns the forearm about it from the upper arm's direction (v × u for this elbow);
        // in the zero posture it is (zero forearm) × forward, and the hand in neutral rides along with the forearm.
        var hinge = Vector3D.Cross(v, u).Normalized();
        var forearm0 = (wrist0 - elbow0).Normalized();
        var hinge0 = Vector3D.Cross(forearm0, Vector3D.UnitZ).Normalized();
        var zeroHand = Rotation(Wrist(left));
        var neutral = QuaternionD.Align(forearm0, hinge0, forearm, hinge) * zeroHand;

        // Palm normal (down in the zero posture) and thumb direction (forward) of the neutral hand.
        var palm = neutral * (zeroHand.Conjugate * new Vector3D(0, -1, 0));
        var thumb = neutral * (zeroHand.Conjugate * Vector3D.UnitZ);
        var flexion = QuaternionD.FromAxisAngleRadians(Vector3D.Cross(forearm, palm), Rad(hand.Flexion));
        var deviation = QuaternionD.FromAxisAngleRadians(Vector3D.Cross(forearm, thumb), Rad(hand.Deviation));
        var twist = QuaternionD.FromAxisAngleRadians(forearm, Rad(hand.Twist));
        return (twist * deviation * flexion * neutral).Normalized();
    }

    private IntermediateSkeleton ZeroSkeleton()
    {
        Skeleton.SetChannelData(Zero);
        return Skeleton;
    }

    private static double Uniform(Random random, double lo, double hi) => lo + (random.NextDouble() * (hi - lo));

    private static double Rad(double degrees) => degrees * Math.PI / 180;
}
