using MMI.Bench;
using System.Diagnostics;
using System.Globalization;
using InverseKinematics.Tests.Support;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Service;
using MMIServices.InverseKinematics.Skeleton;
using MMIServices.InverseKinematics.Solving;
using MMIStandard;

namespace InverseKinematics.Bench;

/// <summary>
/// Accuracy and solve time of the IK library. Targets come from <see cref="HumanReach"/> (where a person can put a
/// hand, with a wrist rotation a person can take there); errors are measured with MMICSharp's IntermediateSkeleton.
/// Usage: <c>dotnet run -c Release --project bench/InverseKinematics.Bench [-- targets]</c> (default 1000).
/// </summary>
internal static class Program
{
    private const double PositionGoal = 0.001;
    private const double RotationGoalDegrees = 1;
    private const double SingleHandBudgetMicroseconds = 200;
    private const double FullBodyBudgetMicroseconds = 1000;

    public static int Main(string[] args)
    {
        CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
        var count = args.Length > 0 ? int.Parse(args[0], CultureInfo.InvariantCulture) : 1000;
        Console.WriteLine($"IK benchmark: {count} targets per case; {Environment.ProcessorCount} cores ({CpuModel()}), {Environment.OSVersion}, .NET {Environment.Version}");
        Console.WriteLine($"Load average at start: {LoadAverage()}");
        Console.WriteLine();

        var ok = true;
        var cases = DrawHandTargets(count, seed: 20261217, body: i => DefaultAvatar.Create("bench-" + i, 1.5 + (new Random(i).NextDouble() * 0.5)));
        ok &= Accuracy("DefaultAvatar 1.5–2.0 m, hand targets ≤ 0.9 arm lengths", cases);
        ok &= Accuracy("MOSIM default skeleton (no Setup), hand targets ≤ 0.9 arm lengths", DrawHandTargets(count, seed: 7, body: i => MosimDefaultSkeleton.CreateDescription("mosim-" + i)));
        FarTargets(count);
        Continuity(20);
        Console.WriteLine();

        ok &= Timing(cases);
        Console.WriteLine();
        Console.WriteLine($"Load average at end: {LoadAverage()}");
        Console.WriteLine(ok ? "All goals met." : "SOME GOALS MISSED.");
        return ok ? 0 : 1;
    }

    private sealed record HandCase(HumanReach Body, IKSolver Solver, bool Left, Vector3D Position, QuaternionD Rotation)
    {
        public IKGoal[] Goals { get; } = [IKGoal.Pose(HumanReach.Wrist(Left), Position, Rotation)];
    }

    private static List<HandCase> DrawHandTargets(int count, int seed, Func<int, MAvatarDescription> body)
    {
        var random = new Random(seed);
        var cases = new List<HandCase>(count);
        for (var i = 0; i < count; i++)
        {
            var reach = new HumanReach(body(i));
            var left = random.Next(2) == 0;
            var position = reach.DrawPosition(random, left);
            cases.Add(new HandCase(reach, new IKSolver(reach.Description), left, position, reach.DrawRotation(random, left, position)));
        }

        return cases;
    }

    private static bool Accuracy(string title, List<HandCase> cases)
    {
        var positionErrors = new List<double>();
        var rotationErrors = new List<double>();
        var met = 0;
        var agree = 0;
        foreach (var c in cases)
        {
            var result = c.Solver.Solve(c.Body.Zero, c.Goals);
            var skeleton = c.Body.Skeleton;
            skeleton.SetChannelData(result.Posture);
            var id = result.Posture.AvatarID;
            var wrist = HumanReach.Wrist(c.Left);
            var positionError = Vector3D.Distance(Vector3D.From(skeleton.GetGlobalJointPosition(id, wrist)), c.Position);
            var rotationError = QuaternionD.AngleRadians(QuaternionD.From(skeleton.GetGlobalJointRotation(id, wrist)), c.Rotation) * 180 / Math.PI;
            positionErrors.Add(positionError);
            rotationErrors.Add(rotationError);
            var ok = positionError <= PositionGoal && rotationError <= RotationGoalDegrees;
            met += ok ? 1 : 0;
            agree += ok == result.Success ? 1 : 0;
        }

        var share = 100.0 * met / cases.Count;
        Console.WriteLine($"{title}:");
        Console.WriteLine($"  within 1 mm and 1°: {met}/{cases.Count} = {share:F1} % (goal ≥ 99 %); Success agrees with the measurement for {agree}/{cases.Count}");
        Console.WriteLine($"  position error p50 {Percentile(positionErrors, 50) * 1000:F6} mm, p99 {Percentile(positionErrors, 99) * 1000:F6} mm, max {positionErrors.Max() * 1000:F6} mm");
        Console.WriteLine($"  rotation error p50 {Percentile(rotationErrors, 50):F6}°, p99 {Percentile(rotationErrors, 99):F6}°, max {rotationErrors.Max():F6}°");
        return share >= 99;
    }

    /// <summary>Targets 0.9–1.1 arm lengths from the shoulder: the spine and shoulder girdle have to help.</summary>
    private static void FarTargets(int count)
    {
        var random = new Random(42);
        var met = 0;
        var spineMoved = 0;
        var errors = new List<double>();
        for (var i = 0; i < count; i++)
        {
            var body = new HumanReach(DefaultAvatar.Create("far-" + i, 1.5 + (random.NextDouble() * 0.5)));
            var left = random.Next(2) == 0;
            var target = body.DrawPosition(random, left, 0.9, 1.1);
            var result = new IKSolver(body.Description).Solve(body.Zero, [IKGoal.Position(HumanReach.Wrist(left), target)]);
            body.Skeleton.SetChannelData(result.Posture);
            var error = Vector3D.Distance(Vector3D.From(body.Skeleton.GetGlobalJointPosition(result.Posture.AvatarID, HumanReach.Wrist(left))), target);
            errors.Add(error);
            met += error <= PositionGoal ? 1 : 0;
            var spine = body.Zero.PostureData.Skip(14).Take(21).SequenceEqual(result.Posture.PostureData.Skip(14).Take(21));
            spineMoved += spine ? 0 : 1;
        }

        Console.WriteLine("Hand targets 0.9–1.1 arm lengths from the shoulder (position only; spine and shoulder girdle help):");
        Console.WriteLine($"  within 1 mm: {met}/{count} = {100.0 * met / count:F1} %; spine moved for {spineMoved}; error p99 {Percentile(errors, 99) * 1000:F3} mm, max {errors.Max() * 1000:F1} mm");
    }

    /// <summary>A hand target moving 1 cm per frame along <see cref="HumanReach.PathWaypoints"/> with the sampler's wrist
    /// choices blended between random ones at the corners (so every frame's rotation is one a person can take), each
    /// frame's result fed back as the next input (as an MMU does): the largest change of any joint's local rotation
    /// between two frames.</summary>
    private static void Continuity(int avatars)
    {
        var random = new Random(3);
        var turns = new List<double>();
        var unmet = 0;
        for (var a = 0; a < avatars; a++)
        {
            var body = new HumanReach(DefaultAvatar.Create("path-" + a, 1.5 + (random.NextDouble() * 0.5)));
            var solver = new IKSolver(body.Description);
            var left = a % 2 == 0;
            var waypoints = body.PathWaypoints(left);
            var hands = waypoints.Select(_ => HumanReach.DrawHand(random)).ToArray();
            var posture = body.Zero;
            List<MQuaternion>? previous = null;
            for (var leg = 0; leg + 1 < waypoints.Length; leg++)
            {
                var steps = (int)Math.Ceiling(Vector3D.Distance(waypoints[leg], waypoints[leg + 1]) / 0.01);
                for (var k = leg == 0 ? 0 : 1; k <= steps; k++)
                {
                    var t = (double)k / steps;
                    var target = Vector3D.Lerp(waypoints[leg], waypoints[leg + 1], t);
                    var goal = IKGoal.Pose(HumanReach.Wrist(left), target, body.Rotation(left, target, HumanReach.Hand.Lerp(hands[leg], hands[leg + 1], t)));
                    var result = solver.Solve(posture, [goal]);
                    unmet += result.Success ? 0 : 1;
                    posture = result.Posture;
                    body.Skeleton.SetChannelData(posture);
                    var local = body.Skeleton.GetLocalJointRotations(posture.AvatarID);
                    if (previous != null)
                    {
                        turns.Add(local.Zip(previous, (x, y) => QuaternionD.AngleRadians(QuaternionD.From(x), QuaternionD.From(y)) * 180 / Math.PI).Max());
                    }

                    previous = local;
                }
            }
        }

        Console.WriteLine($"A hand target moving 1 cm per frame through the reach space ({avatars} avatars, {turns.Count + avatars} frames, output fed back as input):");
        Console.WriteLine($"  largest joint turn per frame: p50 {Percentile(turns, 50):F2}°, p99 {Percentile(turns, 99):F2}°, max {turns.Max():F2}°; frames not met: {unmet}");
    }

    private static bool Timing(List<HandCase> cases)
    {
        var fullBody = FullBodyGoals(cases);
        var registry = new IKAvatarRegistry();
        var service = new InverseKinematicsService(registry);
        foreach (var c in cases)
        {
            service.Setup(c.Body.Description, []);
        }

        var wire = cases.Select(c => new List<MConstraint>
        {
            new(Guid.NewGuid().ToString())
            {
                JointConstraint = new MJointConstraint(HumanReach.Wrist(c.Left))
                {
                    GeometryConstraint = new MGeometryConstraint(string.Empty)
                    {
                        ParentToConstraint = new MTransform(Guid.NewGuid().ToString(), c.Position.ToMVector3(), c.Rotation.ToMQuaternion()),
                    },
                },
            },
        }).ToList();

        // Warm up until the JIT has promoted the hot paths (tiered compilation), then measure.
        var warm = Stopwatch.StartNew();
        while (warm.Elapsed < TimeSpan.FromSeconds(3))
        {
            foreach (var (c, i) in cases.Select((c, i) => (c, i)))
            {
                c.Solver.Solve(c.Body.Zero, c.Goals);
                c.Solver.Solve(c.Body.Zero, fullBody[i]);
                service.CalculateIKPosture(c.Body.Zero, wire[i], []);
            }
        }

        Console.WriteLine("Solve time, Release, one thread, in process (wall time per call; CPU = the thread's CPU time per call):");
        var single = Measure(cases, (c, _) => c.Solver.Solve(c.Body.Zero, c.Goals));
        Report("single hand, IKSolver.Solve (position + rotation)", single, SingleHandBudgetMicroseconds);
        var onWire = Measure(cases, (c, i) => service.CalculateIKPosture(c.Body.Zero, wire[i], []));
        Report("single hand, service CalculateIKPosture (MOSIM-shaped MConstraint)", onWire, SingleHandBudgetMicroseconds);
        var full = Measure(cases, (c, i) => c.Solver.Solve(c.Body.Zero, fullBody[i]));
        Report("hands + feet + pelvis (5 goals)", full, FullBodyBudgetMicroseconds);
        return single.Mean <= SingleHandBudgetMicroseconds && full.Mean <= FullBodyBudgetMicroseconds;
    }

    /// <summary>Both hands at drawn targets, the pelvis lowered and shifted a little, the feet planted or stepping.</summary>
    private static List<IKGoal[]> FullBodyGoals(List<HandCase> cases)
    {
        var random = new Random(5);
        var goals = new List<IKGoal[]>(cases.Count);
        foreach (var c in cases)
        {
            var body = c.Body;
            var other = body.DrawPosition(random, !c.Left);
            var pelvis = body.Position(MJointType.PelvisCentre) + new Vector3D((random.NextDouble() - 0.5) * 0.04, -random.NextDouble() * 0.06, (random.NextDouble() - 0.5) * 0.04);
            var turn = QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, (random.NextDouble() - 0.5) * 0.17);
            var step = new Vector3D(0, random.NextDouble() * 0.08, random.NextDouble() * 0.2);
            var pitch = QuaternionD.FromAxisAngleRadians(Vector3D.UnitX, (random.NextDouble() - 0.5) * 0.35);
            goals.Add(
            [
                c.Goals[0],
                IKGoal.Pose(HumanReach.Wrist(!c.Left), other, body.DrawRotation(random, !c.Left, other)),
                IKGoal.Pose(MJointType.PelvisCentre, pelvis, turn * body.Rotation(MJointType.PelvisCentre)),
                IKGoal.Pose(MJointType.LeftBall, body.Position(MJointType.LeftAnkle), body.Rotation(MJointType.LeftAnkle)),
                IKGoal.Pose(MJointType.RightBall, body.Position(MJointType.RightAnkle) + step, pitch * body.Rotation(MJointType.RightAnkle)),
            ]);
        }

        return goals;
    }

    private sealed record Timings(List<double> Wall, double Mean, double CpuMean);

    private static Timings Measure(List<HandCase> cases, Action<HandCase, int> solve)
    {
        const int Rounds = 5;
        var wall = new List<double>(cases.Count * Rounds);
        var cpuStart = ThreadClock.Seconds();
        var total = Stopwatch.StartNew();
        for (var round = 0; round < Rounds; round++)
        {
            for (var i = 0; i < cases.Count; i++)
            {
                var start = Stopwatch.GetTimestamp();
                solve(cases[i], i);
                wall.Add(Stopwatch.GetElapsedTime(start).TotalMicroseconds);
            }
        }

        var calls = cases.Count * Rounds;
        return new Timings(wall, total.Elapsed.TotalMicroseconds / calls, (ThreadClock.Seconds() - cpuStart) * 1e6 / calls);
    }

    private static void Report(string what, Timings t, double budget)
    {
        var cpu = double.IsNaN(t.CpuMean) ? "n/a" : $"{t.CpuMean:F0} µs";
        Console.WriteLine(
            $"  {what}: mean {t.Mean:F0} µs, p50 {Percentile(t.Wall, 50):F0} µs, p90 {Percentile(t.Wall, 90):F0} µs, p99 {Percentile(t.Wall, 99):F0} µs; CPU {cpu}; budget {budget:F0} µs (mean) {(t.Mean <= budget ? "met" : "MISSED")}");
    }

    private static double Percentile(List<double> values, double percent)
    {
        var sorted = values.Order().ToList();
        var index = (int)Math.Ceiling(percent / 100 * sorted.Count) - 1;
        return sorted[Math.Clamp(index, 0, sorted.Count - 1)];
    }

    private static string LoadAverage() => File.Exists("/proc/loadavg") ? File.ReadAllText("/proc/loadavg").Trim() : "n/a";

    private static string CpuModel()
    {
        if (!File.Exists("/proc/cpuinfo"))
        {
            return "cpu unknown";
        }

        var line = File.ReadLines("/proc/cpuinfo").FirstOrDefault(l => l.StartsWith("model name", StringComparison.Ordinal));
        return line == null ? "cpu unknown" : line[(line.IndexOf(':', StringComparison.Ordinal) + 1)..].Trim();
    }
}
