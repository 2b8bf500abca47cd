using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Colliders;
using MMIServices.CollisionDetection.Floor;
using MMIServices.CollisionDetection.Geometry;
using MMIServices.PathPlanning.Planning;
using MMIStandard;

namespace PathPlanning.Tests;

public class PathPlannerTests
{
    private static readonly PathPlanningOptions Options = new();

    private static List<FloorObstacle> RandomObstacles(Random random, int count, double size)
    {
        var obstacles = new List<FloorObstacle>();
        for (var i = 0; i < count; i++)
        {
            var centre = new Vector3D(random.NextDouble() * size, 0.5, random.NextDouble() * size);
            var shape = random.Next(3) == 0
                ? ConvexShape.Sphere(centre, 0.1 + (random.NextDouble() * 0.4))
                : ConvexShape.Box(centre, QuaternionD.FromCoordinateAxisDegrees(1, random.Next(360)), new Vector3D(0.1 + random.NextDouble(), 0.5, 0.05 + (random.NextDouble() * 0.3)));
            obstacles.Add(new FloorObstacle("o" + i, "", new ColliderPart(shape, "", MColliderType.Box, false), Footprint.Of(shape, Options.Band)!));
        }

        return obstacles;
    }

    /// <summary>Plain Dijkstra on the grid, 8-connected: the reference for the search's path lengths.</summary>
    private static double Dijkstra(OccupancyGrid grid, int start, int goal)
    {
        var distance = new double[grid.Columns * grid.Rows];
        Array.Fill(distance, double.PositiveInfinity);
        var queue = new PriorityQueue<int, double>();
        distance[start] = 0;
        queue.Enqueue(start, 0);
        while (queue.TryDequeue(out var cell, out var d))
        {
            if (d > distance[cell])
            {
                continue;
            }

            if (cell == goal)
            {
                return d;
            }

            var (c, r) = (cell % grid.Columns, cell / grid.Columns);
            for (var dz = -1; dz <= 1; dz++)
            {
                for (var dx = -1; dx <= 1; dx++)
                {
                    if ((dx != 0 || dz != 0) && !grid.IsBlocked(c + dx, r + dz))
                    {
                        var next = ((r + dz) * grid.Columns) + c + dx;
                        var nd = d + (grid.Resolution * (dx != 0 && dz != 0 ? Math.Sqrt(2) : 1));
                        if (nd < distance[next])
                        {
                            distance[next] = nd;
                            queue.Enqueue(next, nd);
                        }
                    }
                }
            }
        }

        return double.PositiveInfinity;
    }

    [Fact]
    public void Jump_point_search_finds_paths_as_short_as_dijkstra()
    {
        var random = new Random(42);
        var compared = 0;
        for (var scene = 0; scene < 6; scene++)
        {
            var obstacles = RandomObstacles(random, 30, 12);
            for (var q = 0; q < 40; q++)
            {
                var start = new Vector2D(random.NextDouble() * 12, random.NextDouble() * 12);
                var goal = new Vector2D(random.NextDouble() * 12, random.NextDouble() * 12);
                var grid = PathPlanner.BuildGrid(start, goal, obstacles, Options)!;
                var (sc, sr) = grid.CellOf(start);
                var (gc, gr) = grid.CellOf(goal);
                if (grid.IsBlocked(sc, sr) || grid.IsBlocked(gc, gr))
                {
                    continue;
                }

                var s = (sr * grid.Columns) + sc;
                var g = (gr * grid.Columns) + gc;
                var jumps = GridSearch.Search(grid, s, g, 1, long.MaxValue, CancellationToken.None, out _, out _);
                var reference = Dijkstra(grid, s, g);
                if (jumps is null)
                {
                    Assert.True(double.IsPositiveInfinity(reference), "the search missed a path Dijkstra found");
                    continue;
                }

                var length = 0.0;
                for (var i = 1; i < jumps.Length; i++)
                {
                    length += Vector2D.Distance(grid.CellCenter(jumps[i - 1] % grid.Columns, jumps[i - 1] / grid.Columns), grid.CellCenter(jumps[i] % grid.Columns, jumps[i] / grid.Columns));

                    // Consecutive jump points lie on one straight or diagonal line.
                    var dx = Math.Abs((jumps[i] % grid.Columns) - (jumps[i - 1] % grid.Columns));
                    var dz = Math.Abs((jumps[i] / grid.Columns) - (jumps[i - 1] / grid.Columns));
                    Assert.True(dx == 0 || dz == 0 || dx == dz);
                }

                Assert.Equal(reference, length, 1e-9);
                compared++;

                // The planned path: never longer than the grid's shortest, and clear of every footprint by the radius.
                var plan = PathPlanner.Plan(start, goal, obstacles, Options);
                Assert.True(plan.Found);
                Assert.True(plan.Length <= reference + Vector2D.Distance(start, grid.CellCenter(sc, sr)) + Vector2D.Distance(goal, grid.CellCenter(gc, gr)) + 1e-9);
                var index = new FloorIndex(obstacles);
                for (var i = 1; i < plan.Points.Count; i++)
                {
                    Assert.Null(index.FirstCloserThan(plan.Points[i - 1], plan.Points[i], Options.AvatarRadius));
                }
            }
        }

        Assert.True(compared > 100, $"only {compared} queries had free ends");
    }

    [Fact]
    public void A_free_start_beside_the_inflated_boundary_is_joined_to_the_grid_with_clearance()
    {
        // A box whose inflated side runs through the start's cell: the start keeps 0.32 m, its cell does not.
        var box = ConvexShape.Box(new Vector3D(0, 0.5, 0), QuaternionD.Identity, new Vector3D(0.5, 0.5, 0.5));
        var obstacles = new List<FloorObstacle> { new("box", "", new ColliderPart(box, "", MColliderType.Box, false), Footprint.Of(box, Options.Band)!) };
        var start = new Vector2D(0.82, 0.0);
        var plan = PathPlanner.Plan(start, new Vector2D(0.82, 3), obstacles, Options);
        Assert.True(plan.Found);
        Assert.False(plan.StartSnapped);
        Assert.Equal(start, plan.Points[0]);
        var index = new FloorIndex(obstacles);
        for (var i = 1; i < plan.Points.Count; i++)
        {
            Assert.Null(index.FirstCloserThan(plan.Points[i - 1], plan.Points[i], Options.AvatarRadius));
        }
    }

    [Fact]
    public void A_timed_out_query_says_so()
    {
        var random = new Random(5);
        var obstacles = RandomObstacles(random, 2000, 60);
        var plan = PathPlanner.Plan(new Vector2D(0, 0), new Vector2D(60, 60), obstacles, Options with { TimeBudget = TimeSpan.FromTicks(1) });
        Assert.Equal(PathPlanningStatus.TimedOut, plan.Status);
        Assert.Empty(plan.Points);
        Assert.Contains("time budget", plan.Reason, StringComparison.Ordinal);

        using var cancelled = new CancellationTokenSource();
        cancelled.Cancel();
        Assert.Equal(PathPlanningStatus.TimedOut, PathPlanner.Plan(new Vector2D(0, 0), new Vector2D(60, 60), obstacles, Options, cancelled.Token).Status);
    }

    [Fact]
    public void Options_out_of_range_are_refused()
    {
        Assert.Throws<ArgumentException>(() => PathPlanner.Plan(Vector2D.Zero, new Vector2D(1, 1), [], Options with { AvatarRadius = -1 }));
        Assert.Throws<ArgumentException>(() => PathPlanner.Plan(Vector2D.Zero, new Vector2D(1, 1), [], Options with { Resolution = double.NaN }));
        Assert.Throws<ArgumentException>(() => PathPlanner.Plan(Vector2D.Zero, new Vector2D(1, 1), [], Options with { SearchWeight = 0.5 }));
        Assert.Throws<ArgumentException>(() => PathPlanner.Plan(new Vector2D(double.NaN, 0), new Vector2D(1, 1), [], Options));
    }
}
