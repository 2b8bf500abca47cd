using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Colliders;
using MMIServices.CollisionDetection.Geometry;
using MMIStandard;
using static CollisionDetection.Tests.Scene;

namespace CollisionDetection.Tests.Colliders;

public class ColliderGeometryTests
{
    [Fact]
    public void Position_offset_is_in_the_objects_rotated_frame()
    {
        // Turning 90° about Y maps local +Z onto world +X.
        var part = Assert.Single(ColliderGeometry.ToParts(Sphere(0.5).WithOffset(0, 0, 1), At(1, 0, 0, Yaw(90))));
        Assert.Equal(ShapeKind.Sphere, part.Shape.Kind);
        Assert.Equal(2.0, part.Shape.Center.X, 1e-12);
        Assert.Equal(0.0, part.Shape.Center.Z, 1e-12);
        Assert.False(part.IsApproximation);
    }

    [Fact]
    public void Rotation_offset_turns_the_box_relative_to_the_object()
    {
        var part = Assert.Single(ColliderGeometry.ToParts(Box(2, 1, 1).WithOffset(0, 0, 0, Yaw(90)), At(0, 0, 0)));
        var bounds = part.Shape.Bounds;
        Assert.Equal(0.5, bounds.Max.X, 1e-12);
        Assert.Equal(1.0, bounds.Max.Z, 1e-12);
    }

    [Fact]
    public void Box_size_is_the_full_edge_length_and_a_mirrored_size_counts_as_positive()
    {
        var part = Assert.Single(ColliderGeometry.ToParts(Box(-1, 2, 3), At(0, 0, 0)));
        Assert.Equal(new Vector3D(0.5, 1, 1.5), part.Shape.HalfExtents);
    }

    [Fact]
    public void Capsule_height_includes_the_caps_and_follows_the_main_axis()
    {
        var upright = Assert.Single(ColliderGeometry.ToParts(Capsule(0.5, 2), At(0, 1, 0))).Shape;
        Assert.Equal(new Vector3D(0, 0.5, 0), upright.SegmentStart);
        Assert.Equal(new Vector3D(0, 1.5, 0), upright.SegmentEnd);
        Assert.Equal(2.0, upright.Bounds.Size.Y, 1e-12);

        var lying = Assert.Single(ColliderGeometry.ToParts(Capsule(0.25, 1.5, new MVector3(2, 0, 0)), At(0, 0, 0))).Shape;
        Assert.Equal(-0.5, lying.SegmentStart.X, 1e-12);
        Assert.Equal(0.5, lying.SegmentEnd.X, 1e-12);

        var stubby = Assert.Single(ColliderGeometry.ToParts(Capsule(0.5, 0.6), At(0, 0, 0))).Shape;
        Assert.Equal(stubby.SegmentStart, stubby.SegmentEnd);
        Assert.Equal(0.5, stubby.Radius);
    }

    [Fact]
    public void Nested_colliders_are_placed_relative_to_their_parent_collider()
    {
        var child = Sphere(0.1, "child").WithOffset(1, 0, 0);
        var parent = Box(0.2, 0.2, 0.2, "parent").WithOffset(0, 0, 1, Yaw(90));
        parent.Colliders = [child];
        var parts = ColliderGeometry.ToParts(parent, At(0, 0, 0));
        Assert.Equal(2, parts.Count);
        Assert.Equal("parent", parts[0].ColliderId);
        var sphere = parts[1];
        Assert.Equal("child", sphere.ColliderId);

        // The parent's frame is at (0, 0, 1) turned 90° about Y, so the child's local +X points to world −Z.
        Assert.Equal(0.0, sphere.Shape.Center.X, 1e-12);
        Assert.Equal(0.0, sphere.Shape.Center.Z, 1e-12);
    }

    [Fact]
    public void Cylinders_cones_and_meshes_become_their_bounding_boxes()
    {
        var cylinder = new MCollider("cyl", MColliderType.Cylinder) { CylinderColliderProperties = new MCylinderColliderProperties(0.3, 1.0) };
        var part = Assert.Single(ColliderGeometry.ToParts(cylinder, At(0, 0.5, 0)));
        Assert.True(part.IsApproximation);
        Assert.Equal(new Vector3D(0.3, 0.5, 0.3), part.Shape.HalfExtents);

        var cone = new MCollider("cone", MColliderType.Cone) { ConeColliderProperties = new MConeColliderProperties(0.2, 0.4) };
        Assert.Equal(new Vector3D(0.2, 0.2, 0.2), Assert.Single(ColliderGeometry.ToParts(cone, At(0, 0, 0))).Shape.HalfExtents);

        var mesh = new MCollider("mesh", MColliderType.Mesh)
        {
            MeshColliderProperties = new MMeshColliderProperties([new MVector3(0, 0, 0), new MVector3(1, 0, 0), new MVector3(0, 2, 3)], [0, 1, 2]),
        };
        var box = Assert.Single(ColliderGeometry.ToParts(mesh, At(10, 0, 0))).Shape;
        Assert.Equal(new Vector3D(10.5, 1, 1.5), box.Center);
        Assert.Equal(new Vector3D(0.5, 1, 1.5), box.HalfExtents);
    }

    [Fact]
    public void Custom_is_a_group_of_its_children_and_refused_without_them()
    {
        Assert.Equal(2, ColliderGeometry.ToParts(Group("g", Sphere(0.1), Box(1, 1, 1)), At(0, 0, 0)).Count);
        var e = Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(new MCollider("c", MColliderType.Custom), At(0, 0, 0)));
        Assert.Equal(ColliderError.UnsupportedType, e.Error);
        Assert.Contains("Custom", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void An_unknown_type_value_is_refused_naming_the_value()
    {
        var e = Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(new MCollider("x", (MColliderType)42), At(0, 0, 0)));
        Assert.Equal(ColliderError.UnsupportedType, e.Error);
        Assert.Contains("42", e.Message, StringComparison.Ordinal);
        Assert.Equal("x", e.ColliderId);
    }

    [Theory]
    [InlineData(double.NaN, 0, 0, 0, 0, 0, 1, ColliderError.NonFiniteValue)]
    [InlineData(0, double.PositiveInfinity, 0, 0, 0, 0, 1, ColliderError.NonFiniteValue)]
    [InlineData(0, 0, 0, double.NaN, 0, 0, 1, ColliderError.NonFiniteValue)]
    [InlineData(0, 0, 0, 0, 0, 0, 0, ColliderError.InvalidRotation)]
    public void Bad_transforms_are_refused(double x, double y, double z, double qx, double qy, double qz, double qw, ColliderError expected)
    {
        var transform = new MTransform("t", new MVector3(x, y, z), new MQuaternion(qx, qy, qz, qw));
        Assert.Equal(expected, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(Sphere(1), transform)).Error);
    }

    [Fact]
    public void Missing_pieces_and_negative_sizes_are_refused()
    {
        Assert.Equal(ColliderError.MissingTransform, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(Sphere(1), null!)).Error);
        Assert.Equal(ColliderError.MissingTransform, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(Sphere(1), new MTransform { ID = "t", Position = new MVector3(0, 0, 0) })).Error);
        Assert.Equal(ColliderError.MissingCollider, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(null!, At(0, 0, 0))).Error);
        Assert.Equal(ColliderError.MissingProperties, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(new MCollider("b", MColliderType.Box), At(0, 0, 0))).Error);
        Assert.Equal(ColliderError.InvalidSize, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(Sphere(-0.1), At(0, 0, 0))).Error);
        Assert.Equal(ColliderError.InvalidMainAxis, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(Capsule(0.1, 1, new MVector3(0, 0, 0)), At(0, 0, 0))).Error);
        Assert.Equal(ColliderError.NonFiniteValue, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(Box(1, double.NaN, 1), At(0, 0, 0))).Error);
        var badMesh = new MCollider("m", MColliderType.Mesh) { MeshColliderProperties = new MMeshColliderProperties([new MVector3(0, 0, 0)], [0, 0, 5]) };
        Assert.Equal(ColliderError.InvalidMesh, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(badMesh, At(0, 0, 0))).Error);
        var withNullChild = Group("g", Sphere(1));
        withNullChild.Colliders.Add(null!);
        Assert.Equal(ColliderError.MissingCollider, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(withNullChild, At(0, 0, 0))).Error);
    }

    [Fact]
    public void Too_deep_and_cyclic_trees_are_refused()
    {
        var root = Group("level0", Sphere(0.1));
        var node = root;
        for (var i = 1; i <= ColliderGeometry.MaxNestingDepth + 1; i++)
        {
            var next = Group("level" + i, Sphere(0.1));
            node.Colliders.Add(next);
            node = next;
        }

        Assert.Equal(ColliderError.TooDeep, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(root, At(0, 0, 0))).Error);

        var cycle = Group("cycle", Sphere(0.1));
        cycle.Colliders.Add(cycle);
        Assert.Equal(ColliderError.TooDeep, Assert.Throws<ColliderException>(() => ColliderGeometry.ToParts(cycle, At(0, 0, 0))).Error);
    }
}
