using System.Diagnostics;
using MMIServices.CollisionDetection.Floor;
using MMIServices.CollisionDetection.Geometry;

namespace MMIServices.PathPlanning.Planning;

/// <summary>
/// Plans a walk on the floor plane around obstacle footprints, keeping the avatar's radius from all of them: an
/// <see cref="OccupancyGrid"/> over the scene, jump point search (A* pruned to the cells where a shortest path may turn) on its free cells (8-connected), then the path pulled straight
/// wherever a straight segment stays in free cells. Pure and thread-safe: every call builds its own grid.
/// </summary>
/// <remarks>
/// <para>Guarantees: every point of a returned path keeps at least <see cref="PathPlanningOptions.AvatarRadius"/> from
/// every footprint (see <see cref="OccupancyGrid"/>), except the first leg when the start was snapped out of an
/// obstacle; and the path is at most <see cref="PathPlanningOptions.SearchWeight"/> (default 1) times as long as
/// the shortest 8-connected path through the same grid (from the start through the cell centres to the goal),
/// because the weighted search keeps that bound and straightening only replaces corners by shortcuts.</para>
/// <para>Start and goal: a point whose own cell is free is used as it is. A point that is free but whose cell is
/// blocked (it lies within half a cell of the inflated boundary) is joined to the nearest free cell whose centre it
/// sees with the avatar's clearance. A point inside an obstacle inflated by the radius is snapped to the centre of
/// the nearest free cell within <see cref="PathPlanningOptions.SnapDistance"/>, which then becomes the path's first
/// (or last) point; farther than that, the query answers <see cref="PathPlanningStatus.StartBlocked"/> or
/// <see cref="PathPlanningStatus.GoalBlocked"/> naming the object.</para>
/// <para>The grid covers start, goal and all obstacles with a margin, so a way around everything exists in it; when
/// that exceeds <see cref="PathPlanningOptions.MaxCells"/>, only the largest window around start and goal that fits is
/// searched (<see cref="PathPlanningResult.Windowed"/>).</para>
/// </remarks>
public static class PathPlanner
{

    // How many points past the last visible one the straightening still tries: a path that bends around an obstacle
    // often sees farther ahead again after a few blocked points.
    private const int Lookahead = 12;

    /// <summary>Plans a path.</summary>
    /// <param name="start">Where the walk starts (world X, Z, metres).</param>
    /// <param name="goal">Where it ends.</param>
    /// <param name="obstacles">The obstacles of the walking band (<see cref="FloorScene.Obstacles"/>).</param>
    /// <param name="options">Radius, grid and limits; defaults when null.</param>
    /// <param name="cancellationToken">Stops the query, which then answers <see cref="PathPlanningStatus.TimedOut"/>.</param>
    /// <returns>The path or why there is none.</returns>
    /// <exception cref="ArgumentException">Start or goal is not finite, or an option is out of range.</exception>
    public static PathPlanningResult Plan(Vector2D start, Vector2D goal, IReadOnlyList<FloorObstacle> obstacles, PathPlanningOptions? options = null, CancellationToken cancellationToken = default)
    {
        ArgumentNullException.ThrowIfNull(obstacles);
        options ??= new PathPlanningOptions();
        options.Validate();
        RequireFinite(start, nameof(start));
        RequireFinite(goal, nameof(goal));
        var deadline = Stopwatch.GetTimestamp() + (long)Math.Min(options.TimeBudget.TotalSeconds * Stopwatch.Frequency, long.MaxValue / 4.0);

        var (area, windowed) = SearchArea(start, goal, obstacles, options);
        if (area is not { } searchArea)
        {
            return new PathPlanningResult(PathPlanningStatus.SearchAreaTooLarge, $"Start and goal are {Invariant.Number(Vector2D.Distance(start, goal))} m apart, too far for {options.MaxCells} grid cells of {Invariant.Number(options.Resolution)} m; use a coarser resolution.", [])
            {
                ObstacleCount = obstacles.Count,
            };
        }

        var grid = OccupancyGrid.Build(searchArea, options.Resolution, options.AvatarRadius, obstacles, deadline, cancellationToken);
        if (grid is null)
        {
            return TimedOut(options, obstacles.Count, 0, windowed);
        }

        var cells = (long)grid.Columns * grid.Rows;
        var index = new Lazy<FloorIndex>(() => new FloorIndex(obstacles), LazyThreadSafetyMode.None);
        var from = Anchor(start, grid, index, options);
        if (from.Cell < 0)
        {
            return Blocked(PathPlanningStatus.StartBlocked, "start", start, from.Blocker, options, obstacles.Count, cells, windowed);
        }

        var to = Anchor(goal, grid, index, options);
        if (to.Cell < 0)
        {
            return Blocked(PathPlanningStatus.GoalBlocked, "goal", goal, to.Blocker, options, obstacles.Count, cells, windowed);
        }

        var expanded = 0;
        List<Vector2D> points;
        if (!from.Snapped && !to.Snapped && from.Connector is null && to.Connector is null && grid.LineOfSight(from.Point, to.Point))
        {
            points = [from.Point, to.Point];
        }
        else
        {
            var path = GridSearch.Search(grid, from.Cell, to.Cell, options.SearchWeight, deadline, cancellationToken, out expanded, out var timedOut);
            if (path is null)
            {
                return timedOut
                    ? TimedOut(options, obstacles.Count, cells, windowed)
                    : new PathPlanningResult(PathPlanningStatus.NoPath, $"No path with {Invariant.Number(options.AvatarRadius)} m clearance connects {Point(start)} and {Point(goal)}{(windowed ? " within the searched window around them (the scene exceeds the grid's cell budget)" : "")}.", [])
                    {
                        ObstacleCount = obstacles.Count,
                        GridCells = cells,
                        ExpandedCells = expanded,
                        Windowed = windowed,
                    };
            }

            points = [from.Point];
            if (from.Connector is { } startConnector)
            {
                points.Add(startConnector);
            }

            foreach (var cell in path)
            {
                points.Add(grid.CellCenter(cell % grid.Columns, cell / grid.Columns));
            }

            if (to.Connector is { } goalConnector)
            {
                points.Add(goalConnector);
            }

            points.Add(to.Point);
            points = Straighten(Deduplicate(points), grid);
        }

        if (points.Count == 1)
        {
            points.Add(points[0]);
        }

        return new PathPlanningResult(PathPlanningStatus.Found, "", points)
        {
            StartSnapped = from.Snapped,
            GoalSnapped = to.Snapped,
            BlockingObjectId = from.Blocker?.ObjectId ?? to.Blocker?.ObjectId,
            ObstacleCount = obstacles.Count,
            GridCells = cells,
            ExpandedCells = expanded,
            Windowed = windowed,
        };
    }

    /// <summary>The grid <see cref="Plan"/> builds for the same query, for tools that check its paths (e.g. against an
    /// independent shortest-path search).</summary>
    /// <param name="start">Where the walk starts.</param>
    /// <param name="goal">Where it ends.</param>
    /// <param name="obstacles">The obstacles.</param>
    /// <param name="options">Radius and grid; defaults when null.</param>
    /// <returns>The grid, or null when the search area is too large.</returns>
    public static OccupancyGrid? BuildGrid(Vector2D start, Vector2D goal, IReadOnlyList<FloorObstacle> obstacles, PathPlanningOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(obstacles);
        options ??= new PathPlanningOptions();
        options.Validate();
        var (area, _) = SearchArea(start, goal, obstacles, options);
        return area is { } a ? OccupancyGrid.Build(a, options.Resolution, options.AvatarRadius, obstacles, long.MaxValue, CancellationToken.None) : null;
    }

    private static (Rect2D? Area, bool Windowed) SearchArea(Vector2D start, Vector2D goal, IReadOnlyList<FloorObstacle> obstacles, PathPlanningOptions options)
    {
        var res = options.Resolution;
        var pad = options.AvatarRadius + (2 * res) + (res * Math.Sqrt(0.5));
        var ends = Rect2D.Around(start, goal);
        var all = ends;
        foreach (var o in obstacles)
        {
            all = all.Union(o.Footprint.Bounds);
        }

        var full = all.Inflate(pad);
        if (Cells(full, res) <= options.MaxCells)
        {
            return (full, false);
        }

        // The largest margin m around start and goal with (w + 2m)(d + 2m) cells of res² fitting the budget.
        var w = ends.Width;
        var d = ends.Depth;
        var budget = options.MaxCells * 0.95 * res * res;
        var b = w + d;
        var discriminant = (b * b) - (4 * ((w * d) - budget));
        var margin = discriminant < 0 ? -1 : (-b + Math.Sqrt(discriminant)) / 4;
        if (margin < pad)
        {
            return (null, true);
        }

        return (ends.Inflate(margin).Intersect(full), true);
    }

    private static long Cells(Rect2D area, double resolution) =>
        (long)Math.Ceiling(area.Width / resolution) * (long)Math.Ceiling(area.Depth / resolution);

    /// <summary>Where the path leaves from (or arrives at) <paramref name="point"/>: its cell, the path's end point, an
    /// optional cell centre joining a free point in a blocked cell to the grid, or the obstacle blocking it.</summary>
    private static (int Cell, Vector2D Point, Vector2D? Connector, bool Snapped, FloorObstacle? Blocker) Anchor(Vector2D point, OccupancyGrid grid, Lazy<FloorIndex> lazyIndex, PathPlanningOptions options)
    {
        var (column, row) = grid.CellOf(point);
        if (!grid.IsBlocked(column, row))
        {
            return ((row * grid.Columns) + column, point, null, false, null);
        }

        var index = lazyIndex.Value;
        var radius = options.AvatarRadius;
        var (blocker, distance) = index.Nearest(point, radius);
        var inside = blocker is not null && distance < radius;
        var reach = inside ? options.SnapDistance : Math.Max(options.SnapDistance, 3 * grid.Resolution);
        var span = (int)Math.Ceiling(reach / grid.Resolution) + 1;
        var candidates = new List<(double Distance, int Column, int Row)>();
        for (var r = row - span; r <= row + span; r++)
        {
            for (var c = column - span; c <= column + span; c++)
            {
                if (grid.IsBlocked(c, r))
                {
                    continue;
                }

                var d = Vector2D.Distance(grid.CellCenter(c, r), point);
                if (d <= reach)
                {
                    candidates.Add((d, c, r));
                }
            }
        }

        candidates.Sort((a, b) => a.Distance.CompareTo(b.Distance));
        foreach (var (_, c, r) in candidates)
        {
            var centre = grid.CellCenter(c, r);
            if (inside)
            {
                return ((r * grid.Columns) + c, centre, null, true, blocker);
            }

            // A free point beside the inflated boundary: the leg to the grid must itself keep the clearance.
            if (index.FirstCloserThan(point, centre, radius) is null)
            {
                return ((r * grid.Columns) + c, point, centre, false, null);
            }
        }

        return (-1, point, null, false, blocker ?? index.Nearest(point, radius + grid.Resolution).Obstacle);
    }

    /// <summary>String pulling: from each kept corner, jump to the farthest later point a straight segment in free
    /// cells reaches, looking up to <see cref="Lookahead"/> points past the last one seen; twice, so the second pass
    /// also cuts the corners the first one kept.</summary>
    private static List<Vector2D> Straighten(List<Vector2D> points, OccupancyGrid grid)
    {
        for (var pass = 0; pass < 2 && points.Count > 2; pass++)
        {
            var result = new List<Vector2D> { points[0] };
            var anchor = 0;
            while (anchor < points.Count - 1)
            {
                // The next point is always reachable: consecutive points are the search's own steps or a checked leg.
                var best = anchor + 1;
                var misses = 0;
                for (var j = anchor + 2; j < points.Count && misses < Lookahead; j++)
                {
                    if (grid.LineOfSight(points[anchor], points[j]))
                    {
                        best = j;
                        misses = 0;
                    }
                    else
                    {
                        misses++;
                    }
                }

                result.Add(points[best]);
                anchor = best;
            }

            points = result;
        }

        return points;
    }

    private static List<Vector2D> Deduplicate(List<Vector2D> points)
    {
        var result = new List<Vector2D>(points.Count);
        foreach (var p in points)
        {
            if (result.Count == 0 || Vector2D.Distance(result[^1], p) > 1e-12)
            {
                result.Add(p);
            }
        }

        return result;
    }

    private static PathPlanningResult Blocked(PathPlanningStatus status, string which, Vector2D point, FloorObstacle? blocker, PathPlanningOptions options, int obstacles, long cells, bool windowed)
    {
        var what = blocker is null ? "obstacles" : $"scene object '{blocker.ObjectId}' ({blocker.ObjectName})";
        return new PathPlanningResult(status, $"The {which} {Point(point)} lies within {Invariant.Number(options.AvatarRadius)} m of {what} and no free cell is within the snap distance of {Invariant.Number(options.SnapDistance)} m.", [])
        {
            BlockingObjectId = blocker?.ObjectId,
            ObstacleCount = obstacles,
            GridCells = cells,
            Windowed = windowed,
        };
    }

    private static PathPlanningResult TimedOut(PathPlanningOptions options, int obstacles, long cells, bool windowed) =>
        new(PathPlanningStatus.TimedOut, $"The query ran out of its time budget of {Invariant.Number(options.TimeBudget.TotalSeconds)} s ({obstacles} obstacles, {cells} grid cells).", [])
        {
            ObstacleCount = obstacles,
            GridCells = cells,
            Windowed = windowed,
        };

    private static string Point(Vector2D p) => $"({Invariant.Number(p.X)}, {Invariant.Number(p.Z)})";

    private static void RequireFinite(Vector2D p, string name)
    {
        if (!p.IsFinite)
        {
            throw new ArgumentException($"The {name} {Point(p)} is not a finite point.", name);
        }
    }
}
