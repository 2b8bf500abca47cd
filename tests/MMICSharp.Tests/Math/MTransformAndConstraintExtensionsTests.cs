using MMIStandard;

namespace MMICSharp.Tests.Math;

public class MTransformAndConstraintExtensionsTests
{
    private const double Tol = 1e-12;
    private static readonly MQuaternion Y90 = MQuaternionExtensions.FromEuler(new MVector3(0, 90, 0));

    private static MTransform Pose(string id, MVector3 position, MQuaternion rotation, string? parent = null)
    {
        var t = new MTransform(id, position, rotation);
        if (parent != null)
        {
            t.Parent = parent;
        }

        return t;
    }

    [Fact]
    public void TransformPoint_rotates_then_translates()
    {
        var t = Pose("t", new MVector3(1, 2, 3), Y90);
        MathAssert.Near(new MVector3(2, 2, 3), t.TransformPoint(new MVector3(0, 0, 1)), Tol);
        MathAssert.Near(new MVector3(0, 0, 1), t.InverseTransformPoint(new MVector3(2, 2, 3)), Tol);
        var q = MQuaternionExtensions.FromEuler(new MVector3(0, 0, 30));
        MathAssert.Near(Y90.Multiply(q), t.TransformRotation(q), Tol);
        MathAssert.Near(q, t.InverseTransformRotation(t.TransformRotation(q)), Tol);
    }

    [Fact]
    public void Multiply_uses_mosim_formula_and_keeps_id()
    {
        var a = Pose("a", new MVector3(0, 0, 1), MQuaternionExtensions.FromEuler(new MVector3(10, 0, 0)), parent: "p");
        var b = Pose("b", new MVector3(5, 0, 0), Y90);
        var product = a.Multiply(b);
        Assert.Equal("a", product.ID);
        Assert.Null(product.Parent);
        MathAssert.Near(new MVector3(6, 0, 0), product.Position!, Tol);
        MathAssert.Near(a.Rotation!.Multiply(b.Rotation!), product.Rotation!, Tol);
    }

    [Fact]
    public void LocalToGlobal_follows_parent_chain()
    {
        var world = Pose("body", new MVector3(10, 0, 0), Y90);
        var hand = Pose("hand", new MVector3(0, 1, 0), MQuaternionExtensions.Identity(), parent: "body");
        var cup = Pose("cup", new MVector3(0, 0, 2), MQuaternionExtensions.Identity(), parent: "hand");
        var scene = FakeScene.With(world, hand);
        var global = cup.LocalToGlobal(scene);
        // cup in hand (0,0,2) → hand frame (0,1,2) → body turned 90° about Y: (2,1,0) + (10,0,0).
        MathAssert.Near(new MVector3(12, 1, 0), global.Position!, Tol);
        MathAssert.SameRotation(Y90, global.Rotation!, Tol);
        Assert.Equal("cup", global.ID);
        MathAssert.Near(new MVector3(0, 0, 2), cup.Position!, 0, "input unchanged");
    }

    [Fact]
    public void LocalToGlobal_rejects_cycles()
    {
        var a = Pose("a", new MVector3(0, 0, 0), MQuaternionExtensions.Identity(), parent: "b");
        var b = Pose("b", new MVector3(0, 0, 0), MQuaternionExtensions.Identity(), parent: "a");
        Assert.Throws<ArgumentException>(() => a.LocalToGlobal(FakeScene.With(a, b)));
    }

    [Fact]
    public void Geometry_constraint_global_pose_uses_parent_object()
    {
        var table = Pose("table", new MVector3(0, 1, 0), Y90);
        var constraint = new MGeometryConstraint("table") { ParentToConstraint = Pose("c", new MVector3(0, 0, 0.5), MQuaternionExtensions.Identity()) };
        var scene = FakeScene.With(table);
        MathAssert.Near(new MVector3(0.5, 1, 0), constraint.GetGlobalPosition(scene)!, Tol);
        MathAssert.SameRotation(Y90, constraint.GetGlobalRotation(scene)!, Tol);

        var free = new MGeometryConstraint(string.Empty) { ParentToConstraint = Pose("c", new MVector3(1, 2, 3), Y90) };
        MathAssert.Near(new MVector3(1, 2, 3), free.GetGlobalPosition(scene)!, 0);
        Assert.Null(new MGeometryConstraint(string.Empty).GetGlobalPosition(scene));
        Assert.Null(new MGeometryConstraint(string.Empty).GetGlobalRotation(scene));
    }

    [Fact]
    public void Translation_and_rotation_constraints_read_interval_centres()
    {
        var limits = new MInterval3(new MInterval(1, 3), new MInterval(-1, 1), new MInterval(4, 4));
        var translation = new MTranslationConstraint(MTranslationConstraintType.BOX, limits);
        MathAssert.Near(new MVector3(2, 0, 4), translation.GetVector3(), 0);
        Assert.Equal(2, translation.X());
        Assert.Equal(0, translation.Y());
        Assert.Equal(4, translation.Z());
        Assert.Equal(2, limits.X());

        var rotation = new MRotationConstraint(new MInterval3(new MInterval(0, 0), new MInterval(80, 100), new MInterval(0, 0)));
        MathAssert.Near(new MVector3(0, 90, 0), rotation.GetVector3(), 0);
        MathAssert.Near(Y90, rotation.GetQuaternion(), Tol);
        Assert.Equal(90, rotation.Y());
    }

    [Fact]
    public void Path_constraint_lists_point_poses()
    {
        var withPose = new MGeometryConstraint(string.Empty) { ParentToConstraint = Pose("p0", new MVector3(1, 0, 0), Y90) };
        var withLimits = new MGeometryConstraint("obj")
        {
            TranslationConstraint = new MTranslationConstraint(MTranslationConstraintType.BOX, new MInterval3(new MInterval(2, 2), new MInterval(0, 0), new MInterval(1, 3))),
            RotationConstraint = new MRotationConstraint(new MInterval3(new MInterval(0, 0), new MInterval(90, 90), new MInterval(0, 0))),
        };
        var path = new MPathConstraint([withPose, withLimits]);
        var transforms = path.GetMTransformList();
        Assert.Equal(2, transforms.Count);
        Assert.Equal("p0", transforms[0].ID);
        MathAssert.Near(new MVector3(1, 0, 0), transforms[0].Position!, 0);
        Assert.NotSame(withPose.ParentToConstraint!.Position, transforms[0].Position);
        MathAssert.Near(new MVector3(2, 0, 2), transforms[1].Position!, 0);
        MathAssert.Near(Y90, transforms[1].Rotation!, Tol);
        Assert.Equal(2, path.GetMVector3List().Count);
        MathAssert.Near(Y90, path.GetMQuaternionList()[0], 0);
    }

    [Fact]
    public void Copy_and_clone_helpers_are_independent()
    {
        var values = new MAvatarPostureValues("a", [1, 2, 3]) { PartialJointList = [MJointType.Root] };
        var copy = values.Copy();
        copy.PostureData![0] = 99;
        Assert.Equal(1, values.PostureData![0]);
        Assert.Equal("a", copy.AvatarID);
        Assert.Null(copy.PartialJointList);

        var joint = new MJoint("j", MJointType.LeftElbow, new MVector3(0, 1, 0), Y90) { Channels = [MChannel.WRotation], Parent = "p" };
        var jointCopy = joint.Clone();
        jointCopy.Position!.X = 5;
        jointCopy.Channels!.Add(MChannel.XRotation);
        Assert.Equal(0, joint.Position!.X);
        Assert.Single(joint.Channels!);
        Assert.Equal("p", jointCopy.Parent);

        var t = Pose("t", new MVector3(1, 2, 3), Y90, parent: "q");
        var tCopy = t.Clone();
        tCopy.Rotation!.W = 0;
        Assert.Equal(Y90.W, t.Rotation!.W);
        Assert.Equal("q", tCopy.Parent);

        var names = new Dictionary<string, MJointType>(StringComparer.Ordinal) { ["hip_l"] = MJointType.LeftHip, ["knee_l"] = MJointType.LeftKnee };
        Assert.Equal("hip_l", names.Invert()[MJointType.LeftHip]);

        var avatar = new MAvatar("id", "name", new MAvatarDescription("id", null), values) { SceneObjects = ["x"] };
        var avatarCopy = avatar.Clone();
        Assert.Same(avatar.Description, avatarCopy.Description);
        avatarCopy.SceneObjects!.Add("y");
        Assert.Single(avatar.SceneObjects!);
    }
}
