using System.Diagnostics;
using System.Globalization;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMUs.BlendReach;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Synthesis;
using MMUs.BlendReach.Table;

namespace BlendReach.Tools;

internal static class Program
{
    private const string Usage = """
        BlendReach developer commands (run from the repository root):
          clips   [--out src/MMUs/BlendReach/Clips]           synthesise the source reach clips as BVH + blend-space.json
          table   [--clips DIR] [--out artifacts/blendreach/reach-table.csv]
                                                               sample the lookup table as CSV (the build does this into obj/)
          picture [--clips DIR] [--out docs/images/reach-table.png] [--panels DIR]
                                                               draw slices through the reachable volume and the arm
                                                               (--panels: each panel also as its own larger PNG)
          stats   [--clips DIR]                                clip end points and elbows, turn rates, table spacing, folds
          coverage [--clips DIR] [--targets 20000]             how much of the anatomical region the table and the blend cover
          profile NAME                                         per-frame arm turn of one synthesised clip (tuning)
        """;

    public static int Main(string[] args)
    {
        CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
        if (args.Length == 0)
        {
            Console.Error.WriteLine(Usage);
            return 2;
        }

        string Option(string name, string fallback)
        {
            var i = Array.IndexOf(args, name);
            return i >= 0 && i + 1 < args.Length ? args[i + 1] : fallback;
        }

        var clips = Option("--clips", Path.Combine("src", "MMUs", "BlendReach", "Clips"));
        var watch = Stopwatch.StartNew();
        switch (args[0])
        {
            case "clips":
                ClipWriter.Write(Option("--out", clips));
                break;
            case "table":
                var output = Option("--out", Path.Combine("artifacts", "blendreach", ReachTableBuilder.DefaultFileName));
                ReachTableBuilder.BuildFromClips(clips, output);
                Console.WriteLine($"Wrote {output}");
                break;
            case "profile":
                Profile(args.Length > 1 ? args[1] : ReachClipSpec.Defaults[^1].Name);
                return 0;
            case "stats":
                Stats(clips);
                break;
            case "coverage":
                Coverage(clips, int.Parse(Option("--targets", "20000"), CultureInfo.InvariantCulture));
                break;
            case "picture":
                ReachPicture.Render(clips, Option("--out", Path.Combine("docs", "images", "reach-table.png")), Option("--panels", string.Empty) is { Length: > 0 } panels ? panels : null);
                break;
            default:
                Console.Error.WriteLine(Usage);
                return 2;
        }

        Console.WriteLine($"{args[0]}: {watch.Elapsed.TotalSeconds:F2} s");
        return 0;
    }

    private static void Profile(string name)
    {
        // Per-frame turn of the arm joints of one synthesised clip at its unpaced duration (for tuning the synthesis).
        var skeleton = new SkeletonModel(DefaultAvatar.Create());
        var synthesizer = new ReachSynthesizer(skeleton);
        var spec = ReachClipSpec.Defaults.First(c => string.Equals(c.Name, name, StringComparison.Ordinal));
        var frames = synthesizer.Synthesize(spec, synthesizer.NaturalDuration(spec));
        var arm = new ArmChain(skeleton, ReachSide.Right);
        var gp = new Vector3D[skeleton.Count];
        var a = new QuaternionD[skeleton.Count];
        var b = new QuaternionD[skeleton.Count];
        skeleton.Forward(frames[0], gp, a);
        for (var f = 1; f < frames.Count; f++)
        {
            skeleton.Forward(frames[f], gp, b);
            double T(int j) => QuaternionD.AngleRadians(a[j], b[j]) * 180 / Math.PI;
            Console.WriteLine($"{f,3} shoulder {T(arm.Shoulder),6:F2} elbow {T(arm.Elbow),6:F2} wrist {T(arm.Wrist),6:F2}  wrist at {gp[arm.Wrist]}");
            (a, b) = (b, a);
        }
    }

    private static void Coverage(string clips, int count)
    {
        // Region targets of the default avatar at rest, right hand: does the table hold each one exactly (inside one
        // of its tetrahedra), and how close does the polished blend get?
        var avatar = DefaultAvatar.Create("coverage");
        var model = new ReachModelCache().Get(clips, null, avatar).Model;
        var rest = model.Library.RestPose();
        var region = new BlendReach.Testing.ReachRegion(avatar, model.Library.Skeleton.ToValues(rest), left: false);
        var gp = new Vector3D[model.Library.Skeleton.Count];
        var gr = new QuaternionD[model.Library.Skeleton.Count];
        model.Library.Skeleton.Forward(rest, gp, gr);
        var pelvis = gp[model.Library.RightArm.Pelvis];
        var random = new Random(11);
        var (exact, worst, over1mm) = (0, 0.0, 0);
        var worstAt = (0.0, 0.0, 0.0);
        for (var n = 0; n < count; n++)
        {
            var target = region.Sample(random);
            var local = target - pelvis;
            var (index, _) = model.RightTable.Nearest(local);
            if (model.RightTable.Interpolate(local, index).Residual < 1e-9)
            {
                exact++;
                continue;
            }

            var gap = model.Plan(local, ReachSide.Right, interpolate: true).Gap;
            over1mm += gap > 0.001 ? 1 : 0;
            if (gap > worst)
            {
                (worst, worstAt) = (gap, region.Describe(target));
            }
        }

        Console.WriteLine(exact == count
            ? $"{count} region targets: all inside the table's tetrahedra"
            : $"{count} region targets: {exact} inside the table's tetrahedra; of the others {over1mm} more than 1 mm from the blend, the worst {worst * 1000:F2} mm at (reach {worstAt.Item1:F3}, height {worstAt.Item2:F3} m, azimuth {worstAt.Item3:F1} deg)");
    }

    private static void Stats(string clips)
    {
        var load = Stopwatch.StartNew();
        var library = ClipLibrary.Load(clips, DefaultAvatar.Create());
        Console.WriteLine($"clips loaded in {load.Elapsed.TotalMilliseconds:F0} ms (JIT included)");
        var s = library.Skeleton;
        var arm = library.RightArm;
        var gp = new Vector3D[s.Count];
        var gr = new QuaternionD[s.Count];
        var shoulder0 = s.ZeroGlobalPosition[arm.Shoulder];
        var length = arm.UpperLength + arm.LowerLength;
        Console.WriteLine("clip                 wrist from shoulder (m)     reach  elbow off the line (unit)   duration  peak turn");
        foreach (var clip in library.Right)
        {
            var pose = library.RestPose();
            clip.WriteFrame(clip.FrameCount - 1, pose);
            s.Forward(pose, gp, gr);
            var line = (gp[arm.Wrist] - gp[arm.Shoulder]).Normalized();
            var e = gp[arm.Elbow] - gp[arm.Shoulder];
            var off = (e - (line * Vector3D.Dot(e, line))).Normalized();
            var w = gp[arm.Wrist] - shoulder0;
            Console.WriteLine($"{clip.Name,-20} ({w.X,6:F3},{w.Y,6:F3},{w.Z,6:F3})  {w.Length / length,5:F2}  ({off.X,5:F2},{off.Y,5:F2},{off.Z,5:F2})  {clip.Duration,5:F2} s  {clip.PeakAngularSpeed / 30,5:F2} deg/frame");
        }

        load.Restart();
        var table = ReachTable.Build(library, ReachSide.Right);
        Console.WriteLine($"table sampled in {load.Elapsed.TotalMilliseconds:F0} ms");
        var (du, dv, dw) = table.Divisions;
        double sum = 0, max = 0;
        var n = 0;
        for (var i = 0; i < du; i++)
        {
            for (var j = 0; j < dv; j++)
            {
                for (var k = 0; k < dw; k++)
                {
                    var p = table.At(i, j, k);
                    var d = Math.Max(Vector3D.Distance(p, table.At(i + 1, j, k)), Math.Max(Vector3D.Distance(p, table.At(i, j + 1, k)), Vector3D.Distance(p, table.At(i, j, k + 1))));
                    sum += d;
                    max = Math.Max(max, d);
                    n++;
                }
            }
        }

        var (positive, negative, degenerate) = table.Orientations();
        Console.WriteLine($"table: {table.Count} entries ({du + 1} x {dv + 1} x {dw + 1}), step to the next entry: mean {sum / n * 1000:F1} mm, max {max * 1000:F1} mm");
        Console.WriteLine($"tetrahedra: {positive} positive, {negative} inverted, {degenerate} degenerate");
    }
}
