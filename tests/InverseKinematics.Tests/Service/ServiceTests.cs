using InverseKinematics.Tests.Support;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Service;
using MMIServices.InverseKinematics.Skeleton;
using MMIStandard;

namespace InverseKinematics.Tests.Service;

/// <summary>The service as MOSIM's MMUs and co-simulation call it (mosim-conventions §3.1).</summary>
public sealed class ServiceTests
{
    [Fact]
    public void A_mosim_shaped_constraint_is_solved_and_only_the_posture_needs_reading()
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar-1", 1.8));
        var service = new InverseKinematicsService(new IKAvatarRegistry());
        Assert.True(service.Setup(body.Description, []).Successful);
        var random = new Random(3);
        var target = body.DrawPosition(random, left: false);
        var rotation = body.DrawRotation(random, false, target);
        var input = Kit.WithCurledFingers(body.Description, body.Zero, 1);

        var result = service.CalculateIKPosture(input, [Kit.MosimConstraint(MJointType.RightWrist, target, rotation)], []);

        Assert.True(result.Success);
        Assert.Single(result.Error);
        Assert.InRange(result.Error[0], 0, 1e-6);
        Assert.Equal("avatar-1", result.Posture.AvatarID);
        Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, result.Posture, MJointType.RightWrist), target), 6);
        Assert.Equal(0, Kit.Degrees(Kit.Rotation(body.Skeleton, result.Posture, MJointType.RightWrist), rotation), 3);

        // The other arm, the fingers and the root are the input's, bit for bit.
        var moved = Kit.ChangedJoints(body.Description, input, result.Posture);
        Assert.Subset(new HashSet<MJointType> { MJointType.RightShoulder, MJointType.RightElbow, MJointType.RightWrist }, moved);
    }

    [Fact]
    public void Setup_decides_the_skeleton_and_an_avatar_never_set_up_is_answered_with_mosims_default_skeleton()
    {
        var registry = new IKAvatarRegistry();
        var service = new InverseKinematicsService(registry);
        var tall = new HumanReach(DefaultAvatar.Create("tall", 1.98));
        var mosim = new HumanReach(MosimDefaultSkeleton.CreateDescription("never-set-up"));
        Assert.True(service.Setup(tall.Description, null!).Successful);
        Assert.True(registry.IsSetUp("tall"));
        Assert.False(registry.IsSetUp("never-set-up"));

        var random = new Random(8);
        foreach (var body in new[] { tall, mosim })
        {
            var target = body.DrawPosition(random, left: true);
            var rotation = body.DrawRotation(random, true, target);
            var result = service.CalculateIKPosture(body.Zero, [Kit.MosimConstraint(MJointType.LeftWrist, target, rotation)], []);
            Assert.True(result.Success);
            Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, result.Posture, MJointType.LeftWrist), target), 6);
        }

        // Without Setup the tall avatar's posture is read with MOSIM's proportions, so its own skeleton misses the target.
        var other = new InverseKinematicsService(new IKAvatarRegistry());
        var farTarget = tall.DrawPosition(new Random(1), left: true);
        var unset = other.CalculateIKPosture(tall.Zero, [Kit.MosimConstraint(MJointType.LeftWrist, farTarget, tall.DrawRotation(new Random(2), true, farTarget))], []);
        Assert.True(Vector3D.Distance(Kit.Position(tall.Skeleton, unset.Posture, MJointType.LeftWrist), farTarget) > 0.01);
    }

    [Fact]
    public void Per_avatar_state_is_shared_by_service_instances_on_one_registry_and_kept_apart_by_avatar_id()
    {
        var registry = new IKAvatarRegistry();
        var reach = new InverseKinematicsService(registry);
        var carry = new InverseKinematicsService(registry);
        var small = new HumanReach(DefaultAvatar.Create("small", 1.52));
        var large = new HumanReach(DefaultAvatar.Create("large", 1.97));
        reach.Setup(small.Description, []);
        carry.Setup(large.Description, []);

        var random = new Random(4);
        foreach (var (service, body) in new[] { (carry, small), (reach, large) })
        {
            var target = body.DrawPosition(random, left: false);
            var result = service.CalculateIKPosture(body.Zero, [Kit.MosimConstraint(MJointType.RightWrist, target, body.DrawRotation(random, false, target))], []);
            Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, result.Posture, MJointType.RightWrist), target), 6);
        }

        Assert.Equal(2, registry.Count);
        Assert.Equal("2", carry.GetStatus()["Avatars"]);
        Assert.Same(IKAvatarRegistry.Shared, new InverseKinematicsService().Avatars);
    }

    [Fact]
    public void Compute_ik_maps_hands_feet_and_root_onto_the_same_solver()
    {
        var body = new HumanReach(DefaultAvatar.Create("legacy", 1.7));
        var service = new InverseKinematicsService(new IKAvatarRegistry());
        service.Setup(body.Description, []);
        var random = new Random(12);
        var hand = body.DrawPosition(random, left: true);
        var handRotation = body.DrawRotation(random, true, hand);
        var foot = body.Position(MJointType.RightAnkle) + new Vector3D(0, 0.1, 0.2);
        var pelvis = body.Position(MJointType.PelvisCentre) + new Vector3D(0, -0.03, 0);
        var properties = new List<MIKProperty>
        {
            new([hand.X, hand.Y, hand.Z], 1, MEndeffectorType.LeftHand, MIKOperationType.SetPosition),
            new([handRotation.X, handRotation.Y, handRotation.Z, handRotation.W], 1, MEndeffectorType.LeftHand, MIKOperationType.SetRotation),
            new([foot.X, foot.Y, foot.Z], 1, MEndeffectorType.RightFoot, MIKOperationType.SetPosition),
            new([pelvis.X, pelvis.Y, pelvis.Z], 1, MEndeffectorType.Root, MIKOperationType.SetPosition),
        };

        var posture = service.ComputeIK(body.Zero, properties);

        Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, posture, MJointType.LeftWrist), hand), 6);
        Assert.Equal(0, Kit.Degrees(Kit.Rotation(body.Skeleton, posture, MJointType.LeftWrist), handRotation), 3);
        Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, posture, MJointType.RightAnkle), foot), 6);
        Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, posture, MJointType.PelvisCentre), pelvis), 6);

        var constraints = new List<MConstraint>
        {
            Kit.MosimConstraint(MJointType.LeftWrist, hand, handRotation),
            new("foot") { JointConstraint = new MJointConstraint(MJointType.RightAnkle) { GeometryConstraint = new MGeometryConstraint(string.Empty) { ParentToConstraint = new MTransform("t", foot.ToMVector3(), null) } } },
            new("pelvis") { JointConstraint = new MJointConstraint(MJointType.PelvisCentre) { GeometryConstraint = new MGeometryConstraint(string.Empty) { ParentToConstraint = new MTransform("t", pelvis.ToMVector3(), null) } } },
        };
        Assert.Equal(posture.PostureData, service.CalculateIKPosture(body.Zero, constraints, []).Posture.PostureData);
    }

    [Fact]
    public void A_constraint_relative_to_a_scene_object_uses_the_objects_transform()
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.75));
        var scene = new MMIScene();
        var box = new MSceneObject("box-1", "Box", new MTransform("box-1", new MVector3(0.3, 1.2, 0.4), QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, 0.5).ToMQuaternion()));
        scene.Apply(new MSceneUpdate { AddedSceneObjects = [box] });
        var service = new InverseKinematicsService(new IKAvatarRegistry(), scene);
        service.Setup(body.Description, []);

        var local = new Vector3D(0, 0.05, -0.1);
        var constraint = new MConstraint("grip")
        {
            JointConstraint = new MJointConstraint(MJointType.RightWrist)
            {
                GeometryConstraint = new MGeometryConstraint("box-1") { ParentToConstraint = new MTransform("g", local.ToMVector3(), null) },
            },
        };
        var result = service.CalculateIKPosture(body.Zero, [constraint], []);
        var expected = new Vector3D(0.3, 1.2, 0.4) + (QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, 0.5) * local);
        Assert.True(result.Success);
        Assert.Equal(0, Vector3D.Distance(Kit.Position(body.Skeleton, result.Posture, MJointType.RightWrist), expected), 6);
    }

    [Fact]
    public void The_mmi_service_base_methods_answer_as_mosim_expects()
    {
        var registry = new IKAvatarRegistry();
        var service = new InverseKinematicsService(registry, serviceId: "ik-1", addresses: [new MIPAddress("127.0.0.1", 8950)]);
        var description = service.GetDescription();
        Assert.Equal("ikService", description.Name);
        Assert.Equal(ServiceNames.InverseKinematics, description.Name);
        Assert.Equal("ik-1", description.ID);
        Assert.Equal("C#", description.Language);
        Assert.Equal(8950, Assert.Single(description.Addresses).Port);
        Assert.Equal("True", service.GetStatus()["Running"]);
        Assert.Empty(service.Consume([]));

        service.Setup(DefaultAvatar.Create("a", 1.6), null!);
        service.Setup(DefaultAvatar.Create("b", 1.6), []);
        Assert.True(service.Dispose(new Dictionary<string, string>(StringComparer.Ordinal) { ["AvatarID"] = "a" }).Successful);
        Assert.False(registry.IsSetUp("a"));
        Assert.True(registry.IsSetUp("b"));
        Assert.True(service.Dispose([]).Successful);
        Assert.True(registry.IsSetUp("b"));
        Assert.True(service.Restart([]).Successful);
        Assert.Equal(0, registry.Count);
    }

    [Fact]
    public void Setup_properties_become_the_avatars_defaults_and_call_properties_override_them()
    {
        var body = new HumanReach(DefaultAvatar.Create("avatar", 1.75));
        var service = new InverseKinematicsService(new IKAvatarRegistry());
        var far = body.Position(MJointType.RightShoulder) + new Vector3D(0.3, -0.2, 1.0) * body.ArmLength(left: false);
        var constraint = Kit.MosimConstraint(MJointType.RightWrist, far, body.Rotation(MJointType.RightWrist));
        service.Setup(body.Description, new Dictionary<string, string>(StringComparer.Ordinal) { ["UseSpine"] = "False", ["RotationTolerance"] = "180" });
        Assert.False(service.CalculateIKPosture(body.Zero, [constraint], []).Success);
        Assert.True(service.CalculateIKPosture(body.Zero, [constraint], new Dictionary<string, string>(StringComparer.Ordinal) { ["UseSpine"] = "true" }).Success);
    }
}
