using System.Globalization;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;

namespace BlendReach.Testing;

/// <summary>What one reach did, judged from the postures the MMU returned, through an independent
/// <see cref="IntermediateSkeleton"/>.</summary>
/// <param name="Accepted">Whether AssignInstruction succeeded.</param>
/// <param name="Message">AssignInstruction's LogData.</param>
/// <param name="Error">Final wrist-to-target distance, metres (NaN when refused).</param>
/// <param name="MaxTurnDegrees">Largest change of any joint's global rotation between two consecutive frames.</param>
/// <param name="Overshoot">How far the wrist went past the target along the way, metres: the largest distance beyond
/// the plane through the target across the direction from the start to the target.</param>
/// <param name="Elbow">Unit direction (body frame: right, up, forward) in which the elbow sits off the shoulder–wrist
/// line at the end, with x mirrored for the left arm so +x is always outwards.</param>
/// <param name="Events">The event types, in order.</param>
/// <param name="Frames">Number of DoStep calls until <c>end</c>.</param>
/// <param name="Final">The last posture.</param>
internal sealed record ReachOutcome(bool Accepted, string Message, double Error, double MaxTurnDegrees, double Overshoot, Vector3D Elbow, IReadOnlyList<string> Events, int Frames, List<double> Final);

/// <summary>Drives a reach as a co-simulator does: AssignInstruction with the target, then DoStep at 30 Hz with the
/// previous result as the current posture until <c>end</c>.</summary>
internal static class ReachDriver
{
    public const double Dt = 1.0 / 30;

    /// <summary>Runs one reach through the given calls (in process or over Thrift).</summary>
    public static async Task<ReachOutcome> RunAsync(
        Func<MInstruction, MSimulationState, Task<MBoolResponse>> assign,
        Func<double, MSimulationState, Task<MSimulationResult>> step,
        MAvatarDescription avatar,
        List<double> start,
        Vector3D target,
        bool left,
        IReadOnlyDictionary<string, string>? properties = null,
        int maxFrames = 600)
    {
        var id = avatar.AvatarID;
        var instruction = new MInstruction(Guid.NewGuid().ToString(), "reach", "Pose/Reach")
        {
            Properties = new Dictionary<string, string>(properties ?? new Dictionary<string, string>(StringComparer.Ordinal), StringComparer.Ordinal)
            {
                ["TargetPosition"] = string.Create(CultureInfo.InvariantCulture, $"{target.X:R},{target.Y:R},{target.Z:R}"),
                ["Hand"] = left ? "Left" : "Right",
            },
        };
        var initial = new MAvatarPostureValues(id, start);
        var response = await assign(instruction, new MSimulationState(initial, initial)).ConfigureAwait(false);
        var message = string.Join(" ", response.LogData ?? []);
        if (!response.Successful)
        {
            return new ReachOutcome(false, message, double.NaN, 0, 0, Vector3D.Zero, [], 0, start);
        }

        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var wristJoint = left ? MJointType.LeftWrist : MJointType.RightWrist;
        skeleton.SetChannelData(initial);
        var startWrist = Vector3D.From(skeleton.GetGlobalJointPosition(id, wristJoint));
        var approach = (target - startWrist).Normalized();
        var previous = Rotations(skeleton, id);
        var maxTurn = 0.0;
        var overshoot = 0.0;
        var events = new List<string>();
        var posture = start;
        for (var frame = 1; frame <= maxFrames; frame++)
        {
            var result = await step(Dt, new MSimulationState(initial, new MAvatarPostureValues(id, posture))).ConfigureAwait(false);
            posture = result.Posture.PostureData;
            events.AddRange((result.Events ?? []).Select(e => e.Type));
            skeleton.SetChannelData(new MAvatarPostureValues(id, posture));
            var current = Rotations(skeleton, id);
            for (var j = 0; j < current.Length; j++)
            {
                maxTurn = Math.Max(maxTurn, QuaternionD.AngleRadians(previous[j], current[j]) * 180 / Math.PI);
            }

            previous = current;
            var wrist = Vector3D.From(skeleton.GetGlobalJointPosition(id, wristJoint));
            overshoot = Math.Max(overshoot, Vector3D.Dot(wrist - target, approach));
            if (events.Contains(mmiConstants.MSimulationEvent_End))
            {
                return new ReachOutcome(true, message, Vector3D.Distance(wrist, target), maxTurn, overshoot, ElbowDirection(skeleton, id, left), events, frame, posture);
            }
        }

        throw new InvalidOperationException($"The reach did not raise end within {maxFrames} frames.");
    }

    /// <summary>Runs one reach through an in-process MMU.</summary>
    public static ReachOutcome Run(IMotionModelUnitDev mmu, MAvatarDescription avatar, List<double> start, Vector3D target, bool left, IReadOnlyDictionary<string, string>? properties = null) =>
        RunAsync((i, s) => Task.FromResult(mmu.AssignInstruction(i, s)), (t, s) => Task.FromResult(mmu.DoStep(t, s)), avatar, start, target, left, properties).GetAwaiter().GetResult();

    /// <summary>The zero posture of an avatar (a T-pose), as a client without an idle MMU sends it.</summary>
    public static List<double> ZeroPosture(MAvatarDescription avatar)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        return skeleton.GetCurrentPostureValues(avatar.AvatarID).PostureData;
    }

    /// <summary>The zero posture with the arms lowered to hang beside the body (turned 80° down about the body's
    /// forward axis at the shoulders), the avatar placed at <paramref name="position"/> and turned by
    /// <paramref name="yawDegrees"/> about the vertical.</summary>
    public static List<double> StandingPosture(MAvatarDescription avatar, Vector3D position, double yawDegrees)
    {
        var id = avatar.AvatarID;
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        foreach (var (joint, sign) in new[] { (MJointType.RightShoulder, -1.0), (MJointType.LeftShoulder, 1.0) })
        {
            var lower = QuaternionD.FromAxisAngleRadians(Vector3D.UnitZ, sign * 80 * Math.PI / 180);
            var global = QuaternionD.From(skeleton.GetGlobalJointRotation(id, joint));
            skeleton.SetGlobalJointRotation(id, joint, (lower * global).Normalized().ToMQuaternion());
        }

        var yaw = QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, yawDegrees * Math.PI / 180);
        skeleton.SetRootRotation(id, yaw.ToMQuaternion());
        skeleton.SetRootPosition(id, position.ToMVector3());
        return skeleton.GetCurrentPostureValues(id).PostureData;
    }

    private static QuaternionD[] Rotations(IntermediateSkeleton skeleton, string id) =>
        skeleton.GetCurrentGlobalPosture(id).Joints.Select(j => QuaternionD.From(j.Rotation)).ToArray();

    private static Vector3D ElbowDirection(IntermediateSkeleton skeleton, string id, bool left)
    {
        Vector3D At(MJointType joint) => Vector3D.From(skeleton.GetGlobalJointPosition(id, joint));
        var shoulder = At(left ? MJointType.LeftShoulder : MJointType.RightShoulder);
        var elbow = At(left ? MJointType.LeftElbow : MJointType.RightElbow);
        var wrist = At(left ? MJointType.LeftWrist : MJointType.RightWrist);
        var line = (wrist - shoulder).Normalized();
        var off = elbow - shoulder;
        var world = (off - (line * Vector3D.Dot(off, line))).Normalized();

        // Into the body frame (the pelvis' rotation from its zero posture), outwards positive for both arms.
        var pelvis = QuaternionD.From(skeleton.GetGlobalJointRotation(id, MJointType.PelvisCentre));
        var zero = new IntermediateSkeleton();
        zero.InitializeAnthropometry(skeleton.GetAvatarDescription(id));
        var body = (pelvis * QuaternionD.From(zero.GetGlobalJointRotation(id, MJointType.PelvisCentre)).Inverse).Normalized();
        var local = body.Inverse * world;
        return left ? new Vector3D(-local.X, local.Y, local.Z) : local;
    }
}
