using System.Diagnostics;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMICSharp.Skeleton.Bvh;
using MMUs.BlendReach;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Synthesis;

namespace BlendReach.Tools;

internal static class Program
{
    private const string Usage = """
        BlendReach developer commands (run from the repository root):
          clips   [--out src/MMUs/BlendReach/Clips]           synthesise the source reach clips as BVH + blend-space.json
          table   [--clips DIR] [--out FILE]                   rebuild the lookup table CSV (default: the MMU's Data/reach-table.csv)
          picture [--clips DIR] [--out docs/images/reach-table.png]  draw the table's points around the avatar
          stats   [--clips DIR]                                clip end points, per-clip turn rates, grid spacing
          profile NAME                                         per-frame arm turn of one synthesised clip (tuning)
        """;

    public static int Main(string[] args)
    {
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

        var mmuFolder = Path.Combine("src", "MMUs", "BlendReach");
        var clips = Option("--clips", Path.Combine(mmuFolder, "Clips"));
        var watch = Stopwatch.StartNew();
        switch (args[0])
        {
            case "clips":
                WriteClips(Option("--out", clips));
                break;
            case "table":
                var output = Option("--out", Path.Combine(mmuFolder, "Data", ReachTableBuilder.DefaultFileName));
                ReachTableBuilder.BuildFromClips(clips, output);
                Console.WriteLine($"Wrote {output}");
                break;
            case "profile":
                Profile(args.Length > 1 ? args[1] : "across-up");
                return 0;
            case "stats":
                Stats(clips);
                break;
            case "picture":
                ReachPicture.Render(clips, Option("--out", Path.Combine("docs", "images", "reach-table.png")));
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
        var spec = ReachClipSpec.Defaults.First(c => c.Name == name);
        var frames = synthesizer.Synthesize(spec);
        var arm = new ArmChain(skeleton, ReachSide.Right);
        var gp = new Vector3D[skeleton.Count];
        var a = new QuaternionD[skeleton.Count];
        var b = new QuaternionD[skeleton.Count];
        skeleton.Forward(frames[0], gp, a);
        for (var f = 1; f < frames.Count; f++)
        {
            skeleton.Forward(frames[f], gp, b);
            double T(int j) => QuaternionD.AngleRadians(a[j], b[j]) * 180 / Math.PI;
            Console.WriteLine($"{f,3} shoulder {T(arm.Shoulder),6:F2} elbow {T(arm.Elbow),6:F2} wrist {T(arm.Wrist),6:F2}  local elbow {QuaternionD.AngleRadians(frames[f - 1].Rotation[arm.Elbow], frames[f].Rotation[arm.Elbow]) * 180 / Math.PI,6:F2}");
            (a, b) = (b, a);
        }
    }

    private static void Stats(string clips)
    {
        var library = ClipLibrary.Load(clips, DefaultAvatar.Create());
        var pose = library.Skeleton.NewPose();
        foreach (var clip in library.Right)
        {
            var w = new double[library.Space.Count];
            w[library.Right.ToList().IndexOf(clip)] = 1;
            library.RightBlender.Evaluate(w, 1, pose);
            var p = library.RightArm.WristInPelvisFrame(pose);
            Console.WriteLine($"{clip.Name,-14} ({clip.BlendX:F3},{clip.BlendY:F3}) wrist {p.X:F3} {p.Y:F3} {p.Z:F3}  {clip.Duration:F2}s");
        }

        var gp = new Vector3D[library.Skeleton.Count];
        var a = new QuaternionD[library.Skeleton.Count];
        var b = new QuaternionD[library.Skeleton.Count];
        foreach (var clip in library.Right.Concat(library.Left))
        {
            var worst = (Turn: 0.0, Joint: "", Frame: 0);
            library.Skeleton.Forward(clip.Frames[0], gp, a);
            for (var f = 1; f < clip.Frames.Count; f++)
            {
                library.Skeleton.Forward(clip.Frames[f], gp, b);
                for (var j = 0; j < library.Skeleton.Count; j++)
                {
                    var t = QuaternionD.AngleRadians(a[j], b[j]) * 180 / Math.PI;
                    if (t > worst.Turn)
                    {
                        worst = (t, library.Skeleton.Ids[j], f);
                    }
                }

                (a, b) = (b, a);
            }

            Console.WriteLine($"{clip.Name,-14} max turn {worst.Turn:F2} deg at {worst.Joint} frame {worst.Frame}");
        }

        var table = MMUs.BlendReach.Table.ReachTable.Build(library, ReachSide.Right);
        double sum = 0, max = 0;
        for (var i = 0; i < 100; i++)
        {
            for (var j = 0; j < 100; j++)
            {
                var d = Math.Max(Vector3D.Distance(table.At(i, j), table.At(i + 1, j)), Vector3D.Distance(table.At(i, j), table.At(i, j + 1)));
                sum += d;
                max = Math.Max(max, d);
            }
        }

        Console.WriteLine($"grid step: mean {sum / 10000 * 1000:F1} mm, max {max * 1000:F1} mm");
    }

    private static void WriteClips(string folder)
    {
        Directory.CreateDirectory(folder);
        var avatar = DefaultAvatar.Create();
        var skeleton = new SkeletonModel(avatar);
        var synthesizer = new ReachSynthesizer(skeleton);
        var manifest = new BlendSpaceManifest();
        foreach (var defaults in ReachClipSpec.Defaults)
        {
            var (frames, spec) = synthesizer.SynthesizePaced(defaults);
            var postures = frames.Select(f => new MMIStandard.MAvatarPostureValues(avatar.AvatarID, skeleton.ToValues(f))).ToList();
            var document = BvhSkeletonConverter.FromPostures(avatar, postures, 1 / ReachSynthesizer.FrameRate);

            // Micro-degree and 10 nm resolution is far below what the table can tell apart and halves the files.
            foreach (var frame in document.Frames)
            {
                for (var c = 0; c < frame.Length; c++)
                {
                    frame[c] = Math.Round(frame[c], 6);
                }
            }

            var file = spec.Name + ".bvh";
            BvhWriter.WriteFile(document, Path.Combine(folder, file));
            manifest.Clips.Add(new BlendSpaceManifest.ClipEntry { Name = spec.Name, File = file, X = spec.BlendX, Y = spec.BlendY });
            Console.WriteLine($"{file}: {frames.Count} frames, {spec.DurationSeconds:F2} s, max turn {synthesizer.MaxTurnDegrees(frames):F1} deg/frame");
        }

        manifest.Write(Path.Combine(folder, BlendSpaceManifest.FileName));
    }
}
