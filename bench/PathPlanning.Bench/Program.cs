using MMI.Bench;
using System.Diagnostics;
using System.Globalization;
using System.Text;
using MMIServices.CollisionDetection.Floor;
using MMIServices.PathPlanning.Planning;
using MMIServices.PathPlanning.Service;
using MMIStandard;

namespace PathPlanning.Bench;

/// <summary>
/// Plans random walks through a generated hall with the path planning service, checks each path by dense sampling
/// against the real shapes, compares its length with the shortest 8-connected path through the same grid (a plain
/// Dijkstra written here), and times the service calls. Exits with 1 when a target is missed.
/// </summary>
internal static class Program
{
    private const double Radius = 0.3;
    private const double Bottom = PathPlanningOptions.DefaultFloorClearance;
    private const double Top = 1.75;

    public static int Main(string[] args)
    {
        CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
        var queries = Option(args, "--queries", 100);
        var obstacleCount = Option(args, "--obstacles", 200);
        var seed = Option(args, "--seed", 2026);
        var output = new StringBuilder();
        void Say(string line)
        {
            Console.WriteLine(line);
            output.AppendLine(line);
        }

        Say($"Path planning benchmark: {Hall.Size} x {Hall.Size} m hall, {obstacleCount} obstacles, {queries} queries, seed {seed}");
        Say($"Machine: {Environment.ProcessorCount} cores, {Environment.OSVersion}, .NET {Environment.Version}, {(IsRelease() ? "Release" : "DEBUG build: timings are not representative")}, load average {LoadAverage()}");

        var obstacles = Hall.Generate(obstacleCount, seed);
        var scene = obstacles.Select(o => o.SceneObject).Append(Hall.Floor()).ToList();
        var properties = new Dictionary<string, string>(StringComparer.Ordinal)
        {
            ["mode"] = "2D",
            ["time"] = "1",
            ["radius"] = Radius.ToString("R", CultureInfo.InvariantCulture),
            ["height"] = "0.5",
        };
        var options = PathPlanningOptions.FromProperties(properties);
        var floorScene = FloorScene.Build(scene, options.Band);
        var kinds = obstacles.GroupBy(o => o.Kind, StringComparer.Ordinal).Select(g => $"{g.Count()} {(string.Equals(g.Key, "box", StringComparison.Ordinal) ? "boxes" : g.Key + "s")}");
        Say($"Obstacles: {string.Join(", ", kinds)}; {floorScene.Obstacles.Count} of them reach into the band {Bottom}–{Top} m (the others are overhead), plus the floor slab");

        var service = new PathPlanningService();
        var random = new Random(seed + 1);
        var pairs = new List<(Vector2D Start, Vector2D Goal)>();
        while (pairs.Count < queries + 5)
        {
            var s = new Vector2D(0.3 + (random.NextDouble() * (Hall.Size - 0.6)), 0.3 + (random.NextDouble() * (Hall.Size - 0.6)));
            var g = new Vector2D(0.3 + (random.NextDouble() * (Hall.Size - 0.6)), 0.3 + (random.NextDouble() * (Hall.Size - 0.6)));
            if (Vector2D.Distance(s, g) < 2 || !Free(obstacles, s) || !Free(obstacles, g))
            {
                continue;
            }

            // Start and goal in free grid cells, so the shortest grid path below starts and ends where the planner's does.
            var grid = PathPlanner.BuildGrid(s, g, floorScene.Obstacles, options)!;
            var (sc, sr) = grid.CellOf(s);
            var (gc, gr) = grid.CellOf(g);
            if (grid.IsBlocked(sc, sr) || grid.IsBlocked(gc, gr))
            {
                continue;
            }

            pairs.Add((s, g));
        }

        // Warm-up, not measured: every query once, so that tiered compilation has optimised the code as it would
        // have in a service that has been running for a while.
        foreach (var (s, g) in pairs)
        {
            service.ComputePath(XZ(s), XZ(g), scene, properties);
        }

        // Timed loop: only the service calls, so that the checks' own allocations cannot put a collection into a call.
        var times = new List<double>();
        var cpu = new List<double>();
        var answers = new List<MPathConstraint>();
        GC.Collect();
        foreach (var (s, g) in pairs.Skip(5))
        {
            var cpuBefore = ThreadClock.NowMilliseconds();
            var watch = Stopwatch.StartNew();
            var path = service.ComputePath(XZ(s), XZ(g), scene, properties);
            watch.Stop();
            cpu.Add(ThreadClock.NowMilliseconds() - cpuBefore);
            times.Add(watch.Elapsed.TotalMilliseconds);
            answers.Add(path);
        }

        var ratios = new List<double>();
        var found = 0;
        var bothNone = 0;
        var missed = 0;
        var violations = 0;
        long samples = 0;
        var closest = double.PositiveInfinity;
        var corners = new List<int>();
        foreach (var ((s, g), path) in pairs.Skip(5).Zip(answers))
        {
            var grid = PathPlanner.BuildGrid(s, g, floorScene.Obstacles, options)!;
            var optimum = ShortestGridPath(grid, s, g);
            var points = path.PolygonPoints.Select(p => new Vector2D(p.ParentToConstraint.Position.X, p.ParentToConstraint.Position.Z)).ToList();
            if (points.Count == 0)
            {
                if (double.IsPositiveInfinity(optimum))
                {
                    bothNone++;
                }
                else
                {
                    missed++;
                    Say($"  MISSED: no path from {s} to {g}, the grid has one of {optimum:F3} m");
                }

                continue;
            }

            found++;
            corners.Add(points.Count);
            var length = 0.0;
            for (var i = 1; i < points.Count; i++)
            {
                length += Vector2D.Distance(points[i - 1], points[i]);
                var n = Math.Max(1, (int)Math.Ceiling(Vector2D.Distance(points[i - 1], points[i]) / 0.01));
                for (var k = 0; k <= n; k++)
                {
                    var q = Vector2D.Lerp(points[i - 1], points[i], (double)k / n);
                    samples++;
                    foreach (var o in obstacles)
                    {
                        var c = Checker.Clearance(o, q.X, q.Z, Radius, Bottom, Top);
                        closest = Math.Min(closest, c);
                        if (c < -1e-9)
                        {
                            violations++;
                            Say($"  COLLISION: path {s} -> {g} at {q} overlaps {o.SceneObject.ID} ({o.Kind}) by {-c:F6} m");
                        }
                    }
                }
            }

            ratios.Add(length / optimum);
        }

        times.Sort();
        cpu.Sort();
        ratios.Sort();
        double P(List<double> v, double p) => v[Math.Min(v.Count - 1, (int)Math.Ceiling(p * v.Count) - 1)];
        var timeOk = times[^1] <= 20;
        var ratioOk = ratios.Count == 0 || ratios[^1] <= 1.1;
        Say("");
        Say("| measure | result | target |");
        Say("| --- | --- | --- |");
        Say($"| queries | {times.Count} ({found} paths, {bothNone} without any grid path, {missed} missed) | every path the grid has is found |");
        Say($"| collisions in {samples:N0} samples every 1 cm x {obstacles.Count} shapes | {violations} (closest approach {closest * 1000:F1} mm beyond the radius) | 0 |");
        Say($"| length / shortest 8-connected grid path (Dijkstra) | mean {ratios.Average():F3}, p50 {P(ratios, 0.5):F3}, max {ratios[^1]:F3} | <= 1.1 |");
        Say($"| corners per path | mean {corners.Average():F1}, max {corners.Max()} | |");
        Say($"| wall time per ComputePath call | p50 {P(times, 0.5):F2} ms, p95 {P(times, 0.95):F2} ms, max {times[^1]:F2} ms, mean {times.Average():F2} ms | <= 20 ms |");
        Say($"| CPU time of the calling thread per call | p50 {P(cpu, 0.5):F2} ms, p95 {P(cpu, 0.95):F2} ms, max {cpu[^1]:F2} ms, mean {cpu.Average():F2} ms | |");
        Say("");
        Breakdown(scene, pairs.Skip(5).ToList(), options, Say);

        var ok = violations == 0 && missed == 0 && ratioOk && timeOk;
        Say(ok ? "All targets met." : "SOME TARGETS MISSED.");
        var directory = Path.Combine(AppContext.BaseDirectory, "..", "..", "..", "..", "..", "artifacts", "bench");
        Directory.CreateDirectory(directory);
        File.WriteAllText(Path.Combine(directory, "pathplanning.md"), output.ToString());
        return ok ? 0 : 1;
    }

    /// <summary>Where the time of a call goes, as the fastest of several repetitions per query (the repetition the
    /// scheduler interrupted least): scene conversion, the planner, and the grid alone.</summary>
    private static void Breakdown(List<MSceneObject> scene, List<(Vector2D Start, Vector2D Goal)> pairs, PathPlanningOptions options, Action<string> say)
    {
        const int Repetitions = 10;
        var build = new List<double>();
        var plan = new List<double>();
        var gridOnly = new List<double>();
        var whole = new List<double>();
        var service = new PathPlanningService();
        var properties = new Dictionary<string, string>(StringComparer.Ordinal) { ["radius"] = "0.3" };
        foreach (var (s, g) in pairs)
        {
            double b = double.MaxValue, p = double.MaxValue, o = double.MaxValue, w = double.MaxValue;
            for (var k = 0; k < Repetitions; k++)
            {
                var watch = Stopwatch.StartNew();
                var floorScene = FloorScene.Build(scene, options.Band);
                b = Math.Min(b, watch.Elapsed.TotalMilliseconds);
                watch.Restart();
                PathPlanner.Plan(s, g, floorScene.Obstacles, options);
                p = Math.Min(p, watch.Elapsed.TotalMilliseconds);
                watch.Restart();
                PathPlanner.BuildGrid(s, g, floorScene.Obstacles, options);
                o = Math.Min(o, watch.Elapsed.TotalMilliseconds);
                watch.Restart();
                service.ComputePath(XZ(s), XZ(g), scene, properties);
                w = Math.Min(w, watch.Elapsed.TotalMilliseconds);
            }

            build.Add(b);
            plan.Add(p);
            gridOnly.Add(o);
            whole.Add(w);
        }

        whole.Sort();
        say($"Fastest of {Repetitions} per query: whole ComputePath call median {whole[whole.Count / 2]:F2} ms, max {whole[^1]:F2} ms; means: scene objects to footprints {build.Average():F2} ms, planner {plan.Average():F2} ms, of which the grid {gridOnly.Average():F2} ms.");
    }

    /// <summary>Plain Dijkstra over the free cells, 8-connected with step costs 1 and √2 cells, from the start's cell to
    /// the goal's; plus the legs from start and goal to their cell centres. +∞ when the cells are not connected.</summary>
    private static double ShortestGridPath(OccupancyGrid grid, Vector2D start, Vector2D goal)
    {
        var (sc, sr) = grid.CellOf(start);
        var (gc, gr) = grid.CellOf(goal);
        var distance = new double[grid.Columns * grid.Rows];
        Array.Fill(distance, double.PositiveInfinity);
        var queue = new PriorityQueue<(int C, int R), double>();
        distance[(sr * grid.Columns) + sc] = 0;
        queue.Enqueue((sc, sr), 0);
        while (queue.TryDequeue(out var cell, out var d))
        {
            if (d > distance[(cell.R * grid.Columns) + cell.C])
            {
                continue;
            }

            if (cell.C == gc && cell.R == gr)
            {
                return d + Vector2D.Distance(start, grid.CellCenter(sc, sr)) + Vector2D.Distance(goal, grid.CellCenter(gc, gr));
            }

            for (var dz = -1; dz <= 1; dz++)
            {
                for (var dx = -1; dx <= 1; dx++)
                {
                    var (c, r) = (cell.C + dx, cell.R + dz);
                    if ((dx == 0 && dz == 0) || grid.IsBlocked(c, r))
                    {
                        continue;
                    }

                    var next = d + (grid.Resolution * (dx != 0 && dz != 0 ? Math.Sqrt(2) : 1));
                    if (next < distance[(r * grid.Columns) + c])
                    {
                        distance[(r * grid.Columns) + c] = next;
                        queue.Enqueue((c, r), next);
                    }
                }
            }
        }

        return double.PositiveInfinity;
    }

    private static bool Free(List<Obstacle> obstacles, Vector2D p) => obstacles.All(o => Checker.Clearance(o, p.X, p.Z, Radius, Bottom, Top) >= 0);

    private static MVector XZ(Vector2D p) => new() { Values = [p.X, p.Z] };

    private static int Option(string[] args, string name, int fallback)
    {
        var i = Array.IndexOf(args, name);
        return i >= 0 && i + 1 < args.Length ? int.Parse(args[i + 1], CultureInfo.InvariantCulture) : fallback;
    }

    private static bool IsRelease()
    {
#if DEBUG
        return false;
#else
        return true;
#endif
    }

    private static string LoadAverage()
    {
        try
        {
            return File.ReadAllText("/proc/loadavg").Split(' ')[0];
        }
        catch (IOException)
        {
            return "unknown";
        }
    }
}
