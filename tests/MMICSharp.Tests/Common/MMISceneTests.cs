using MMICSharp.Common;
using MMICSharp.Common.Communication;
using MMIStandard;

namespace MMICSharp.Tests.Common;

public class MMISceneTests
{
    private static MSceneObject Box(string id, double x = 0, string? name = null)
    {
        return new MSceneObject(id, name ?? id, new MTransform(id, new MVector3(x, 0, 0), new MQuaternion(0, 0, 0, 1)));
    }

    private static MAvatar Avatar(string id, double x)
    {
        var values = new List<double> { x, 0, 0, 1, 0, 0, 0 };
        return new MAvatar(id, "Avatar " + id, new MAvatarDescription(id, new MAvatarPosture(id, new List<MJoint>())), new MAvatarPostureValues(id, values));
    }

    [Fact]
    public void Added_objects_and_avatars_can_be_queried()
    {
        var scene = new MMIScene();
        var response = scene.Apply(new MSceneUpdate
        {
            AddedSceneObjects = new List<MSceneObject> { Box("a", 0), Box("b", 5, "Bee") },
            AddedAvatars = new List<MAvatar> { Avatar("w1", 1) },
        });

        Assert.True(response.Successful);
        Assert.Equal(new[] { "a", "b" }, scene.GetSceneObjects().Select(o => o.ID), StringComparer.Ordinal);
        Assert.Equal("b", scene.GetSceneObjectByName("Bee").ID);
        Assert.Equal(5, scene.GetTransformByID("b").Position!.X);
        Assert.Null(scene.GetSceneObjectByID("missing"));
        Assert.Equal(new[] { "a" }, scene.GetSceneObjectsInRange(new MVector3(0.5, 0, 0), 1).Select(o => o.ID), StringComparer.Ordinal);
        Assert.Equal("w1", scene.GetAvatarByName("Avatar w1").ID);
        Assert.Single(scene.GetAvatarsInRange(new MVector3(0, 0, 0), 1.5));
        Assert.Empty(scene.GetAvatarsInRange(new MVector3(0, 0, 0), 0.5));
    }

    [Fact]
    public void Every_part_of_an_object_update_is_applied()
    {
        var scene = new MMIScene();
        var box = Box("a");
        box.Properties = new Dictionary<string, string>(StringComparer.Ordinal) { ["colour"] = "red", ["weight"] = "2" };
        scene.Apply(new MSceneUpdate { AddedSceneObjects = new List<MSceneObject> { box, Box("table") } });

        var collider = new MCollider("col", MColliderType.Sphere) { SphereColliderProperties = new MSphereColliderProperties(0.2) };
        var mesh = new MMesh("mesh", new List<MVector3> { new(0, 0, 0) }, new List<int> { 0, 0, 0 });
        var response = scene.Apply(new MSceneUpdate
        {
            ChangedSceneObjects = new List<MSceneObjectUpdate>
            {
                new()
                {
                    ID = "a",
                    Name = "Box",
                    Transform = new MTransformUpdate { Position = new List<double> { 1, 2, 3 }, Rotation = new List<double> { 0, 1, 0, 0 }, Parent = "table" },
                    Collider = collider,
                    Mesh = mesh,
                    PhysicsProperties = new MPhysicsProperties(3.5, new List<double> { 0, 0, 0 }),
                    HandPoses = new List<MHandPose> { new(new List<MJoint>()) },
                    Properties = new List<MPropertyUpdate> { new("colour") { Value = "blue" }, new("weight"), new("new") { Value = "x" } },
                    Attachments = new List<MAttachment> { new("table", "a") },
                    Constraints = new List<MConstraint> { new("grip") },
                },
            },
        });

        Assert.True(response.Successful);
        var changed = scene.GetSceneObjectByID("a");
        Assert.Equal("Box", changed.Name);
        Assert.Equal((1.0, 2.0, 3.0), (changed.Transform.Position!.X, changed.Transform.Position.Y, changed.Transform.Position.Z));
        Assert.Equal(1, changed.Transform.Rotation!.Y);
        Assert.Equal("table", changed.Transform.Parent);
        Assert.Same(collider, scene.GetColliderById("col"));
        Assert.Same(mesh, scene.GetMeshByID("a"));
        Assert.Equal(3.5, changed.PhysicsProperties!.Mass);
        Assert.Single(scene.GetHandPoses("a"));
        Assert.Equal(new Dictionary<string, string>(StringComparer.Ordinal) { ["colour"] = "blue", ["new"] = "x" }, changed.Properties);
        Assert.Single(scene.GetAttachmentsByID("table"));
        Assert.Equal("grip", changed.Constraints!.Single().ID);
    }

    [Fact]
    public void Avatar_updates_and_removals_are_applied()
    {
        var scene = new MMIScene();
        scene.Apply(new MSceneUpdate { AddedAvatars = new List<MAvatar> { Avatar("w1", 0), Avatar("w2", 0) } });

        var posture = new MAvatarPostureValues("w1", new List<double> { 9, 0, 0, 1, 0, 0, 0 });
        scene.Apply(new MSceneUpdate
        {
            ChangedAvatars = new List<MAvatarUpdate>
            {
                new() { ID = "w1", PostureValues = posture, SceneObjects = new List<string> { "a" }, Properties = new List<MPropertyUpdate> { new("role") { Value = "worker" } } },
            },
            RemovedAvatars = new List<string> { "w2" },
        });

        var avatar = scene.GetAvatarByID("w1");
        Assert.Same(posture, avatar.PostureValues);
        Assert.Equal(new[] { "a" }, avatar.SceneObjects, StringComparer.Ordinal);
        Assert.Equal("worker", avatar.Properties!["role"]);
        Assert.Null(scene.GetAvatarByID("w2"));
    }

    [Fact]
    public void Unknown_ids_are_reported_and_the_rest_of_the_update_is_still_applied()
    {
        var scene = new MMIScene();
        var response = scene.Apply(new MSceneUpdate
        {
            AddedSceneObjects = new List<MSceneObject> { Box("a") },
            ChangedSceneObjects = new List<MSceneObjectUpdate> { new() { ID = "ghost", Name = "x" } },
            RemovedSceneObjects = new List<string> { "nobody" },
        });

        Assert.False(response.Successful);
        Assert.Contains(response.LogData!, line => line.Contains("'ghost'", StringComparison.Ordinal));
        Assert.Contains(response.LogData!, line => line.Contains("'nobody'", StringComparison.Ordinal));
        Assert.NotNull(scene.GetSceneObjectByID("a"));
    }

    [Fact]
    public void Malformed_transform_deltas_are_reported_not_thrown()
    {
        var scene = new MMIScene();
        scene.Apply(new MSceneUpdate { AddedSceneObjects = new List<MSceneObject> { Box("a", 4) } });
        var response = scene.Apply(new MSceneUpdate
        {
            ChangedSceneObjects = new List<MSceneObjectUpdate> { new() { ID = "a", Transform = new MTransformUpdate { Position = new List<double> { 1 } } } },
        });

        Assert.False(response.Successful);
        Assert.Equal(4, scene.GetTransformByID("a").Position!.X);
    }

    [Fact]
    public void Removing_and_re_adding_in_one_update_replaces_the_object()
    {
        var scene = new MMIScene();
        scene.Apply(new MSceneUpdate { AddedSceneObjects = new List<MSceneObject> { Box("a", 1) } });
        scene.Apply(new MSceneUpdate { RemovedSceneObjects = new List<string> { "a" }, AddedSceneObjects = new List<MSceneObject> { Box("a", 2) } });
        Assert.Equal(2, scene.GetTransformByID("a").Position!.X);
        Assert.Single(scene.GetSceneObjects());
    }

    [Fact]
    public void History_keeps_the_last_updates_and_changes_are_the_last_one()
    {
        var scene = new MMIScene { HistoryBufferSize = 3 };
        MSceneUpdate? last = null;
        for (var i = 0; i < 5; i++)
        {
            last = new MSceneUpdate { AddedSceneObjects = new List<MSceneObject> { Box("o" + i) } };
            scene.Apply(last);
        }

        Assert.Equal(5, scene.FrameID);
        Assert.Equal(new[] { 3, 4, 5 }, scene.SceneHistory.Select(h => h.Item1));
        Assert.Null(scene.GetSceneUpdate(1));
        Assert.Same(last, scene.GetSceneUpdate(5));
        Assert.Same(last, scene.GetSceneChanges());
    }

    [Fact]
    public void Deep_copies_do_not_share_objects_with_the_caller()
    {
        var scene = new MMIScene();
        var box = Box("a", 1);
        scene.Apply(new MSceneUpdate { AddedSceneObjects = new List<MSceneObject> { box } }, deepCopy: true);
        box.Transform.Position!.X = 99;
        Assert.Equal(1, scene.GetTransformByID("a").Position!.X);
    }

    [Fact]
    public void Attachments_are_walked_recursively_in_both_directions()
    {
        var scene = new MMIScene();
        var hand = Box("hand");
        hand.Attachments = new List<MAttachment> { new("hand", "cup") };
        var cup = Box("cup");
        cup.Attachments = new List<MAttachment> { new("cup", "spoon") };
        scene.Apply(new MSceneUpdate { AddedSceneObjects = new List<MSceneObject> { hand, cup, Box("spoon") } });

        Assert.Equal(new[] { "cup", "spoon" }, scene.GetAttachmentsChildrenRecursive("hand").Select(a => a.Child), StringComparer.Ordinal);
        Assert.Equal(new[] { "cup", "hand" }, scene.GetAttachmentsParentsRecursive("spoon").Select(a => a.Parent), StringComparer.Ordinal);
        Assert.Equal(2, scene.GetAttachmentsByName("cup").Count);
    }

    [Fact]
    public void Full_scene_copies_into_another_scene_and_survives_the_wire_format()
    {
        var scene = new MMIScene();
        scene.Apply(new MSceneUpdate
        {
            AddedSceneObjects = new List<MSceneObject> { Box("a", 1) },
            AddedAvatars = new List<MAvatar> { Avatar("w1", 2) },
        });

        var copy = new MMIScene();
        copy.CopyScene(scene);
        Assert.Equal(1, copy.GetTransformByID("a").Position!.X);
        Assert.NotSame(scene.GetSceneObjectByID("a"), copy.GetSceneObjectByID("a"));

        var bytes = scene.GetData(MMIScene.CompactDataFormat, "");
        var decoded = ThriftSerialization.FromBytes<MSceneUpdate>(bytes);
        Assert.Equal(scene.GetFullScene(), decoded);
        Assert.Throws<NotSupportedException>(() => scene.GetData("fbx", ""));
    }

    [Fact]
    public void A_null_update_is_refused_and_clear_empties_the_scene()
    {
        var scene = new MMIScene();
        Assert.False(scene.Apply(null!).Successful);
        scene.Apply(new MSceneUpdate { AddedSceneObjects = new List<MSceneObject> { Box("a") } });
        scene.Clear();
        Assert.Empty(scene.GetSceneObjects());
        Assert.Equal(0, scene.FrameID);
    }
}
