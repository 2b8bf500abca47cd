using MMICoSimulation.Recording;
using MMICSharp.Common;
using MMIStandard;

namespace CoSimulation.Tests.Output;

/// <summary>Recordings made the way the engine makes them: real postures stepped through the intermediate skeleton.</summary>
internal static class TestRecordings
{
    public const double FrameTime = 1 / 30.0;

    /// <summary>30 frames: the right arm swings down from the T-pose, the left elbow bends, the head nods and the root
    /// walks sideways, so rotations and a translation channel all change.</summary>
    public static MotionRecording ArmSwing(string avatarId = "a", int frames = 30, double rootX = 0)
    {
        var avatar = DefaultAvatar.Create(avatarId);
        var recording = new MotionRecording(avatar, FrameTime);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        for (var f = 0; f < frames; f++)
        {
            var s = f / (double)Math.Max(1, frames - 1);
            skeleton.SetChannelData(new MAvatarPostureValues(avatarId, avatar.ZeroPosture.Joints.SelectMany(ZeroChannels).ToList()));
            skeleton.SetLocalJointRotation(avatarId, MJointType.RightShoulder, Axis(0, 0, 1, 80 * s));
            skeleton.SetLocalJointRotation(avatarId, MJointType.LeftElbow, Axis(1, 0, 0, 60 * s));
            skeleton.SetLocalJointRotation(avatarId, MJointType.HeadJoint, Axis(1, 0, 0, 20 * Math.Sin(Math.PI * s)));
            var values = skeleton.GetCurrentPostureValues(avatarId);

            // The root's X translation is value 0 of the layout (Root comes first, translation before rotation).
            values.PostureData[0] = rootX + (0.01 * f);
            recording.Frames.Add(values);
        }

        return recording;
    }

    public static MQuaternion Axis(double x, double y, double z, double degrees)
    {
        var l = Math.Sqrt((x * x) + (y * y) + (z * z));
        var half = degrees * Math.PI / 360;
        var s = Math.Sin(half) / l;
        return new MQuaternion(x * s, y * s, z * s, Math.Cos(half));
    }

    // The zero posture's channel values: no translation, identity rotation (W first).
    private static IEnumerable<double> ZeroChannels(MJoint joint) =>
        (joint.Channels ?? []).Select(c => c == MChannel.WRotation ? 1.0 : 0.0);
}
