using MMICSharp.MMIStandard.Utils;
using MMIStandard;
using MMIStandard.Utils;

namespace MMICSharp.Tests.Instructions;

public class PropertiesAndSceneObjectFactoryTests
{
    [Fact]
    public void PropertiesCreator_pairs_keys_and_values()
    {
        var properties = PropertiesCreator.Create("TargetID", "t-1", "Hand", "Right");

        Assert.Equal(2, properties.Count);
        Assert.Equal("t-1", properties["TargetID"]);
        Assert.Equal("Right", properties["Hand"]);
        Assert.Empty(PropertiesCreator.Create());
    }

    [Fact]
    public void PropertiesCreator_rejects_odd_counts_duplicates_and_nulls()
    {
        Assert.Throws<ArgumentException>(() => PropertiesCreator.Create("a"));
        Assert.Throws<ArgumentException>(() => PropertiesCreator.Create("a", "1", "a", "2"));
        Assert.Throws<ArgumentException>(() => PropertiesCreator.Create("a", null!));
        Assert.Throws<ArgumentException>(() => PropertiesCreator.Create(null!, "1"));
    }

    [Fact]
    public void SceneObjectFactory_uses_one_guid_for_object_and_transform()
    {
        var position = new MVector3(1, 2, 3);
        var rotation = new MQuaternion(0, 0.7071, 0, 0.7071);
        var sceneObject = MSceneObjectFactory.CreateSceneObject("Table", position, rotation, "room");

        Assert.True(Guid.TryParse(sceneObject.ID, out _));
        Assert.Equal(sceneObject.ID, sceneObject.Transform!.ID);
        Assert.Equal("Table", sceneObject.Name);
        Assert.Equal("room", sceneObject.Transform.Parent);
        Assert.Equal(position, sceneObject.Transform.Position);
        Assert.NotSame(position, sceneObject.Transform.Position);
        Assert.Equal(rotation, sceneObject.Transform.Rotation);
    }

    [Fact]
    public void SceneObjectFactory_default_pose_is_origin_and_identity()
    {
        var first = MSceneObjectFactory.CreateSceneObject("A");
        var second = MSceneObjectFactory.CreateSceneObject("A");

        Assert.NotEqual(first.ID, second.ID, StringComparer.Ordinal);
        Assert.Equal(new MVector3(0, 0, 0), first.Transform!.Position);
        Assert.Equal(new MQuaternion(0, 0, 0, 1), first.Transform.Rotation);
        Assert.False(first.Transform.__isset.Parent);
    }
}
