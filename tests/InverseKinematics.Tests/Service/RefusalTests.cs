using InverseKinematics.Tests.Support;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics;
using MMIServices.InverseKinematics.Service;
using MMIStandard;

namespace InverseKinematics.Tests.Service;

/// <summary>Bad input is refused with an <see cref="IKException"/> whose code and message say what is wrong.</summary>
public sealed class RefusalTests
{
    private static readonly HumanReach Body = new(DefaultAvatar.Create("avatar", 1.75));

    private static readonly Vector3D Target = Body.Position(MJointType.RightShoulder) + new Vector3D(0.2, -0.1, 0.3);

    private static InverseKinematicsService NewService()
    {
        var service = new InverseKinematicsService(new IKAvatarRegistry());
        service.Setup(Body.Description, []);
        return service;
    }

    private static MConstraint Good() => Kit.MosimConstraint(MJointType.RightWrist, Target, Body.Rotation(MJointType.RightWrist));

    private static void Refused(IKErrorCode code, string words, Action call)
    {
        var exception = Assert.Throws<IKException>(call);
        Assert.Equal(code, exception.Code);
        Assert.Contains(words, exception.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Postures_that_are_null_too_short_too_long_or_not_finite_are_refused()
    {
        var service = NewService();
        Refused(IKErrorCode.MissingArgument, "posture", () => service.CalculateIKPosture(null!, [Good()], []));
        Refused(IKErrorCode.MissingArgument, "PostureData", () => service.CalculateIKPosture(new MAvatarPostureValues("avatar", null!), [Good()], []));
        Refused(IKErrorCode.MissingArgument, "AvatarID", () => service.CalculateIKPosture(new MAvatarPostureValues(null!, Body.Zero.PostureData), [Good()], []));
        Refused(IKErrorCode.PostureLength, "258", () => service.CalculateIKPosture(new MAvatarPostureValues("avatar", Body.Zero.PostureData.Take(257).ToList()), [Good()], []));
        Refused(IKErrorCode.PostureLength, "259", () => service.CalculateIKPosture(new MAvatarPostureValues("avatar", [.. Body.Zero.PostureData, 0]), [Good()], []));
        Refused(IKErrorCode.InvalidNumber, "PostureData[150]", () => service.CalculateIKPosture(Kit.With(Body.Zero, (150, double.NaN)), [Good()], []));
        Refused(IKErrorCode.InvalidNumber, "LeftIndexMeta", () => service.CalculateIKPosture(Kit.With(Body.Zero, (84, double.PositiveInfinity)), [Good()], []));

        // An avatar never set up is read as MOSIM's 258-value skeleton.
        Refused(IKErrorCode.PostureLength, "Setup", () => service.CalculateIKPosture(new MAvatarPostureValues("stranger", [0, 0, 0, 1, 0, 0, 0]), [Good()], []));
    }

    [Fact]
    public void Malformed_constraints_are_refused_with_their_index_and_id()
    {
        var service = NewService();
        MIKServiceResult Call(params MConstraint[] constraints) => service.CalculateIKPosture(Body.Zero, [.. constraints], []);

        Refused(IKErrorCode.MissingArgument, "constraints", () => service.CalculateIKPosture(Body.Zero, null!, []));
        Refused(IKErrorCode.MissingArgument, "Constraint 1", () => service.CalculateIKPosture(Body.Zero, [Good(), null!], []));
        Refused(IKErrorCode.InvalidConstraint, "'path-1'", () => Call(new MConstraint("path-1") { PathConstraint = new MPathConstraint([]) }));
        Refused(IKErrorCode.InvalidConstraint, "velocity", () => Call(new MConstraint("v") { JointConstraint = new MJointConstraint(MJointType.RightWrist) }));

        var nan = Good();
        nan.JointConstraint.GeometryConstraint.ParentToConstraint.Position.Y = double.NaN;
        Refused(IKErrorCode.InvalidNumber, "ParentToConstraint.Position", () => Call(nan));

        var zero = Good();
        zero.JointConstraint.GeometryConstraint.ParentToConstraint.Rotation = new MQuaternion(0, 0, 0, 0);
        Refused(IKErrorCode.InvalidNumber, "zero quaternion", () => Call(zero));

        var empty = Good();
        empty.JointConstraint.GeometryConstraint.ParentToConstraint = null!;
        Refused(IKErrorCode.InvalidConstraint, "neither position nor rotation", () => Call(empty));

        var heavy = Good();
        heavy.JointConstraint.GeometryConstraint.WeightingFactor = 1.5;
        Refused(IKErrorCode.InvalidConstraint, "WeightingFactor 1.5", () => Call(heavy));

        var interval = Good();
        interval.JointConstraint.GeometryConstraint.TranslationConstraint = new MTranslationConstraint(
            MTranslationConstraintType.BOX, new MInterval3(new MInterval(0.1, -0.1), new MInterval(0, 0), new MInterval(0, 0)));
        Refused(IKErrorCode.InvalidConstraint, "Min ≤ Max", () => Call(interval));

        var noLimits = Good();
        noLimits.JointConstraint.GeometryConstraint.RotationConstraint = new MRotationConstraint(null!);
        Refused(IKErrorCode.InvalidConstraint, "without limits", () => Call(noLimits));
    }

    [Fact]
    public void Joints_the_solver_does_not_drive_or_the_skeleton_lacks_are_refused()
    {
        var service = NewService();
        var elbow = Kit.MosimConstraint(MJointType.LeftElbow, Target, QuaternionD.Identity);
        Refused(IKErrorCode.UnsupportedJoint, "LeftElbow", () => service.CalculateIKPosture(Body.Zero, [elbow], []));
        var eye = Kit.MosimConstraint(MJointType.MidEye, Target, QuaternionD.Identity);
        Refused(IKErrorCode.MissingJoint, "MidEye", () => service.CalculateIKPosture(Body.Zero, [eye], []));

        // An upper-body avatar: the first 54 joints (root to the right thumb), no legs.
        var description = DefaultAvatar.Create("torso", 1.75);
        description.ZeroPosture.Joints = description.ZeroPosture.Joints.Take(54).ToList();
        service.Setup(description, []);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(description);
        var torso = skeleton.GetCurrentPostureValues("torso");
        var foot = Kit.MosimConstraint(MJointType.LeftBall, new Vector3D(0, 0.1, 0.2), QuaternionD.Identity);
        Refused(IKErrorCode.MissingJoint, "LeftAnkle", () => service.CalculateIKPosture(torso, [foot], []));
        Assert.InRange(service.CalculateIKPosture(torso, [Good()], []).Error[0], 0, 1e-6);
    }

    [Fact]
    public void Unknown_or_unparsable_properties_are_refused()
    {
        var service = NewService();
        Refused(IKErrorCode.UnknownProperty, "'Iterations'", () => service.CalculateIKPosture(Body.Zero, [Good()], new Dictionary<string, string>(StringComparer.Ordinal) { ["Iterations"] = "10" }));
        Refused(IKErrorCode.UnknownProperty, "'PositionTolerance'", () => service.CalculateIKPosture(Body.Zero, [Good()], new Dictionary<string, string>(StringComparer.Ordinal) { ["PositionTolerance"] = "0,001" }));
        Refused(IKErrorCode.UnknownProperty, "'UseSpine'", () => service.Setup(Body.Description, new Dictionary<string, string>(StringComparer.Ordinal) { ["UseSpine"] = "maybe" }));
        Refused(IKErrorCode.UnknownProperty, "'Scale'", () => service.Setup(Body.Description, new Dictionary<string, string>(StringComparer.Ordinal) { ["Scale"] = "2" }));
        Refused(IKErrorCode.UnknownProperty, "Restart", () => service.Restart(new Dictionary<string, string>(StringComparer.Ordinal) { ["Hard"] = "true" }));
    }

    [Fact]
    public void Bad_avatar_descriptions_scene_objects_and_legacy_properties_are_refused()
    {
        var service = NewService();
        Refused(IKErrorCode.MissingArgument, "description", () => service.Setup(null!, []));
        var repeated = DefaultAvatar.Create("twice", 1.7);
        repeated.ZeroPosture.Joints[5].ID = repeated.ZeroPosture.Joints[4].ID;
        Refused(IKErrorCode.InvalidAvatar, "repeated ID", () => service.Setup(repeated, []));
        var orphan = DefaultAvatar.Create("orphan", 1.7);
        orphan.ZeroPosture.Joints[9].Parent = "Nowhere";
        Refused(IKErrorCode.InvalidAvatar, "'Nowhere'", () => service.Setup(orphan, []));

        var relative = Good();
        relative.JointConstraint.GeometryConstraint.ParentObjectID = "cup-7";
        Refused(IKErrorCode.UnknownSceneObject, "no scene", () => service.CalculateIKPosture(Body.Zero, [relative], []));
        var withScene = new InverseKinematicsService(new IKAvatarRegistry(), new MMIScene());
        Refused(IKErrorCode.UnknownSceneObject, "'cup-7'", () => withScene.CalculateIKPosture(Body.Zero, [relative], []));

        Refused(IKErrorCode.MissingArgument, "IK properties", () => service.ComputeIK(Body.Zero, null!));
        Refused(IKErrorCode.InvalidIKProperty, "SetRotation X, Y, Z, W", () => service.ComputeIK(Body.Zero, [new([0, 1, 0], 1, MEndeffectorType.LeftHand, MIKOperationType.SetRotation)]));
        Refused(IKErrorCode.InvalidIKProperty, "end effector 9", () => service.ComputeIK(Body.Zero, [new([0, 1, 0], 1, (MEndeffectorType)9, MIKOperationType.SetPosition)]));
        Refused(IKErrorCode.InvalidNumber, "not finite", () => service.ComputeIK(Body.Zero, [new([0, double.NaN, 0], 1, MEndeffectorType.LeftHand, MIKOperationType.SetPosition)]));
    }
}
