using Microsoft.Extensions.Logging;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Colliders;
using MMIServices.CollisionDetection.ServiceSupport;
using MMIServices.WalkPoints.Estimation;
using MMIServices.WalkPoints.Service;
using MMIStandard;
using static WalkPoints.Tests.TestScene;

namespace WalkPoints.Tests;

public class WalkPointEstimationServiceTests
{
    private const double Radius = 0.3;
    private readonly ListLogger _log = new();
    private readonly WalkPointEstimationService _service;

    public WalkPointEstimationServiceTests()
    {
        _service = new WalkPointEstimationService(_log);
    }

    /// <summary>Shoulder height, half shoulder width and shoulder-to-knuckle reach of DefaultAvatar's skeleton, measured
    /// here with the intermediate skeleton; the squat is the documented 35 % of body height, 15 % forward.</summary>
    private static (double Shoulder, double Crouch, double Forward, double HalfWidth, double Arm) Measure(double height)
    {
        var description = DefaultAvatar.Create("m", height);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(description);
        Vector3D P(MJointType j)
        {
            var v = skeleton.GetGlobalJointPosition("m", j);
            return new Vector3D(v.X, v.Y, v.Z);
        }

        var arm = Vector3D.Distance(P(MJointType.RightShoulder), P(MJointType.RightElbow)) + Vector3D.Distance(P(MJointType.RightElbow), P(MJointType.RightWrist)) + Vector3D.Distance(P(MJointType.RightWrist), P(MJointType.RightMiddleProximal));
        return (P(MJointType.RightShoulder).Y, 0.35 * height, 0.15 * height, Math.Abs(P(MJointType.RightShoulder).X), arm);
    }

    private static MSceneObject Cup(double x, double y, double z) => Box("cup", x, y, z, 0.08, 0.1, 0.08);

    private static void AssertFreeAndReaching(IEnumerable<MWalkPoint> points, IReadOnlyList<MSceneObject> boxes, MSceneObject cup, double height)
    {
        var (shoulder, crouch, forward, halfWidth, arm) = Measure(height);
        var c = cup.Transform.Position;
        var s = cup.Collider.BoxColliderProperties.Size;
        foreach (var point in points)
        {
            var p = point.PositionConstraint.ParentToConstraint.Position;
            foreach (var box in boxes)
            {
                Assert.True(FloorDistance(p.X, p.Z, box) >= Radius - 1e-9, $"({p.X}, {p.Z}) is within the radius of {box.ID}");
            }

            Assert.True(Reaches(point, new Vector3D(c.X, c.Y, c.Z), new Vector3D(s.X / 2, s.Y / 2, s.Z / 2), shoulder, crouch, forward, halfWidth, arm), $"({p.X}, {p.Z}) does not reach the cup");
            Assert.InRange(point.Suitability, 0, 1);
        }
    }

    [Fact]
    public void Describes_itself_under_mosims_name()
    {
        Assert.Equal(ServiceNames.WalkPointEstimation, _service.GetDescription().Name);
        Assert.Contains(_service.GetDescription().Parameters, p => string.Equals(p.Name, "avatarID", StringComparison.Ordinal));
    }

    [Fact]
    public void Default_proportions_are_the_default_avatars_skeleton()
    {
        var byRatio = AvatarReach.FromBodyHeight(1.75);
        var measured = AvatarReach.FromDescription(DefaultAvatar.Create("a", 1.75));
        Assert.Equal(measured.ShoulderHeight, byRatio.ShoulderHeight, 0.002);
        Assert.Equal(measured.ShoulderHalfWidth, byRatio.ShoulderHalfWidth, 0.002);
        Assert.Equal(measured.ArmReach, byRatio.ArmReach, 0.002);
        Assert.Equal(1.75, measured.BodyHeight, 1e-9);
    }

    [Fact]
    public void Stand_points_by_a_cup_on_a_table_are_free_reach_it_and_face_it()
    {
        var table = Table(0, 0, 1.2, 0.8);
        var cup = Cup(0.5, 0.8, 0);
        var scene = table.Append(cup).ToList();
        var points = _service.EstimateWalkPoints(scene, cup, 6, null!);

        Assert.InRange(points.Count, 1, 6);
        AssertFreeAndReaching(points, table, cup, DefaultAvatar.DefaultBodyHeight);
        for (var i = 1; i < points.Count; i++)
        {
            Assert.True(points[i - 1].Suitability >= points[i].Suitability, "ranked best first");
            for (var j = 0; j < i; j++)
            {
                var a = points[i].PositionConstraint.ParentToConstraint.Position;
                var b = points[j].PositionConstraint.ParentToConstraint.Position;
                Assert.True(Math.Sqrt(((a.X - b.X) * (a.X - b.X)) + ((a.Z - b.Z) * (a.Z - b.Z))) >= 0.25 - 1e-9, "points are at least 0.25 m apart");
            }
        }

        // The best place is at the table's edge next to the cup, facing it.
        var best = points[0].PositionConstraint.ParentToConstraint.Position;
        Assert.True(best.X > 0.6, $"best point ({best.X}, {best.Z}) is not at the cup's edge");
        var forward = Forward(points[0]);
        var toCup = new Vector3D(0.5 - best.X, 0, 0 - best.Z).Normalized();
        Assert.True(Vector3D.Dot(forward, toCup) > 0.9, "the avatar faces the cup");
    }

    [Fact]
    public void Answers_in_the_wire_shape()
    {
        var cup = Cup(0, 0.8, 0);
        foreach (var point in _service.EstimateWalkPoints([.. Table(0, 0, 1, 0.6), cup], cup, 3, []))
        {
            var c = point.PositionConstraint;
            Assert.Equal("", c.ParentObjectID);
            Assert.Equal(0.0, c.ParentToConstraint.Position.Y);
            var q = c.ParentToConstraint.Rotation;
            Assert.Equal(0.0, q.X, 1e-12);
            Assert.Equal(0.0, q.Z, 1e-12);
            Assert.Equal(1.0, (q.Y * q.Y) + (q.W * q.W), 1e-12);
        }
    }

    [Fact]
    public void A_target_in_the_middle_of_a_big_table_gives_no_points_and_the_reason()
    {
        var table = Table(0, 0, 3, 3);
        var cup = Cup(0, 0.8, 0);
        Assert.Empty(_service.EstimateWalkPoints([.. table, cup], cup, 5, null!));
        var result = _service.Estimate([.. table, cup], cup, 5, null);
        Assert.Contains("'cup'", result.Reason, StringComparison.Ordinal);
        Assert.Contains(_log.Entries, e => e.Level == LogLevel.Warning && e.Message.Contains("cup", StringComparison.Ordinal));
    }

    [Fact]
    public void A_taller_avatar_set_up_by_description_reaches_farther()
    {
        // The cup stands in the middle of a 1.2 m wide table: a 2.0 m person reaches it leaning over the table, a
        // 1.5 m person does not.
        var table = Table(0, 0, 1.2, 2.0);
        var cup = Cup(0, 0.8, 0);
        Assert.True(_service.Setup(DefaultAvatar.Create("tall", 2.0), []).Successful);
        Assert.True(_service.Setup(DefaultAvatar.Create("short", 1.5), []).Successful);
        var tall = _service.EstimateWalkPoints([.. table, cup], cup, 5, new Dictionary<string, string>(StringComparer.Ordinal) { ["avatarID"] = "tall" });
        var shortOnes = _service.EstimateWalkPoints([.. table, cup], cup, 5, new Dictionary<string, string>(StringComparer.Ordinal) { ["avatarID"] = "short" });
        Assert.NotEmpty(tall);
        Assert.Empty(shortOnes);
        AssertFreeAndReaching(tall, table, cup, 2.0);

        // The same by height alone.
        Assert.NotEmpty(_service.EstimateWalkPoints([.. table, cup], cup, 5, new Dictionary<string, string>(StringComparer.Ordinal) { ["avatarHeight"] = "2" }));
        Assert.Empty(_service.EstimateWalkPoints([.. table, cup], cup, 5, new Dictionary<string, string>(StringComparer.Ordinal) { ["avatarHeight"] = "1.5" }));
    }

    [Fact]
    public void A_box_on_the_floor_is_reached_bending_and_ranks_lower_than_on_a_table()
    {
        var onFloor = Box("crate", 0, 0.1, 0, 0.3, 0.2, 0.3);
        var low = _service.Estimate([onFloor], onFloor, 4, null);
        Assert.NotEmpty(low.Points);
        Assert.All(low.Points, p => Assert.True(p.ShoulderHeight < AvatarReach.FromBodyHeight(1.75).ShoulderHeight, "reaching the floor needs a bend"));
        AssertFreeAndReaching(low.Points.Select(WalkPointEstimationService.ToWalkPoint), [onFloor], onFloor, 1.75);

        var onTable = Box("crate", 0, 0.95, 0, 0.3, 0.2, 0.3);
        var table = Box("top", 0, 0.835, 0, 0.5, 0.03, 0.5);
        var high = _service.Estimate([onTable, table], onTable, 4, null);
        Assert.True(high.Points[0].Suitability > low.Points[0].Suitability);
    }

    [Fact]
    public void A_wall_between_keeps_the_reach_from_passing_through_it()
    {
        // The target hangs 0.25 m behind a 2 m wall along x = 0: close enough to the wall's west side to reach through it.
        var wall = Box("wall", 0, 1, 0, 0.1, 2, 4);
        var target = Box("switch", 0.25, 1.2, 0, 0.06, 0.06, 0.06);
        var points = _service.EstimateWalkPoints([wall, target], target, 20, null!);
        Assert.NotEmpty(points);
        Assert.All(points, p => Assert.True(p.PositionConstraint.ParentToConstraint.Position.X > 0.05, "no point reaches through the wall"));

        var throughWalls = _service.EstimateWalkPoints([wall, target], target, 500, new Dictionary<string, string>(StringComparer.Ordinal) { ["lineOfReach"] = "false", ["minSeparation"] = "0.1" });
        Assert.Contains(throughWalls, p => p.PositionConstraint.ParentToConstraint.Position.X < 0);
    }

    [Fact]
    public void Stand_points_in_clutter_are_never_inside_an_inflated_collider()
    {
        var random = new Random(12);
        var cup = Cup(0, 0.9, 0);
        var stand = Box("stand", 0, 0.42, 0, 0.3, 0.84, 0.3);
        var clutter = Enumerable.Range(0, 25).Select(i => Box("c" + i, (random.NextDouble() * 3) - 1.5, 0.5, (random.NextDouble() * 3) - 1.5, 0.1 + (random.NextDouble() * 0.4), 1, 0.1 + (random.NextDouble() * 0.4), random.Next(180)))
            .Where(b => FloorDistance(0, 0, b) > 0.5).ToList();
        var boxes = clutter.Append(stand).ToList();
        var points = _service.EstimateWalkPoints([.. boxes, cup], cup, 10, new Dictionary<string, string>(StringComparer.Ordinal) { ["lineOfReach"] = "false" });
        Assert.NotEmpty(points);
        AssertFreeAndReaching(points, boxes, cup, 1.75);
    }

    [Fact]
    public void Bad_input_is_refused_and_empty_or_null_scenes_are_answered()
    {
        var cup = Cup(0, 0.8, 0);
        Assert.Throws<ArgumentNullException>(() => _service.EstimateWalkPoints([], null!, 1, null!));
        Assert.Throws<ArgumentOutOfRangeException>(() => _service.EstimateWalkPoints([], cup, 0, null!));
        var nan = Cup(double.NaN, 0.8, 0);
        Assert.Throws<ColliderException>(() => _service.EstimateWalkPoints([], nan, 1, null!));
        var unknown = new MSceneObject("u", "u", new MTransform("u", new MVector3(1, 0, 0), MQuaternion.Identity)) { Collider = new MCollider("u", (MColliderType)12) };
        Assert.Throws<ColliderException>(() => _service.EstimateWalkPoints([unknown], cup, 1, null!));
        Assert.Throws<ArgumentException>(() => _service.EstimateWalkPoints([null!], cup, 1, null!));
        Assert.Equal("radius", Assert.Throws<ServicePropertyException>(() => _service.EstimateWalkPoints([], cup, 1, new Dictionary<string, string>(StringComparer.Ordinal) { ["radius"] = "x" })).Key);
        Assert.Equal("avatarID", Assert.Throws<ServicePropertyException>(() => _service.EstimateWalkPoints([], cup, 1, new Dictionary<string, string>(StringComparer.Ordinal) { ["avatarID"] = "nobody" })).Key);

        Assert.NotEmpty(_service.EstimateWalkPoints(null!, cup, 3, null!));
        Assert.NotEmpty(_service.EstimateWalkPoints([], cup, 3, []));
        var marker = new MSceneObject("m", "WalkTarget", new MTransform("m", new MVector3(2, 0.9, 2), MQuaternion.Identity));
        Assert.NotEmpty(_service.EstimateWalkPoints([], marker, 3, []));
        Assert.Single(_service.EstimateWalkPoints([], cup, int.MaxValue, new Dictionary<string, string>(StringComparer.Ordinal) { ["minSeparation"] = "5" }));
    }

    [Fact]
    public void Setup_refuses_descriptions_it_cannot_measure()
    {
        var unit = IntermediateSkeleton.GenerateFromDescriptionFile("unit");
        var refused = _service.Setup(unit, []);
        Assert.False(refused.Successful);
        Assert.NotEmpty(refused.LogData);
        Assert.False(_service.Setup(new MAvatarDescription("empty", new MAvatarPosture("empty", [])), []).Successful);
        Assert.False(_service.Setup(null!, []).Successful);
    }

    [Fact]
    public void A_hundred_thousand_scene_objects_are_answered()
    {
        var random = new Random(7);
        var scene = new List<MSceneObject>(100_005);
        for (var i = 0; i < 100_000; i++)
        {
            scene.Add(Sphere("s" + i, 5 + (random.NextDouble() * 300), 0.5, 5 + (random.NextDouble() * 300), 0.1));
        }

        var table = Table(0, 0, 1.2, 0.8);
        var cup = Cup(0.5, 0.8, 0);
        scene.AddRange(table);
        scene.Add(cup);
        var points = _service.EstimateWalkPoints(scene, cup, 5, null!);
        Assert.NotEmpty(points);
        AssertFreeAndReaching(points, table, cup, 1.75);
    }

    [Fact]
    public void Concurrent_calls_give_the_same_answers_as_sequential_ones()
    {
        var table = Table(0, 0, 1.2, 0.8);
        var cups = Enumerable.Range(0, 24).Select(i => Cup(-0.5 + (i * 0.04), 0.8, -0.3 + ((i % 5) * 0.15))).ToArray();
        static string Text(List<MWalkPoint> points) => string.Join(";", points.Select(p => FormattableString.Invariant($"{p.PositionConstraint.ParentToConstraint.Position.X:R},{p.PositionConstraint.ParentToConstraint.Position.Z:R},{p.Suitability:R}")));
        var sequential = cups.Select(c => Text(_service.EstimateWalkPoints(table, c, 4, null!))).ToArray();
        var parallel = new string[cups.Length];
        Parallel.For(0, cups.Length, new ParallelOptions { MaxDegreeOfParallelism = 6 }, i => parallel[i] = Text(_service.EstimateWalkPoints(table, cups[i], 4, null!)));
        Assert.Equal(sequential, parallel);
    }
}
