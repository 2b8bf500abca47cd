using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;

namespace BlendReach.Testing;

/// <summary>The avatars issue 15 names, built the way a client builds them, independent of the MMU.</summary>
/// <remarks>Shared by the tests and the benchmark (linked into bench/BlendReach.Bench), so both judge the same avatars.</remarks>
internal static class IssueAvatars
{
    /// <summary>Right shoulder of the issue's "default description", metres.</summary>
    public static readonly Vector3D IssueShoulder = new(0.18, 1.437, 0);

    /// <summary>Arm length (shoulder to wrist) of the issue's "default description", metres.</summary>
    public const double IssueArm = 0.56;

    /// <summary>The description the issue reports (right shoulder at (0.18, 1.437, 0), arm 0.56 m: wider shoulders and
    /// longer arms than <see cref="DefaultAvatar"/> of that shoulder height), built like a MOSIM target engine's
    /// retargeted description: MOSIM's 64-joint intermediate skeleton with its offsets set to those proportions.</summary>
    /// <remarks>MMICSharp's own default description, <c>IntermediateSkeleton.GenerateFromDescriptionFile</c>, has unit
    /// offsets (right shoulder at (1, 0.76, 0), arm 2 m), not the issue's numbers; see <see cref="UnitDefault"/>.</remarks>
    public static MAvatarDescription IssueDefault(string avatarId)
    {
        var height = IssueShoulder.Y / DefaultAvatar.ShoulderHeightRatio;
        var description = DefaultAvatar.Create(avatarId, height);
        var upper = IssueArm * DefaultAvatar.UpperArmRatio / (DefaultAvatar.UpperArmRatio + DefaultAvatar.ForearmRatio);
        foreach (var joint in description.ZeroPosture.Joints)
        {
            var sign = joint.ID.StartsWith("Left", StringComparison.Ordinal) ? -1 : 1;
            switch (joint.Type)
            {
                case MJointType.LeftShoulder or MJointType.RightShoulder:
                    joint.Position = new MVector3(joint.Position.X, joint.Position.Y, sign * IssueShoulder.X);
                    break;
                case MJointType.LeftElbow or MJointType.RightElbow:
                    joint.Position = new MVector3(0, upper, 0);
                    break;
                case MJointType.LeftWrist or MJointType.RightWrist:
                    joint.Position = new MVector3(0, IssueArm - upper, 0);
                    break;
            }
        }

        description.Properties = [];
        return description;
    }

    /// <summary>MMICSharp's default description (<c>IntermediateSkeleton.GenerateFromDescriptionFile</c>): MOSIM's unit
    /// offsets, right shoulder at (1, 0.76, 0), arms 2 m long, pelvis on the ground.</summary>
    public static MAvatarDescription UnitDefault(string avatarId) => IntermediateSkeleton.GenerateFromDescriptionFile(avatarId);
}

/// <summary>The anatomical region of issue 15 for one arm of one avatar in one posture: targets 0.25–0.50 m from the
/// shoulder of a 0.56 m arm (scaled to this arm: 0.446–0.893 arm lengths), between hip and head height, from 30° across
/// the body to 60° to the arm's side. Everything is measured with MMICSharp's <see cref="IntermediateSkeleton"/>, not
/// with the MMU.</summary>
internal sealed class ReachRegion
{
    /// <summary>Nearest and farthest distance from the shoulder, in arm lengths.</summary>
    public const double Near = 0.25 / IssueAvatars.IssueArm;

    /// <summary>Farthest distance from the shoulder, in arm lengths.</summary>
    public const double Far = 0.50 / IssueAvatars.IssueArm;

    /// <summary>Azimuth limits in degrees, positive towards the arm's side.</summary>
    public const double Across = -30;

    /// <summary>Azimuth limit towards the arm's side, degrees.</summary>
    public const double Out = 60;

    public ReachRegion(MAvatarDescription avatar, List<double> posture, bool left)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var id = avatar.AvatarID;
        Vector3D At(MJointType joint) => Vector3D.From(skeleton.GetGlobalJointPosition(id, joint));

        // The arm's length from the zero posture, where it is straight.
        var zeroShoulder = At(left ? MJointType.LeftShoulder : MJointType.RightShoulder);
        var zeroElbow = At(left ? MJointType.LeftElbow : MJointType.RightElbow);
        var zeroWrist = At(left ? MJointType.LeftWrist : MJointType.RightWrist);
        ArmLength = Vector3D.Distance(zeroShoulder, zeroElbow) + Vector3D.Distance(zeroElbow, zeroWrist);
        var zeroPelvis = QuaternionD.From(skeleton.GetGlobalJointRotation(id, MJointType.PelvisCentre));

        skeleton.SetChannelData(new MAvatarPostureValues(id, posture));
        Shoulder = At(left ? MJointType.LeftShoulder : MJointType.RightShoulder);
        Hip = At(left ? MJointType.LeftHip : MJointType.RightHip).Y;
        Head = At(MJointType.HeadJoint).Y;
        Body = (QuaternionD.From(skeleton.GetGlobalJointRotation(id, MJointType.PelvisCentre)) * zeroPelvis.Inverse).Normalized();
        Side = left ? -1 : 1;
    }

    public Vector3D Shoulder { get; }

    public double ArmLength { get; }

    /// <summary>Height of the hip joint, metres.</summary>
    public double Hip { get; }

    /// <summary>Height of the head joint, metres.</summary>
    public double Head { get; }

    /// <summary>The body's axes: right, up, forward are Body·X, Body·Y, Body·Z.</summary>
    public QuaternionD Body { get; }

    /// <summary>+1 for the right arm, −1 for the left.</summary>
    public int Side { get; }

    /// <summary>Distance from the shoulder (arm lengths), height (metres) and azimuth (degrees, positive to the arm's side).</summary>
    public (double Reach, double Height, double Azimuth) Describe(Vector3D world)
    {
        var local = Body.Inverse * (world - Shoulder);
        return (local.Length / ArmLength, world.Y, Math.Atan2(Side * local.X, local.Z) * 180 / Math.PI);
    }

    public bool Contains(Vector3D world)
    {
        // On the border counts as inside (targets built from the border values land there up to rounding).
        const double slack = 1e-9;
        var (reach, height, azimuth) = Describe(world);
        return reach >= Near - slack && reach <= Far + slack && height >= Hip - slack && height <= Head + slack && azimuth >= Across - slack && azimuth <= Out + slack;
    }

    /// <summary>A target from a given distance (arm lengths), elevation and azimuth (degrees) from the shoulder.</summary>
    public Vector3D At(double reach, double elevation, double azimuth)
    {
        var a = azimuth * Math.PI / 180;
        var e = elevation * Math.PI / 180;
        var local = new Vector3D(Side * Math.Sin(a) * Math.Cos(e), Math.Sin(e), Math.Cos(a) * Math.Cos(e)) * (reach * ArmLength);
        return Shoulder + (Body * local);
    }

    /// <summary>A target drawn uniformly from the region's volume.</summary>
    public Vector3D Sample(Random random)
    {
        while (true)
        {
            var local = new Vector3D((random.NextDouble() * 2) - 1, (random.NextDouble() * 2) - 1, (random.NextDouble() * 2) - 1) * (Far * ArmLength);
            var world = Shoulder + (Body * local);
            if (Contains(world))
            {
                return world;
            }
        }
    }

    /// <summary>The issue's 24 targets: 0.25, 0.33, 0.42 and 0.50 m from the shoulder of a 0.56 m arm (scaled), 30°
    /// across, 15° out and 60° out, 40° below and 15° above the shoulder — all between hip and head height.</summary>
    public IEnumerable<Vector3D> IssueTargets()
    {
        foreach (var metres in new[] { 0.25, 0.33, 0.42, 0.50 })
        {
            foreach (var azimuth in new[] { Across, 15, Out })
            {
                foreach (var elevation in new[] { -40.0, 15 })
                {
                    yield return At(metres / IssueAvatars.IssueArm, elevation, azimuth);
                }
            }
        }
    }
}
