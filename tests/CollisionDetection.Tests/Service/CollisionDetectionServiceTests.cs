using MMICSharp.Common;
using MMIServices.CollisionDetection.Colliders;
using MMIServices.CollisionDetection.Service;
using MMIStandard;
using static CollisionDetection.Tests.Scene;

namespace CollisionDetection.Tests.Service;

public class CollisionDetectionServiceTests
{
    private readonly CollisionDetectionService _service = new();

    [Fact]
    public void Describes_itself_under_mosims_name()
    {
        var description = _service.GetDescription();
        Assert.Equal(ServiceNames.CollisionDetection, description.Name);
        Assert.Equal("C#", description.Language);
        Assert.Empty(description.Addresses);
        Assert.Equal("True", _service.GetStatus()["Running"]);
        Assert.True(_service.Setup(MMICSharp.Common.DefaultAvatar.Create("a"), []).Successful);
        Assert.True(_service.Restart([]).Successful);
        Assert.True(_service.Dispose([]).Successful);
        Assert.Empty(_service.Consume([]));
    }

    [Fact]
    public void A_table_and_a_box_placed_on_it_touch_but_do_not_collide()
    {
        // Table top 1.2 × 0.03 × 0.8 with its top face at 0.75 m; a 0.2 m box standing on it.
        var table = Box(1.2, 0.03, 0.8, "top");
        var box = Box(0.2, 0.2, 0.2);
        Assert.False(_service.CausesCollision(box, At(0.3, 0.85, 0.1, Yaw(30)), table, At(0, 0.735, 0)));
        Assert.True(_service.CausesCollision(box, At(0.3, 0.84, 0.1, Yaw(30)), table, At(0, 0.735, 0)));

        var push = _service.ComputePenetration(box, At(0.3, 0.84, 0.1, Yaw(30)), table, At(0, 0.735, 0));
        Assert.Equal(0.0, push.X, 1e-12);
        Assert.Equal(0.01, push.Y, 1e-12);
        Assert.Equal(0.0, push.Z, 1e-12);
    }

    [Fact]
    public void Penetration_is_zero_for_separate_colliders_and_moves_a_out_of_b()
    {
        Assert.Equal(0.0, V(_service.ComputePenetration(Sphere(0.5), At(0, 0, 0), Capsule(0.2, 2), At(2, 0, 0))).Length);

        var v = _service.ComputePenetration(Sphere(0.5), At(0, 0.3, 0), Capsule(0.2, 2), At(0.6, 0, 0));
        Assert.Equal(-0.1, v.X, 1e-12);
        Assert.False(_service.CausesCollision(Sphere(0.5), At(v.X, 0.3 + v.Y, v.Z), Capsule(0.2, 2), At(0.6, 0, 0)));
    }

    [Fact]
    public void A_compound_collider_is_pushed_until_no_part_overlaps()
    {
        // A two-part body against a wall of two boxes: the deepest pair first, then whatever still overlaps.
        var body = Group("body", Sphere(0.3, "torso").WithOffset(0, 1, 0), Sphere(0.2, "head").WithOffset(0.1, 1.6, 0));
        var wall = Group("wall", Box(0.1, 1, 2, "low").WithOffset(0, 0.5, 0), Box(0.1, 1, 2, "high").WithOffset(0.1, 1.5, 0));
        var v = _service.ComputePenetration(body, At(0.2, 0, 0), wall, At(0, 0, 0));
        Assert.True(v.X > 0);
        Assert.False(_service.CausesCollision(body, At(0.2 + v.X, v.Y, v.Z), wall, At(0, 0, 0)));
    }

    [Fact]
    public void A_hundred_thousand_part_collider_is_answered_correctly()
    {
        // 100,000 small spheres on a 1 cm grid in the XZ plane, and a probe that touches exactly one of them.
        var children = new MCollider[100_000];
        for (var i = 0; i < children.Length; i++)
        {
            children[i] = Sphere(0.004, "s" + i).WithOffset((i % 316) * 0.01, 0, (i / 316) * 0.01);
        }

        var field = Group("field", children);
        Assert.True(_service.CausesCollision(Sphere(0.003), At(1.0, 0.005, 1.0), field, At(0, 0, 0)));
        Assert.False(_service.CausesCollision(Sphere(0.003), At(1.005, 0.0, 1.005), field, At(0, 0, 0)));

        // And against itself, shifted by half a step: every sphere overlaps its neighbours.
        Assert.True(_service.CausesCollision(field, At(0.005, 0, 0), field, At(0, 0, 0)));
        Assert.False(_service.CausesCollision(field, At(0, 0.01, 0), field, At(0, 0, 0)));
    }

    [Fact]
    public void Bad_input_is_refused_with_an_argument_exception()
    {
        Assert.Throws<ColliderException>(() => _service.CausesCollision(null!, At(0, 0, 0), Sphere(1), At(0, 0, 0)));
        Assert.Throws<ColliderException>(() => _service.CausesCollision(Sphere(1), At(double.NaN, 0, 0), Sphere(1), At(0, 0, 0)));
        Assert.Throws<ColliderException>(() => _service.ComputePenetration(Sphere(1), At(0, 0, 0), new MCollider("m", MColliderType.Mesh), At(0, 0, 0)));
        var e = Assert.Throws<ColliderException>(() => _service.ComputePenetration(Sphere(1), At(0, 0, 0), new MCollider("u", (MColliderType)7), At(0, 0, 0)));
        Assert.IsAssignableFrom<ArgumentException>(e);
    }

    [Fact]
    public void Concurrent_calls_give_the_same_answers_as_sequential_ones()
    {
        var random = new Random(11);
        var cases = Enumerable.Range(0, 400).Select(_ => (
            A: random.Next(2) == 0 ? Box(random.NextDouble() + 0.1, random.NextDouble() + 0.1, random.NextDouble() + 0.1) : Capsule(0.2, 1.2),
            TA: At(random.NextDouble(), random.NextDouble(), random.NextDouble(), Yaw(random.Next(360))),
            B: Sphere(0.4),
            TB: At(random.NextDouble(), random.NextDouble(), random.NextDouble()))).ToArray();
        var sequential = cases.Select(c => V(_service.ComputePenetration(c.A, c.TA, c.B, c.TB))).ToArray();
        var parallel = new MMICSharp.Common.Numerics.Vector3D[cases.Length];
        Parallel.For(0, cases.Length, new ParallelOptions { MaxDegreeOfParallelism = 8 }, i =>
            parallel[i] = V(_service.ComputePenetration(cases[i].A, cases[i].TA, cases[i].B, cases[i].TB)));
        Assert.Equal(sequential, parallel);
        Assert.Contains(sequential, v => v.Length > 0);
    }
}
