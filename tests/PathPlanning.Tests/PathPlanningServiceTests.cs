using Microsoft.Extensions.Logging;
using MMICSharp.Common;
using MMICSharp.Common.Communication;
using MMIServices.CollisionDetection.Colliders;
using MMIServices.CollisionDetection.ServiceSupport;
using MMIServices.PathPlanning.Planning;
using MMIServices.PathPlanning.Service;
using MMIStandard;
using static PathPlanning.Tests.TestScene;

namespace PathPlanning.Tests;

public class PathPlanningServiceTests
{
    private readonly ListLogger _log = new();
    private readonly PathPlanningService _service;

    public PathPlanningServiceTests()
    {
        _service = new PathPlanningService(_log);
    }

    /// <summary>The properties exactly as MOSIM's UnityLocomotionMMU writes them.</summary>
    private static Dictionary<string, string> MosimProperties() => new(StringComparer.Ordinal)
    {
        ["mode"] = "2D",
        ["time"] = Serialization.ToJsonString(1.0f),
        ["radius"] = Serialization.ToJsonString(0.3f),
        ["height"] = Serialization.ToJsonString(0.5f),
    };

    [Fact]
    public void Describes_itself_under_mosims_name_with_its_properties()
    {
        var description = _service.GetDescription();
        Assert.Equal(ServiceNames.PathPlanning, description.Name);
        Assert.Contains(description.Parameters, p => string.Equals(p.Name, "radius", StringComparison.Ordinal));
        Assert.Contains(description.Parameters, p => string.Equals(p.Name, "resolution", StringComparison.Ordinal));
        Assert.Equal("True", _service.GetStatus()["Running"]);
    }

    [Fact]
    public void Answers_mosims_call_in_the_shape_of_mosims_unity_planner()
    {
        var table = Table("table", 0, 0, 1.2, 0.8).ToList();
        var path = _service.ComputePath(XZ(-2, 0.1), XZ(2, -0.1), table, MosimProperties());

        Assert.True(path.PolygonPoints.Count >= 3, "a table in the way needs corners");
        foreach (var corner in path.PolygonPoints)
        {
            Assert.Equal("", corner.ParentObjectID);
            var p = corner.ParentToConstraint.Position;
            Assert.Equal(0.0, p.Y);
            Assert.Equal((0.0, 0.0, 0.0, 1.0), (corner.ParentToConstraint.Rotation.X, corner.ParentToConstraint.Rotation.Y, corner.ParentToConstraint.Rotation.Z, corner.ParentToConstraint.Rotation.W));
            var limits = corner.TranslationConstraint.Limits;
            Assert.Equal(MTranslationConstraintType.BOX, corner.TranslationConstraint.Type);
            Assert.Equal(p.X - 0.1, limits.X.Min, 1e-12);
            Assert.Equal(p.X + 0.1, limits.X.Max, 1e-12);
            Assert.Equal((0.0, 0.0), (limits.Y.Min, limits.Y.Max));
            Assert.Equal(p.Z - 0.1, limits.Z.Min, 1e-12);
            Assert.Equal(p.Z + 0.1, limits.Z.Max, 1e-12);
        }

        // Both ways MOSIM's locomotion MMU reads a path give the same corners, starting at start and ending at goal.
        var byTransform = ReadLikeMosim(path);
        var copy = ThriftSerialization.FromBytes<MPathConstraint>(ThriftSerialization.ToBytes(path));
        foreach (var corner in copy.PolygonPoints)
        {
            corner.ParentToConstraint = null!;
        }

        var byIntervals = ReadLikeMosim(copy);
        Assert.Equal(byTransform.Count, byIntervals.Count);
        for (var i = 0; i < byTransform.Count; i++)
        {
            Assert.Equal(byTransform[i].X, byIntervals[i].X, 1e-12);
            Assert.Equal(byTransform[i].Z, byIntervals[i].Z, 1e-12);
        }

        Assert.Equal((-2.0, 0.1), byTransform[0]);
        Assert.Equal((2.0, -0.1), byTransform[^1]);

        // MOSIM's height of 0.5 does not let the path pass under the table top at 0.72–0.75 m.
        var top = table[0];
        Assert.All(Sample(byTransform), s => Assert.True(DistanceToUprightBox(s.X, s.Z, top) >= 0.3 - 1e-9, $"({s.X}, {s.Z}) is within the radius of the table top"));
    }

    [Fact]
    public void A_lamp_above_the_head_is_walked_under_and_a_low_person_walks_under_the_table()
    {
        var lamp = Sphere("lamp", 0, 2.5, 0, 0.3);
        var straight = ReadLikeMosim(_service.ComputePath(XZ(-2, 0), XZ(2, 0), [lamp], MosimProperties()));
        Assert.Equal([(-2.0, 0.0), (2.0, 0.0)], straight);

        // Without legs in the way, a table top at 0.72 m is above a 0.7 m tall avatar.
        var top = Box("top", 0, 0.735, 0, 1.2, 0.03, 0.8);
        var child = new Dictionary<string, string>(StringComparer.Ordinal) { ["avatarHeight"] = "0.7" };
        Assert.Equal(2, _service.ComputePath(XZ(-2, 0), XZ(2, 0), [top], child).PolygonPoints.Count);
        Assert.True(_service.ComputePath(XZ(-2, 0), XZ(2, 0), [top], MosimProperties()).PolygonPoints.Count > 2);
    }

    [Fact]
    public void Empty_and_null_scenes_give_the_straight_line()
    {
        Assert.Equal([(0.0, 0.0), (3.0, 4.0)], ReadLikeMosim(_service.ComputePath(XZ(0, 0), XZ(3, 4), [], null!)));
        Assert.Equal([(0.0, 0.0), (3.0, 4.0)], ReadLikeMosim(_service.ComputePath(XZ(0, 0), XZ(3, 4), null!, MosimProperties())));
        var floor = Box("floor", 0, -0.05, 0, 20, 0.1, 20);
        Assert.Equal(2, _service.ComputePath(XZ(0, 0), XZ(3, 4), [floor], MosimProperties()).PolygonPoints.Count);
    }

    [Fact]
    public void An_enclosed_goal_gives_an_empty_path_and_the_reason_in_the_log()
    {
        // A closed square room of walls around the goal.
        var room = new[]
        {
            Box("north", 5, 1, 1.5, 3.2, 2, 0.2), Box("south", 5, 1, -1.5, 3.2, 2, 0.2),
            Box("east", 6.5, 1, 0, 0.2, 2, 3.2), Box("west", 3.5, 1, 0, 0.2, 2, 3.2),
        };
        var path = _service.ComputePath(XZ(0, 0), XZ(5, 0), [.. room], MosimProperties());
        Assert.Empty(path.PolygonPoints);

        var result = _service.Plan(XZ(0, 0), XZ(5, 0), room, MosimProperties());
        Assert.Equal(PathPlanningStatus.NoPath, result.Status);
        Assert.Contains("No path", result.Reason, StringComparison.Ordinal);
        Assert.Contains(_log.Entries, e => e.Level == LogLevel.Warning && e.Message.Contains("NoPath", StringComparison.Ordinal));
    }

    [Fact]
    public void A_start_inside_an_obstacle_is_refused_beyond_the_snap_distance_and_snapped_within_it()
    {
        var pillar = Box("pillar", 0, 1, 0, 0.8, 2, 0.8);
        var refused = _service.Plan(XZ(0, 0), XZ(3, 0), [pillar], MosimProperties());
        Assert.Equal(PathPlanningStatus.StartBlocked, refused.Status);
        Assert.Equal("pillar", refused.BlockingObjectId);
        Assert.Contains("'pillar'", refused.Reason, StringComparison.Ordinal);
        Assert.Empty(_service.ComputePath(XZ(0, 0), XZ(3, 0), [pillar], MosimProperties()).PolygonPoints);

        var far = new Dictionary<string, string>(MosimProperties(), StringComparer.Ordinal) { ["snapDistance"] = "1" };
        var snapped = _service.Plan(XZ(0, 0), XZ(3, 0), [pillar], far);
        Assert.Equal(PathPlanningStatus.Found, snapped.Status);
        Assert.True(snapped.StartSnapped);
        var first = snapped.Points[0];
        Assert.True(DistanceToUprightBox(first.X, first.Z, pillar) >= 0.3, "the snapped start is free");
        Assert.True(Math.Sqrt((first.X * first.X) + (first.Z * first.Z)) <= 1.0);

        var goalInside = _service.Plan(XZ(3, 0), XZ(0.1, 0), [pillar], MosimProperties());
        Assert.Equal(PathPlanningStatus.GoalBlocked, goalInside.Status);
    }

    [Fact]
    public void The_radius_decides_whether_a_corridor_is_passable()
    {
        // A closed room split by a wall at x = 0 whose only opening is 1 m wide.
        var walls = Room(gapWidth: 1.0);
        var slim = _service.Plan(XZ(-3, 0), XZ(3, 0), walls, new Dictionary<string, string>(StringComparer.Ordinal) { ["radius"] = "0.3" });
        Assert.Equal(PathPlanningStatus.Found, slim.Status);
        Assert.All(Sample(slim.Points.Select(p => (p.X, p.Z)).ToList()), s => Assert.True(walls.Min(w => DistanceToUprightBox(s.X, s.Z, w)) >= 0.3 - 1e-9));

        var wide = _service.Plan(XZ(-3, 0), XZ(3, 0), walls, new Dictionary<string, string>(StringComparer.Ordinal) { ["radius"] = "0.45" });
        Assert.Equal(PathPlanningStatus.NoPath, wide.Status);
    }

    [Fact]
    public void The_resolution_decides_whether_a_narrow_gap_is_found()
    {
        // A 0.7 m opening for a 0.3 m radius leaves 0.1 m of free space: found with 2 cm cells, not with 20 cm cells.
        var walls = Room(gapWidth: 0.7);
        var fine = _service.Plan(XZ(-3, 0), XZ(3, 0), walls, new Dictionary<string, string>(StringComparer.Ordinal) { ["resolution"] = "0.02" });
        Assert.Equal(PathPlanningStatus.Found, fine.Status);
        Assert.All(Sample(fine.Points.Select(p => (p.X, p.Z)).ToList()), s => Assert.True(walls.Min(w => DistanceToUprightBox(s.X, s.Z, w)) >= 0.3 - 1e-9));

        var coarse = _service.Plan(XZ(-3, 0), XZ(3, 0), walls, new Dictionary<string, string>(StringComparer.Ordinal) { ["resolution"] = "0.2" });
        Assert.Equal(PathPlanningStatus.NoPath, coarse.Status);
    }

    /// <summary>A closed 8 × 6 m room around x = 0, split along x = 0 by a wall with one opening centred on z = 0.</summary>
    private static MSceneObject[] Room(double gapWidth)
    {
        var piece = (3 - (gapWidth / 2)) + 0.1;
        return
        [
            Box("north", 0, 1, 3.1, 8.4, 2, 0.2), Box("south", 0, 1, -3.1, 8.4, 2, 0.2),
            Box("east", 4.1, 1, 0, 0.2, 2, 6.4), Box("west", -4.1, 1, 0, 0.2, 2, 6.4),
            Box("splitN", 0, 1, 3.1 - (piece / 2), 0.2, 2, piece), Box("splitS", 0, 1, -3.1 + (piece / 2), 0.2, 2, piece),
        ];
    }

    [Theory]
    [InlineData("radius", "abc")]
    [InlineData("radius", "-0.1")]
    [InlineData("radius", "NaN")]
    [InlineData("resolution", "0")]
    [InlineData("time", "0")]
    [InlineData("avatarHeight", "0.01")]
    [InlineData("mode", "3D")]
    public void Malformed_properties_are_refused_naming_the_key(string key, string value)
    {
        var properties = new Dictionary<string, string>(StringComparer.Ordinal) { [key] = value };
        var e = Assert.Throws<ServicePropertyException>(() => _service.ComputePath(XZ(0, 0), XZ(1, 1), [], properties));
        Assert.Equal(key, e.Key);
        Assert.Contains(key, e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Bad_points_and_bad_scene_objects_are_refused()
    {
        Assert.Throws<ArgumentNullException>(() => _service.ComputePath(null!, XZ(1, 1), [], null!));
        Assert.Throws<ArgumentException>(() => _service.ComputePath(new MVector { Values = [1, 2, 3] }, XZ(1, 1), [], null!));
        Assert.Throws<ArgumentException>(() => _service.ComputePath(new MVector(), XZ(1, 1), [], null!));
        Assert.Throws<ArgumentException>(() => _service.ComputePath(XZ(double.NaN, 0), XZ(1, 1), [], null!));
        Assert.Throws<ArgumentException>(() => _service.ComputePath(XZ(0, 0), XZ(1, double.PositiveInfinity), [], null!));

        var nan = Box("nan", 0, 1, 0, 1, 1, 1);
        nan.Transform.Position.X = double.NaN;
        var e = Assert.Throws<ColliderException>(() => _service.ComputePath(XZ(0, 0), XZ(1, 1), [nan], null!));
        Assert.Contains("'nan'", e.Message, StringComparison.Ordinal);

        var unknown = new MSceneObject("u", "u", new MTransform("u", new MVector3(0, 0, 0), MQuaternion.Identity)) { Collider = new MCollider("u", (MColliderType)99) };
        Assert.Equal(ColliderError.UnsupportedType, Assert.Throws<ColliderException>(() => _service.ComputePath(XZ(0, 0), XZ(1, 1), [unknown], null!)).Error);
        Assert.Throws<ArgumentException>(() => _service.ComputePath(XZ(0, 0), XZ(1, 1), [null!], null!));
    }

    [Fact]
    public void A_hundred_thousand_obstacles_are_planned_around()
    {
        // Posts of 5 cm radius on a jittered 0.3 m lattice over 95 × 95 m, leaving gaps too narrow for a 0.3 m person,
        // with one clear street along Z = 50.
        var random = new Random(100);
        var posts = new List<MSceneObject>(100_000);
        for (var i = 0; posts.Count < 100_000; i++)
        {
            var x = ((i % 317) * 0.3) + (random.NextDouble() * 0.05);
            var z = ((i / 317) * 0.3) + (random.NextDouble() * 0.05);
            if (Math.Abs(z - 50) > 0.8)
            {
                posts.Add(Sphere("post" + i, x, 1, z, 0.05));
            }
        }

        var properties = new Dictionary<string, string>(StringComparer.Ordinal) { ["time"] = "60" };
        var result = _service.Plan(XZ(0.1, 50), XZ(94, 50), posts, properties);
        Assert.Equal(PathPlanningStatus.Found, result.Status);
        Assert.Equal(100_000, result.ObstacleCount);
        Assert.All(result.Points, p => Assert.InRange(p.Z, 49.2, 50.8));

        // Into the lattice there is no way: refused as no path, not as a crash.
        var blocked = _service.Plan(XZ(0.1, 50), XZ(20.05, 20.05), posts, properties);
        Assert.NotEqual(PathPlanningStatus.Found, blocked.Status);
        Assert.False(string.IsNullOrEmpty(blocked.Reason));
    }

    [Fact]
    public void A_scene_beyond_the_cell_budget_is_searched_in_a_window_or_refused()
    {
        var near = Box("near", 1, 1, 0, 0.5, 2, 2);
        var farAway = Box("far", 5000, 1, 5000, 1, 2, 1);
        var result = _service.Plan(XZ(0, 0), XZ(2, 0), [near, farAway], MosimProperties());
        Assert.Equal(PathPlanningStatus.Found, result.Status);
        Assert.True(result.Windowed);
        Assert.True(result.GridCells <= PathPlanningOptions.DefaultMaxCells);

        var tooFar = _service.Plan(XZ(0, 0), XZ(3000, 3000), [], new Dictionary<string, string>(StringComparer.Ordinal) { ["resolution"] = "0.01" });
        Assert.Equal(PathPlanningStatus.SearchAreaTooLarge, tooFar.Status);
    }

    [Fact]
    public void Concurrent_calls_give_the_same_paths_as_sequential_ones()
    {
        var random = new Random(3);
        var scene = Enumerable.Range(0, 40).Select(i => Box("b" + i, random.NextDouble() * 10, 0.5, random.NextDouble() * 10, 0.3 + random.NextDouble(), 1, 0.3 + random.NextDouble(), random.Next(180))).ToList();
        var queries = Enumerable.Range(0, 60).Select(_ => (XZ(random.NextDouble() * 10, random.NextDouble() * 10), XZ(random.NextDouble() * 10, random.NextDouble() * 10))).ToArray();
        var properties = new Dictionary<string, string>(MosimProperties(), StringComparer.Ordinal) { ["time"] = "60" };
        var sequential = queries.Select(q => ReadLikeMosim(_service.ComputePath(q.Item1, q.Item2, scene, properties))).ToArray();
        var parallel = new List<(double X, double Z)>[queries.Length];
        Parallel.For(0, queries.Length, new ParallelOptions { MaxDegreeOfParallelism = 6 }, i =>
            parallel[i] = ReadLikeMosim(_service.ComputePath(queries[i].Item1, queries[i].Item2, scene, properties)));
        Assert.Equal(sequential, parallel);
        Assert.Contains(sequential, p => p.Count > 2);
    }
}
