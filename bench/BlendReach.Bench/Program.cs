using System.Diagnostics;
using System.Globalization;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;
using MMUs.BlendReach;
using MMUs.BlendReach.Kinematics;

namespace BlendReach.Bench;

/// <summary>Draws random reachable targets, reaches them with the MMU and reports the errors and timings.</summary>
internal static class Program
{
    private const double Dt = 1.0 / 30;

    private static string WorstTurn = "";

    public static int Main(string[] args)
    {
        CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
        var count = args.Length > 0 ? int.Parse(args[0], CultureInfo.InvariantCulture) : 1000;
        Console.WriteLine($"BlendReach benchmark: {count} targets per case, {Environment.ProcessorCount} cores, {Environment.OSVersion}, .NET {Environment.Version}");
        var ok = true;
        foreach (var height in new[] { DefaultAvatar.DefaultBodyHeight, 1.95, 1.55 })
        {
            ok &= RunAvatar(height, count);
        }

        ok &= LookupTiming();
        Console.WriteLine(ok ? "All targets met." : "SOME TARGETS MISSED.");
        return ok ? 0 : 1;
    }

    private static bool RunAvatar(double height, int count)
    {
        var avatar = DefaultAvatar.Create("bench", height);
        var watch = Stopwatch.StartNew();
        var mmu = new BlendReachMMU();
        var init = mmu.Initialize(avatar, []);
        var initTime = watch.Elapsed;
        if (!init.Successful)
        {
            Console.WriteLine(string.Join("; ", init.LogData ?? []));
            return false;
        }

        var model = mmu.Model!;
        var skeleton = model.Library.Skeleton;
        Console.WriteLine();
        Console.WriteLine($"Avatar {height:F2} m: Initialize {initTime.TotalMilliseconds:F0} ms (table {mmu.TableReport})");

        var random = new Random(20261213 + (int)(height * 100));
        var start = Start(model, skeleton);
        var targets = new List<(Vector3D World, ReachSide Side)>();
        var drawn = new List<(double U, double V)>();
        var arm = model.Library.RightArm;
        var startPose = skeleton.FromValues(start);
        var gp = new Vector3D[skeleton.Count];
        var gr = new QuaternionD[skeleton.Count];
        skeleton.Forward(startPose, gp, gr);
        var body = arm.BodyAxes(startPose, out _);
        for (var i = 0; i < count; i++)
        {
            // A reachable target: the wrist position of a random blend of the clips, on a random side.
            var side = random.Next(2) == 0 ? ReachSide.Right : ReachSide.Left;
            var u = random.NextDouble();
            var v = random.NextDouble();
            var pose = startPose.Clone();
            model.Library.Blender(side).Evaluate(model.Library.Space.Weights(u, v), 1, pose);
            var local = model.Library.Arm(side).WristInPelvisFrame(pose);
            targets.Add((gp[arm.Pelvis] + (body * local), side));
            drawn.Add((u, v));
        }

        var ok = true;

        // The table alone (bilinear inversion, no polish on the blend): the wrist a plan's weights reach at the end.
        var tableOnly = new List<double>();
        foreach (var (target, side) in targets)
        {
            var a = model.Library.Arm(side);
            var local = body.Inverse * (target - gp[a.Pelvis]);
            var plan = model.Plan(local, side, interpolate: true, polish: false);
            tableOnly.Add(Vector3D.Distance(model.WristAt(side, plan.U, plan.V), local));
        }

        Console.WriteLine($"  {"table interpolation only",-30} mean {tableOnly.Average() * 1000,7:F2} mm  max {tableOnly.Max() * 1000,7:F2} mm  p95 {Percentile(tableOnly, 0.95) * 1000,7:F2} mm  (weights only, no MMU run)");
        foreach (var (name, properties, meanLimit, maxLimit) in new (string, Dictionary<string, string>, double, double)[]
        {
            ("nearest entry", new() { ["Interpolate"] = "false" }, 0.030, double.PositiveInfinity),
            ("interpolated (+ blend polish)", new() { ["Interpolate"] = "true" }, 0.010, 0.025),
            ("interpolated + IK refinement", new() { ["Refine"] = "true" }, 0.001, double.PositiveInfinity),
        })
        {
            var errors = new List<double>();
            var maxTurn = 0.0;
            var steps = 0;
            foreach (var (target, side) in targets)
            {
                var p = new Dictionary<string, string>(properties)
                {
                    ["TargetPosition"] = FormattableString.Invariant($"{target.X:R},{target.Y:R},{target.Z:R}"),
                    ["Hand"] = side.ToString(),
                };
                var (error, turn, n) = Reach(mmu, skeleton, start, target, side, p);
                errors.Add(error);
                maxTurn = Math.Max(maxTurn, turn);
                steps += n;
            }

            var worstIndex = errors.IndexOf(errors.Max());
            var mean = errors.Average();
            var max = errors.Max();
            var pass = mean <= meanLimit && max <= maxLimit && maxTurn <= 10;
            ok &= pass;
            Console.WriteLine($"  {name,-30} mean {mean * 1000,7:F2} mm  max {max * 1000,7:F2} mm  p95 {Percentile(errors, 0.95) * 1000,7:F2} mm  max turn/frame {maxTurn,5:F2} deg  ({steps} steps) {(pass ? "ok" : "MISSED")}");
            if (Environment.GetEnvironmentVariable("BENCH_VERBOSE") == "1")
            {
                Console.WriteLine($"    worst target drawn at (u, v) = ({drawn[worstIndex].U:F4}, {drawn[worstIndex].V:F4})");
            }

            if (maxTurn > 10)
            {
                Console.WriteLine($"    largest turn: {WorstTurn}");
            }
        }

        return ok;
    }

    private static (double Error, double MaxTurn, int Steps) Reach(BlendReachMMU mmu, SkeletonModel skeleton, List<double> start, Vector3D target, ReachSide side, Dictionary<string, string> properties)
    {
        var instruction = new MInstruction(Guid.NewGuid().ToString(), "reach", "Pose/Reach") { Properties = properties };
        var state = new MSimulationState(new MAvatarPostureValues("bench", start), new MAvatarPostureValues("bench", start));
        var response = mmu.AssignInstruction(instruction, state);
        if (!response.Successful)
        {
            throw new InvalidOperationException(string.Join("; ", response.LogData ?? []));
        }

        var previous = new QuaternionD[skeleton.Count];
        var current = new QuaternionD[skeleton.Count];
        var gp = new Vector3D[skeleton.Count];
        skeleton.Forward(skeleton.FromValues(start), gp, previous);
        var maxTurn = 0.0;
        var posture = start;
        for (var step = 0; step < 1000; step++)
        {
            var result = mmu.DoStep(Dt, new MSimulationState(state.Initial, new MAvatarPostureValues("bench", posture)));
            posture = result.Posture.PostureData;
            skeleton.Forward(skeleton.FromValues(posture), gp, current);
            for (var j = 0; j < skeleton.Count; j++)
            {
                var turn = QuaternionD.AngleRadians(previous[j], current[j]) * 180 / Math.PI;
                if (turn > maxTurn)
                {
                    maxTurn = turn;
                    WorstTurn = $"{skeleton.Ids[j]} at step {step}, hand {side}";
                }
            }

            (previous, current) = (current, previous);
            if (result.Events.Any(e => e.Type == "end"))
            {
                var wrist = gp[skeleton[side == ReachSide.Left ? MJointType.LeftWrist : MJointType.RightWrist]];
                return (Vector3D.Distance(wrist, target), maxTurn, step + 1);
            }
        }

        throw new InvalidOperationException("The reach did not end.");
    }

    private static List<double> Start(ReachModel model, SkeletonModel skeleton)
    {
        // The idle clip's first frame, stood somewhere in the scene and turned, so the pelvis frame matters.
        var pose = model.Library.Right[0].Frames[0].Clone();
        var left = model.Library.Left[0].Frames[0];
        foreach (var j in model.Library.LeftArm.Driven.Except(model.Library.LeftArm.Spine))
        {
            pose.Rotation[j] = left.Rotation[j];
            pose.Translation[j] = left.Translation[j];
        }

        var root = skeleton[MJointType.Root];
        pose.Translation[root] = new Vector3D(1.2, 0, -0.7);
        pose.Rotation[root] = QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, 35 * Math.PI / 180);
        return skeleton.ToValues(pose);
    }

    private static bool LookupTiming()
    {
        var mmu = new BlendReachMMU();
        mmu.Initialize(DefaultAvatar.Create("bench"), []);
        var model = mmu.Model!;
        var random = new Random(7);
        var table = model.RightTable;
        var queries = Enumerable.Range(0, 10_000).Select(_ => table.Positions[random.Next(table.Count)] + new Vector3D(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5) * 0.04).ToArray();
        var sink = 0.0;
        foreach (var q in queries)
        {
            sink += model.Plan(q, ReachSide.Right, interpolate: true, polish: false).U;
        }

        const int rounds = 20;
        var watch = Stopwatch.StartNew();
        for (var r = 0; r < rounds; r++)
        {
            foreach (var q in queries)
            {
                sink += model.Plan(q, ReachSide.Right, interpolate: true, polish: false).U;
            }
        }

        var perQuery = watch.Elapsed.TotalMicroseconds / (rounds * queries.Length);
        watch.Restart();
        for (var r = 0; r < rounds; r++)
        {
            foreach (var q in queries)
            {
                sink += table.Nearest(q).Distance;
            }
        }

        var nearestOnly = watch.Elapsed.TotalMicroseconds / (rounds * queries.Length);
        watch.Restart();
        foreach (var q in queries.Take(1000))
        {
            sink += table.NearestByScan(q).Distance;
        }

        var scan = watch.Elapsed.TotalMicroseconds / 1000;
        var nearestIdx = queries.Select(q => table.Nearest(q).Index).ToArray();
        watch.Restart();
        for (var r = 0; r < rounds; r++)
        {
            for (var k = 0; k < queries.Length; k++)
            {
                sink += table.Interpolate(queries[k], nearestIdx[k]).U;
            }
        }

        var interp = watch.Elapsed.TotalMicroseconds / (rounds * queries.Length);
        var w = new double[model.Library.Space.Count];
        watch.Restart();
        for (var r = 0; r < rounds; r++)
        {
            for (var k = 0; k < queries.Length; k++)
            {
                model.Library.Space.Weights(table.U(k), table.V(k), w);
                sink += w[0];
            }
        }

        var weights = watch.Elapsed.TotalMicroseconds / (rounds * queries.Length);
        Console.WriteLine($"  parts: interpolation {interp:F2} us, weights {weights:F2} us");
        Console.WriteLine();
        watch.Restart();
        foreach (var q in queries.Take(2000))
        {
            sink += model.Plan(q, ReachSide.Right, interpolate: true, polish: true).U;
        }

        var withPolish = watch.Elapsed.TotalMicroseconds / 2000;
        Console.WriteLine($"Lookup per query: {perQuery:F2} us (k-d nearest {nearestOnly:F2} us + interpolation + weights); linear scan would be {scan:F1} us; whole plan with polish {withPolish:F1} us  [{sink:F0}]");
        return perQuery <= 5;
    }

    private static double Percentile(List<double> values, double p)
    {
        var sorted = values.OrderBy(v => v).ToList();
        return sorted[(int)Math.Min(sorted.Count - 1, Math.Round(p * (sorted.Count - 1)))];
    }
}
