using System.Diagnostics;
using System.Globalization;
using BlendReach.Testing;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;
using MMUs.BlendReach;
using MMUs.BlendReach.Kinematics;

namespace BlendReach.Bench;

/// <summary>Reaches targets drawn from the anatomical region of issue 15 (not from the MMU's own reachable set) on
/// several avatars, through the MMU as a co-simulator drives it, and reports accepted share, errors per region, joint
/// speed, overshoot, elbow direction, lookup and set-up times. Exits with 1 when a target is missed.</summary>
internal static class Program
{
    private static readonly (string Name, Func<string, MAvatarDescription> Create)[] Avatars =
    [
        ("DefaultAvatar 1.50 m", id => DefaultAvatar.Create(id, 1.50)),
        ("DefaultAvatar 1.60 m", id => DefaultAvatar.Create(id, 1.60)),
        ("DefaultAvatar 1.75 m", id => DefaultAvatar.Create(id)),
        ("DefaultAvatar 1.90 m", id => DefaultAvatar.Create(id, 1.90)),
        ("DefaultAvatar 2.00 m", id => DefaultAvatar.Create(id, 2.00)),
        ("issue's description (shoulder 0.18/1.437, arm 0.56 m)", IssueAvatars.IssueDefault),
        ("MMICSharp unit description (arm 2 m)", IssueAvatars.UnitDefault),
    ];

    private static bool _ok = true;

    public static int Main(string[] args)
    {
        CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
        var count = args.Length > 0 ? int.Parse(args[0], CultureInfo.InvariantCulture) : 300;
        Console.WriteLine($"BlendReach benchmark: {count} region targets per avatar (half per hand), {Environment.ProcessorCount} cores, {Environment.OSVersion}, .NET {Environment.Version}");
        Console.WriteLine("Targets: 0.446-0.893 arm lengths (0.25-0.50 m of a 0.56 m arm) from the shoulder, hip to head height, 30 deg across to 60 deg out; avatar at (1.2, 0, -0.7) turned 35 deg, arms hanging.");
        SetUp();
        foreach (var (name, create) in Avatars)
        {
            RunAvatar(name, create, count);
        }

        IssueReproduction();
        Lookup();
        Console.WriteLine(_ok ? "All targets met." : "SOME TARGETS MISSED.");
        return _ok ? 0 : 1;
    }

    private static void Check(bool pass, string what)
    {
        if (!pass)
        {
            _ok = false;
            Console.WriteLine($"  MISSED: {what}");
        }
    }

    private static void SetUp()
    {
        // Set-up per avatar: the first avatar of a shape loads the clips and samples (or reads) its table; every later
        // avatar of the same proportions in the process shares that model.
        Console.WriteLine();
        Console.WriteLine("Set-up (Initialize) per avatar:");
        foreach (var (name, create) in Avatars)
        {
            var watch = Stopwatch.StartNew();
            var first = new BlendReachMMU();
            var response = first.Initialize(create("first"), []);
            var cold = watch.Elapsed.TotalMilliseconds;
            Check(response.Successful, $"{name}: Initialize failed: {string.Join(" ", response.LogData ?? [])}");
            var later = new List<double>();
            GC.Collect();
            for (var n = 0; n < 10; n++)
            {
                watch.Restart();
                var again = new BlendReachMMU();
                again.Initialize(create($"worker-{n}"), []);
                later.Add(watch.Elapsed.TotalMilliseconds);
                Check(again.TableReport.Contains("shared", StringComparison.Ordinal), $"{name}: avatar {n} did not share the model ({again.TableReport})");
            }

            Console.WriteLine($"  {name,-52} first {cold,7:F1} ms ({first.TableReport}); each of 10 more avatars of the same proportions: median {later.Order().ElementAt(5),5:F2} ms, max {later.Max(),5:F2} ms");
            // The median: a single slow one is another process taking the core, not this code.
            Check(later.Order().ElementAt(5) <= 20, $"{name}: set-up after the first took {later.Order().ElementAt(5):F1} ms (median, target <= 20 ms)");
        }
    }

    private static void RunAvatar(string name, Func<string, MAvatarDescription> create, int count)
    {
        var avatar = create("bench");
        var mmu = new BlendReachMMU();
        mmu.Initialize(avatar, []);
        var start = ReachDriver.StandingPosture(avatar, new Vector3D(1.2, 0, -0.7), 35);
        var regions = new[] { new ReachRegion(avatar, start, left: false), new ReachRegion(avatar, start, left: true) };
        var random = new Random(20261217);
        var targets = Enumerable.Range(0, count).Select(n => (Left: n % 2 == 1, Target: regions[n % 2].Sample(random))).ToList();
        Console.WriteLine();
        Console.WriteLine($"{name}: arm {regions[0].ArmLength:F3} m, shoulder at {regions[0].Shoulder.Y:F3} m, hip {regions[0].Hip:F3} m, head {regions[0].Head:F3} m");
        TableOnly(mmu.Model!, start, targets);
        foreach (var (mode, properties, meanLimit, maxLimit) in new (string, Dictionary<string, string>, double, double)[]
        {
            ("interpolated (default)", [], 0.010, 0.025),
            ("+ Refine=true", new(StringComparer.Ordinal) { ["Refine"] = "true" }, 0.001, 0.001),
            ("nearest entry (Interpolate=false)", new(StringComparer.Ordinal) { ["Interpolate"] = "false" }, double.PositiveInfinity, double.PositiveInfinity),
        })
        {
            var outcomes = targets.Select(t => (t.Left, t.Target, Outcome: ReachDriver.Run(mmu, avatar, start, t.Target, t.Left, properties))).ToList();
            var accepted = outcomes.Where(o => o.Outcome.Accepted).ToList();
            var errors = accepted.Select(o => o.Outcome.Error).ToList();
            var turn = accepted.Max(o => o.Outcome.MaxTurnDegrees);
            var overshoot = accepted.Max(o => o.Outcome.Overshoot);
            var natural = accepted.Count(o => o.Outcome.Elbow.Y <= 0.5 && o.Outcome.Elbow.X >= -0.5);
            Console.WriteLine($"  {mode,-34} accepted {accepted.Count,4}/{outcomes.Count} ({100.0 * accepted.Count / outcomes.Count,5:F1} %)  error mean {errors.Average() * 1000,6:F2} mm  p95 {Percentile(errors, 0.95) * 1000,6:F2} mm  max {errors.Max() * 1000,6:F2} mm  max turn/frame {turn,4:F1} deg  overshoot max {overshoot * 1000,4:F1} mm  elbow down/out {natural}/{accepted.Count}");
            Check(accepted.Count == outcomes.Count, $"{name}, {mode}: {outcomes.Count - accepted.Count} region targets refused, e.g. {outcomes.FirstOrDefault(o => !o.Outcome.Accepted).Outcome?.Message}");
            Check(errors.Average() <= meanLimit && errors.Max() <= maxLimit, $"{name}, {mode}: errors mean {errors.Average() * 1000:F2} mm, max {errors.Max() * 1000:F2} mm");
            Check(turn <= 10, $"{name}, {mode}: a joint turned {turn:F1} deg in one frame");
            if (mode.StartsWith("interp", StringComparison.Ordinal))
            {
                Regions(accepted.Select(o => (regions[o.Left ? 1 : 0].Describe(o.Target), o.Outcome.Error, regions[0])).ToList());
            }
        }
    }

    private static void TableOnly(ReachModel model, List<double> start, List<(bool Left, Vector3D Target)> targets)
    {
        // The table's own share: the parameters its interpolation gives (no polish on the blend), evaluated on the
        // blend's end pose; no MMU run.
        var skeleton = model.Library.Skeleton;
        var pose = skeleton.FromValues(start);
        var gp = new Vector3D[skeleton.Count];
        var gr = new QuaternionD[skeleton.Count];
        skeleton.Forward(pose, gp, gr);
        var body = model.Library.RightArm.BodyAxes(pose, out _);
        var errors = targets.Select(t =>
        {
            var side = t.Left ? ReachSide.Left : ReachSide.Right;
            var local = body.Inverse * (t.Target - gp[model.Library.Arm(side).Pelvis]);
            var plan = model.Plan(local, side, interpolate: true, polish: false);
            return Vector3D.Distance(model.WristAt(side, plan.U, plan.V, plan.W), local);
        }).ToList();
        Console.WriteLine($"  {"table interpolation only",-34} (no polish on the blend, no MMU run)     error mean {errors.Average() * 1000,6:F2} mm  p95 {Percentile(errors, 0.95) * 1000,6:F2} mm  max {errors.Max() * 1000,6:F2} mm");
    }

    private static void Regions(List<((double Reach, double Height, double Azimuth) At, double Error, ReachRegion Region)> results)
    {
        // The error per part of the region: near and far, low (below shoulder - 20 cm), middle, high (above the
        // shoulder), across the body, in front, out to the side.
        void Row(string part, Func<(double Reach, double Height, double Azimuth), ReachRegion, bool> selected)
        {
            var errors = results.Where(r => selected(r.At, r.Region)).Select(r => r.Error).ToList();
            if (errors.Count > 0)
            {
                Console.WriteLine($"      {part,-44} {errors.Count,4} targets  mean {errors.Average() * 1000,6:F2} mm  p95 {Percentile(errors, 0.95) * 1000,6:F2} mm  max {errors.Max() * 1000,6:F2} mm");
            }
        }

        var middle = (ReachRegion.Near + ReachRegion.Far) / 2;
        Row("near (0.45-0.67 arm lengths)", (a, _) => a.Reach < middle);
        Row("far (0.67-0.89 arm lengths)", (a, _) => a.Reach >= middle);
        Row("low (hip to shoulder - 0.2 arm lengths)", (a, r) => a.Height < r.Shoulder.Y - (0.4 * r.ArmLength));
        Row("middle (to the shoulder)", (a, r) => a.Height >= r.Shoulder.Y - (0.4 * r.ArmLength) && a.Height < r.Shoulder.Y);
        Row("high (shoulder to head)", (a, r) => a.Height >= r.Shoulder.Y);
        Row("across the body (-30 to 0 deg)", (a, _) => a.Azimuth < 0);
        Row("in front (0 to 30 deg)", (a, _) => a.Azimuth >= 0 && a.Azimuth < 30);
        Row("out to the side (30 to 60 deg)", (a, _) => a.Azimuth >= 30);
    }

    private static void IssueReproduction()
    {
        // The issue's experiment: 24 targets 0.25-0.50 m from the right shoulder of its description, hip to head
        // height, 60 deg to the right to 30 deg across the body, from the zero posture as a client sends it.
        var avatar = IssueAvatars.IssueDefault("issue");
        var mmu = new BlendReachMMU();
        mmu.Initialize(avatar, []);
        var start = ReachDriver.ZeroPosture(avatar);
        var region = new ReachRegion(avatar, start, left: false);
        var outcomes = region.IssueTargets().Select(t => ReachDriver.Run(mmu, avatar, start, t, left: false)).ToList();
        var accepted = outcomes.Where(o => o.Accepted).ToList();
        var reached = accepted.Count(o => o.Error <= 0.025);
        Console.WriteLine();
        Console.WriteLine($"The issue's 24 targets (its description, from the zero posture): right shoulder at {region.Shoulder}, arm {region.ArmLength:F3} m");
        Console.WriteLine($"  accepted {accepted.Count}/24, reached within 25 mm {reached}/24, error mean {accepted.Average(o => o.Error) * 1000:F2} mm, max {accepted.Max(o => o.Error) * 1000:F2} mm, max turn/frame {accepted.Max(o => o.MaxTurnDegrees):F1} deg");
        Check(reached == 24, "the issue's 24 targets");
    }

    private static void Lookup()
    {
        var avatar = DefaultAvatar.Create("lookup");
        var mmu = new BlendReachMMU();
        mmu.Initialize(avatar, []);
        var model = mmu.Model!;
        var skeleton = model.Library.Skeleton;
        var rest = skeleton.ToValues(model.Library.RestPose());
        var region = new ReachRegion(avatar, rest, left: false);
        var random = new Random(7);
        var gp = new Vector3D[skeleton.Count];
        var gr = new QuaternionD[skeleton.Count];
        skeleton.Forward(model.Library.RestPose(), gp, gr);
        var pelvis = gp[model.Library.RightArm.Pelvis];
        var queries = Enumerable.Range(0, 10_000).Select(_ => region.Sample(random) - pelvis).ToArray();
        var table = model.RightTable;
        var weights = new double[model.Library.Space.Count];
        var sink = 0.0;
        foreach (var q in queries)
        {
            sink += model.Plan(q, ReachSide.Right, interpolate: true, polish: false).U;
        }

        // Rounds of 500 queries; the fastest round is what the code costs when the other processes on the machine
        // leave it alone, the median what it cost while they ran.
        (double Best, double Median) Time(Action<Vector3D> query, int rounds = 40)
        {
            var perRound = new List<double>();
            for (var r = 0; r < rounds; r++)
            {
                var watch = Stopwatch.StartNew();
                for (var k = 0; k < 500; k++)
                {
                    query(queries[((r * 500) + k) % queries.Length]);
                }

                perRound.Add(watch.Elapsed.TotalMicroseconds / 500);
            }

            perRound.Sort();
            return (perRound[0], perRound[rounds / 2]);
        }

        var nearest = Time(q => sink += table.Nearest(q).Distance);
        var lookup = Time(q =>
        {
            var (index, _) = table.Nearest(q);
            var (u, v, w, _) = table.Interpolate(q, index);
            model.Library.Space.Weights(u, v, w, weights);
            sink += weights[0];
        });
        var scan = Time(q => sink += table.NearestByScan(q).Distance, 4);
        var plan = Time(q => sink += model.Plan(q, ReachSide.Right, interpolate: true).U, 10);
        Console.WriteLine();
        Console.WriteLine($"Per query ({table.Count} table entries, region targets; fastest / median of rounds of 500):");
        Console.WriteLine($"  table lookup (k-d nearest + tetrahedral interpolation + weights) {lookup.Best:F2} / {lookup.Median:F2} us (target <= 5 us)");
        Console.WriteLine($"  of which k-d nearest {nearest.Best:F2} / {nearest.Median:F2} us; a linear scan would be {scan.Best:F1} / {scan.Median:F1} us");
        Console.WriteLine($"  whole plan with the polish on the blend (once per AssignInstruction) {plan.Best:F1} / {plan.Median:F1} us  [{sink:F0}]");
        Check(lookup.Best <= 5, $"table lookup {lookup.Best:F2} us");
    }

    private static double Percentile(List<double> values, double p)
    {
        var sorted = values.Order().ToList();
        return sorted[(int)Math.Min(sorted.Count - 1, Math.Round(p * (sorted.Count - 1)))];
    }
}
