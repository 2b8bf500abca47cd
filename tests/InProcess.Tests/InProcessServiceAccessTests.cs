using MMICSharp.Common;
using MMIServices.InProcess;
using MMIStandard;

namespace InProcess.Tests;

/// <summary>An MMU's services without sockets: each property answers as its service process would.</summary>
public sealed class InProcessServiceAccessTests
{
    [Fact]
    public void The_IK_service_puts_the_right_wrist_on_a_target_in_front_of_the_avatar()
    {
        var avatar = DefaultAvatar.Create("worker", 1.75);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var posture = skeleton.GetCurrentPostureValues("worker");
        var shoulder = skeleton.GetGlobalJointPosition("worker", MJointType.RightShoulder);
        var target = new MVector3(shoulder.X - 0.1, shoulder.Y - 0.2, shoulder.Z + 0.35);
        IServiceAccess services = new InProcessServiceAccess();
        services.IKService.Setup(avatar, []);

        var result = services.IKService.CalculateIKPosture(posture, [Wrist(target)], []);

        skeleton.SetChannelData(result.Posture);
        Assert.True(result.Success);
        Assert.True(skeleton.GetGlobalJointPosition("worker", MJointType.RightWrist).Subtract(target).Magnitude() < 0.001);
    }

    [Fact]
    public void Path_planning_answers_a_path_around_a_box_between_start_and_goal()
    {
        var box = new MSceneObject("box", "Box", new MTransform("box", new MVector3(2, 0.5, 0), new MQuaternion(0, 0, 0, 1)))
        {
            Collider = new MCollider("box", MColliderType.Box) { PositionOffset = new MVector3(0, 0, 0), RotationOffset = new MQuaternion(0, 0, 0, 1), Colliders = [], Properties = [], BoxColliderProperties = new MBoxColliderProperties(new MVector3(1, 1, 1)) },
        };
        IServiceAccess services = new InProcessServiceAccess();

        var path = services.PathPlanningService.ComputePath(new MVector { Values = [0, 0] }, new MVector { Values = [4, 0] }, [box], new(StringComparer.Ordinal) { ["mode"] = "2D", ["radius"] = "0.3" });

        Assert.True(path.PolygonPoints.Count >= 3, "a path around the box has at least one corner besides start and goal");
    }

    [Fact]
    public void Services_that_do_not_exist_in_process_are_refused_with_their_name()
    {
        IServiceAccess services = new InProcessServiceAccess();

        Assert.Contains(ServiceNames.Retargeting, Assert.Throws<InvalidOperationException>(() => services.RetargetingService).Message, StringComparison.Ordinal);
        Assert.Throws<InvalidOperationException>(() => services.RegisterService);
    }

    private static MConstraint Wrist(MVector3 target) => new("wrist")
    {
        JointConstraint = new MJointConstraint(MJointType.RightWrist)
        {
            // Position only: a translation region of size zero at the target, in the world frame.
            GeometryConstraint = new MGeometryConstraint("")
            {
                TranslationConstraint = new MTranslationConstraint(MTranslationConstraintType.BOX,
                    new MInterval3(new MInterval(target.X, target.X), new MInterval(target.Y, target.Y), new MInterval(target.Z, target.Z))),
            },
        },
    };
}
