using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Geometry;

namespace CollisionDetection.Tests.Geometry;

public class ShapeQueriesTests
{
    private const double Exact = 1e-12;
    private static readonly double HalfDiagonal = Math.Sqrt(2) / 2;

    private static ConvexShape UnitCube(double x = 0, double y = 0, double z = 0, QuaternionD? rotation = null) =>
        ConvexShape.Box(new Vector3D(x, y, z), rotation ?? QuaternionD.Identity, new Vector3D(0.5, 0.5, 0.5));

    [Fact]
    public void Separated_spheres_have_the_gap_between_their_surfaces_as_distance()
    {
        var a = ConvexShape.Sphere(new Vector3D(0, 0, 0), 0.5);
        var b = ConvexShape.Sphere(new Vector3D(3, 4, 0), 1.5);
        Assert.Equal(3.0, ShapeQueries.Distance(a, b), Exact);
        Assert.False(ShapeQueries.Overlaps(a, b));
        Assert.Equal(Penetration.None, ShapeQueries.Penetrate(a, b));
    }

    [Fact]
    public void Touching_spheres_do_not_collide()
    {
        var a = ConvexShape.Sphere(new Vector3D(0, 1, 0), 0.25);
        var b = ConvexShape.Sphere(new Vector3D(0, 1.5, 0), 0.25);
        Assert.Equal(0.0, ShapeQueries.Distance(a, b), Exact);
        Assert.False(ShapeQueries.Overlaps(a, b));
        Assert.Equal(0.0, ShapeQueries.Penetrate(a, b).Depth);
    }

    [Fact]
    public void Deep_spheres_are_pushed_apart_along_the_line_of_their_centres_away_from_b()
    {
        var a = ConvexShape.Sphere(new Vector3D(0.2, 0, 0), 0.5);
        var b = ConvexShape.Sphere(new Vector3D(0, 0, 0), 0.5);
        var p = ShapeQueries.Penetrate(a, b);
        Assert.Equal(0.8, p.Depth, Exact);
        Assert.Equal(1.0, p.Direction.X, Exact);
        Assert.Equal(0.0, ShapeQueries.Distance(a.Translated(p.Vector), b), 1e-12);
        Assert.False(ShapeQueries.Overlaps(a.Translated(p.Vector), b));
    }

    [Fact]
    public void Concentric_spheres_need_the_sum_of_their_radii()
    {
        var a = ConvexShape.Sphere(new Vector3D(1, 1, 1), 0.3);
        var b = ConvexShape.Sphere(new Vector3D(1, 1, 1), 0.2);
        var p = ShapeQueries.Penetrate(a, b);
        Assert.Equal(0.5, p.Depth, Exact);
        Assert.Equal(1.0, p.Direction.Length, Exact);
        Assert.False(ShapeQueries.Overlaps(a.Translated(p.Vector), b));
    }

    [Fact]
    public void Axis_aligned_boxes_overlapping_by_ten_centimetres_push_a_back_along_x()
    {
        var a = UnitCube();
        var b = UnitCube(0.9);
        var p = ShapeQueries.Penetrate(a, b);
        Assert.Equal(0.1, p.Depth, 1e-12);
        Assert.Equal(new Vector3D(-1, 0, 0), p.Direction);
        Assert.True(ShapeQueries.Overlaps(a, b));
    }

    [Fact]
    public void Boxes_sharing_a_face_touch_without_colliding()
    {
        Assert.False(ShapeQueries.Overlaps(UnitCube(), UnitCube(1)));
        Assert.Equal(0.0, ShapeQueries.Distance(UnitCube(), UnitCube(1)), Exact);
    }

    [Fact]
    public void Rotated_box_corner_into_a_face_has_the_corner_depth()
    {
        // B turned 45° about Y puts an edge at x = cx − √2/2; against A's face at x = 0.5 it reaches 5 cm in.
        var cx = 0.5 + HalfDiagonal - 0.05;
        var b = UnitCube(cx, 0, 0, Scene.Yaw(45));
        var p = ShapeQueries.Penetrate(UnitCube(), b);
        Assert.Equal(0.05, p.Depth, 1e-12);
        Assert.Equal(-1.0, p.Direction.X, 1e-12);
    }

    [Fact]
    public void Rotated_boxes_touching_edge_to_face_and_apart_by_twenty_centimetres()
    {
        var touching = UnitCube(0.5 + HalfDiagonal, 0, 0, Scene.Yaw(45));
        Assert.False(ShapeQueries.Overlaps(UnitCube(), touching));
        Assert.Equal(0.0, ShapeQueries.Distance(UnitCube(), touching), 1e-12);

        var apart = UnitCube(0.5 + HalfDiagonal + 0.2, 0, 0, Scene.Yaw(45));
        Assert.Equal(0.2, ShapeQueries.Distance(UnitCube(), apart), 1e-12);
    }

    [Fact]
    public void Crossed_box_edges_meet_edge_to_edge()
    {
        // A turned 45° about Z has an edge along Z at x = √2/2; B turned 45° about Y an edge along Y at cx − √2/2.
        var a = UnitCube(0, 0, 0, Scene.AboutZ(45));
        Assert.Equal(0.1, ShapeQueries.Distance(a, UnitCube((2 * HalfDiagonal) + 0.1, 0, 0, Scene.Yaw(45))), 1e-12);

        var p = ShapeQueries.Penetrate(a, UnitCube((2 * HalfDiagonal) - 0.03, 0, 0, Scene.Yaw(45)));
        Assert.Equal(0.03, p.Depth, 1e-12);
        Assert.Equal(-1.0, p.Direction.X, 1e-12);
    }

    [Fact]
    public void Capsule_end_cap_against_a_sphere_above_it()
    {
        // Core from y = 0 to 1, radius 0.2: the cap reaches y = 1.2; the sphere of 0.15 at y = 1.3 reaches down to 1.15.
        var capsule = ConvexShape.Capsule(new Vector3D(0, 0, 0), new Vector3D(0, 1, 0), 0.2);
        var sphere = ConvexShape.Sphere(new Vector3D(0, 1.3, 0), 0.15);
        var p = ShapeQueries.Penetrate(capsule, sphere);
        Assert.Equal(0.05, p.Depth, 1e-12);
        Assert.Equal(-1.0, p.Direction.Y, 1e-12);

        var offAxis = ConvexShape.Sphere(new Vector3D(0.3, 1.4, 0), 0.1);
        Assert.Equal(0.5 - 0.3, ShapeQueries.Distance(capsule, offAxis), 1e-12);
    }

    [Fact]
    public void Capsule_end_cap_against_a_box_face()
    {
        // Core along X ending at x = 0.3, radius 0.2: the cap's tip is at x = 0.5, the cube's face at x = 0.5 + gap.
        var capsule = ConvexShape.Capsule(new Vector3D(-1, 0, 0), new Vector3D(0.3, 0, 0), 0.2);
        Assert.False(ShapeQueries.Overlaps(capsule, UnitCube(1.0)));
        Assert.Equal(0.0, ShapeQueries.Distance(capsule, UnitCube(1.0)), 1e-12);

        var p = ShapeQueries.Penetrate(capsule, UnitCube(0.99));
        Assert.Equal(0.01, p.Depth, 1e-12);
        Assert.Equal(-1.0, p.Direction.X, 1e-12);

        // The rounded cap against the cube's edge: the edge at (0.5, y, 0.5) of a cube at (1, 0, 1).
        var edge = ShapeQueries.Distance(capsule, UnitCube(1.0, 0, 1.0));
        Assert.Equal(Math.Sqrt((0.2 * 0.2) + (0.5 * 0.5)) - 0.2, edge, 1e-12);
    }

    [Fact]
    public void Capsule_through_a_box_leaves_through_the_nearest_side()
    {
        var box = ConvexShape.Box(Vector3D.Zero, QuaternionD.Identity, new Vector3D(0.5, 0.2, 0.5));
        var capsule = ConvexShape.Capsule(new Vector3D(-2, 0.05, 0), new Vector3D(2, 0.05, 0), 0.1);
        var p = ShapeQueries.Penetrate(capsule, box);
        Assert.Equal(0.2 - 0.05 + 0.1, p.Depth, 1e-12);
        Assert.Equal(1.0, p.Direction.Y, 1e-12);
        Assert.False(ShapeQueries.Overlaps(capsule.Translated(p.Vector), box));
    }

    [Fact]
    public void Sphere_deep_inside_a_box_leaves_through_the_nearest_face()
    {
        var sphere = ConvexShape.Sphere(new Vector3D(0.4, 0, 0.1), 0.05);
        var p = ShapeQueries.Penetrate(sphere, UnitCube());
        Assert.Equal(0.1 + 0.05, p.Depth, 1e-12);
        Assert.Equal(1.0, p.Direction.X, 1e-12);
    }

    [Fact]
    public void Crossing_capsules_separate_by_the_sum_of_their_radii_perpendicular_to_both()
    {
        var a = ConvexShape.Capsule(new Vector3D(-1, 0, 0), new Vector3D(1, 0, 0), 0.1);
        var b = ConvexShape.Capsule(new Vector3D(0, 0, -1), new Vector3D(0, 0, 1), 0.15);
        var p = ShapeQueries.Penetrate(a, b);
        Assert.Equal(0.25, p.Depth, 1e-12);
        Assert.Equal(1.0, Math.Abs(p.Direction.Y), 1e-12);
        Assert.Equal(0.0, ShapeQueries.Distance(a.Translated(p.Vector), b), 1e-12);
    }

    [Fact]
    public void Parallel_capsules_side_by_side()
    {
        var a = ConvexShape.Capsule(new Vector3D(0, 0, 0), new Vector3D(0, 2, 0), 0.3);
        var b = ConvexShape.Capsule(new Vector3D(0.5, 1, 0), new Vector3D(0.5, 3, 0), 0.3);
        var p = ShapeQueries.Penetrate(a, b);
        Assert.Equal(0.1, p.Depth, 1e-12);
        Assert.Equal(-1.0, p.Direction.X, 1e-12);
        Assert.Equal(0.4, ShapeQueries.Distance(a, b.Translated(new Vector3D(0.5, 0, 0))), 1e-12);
    }

    [Fact]
    public void Penetration_of_random_pairs_is_the_minimal_overlap_over_all_directions()
    {
        var random = new Random(20261218);
        var directions = Support.Directions(1000, 5).ToArray();
        var overlapping = 0;
        for (var k = 0; k < 300; k++)
        {
            var a = Support.RandomShape(random);
            var b = Support.RandomShape(random);
            var p = ShapeQueries.Penetrate(a, b);
            if (!p.IsOverlap)
            {
                // Not colliding: no direction may show a gap wider than the distance reported.
                var gap = -directions.Min(u => Support.Overlap(a, b, u));
                Assert.True(gap <= ShapeQueries.Distance(a, b) + 1e-9, $"pair {k}: a gap of {gap} along some direction exceeds the distance");
                continue;
            }

            overlapping++;

            // Moving A by −u·overlap(u) separates along u, so no direction may need less than the depth ...
            foreach (var u in directions)
            {
                Assert.True(Support.Overlap(a, b, u) >= p.Depth - 1e-9, $"pair {k}: overlap {Support.Overlap(a, b, u)} along {u} is below the depth {p.Depth}");
            }

            // ... and along the answer's own direction the overlap is exactly the depth.
            Assert.Equal(p.Depth, Support.Overlap(a, b, -p.Direction), 1e-9);
            Assert.Equal(1.0, p.Direction.Length, 1e-12);
            Assert.False(ShapeQueries.Overlaps(a.Translated(p.Vector), b), $"pair {k} still overlaps after the push");
        }

        Assert.True(overlapping > 80, $"only {overlapping} of the random pairs overlapped");
    }

    [Fact]
    public void Distance_of_random_pairs_matches_the_widest_separating_gap()
    {
        var random = new Random(77);
        var directions = Support.Directions(10000, 6).ToArray();
        var separated = 0;
        for (var k = 0; k < 100; k++)
        {
            var a = Support.RandomShape(random);
            var b = Support.RandomShape(random).Translated(new Vector3D(1.5, 0, 0));
            var d = ShapeQueries.Distance(a, b);
            var widestGap = directions.Max(u => -Support.Overlap(a, b, u));
            if (d == 0)
            {
                Assert.True(widestGap <= 1e-9, $"pair {k}: distance 0 but a gap of {widestGap} along some direction");
                continue;
            }

            separated++;

            // The gap along any direction is a lower bound, reached along the direction of the closest points;
            // 10,000 directions come within a few centimetres of it for shapes of this size.
            Assert.True(d >= widestGap - 1e-9, $"pair {k}: distance {d} below the gap {widestGap}");
            Assert.True(d <= widestGap + 0.05, $"pair {k}: distance {d} far above the widest gap {widestGap}");
            Assert.False(ShapeQueries.Overlaps(a, b));
        }

        Assert.True(separated > 30, $"only {separated} pairs were separated");
    }

    [Fact]
    public void Closest_point_and_segment_proximity()
    {
        var box = UnitCube();
        Assert.Equal(new Vector3D(0.5, 0.2, 0.5), ShapeQueries.ClosestPoint(box, new Vector3D(2, 0.2, 3)));
        Assert.Equal(1.5, ShapeQueries.DistanceToPoint(box, new Vector3D(2, 0.2, 0)), 1e-12);

        var through = ShapeQueries.ProximityToSegment(box, new Vector3D(-2, 0, 0), new Vector3D(2, 0, 0));
        Assert.Equal(0, through.Distance);
        Assert.Equal(1.5 / 4, through.SegmentParameter, 1e-12);

        var past = ShapeQueries.ProximityToSegment(ConvexShape.Sphere(new Vector3D(0, 1, 0), 0.5), new Vector3D(-1, 0, 0), new Vector3D(1, 0, 0));
        Assert.Equal(0.5, past.Distance, 1e-12);
        Assert.Equal(0.5, past.SegmentParameter, 1e-12);
        Assert.Equal(0.5, past.PointOnShape.Y, 1e-12);
    }

    [Fact]
    public void Shapes_refuse_non_finite_numbers_and_negative_sizes()
    {
        Assert.Throws<ArgumentException>(() => ConvexShape.Sphere(new Vector3D(double.NaN, 0, 0), 1));
        Assert.Throws<ArgumentException>(() => ConvexShape.Sphere(Vector3D.Zero, -1));
        Assert.Throws<ArgumentException>(() => ConvexShape.Capsule(Vector3D.Zero, new Vector3D(0, double.PositiveInfinity, 0), 1));
        Assert.Throws<ArgumentException>(() => ConvexShape.Box(Vector3D.Zero, new QuaternionD(0, 0, 0, 0), new Vector3D(1, 1, 1)));
        Assert.Throws<ArgumentException>(() => ConvexShape.Box(Vector3D.Zero, QuaternionD.Identity, new Vector3D(1, -1, 1)));
    }
}
