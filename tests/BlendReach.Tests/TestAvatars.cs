using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;
using MMUs.BlendReach;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;

namespace BlendReach.Tests;

/// <summary>Shared set-up: the MMU's clips on the default avatar, loaded once.</summary>
internal static class TestAvatars
{
    private static readonly Lazy<ClipLibrary> LazyLibrary = new(() => ClipLibrary.Load(ClipsFolder, DefaultAvatar.Create()));

    public static string ClipsFolder => Path.Combine(AppContext.BaseDirectory, "Clips");

    public static string ShippedTable => Path.Combine(AppContext.BaseDirectory, "Data", ReachTableBuilder.DefaultFileName);

    public static ClipLibrary Library => LazyLibrary.Value;

    /// <summary>Both arms at rest (each arm's idle frame), the avatar placed and turned in the scene.</summary>
    public static List<double> RestPosture(ClipLibrary library, Vector3D position, double yawDegrees)
    {
        var pose = library.Right[0].Frames[0].Clone();
        var left = library.Left[0].Frames[0];
        foreach (var j in library.LeftArm.Driven.Except(library.LeftArm.Spine))
        {
            pose.Rotation[j] = left.Rotation[j];
            pose.Translation[j] = left.Translation[j];
        }

        var root = library.Skeleton[MJointType.Root];
        pose.Translation[root] = position;
        pose.Rotation[root] = QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, yawDegrees * Math.PI / 180);
        return library.Skeleton.ToValues(pose);
    }

    /// <summary>The world position the wrist of <paramref name="side"/> reaches with blend parameters (u, v) from the posture.</summary>
    public static Vector3D ReachableTarget(ClipLibrary library, List<double> posture, ReachSide side, double u, double v)
    {
        var s = library.Skeleton;
        var pose = s.FromValues(posture);
        var gp = new Vector3D[s.Count];
        var gr = new QuaternionD[s.Count];
        s.Forward(pose, gp, gr);
        var arm = library.Arm(side);
        var body = arm.BodyAxes(pose, out _);
        var reach = pose.Clone();
        library.Blender(side).Evaluate(library.Space.Weights(u, v), 1, reach);
        return gp[arm.Pelvis] + (body * arm.WristInPelvisFrame(reach));
    }

    public static Vector3D Wrist(SkeletonModel s, List<double> posture, ReachSide side)
    {
        var gp = new Vector3D[s.Count];
        var gr = new QuaternionD[s.Count];
        s.Forward(s.FromValues(posture), gp, gr);
        return gp[s[side == ReachSide.Left ? MJointType.LeftWrist : MJointType.RightWrist]];
    }
}
