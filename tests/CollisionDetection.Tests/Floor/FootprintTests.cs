using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Floor;
using MMIServices.CollisionDetection.Geometry;
using MMIStandard;
using static CollisionDetection.Tests.Scene;

namespace CollisionDetection.Tests.Floor;

public class FootprintTests
{
    private static readonly FloorBand Person = new(0.05, 1.75);

    [Fact]
    public void An_upright_box_turned_about_y_covers_its_turned_rectangle()
    {
        var box = ConvexShape.Box(new Vector3D(1, 0.4, 2), Yaw(30), new Vector3D(0.5, 0.4, 0.25));
        var footprint = Footprint.Of(box, Person)!;
        Assert.Equal(FootprintKind.Polygon, footprint.Kind);
        Assert.Equal(4, footprint.Vertices.Count);

        // Distances from the box's own frame: a point 0.3 m beyond the long side, one beyond a corner.
        var q = Yaw(30);
        Vector2D World(double x, double z)
        {
            var w = new Vector3D(1, 0, 2) + (q * new Vector3D(x, 0, z));
            return new Vector2D(w.X, w.Z);
        }

        Assert.Equal(0.3, footprint.DistanceTo(World(0.1, 0.55)), 1e-12);
        Assert.Equal(0.5, footprint.DistanceTo(World(0.8, 0.65)), 1e-12);
        Assert.Equal(0.0, footprint.DistanceTo(World(0.2, -0.1)));
    }

    [Fact]
    public void A_table_top_is_an_obstacle_a_ceiling_lamp_and_the_floor_are_not()
    {
        var tableTop = ConvexShape.Box(new Vector3D(0, 0.735, 0), QuaternionD.Identity, new Vector3D(0.6, 0.015, 0.4));
        Assert.NotNull(Footprint.Of(tableTop, Person));

        var lamp = ConvexShape.Sphere(new Vector3D(0, 2.5, 0), 0.2);
        Assert.Null(Footprint.Of(lamp, Person));

        var floor = ConvexShape.Box(new Vector3D(0, -0.05, 0), QuaternionD.Identity, new Vector3D(10, 0.05, 10));
        Assert.Null(Footprint.Of(floor, Person));
        Assert.Null(Footprint.Of(floor, new FloorBand(0, 1.75)));

        var mat = ConvexShape.Box(new Vector3D(0, 0.01, 0), QuaternionD.Identity, new Vector3D(1, 0.01, 1));
        Assert.Null(Footprint.Of(mat, Person));

        var shelfAboveHead = ConvexShape.Box(new Vector3D(0, 1.8, 0), QuaternionD.Identity, new Vector3D(1, 0.05, 0.2));
        Assert.Null(Footprint.Of(shelfAboveHead, Person));
    }

    [Fact]
    public void A_sphere_whose_cap_reaches_into_the_band_covers_the_caps_circle()
    {
        // Centre 0.3 m above the band's top, radius 0.5: the cut at 1.75 m is a circle of radius 0.4.
        var footprint = Footprint.Of(ConvexShape.Sphere(new Vector3D(2, 2.05, 1), 0.5), Person)!;
        Assert.Equal(0.4, footprint.Radius, 1e-12);
        Assert.Equal(0.1, footprint.DistanceTo(new Vector2D(2.5, 1)), 1e-12);
    }

    [Fact]
    public void Vertical_and_lying_capsules_give_discs_and_stadiums()
    {
        var pillar = Footprint.Of(ConvexShape.Capsule(new Vector3D(0, 0.2, 0), new Vector3D(0, 3, 0), 0.2), Person)!;
        Assert.Equal(0.2, pillar.Radius, 1e-12);
        Assert.Equal(0.8, pillar.DistanceTo(new Vector2D(1, 0)), 1e-12);

        var pipe = Footprint.Of(ConvexShape.Capsule(new Vector3D(-1, 0.3, 0), new Vector3D(1, 0.3, 0), 0.1), Person)!;
        Assert.Equal(0.4, pipe.DistanceTo(new Vector2D(0, 0.5)), 1e-12);
        Assert.Equal(0.9, pipe.DistanceTo(new Vector2D(2, 0)), 1e-12);

        // A pipe lying on the floor below the clearance reaches the band with a thin slice only.
        var low = Footprint.Of(ConvexShape.Capsule(new Vector3D(-1, 0.0, 0), new Vector3D(1, 0.0, 0), 0.06), Person)!;
        Assert.Equal(Math.Sqrt((0.06 * 0.06) - (0.05 * 0.05)), low.Radius, 1e-12);
    }

    [Fact]
    public void A_tilted_box_footprint_contains_every_point_of_the_box_inside_the_band_and_no_more()
    {
        var box = ConvexShape.Box(new Vector3D(0, 1.6, 0), AboutX(35) * Yaw(20), new Vector3D(0.6, 0.3, 0.4));
        var footprint = Footprint.Of(box, Person)!;
        var random = new Random(4);
        var q = box.Rotation;
        var nearest = double.PositiveInfinity;
        foreach (var _ in Enumerable.Range(0, 20000))
        {
            var local = new Vector3D(((random.NextDouble() * 2) - 1) * 0.6, ((random.NextDouble() * 2) - 1) * 0.3, ((random.NextDouble() * 2) - 1) * 0.4);
            var p = box.Center + (q * local);
            if (p.Y < Person.Bottom || p.Y > Person.Top)
            {
                continue;
            }

            Assert.Equal(0.0, footprint.DistanceTo(new Vector2D(p.X, p.Z)), 1e-12);
            nearest = Math.Min(nearest, footprint.Vertices.Min(v => Vector2D.Distance(v, new Vector2D(p.X, p.Z))));
        }

        // The corners of the footprint are corners of the cut solid, so the samples come close to one of them.
        Assert.True(nearest < 0.05);
        foreach (var corner in footprint.Vertices)
        {
            var onBox = ShapeQueries.ClosestPoint(box, new Vector3D(corner.X, Math.Clamp(box.Center.Y, Person.Bottom, Person.Top), corner.Z));
            Assert.True(new Vector2D(onBox.X - corner.X, onBox.Z - corner.Z).Length < 0.35, "a footprint corner far from the box");
        }
    }

    [Fact]
    public void Segment_distance_to_a_polygon_is_zero_when_crossing()
    {
        var square = Footprint.ConvexHull([new Vector2D(0, 0), new Vector2D(1, 0), new Vector2D(1, 1), new Vector2D(0, 1), new Vector2D(0.5, 0.5)]);
        Assert.Equal(4, square.Vertices.Count);
        Assert.Equal(0.0, square.DistanceToSegment(new Vector2D(-1, 0.5), new Vector2D(2, 0.5)));
        Assert.Equal(0.5, square.DistanceToSegment(new Vector2D(-1, 1.5), new Vector2D(2, 1.5)), 1e-12);
        Assert.Equal(Math.Sqrt(0.5), square.DistanceToSegment(new Vector2D(3, 0), new Vector2D(0, 3)), 1e-12);
        var segment = Footprint.ConvexHull([new Vector2D(0, 0), new Vector2D(1, 1), new Vector2D(2, 2)]);
        Assert.Equal(FootprintKind.Stadium, segment.Kind);
        Assert.Equal(Math.Sqrt(2), segment.DistanceTo(new Vector2D(2, 0)), 1e-12);
    }

    [Fact]
    public void Scene_objects_become_obstacles_by_the_height_rule_and_bad_objects_are_named()
    {
        var table = new MSceneObject("t1", "Table", At(0, 0.735, 0)) { Collider = Box(1.2, 0.03, 0.8) };
        var lamp = new MSceneObject("l1", "Lamp", At(0, 2.5, 0)) { Collider = Sphere(0.2) };
        var marker = new MSceneObject("m1", "WalkTarget", At(1, 0, 0));
        var scene = FloorScene.Build([table, lamp, marker], Person);
        Assert.Equal("t1", Assert.Single(scene.Obstacles).ObjectId);
        Assert.Equal(2, scene.Solids.Count);
        Assert.Equal(1, scene.ObjectsWithoutCollider);
        Assert.Empty(FloorScene.Build(null, Person).Obstacles);

        var broken = new MSceneObject("b1", "Broken", At(double.NaN, 0, 0)) { Collider = Sphere(0.2) };
        var e = Assert.Throws<MMIServices.CollisionDetection.Colliders.ColliderException>(() => FloorScene.Build([table, broken], Person));
        Assert.Contains("'b1'", e.Message, StringComparison.Ordinal);
        Assert.Contains("sceneObjects[1]", e.Message, StringComparison.Ordinal);
        Assert.Throws<ArgumentException>(() => FloorScene.Build([table, null!], Person));
    }

    [Fact]
    public void Index_finds_what_a_scan_of_all_obstacles_finds()
    {
        var random = new Random(8);
        var obstacles = new List<FloorObstacle>();
        for (var i = 0; i < 3000; i++)
        {
            var c = new Vector3D(random.NextDouble() * 40, 0.5, random.NextDouble() * 40);
            var shape = i % 50 == 0
                ? ConvexShape.Box(c, Yaw(random.Next(360)), new Vector3D(5, 0.5, 0.2))
                : ConvexShape.Sphere(c, 0.05 + (random.NextDouble() * 0.3));
            obstacles.Add(new FloorObstacle("o" + i, "", new MMIServices.CollisionDetection.Colliders.ColliderPart(shape, "", MColliderType.Sphere, false), Footprint.Of(shape, Person)!));
        }

        var index = new FloorIndex(obstacles);
        for (var k = 0; k < 1000; k++)
        {
            var p = new Vector2D((random.NextDouble() * 44) - 2, (random.NextDouble() * 44) - 2);
            var (found, distance) = index.Nearest(p, 1.0);
            var scan = obstacles.Select(o => o.Footprint.DistanceTo(p)).Min();
            if (scan <= 1.0)
            {
                Assert.NotNull(found);
                Assert.Equal(scan, distance, 1e-12);
            }
            else
            {
                Assert.Null(found);
            }

            var q = p + new Vector2D((random.NextDouble() * 4) - 2, (random.NextDouble() * 4) - 2);
            var blocked = obstacles.Any(o => o.Footprint.DistanceToSegment(p, q) < 0.3);
            Assert.Equal(blocked, index.FirstCloserThan(p, q, 0.3) is not null);

            var area = Rect2D.Around(p, q);
            var listed = new List<FloorObstacle>();
            index.Query(area, listed);
            Assert.Equal(obstacles.Count(o => o.Footprint.Bounds.Intersects(area)), listed.Count);
            Assert.Equal(listed.Count, listed.Distinct().Count());
        }
    }
}
