using MMICSharp.Common;
using MMICSharp.Skeleton.Bvh;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Synthesis;

namespace BlendReach.Tools;

/// <summary>Synthesises the default clip grid on the default avatar and writes it as BVH files plus blend-space.json.</summary>
internal static class ClipWriter
{
    // The joints a right-arm reach moves, and their ancestors. Everything else (the other arm, legs, head, fingers)
    // stays in the rest pose, and a BVH reader maps joints missing from a file to the rest pose, so the files carry
    // only these: a third of the size of the whole skeleton.
    private static readonly HashSet<string> Kept = new(StringComparer.Ordinal)
    {
        "Root", "PelvisCenter", "S1L5Joint", "T12L1Joint", "T1T2Joint", "RightShoulder", "RightElbow", "RightWrist",
    };

    public static void Write(string folder)
    {
        Directory.CreateDirectory(folder);
        foreach (var old in Directory.GetFiles(folder, "*.bvh"))
        {
            File.Delete(old);
        }

        var avatar = DefaultAvatar.Create();
        var skeleton = new SkeletonModel(avatar);
        var synthesizer = new ReachSynthesizer(skeleton);
        var manifest = new BlendSpaceManifest();
        var results = new (ReachClipSpec Spec, List<Pose> Frames, double Duration)[ReachClipSpec.Defaults.Count];
        Parallel.For(0, results.Length, new ParallelOptions { MaxDegreeOfParallelism = 2 }, n =>
        {
            var spec = ReachClipSpec.Defaults[n];
            var (frames, duration) = new ReachSynthesizer(skeleton).SynthesizePaced(spec);
            results[n] = (spec, frames, duration);
        });

        foreach (var (spec, frames, duration) in results)
        {
            var postures = frames.Select(f => new MMIStandard.MAvatarPostureValues(avatar.AvatarID, skeleton.ToValues(f))).ToList();
            var document = Prune(BvhSkeletonConverter.FromPostures(avatar, postures, 1 / ReachSynthesizer.FrameRate));
            var file = spec.Name + ".bvh";
            BvhWriter.WriteFile(document, Path.Combine(folder, file));
            manifest.Clips.Add(new BlendSpaceManifest.ClipEntry { Name = spec.Name, File = file, Azimuth = spec.AzimuthDegrees, Elevation = spec.ElevationDegrees, Reach = spec.ReachFraction });
            Console.WriteLine($"{file}: {frames.Count} frames, {duration:F2} s, max turn {synthesizer.MaxTurnDegrees(frames):F1} deg/frame");
        }

        manifest.Write(Path.Combine(folder, BlendSpaceManifest.FileName));
    }

    /// <summary>A copy of <paramref name="document"/> with only the <see cref="Kept"/> joints, values rounded to 1e-5
    /// (degrees and centimetres: 0.1 µm at the wrist, far below what the table tells apart).</summary>
    private static BvhDocument Prune(BvhDocument document)
    {
        var columns = new List<int>();
        var column = 0;
        var kept = new Dictionary<BvhJoint, BvhJoint>();
        foreach (var joint in document.Joints)
        {
            if (Kept.Contains(joint.Name))
            {
                kept[joint] = new BvhJoint(joint.Name, joint.Offset, joint.Channels) { EndSite = joint.EndSite };
                columns.AddRange(Enumerable.Range(column, joint.Channels.Count));
            }

            column += joint.Channels.Count;
        }

        foreach (var (source, copy) in kept)
        {
            foreach (var child in source.Children.Where(kept.ContainsKey))
            {
                copy.Add(kept[child]);
            }

            // A joint whose children were all left out ends in an End Site at its first child, as BVH needs.
            if (copy.Children.Count == 0 && copy.EndSite is null && source.Children.Count > 0)
            {
                copy.EndSite = source.Children[0].Offset;
            }
        }

        var pruned = new BvhDocument(kept[document.Root], document.FrameTime);
        foreach (var frame in document.Frames)
        {
            pruned.Frames.Add([.. columns.Select(c => Math.Round(frame[c], 5))]);
        }

        return pruned;
    }
}
