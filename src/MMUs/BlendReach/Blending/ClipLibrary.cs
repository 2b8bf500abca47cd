using System.Text.Json;
using System.Text.Json.Serialization;
using MMICSharp.Common.Numerics;
using MMICSharp.Skeleton.Bvh;
using MMIStandard;
using MMUs.BlendReach.Kinematics;

namespace MMUs.BlendReach.Blending;

/// <summary>The contents of <c>Clips/blend-space.json</c>: which BVH files make up the blend space and where they sit.</summary>
internal sealed class BlendSpaceManifest
{
    public const string FileName = "blend-space.json";

    private static readonly JsonSerializerOptions JsonOptions = new()
    {
        PropertyNamingPolicy = JsonNamingPolicy.CamelCase,
        WriteIndented = true,
        Converters = { new JsonStringEnumConverter() },
    };

    /// <summary>Interpolation of the blend space.</summary>
    public BlendSpaceMode Mode { get; set; } = BlendSpaceMode.FreeformDirectional;

    /// <summary>Johansen's α.</summary>
    public double AngularWeight { get; set; } = 2;

    /// <summary>BVH units per metre.</summary>
    public double UnitsPerMetre { get; set; } = 100;

    /// <summary>Whether the BVH files use right-handed axes.</summary>
    public bool RightHanded { get; set; } = true;

    /// <summary>The arm the clips move; the other arm is obtained by mirroring.</summary>
    public string Side { get; set; } = "Right";

    /// <summary>BVH joint name → intermediate skeleton joint type; null when the BVH names are the skeleton's joint IDs.</summary>
    public Dictionary<string, MJointType>? JointMap { get; set; }

    public List<ClipEntry> Clips { get; set; } = [];

    public static BlendSpaceManifest Read(string path)
    {
        var manifest = JsonSerializer.Deserialize<BlendSpaceManifest>(File.ReadAllText(path), JsonOptions)
            ?? throw new InvalidDataException($"{path} is empty.");
        if (manifest.Clips.Count < 2)
        {
            throw new InvalidDataException($"{path} lists {manifest.Clips.Count} clips; a blend space needs at least two.");
        }

        return manifest;
    }

    public void Write(string path) => File.WriteAllText(path, JsonSerializer.Serialize(this, JsonOptions) + "\n");

    internal sealed class ClipEntry
    {
        public string Name { get; set; } = "";

        public string File { get; set; } = "";

        public double X { get; set; }

        public double Y { get; set; }
    }
}

/// <summary>The source clips of both arms on one avatar, with their blend space and blenders.</summary>
internal sealed class ClipLibrary
{
    private ClipLibrary(SkeletonModel skeleton, BlendSpace space, IReadOnlyList<ReachClip> right, IReadOnlyList<ReachClip> left)
    {
        Skeleton = skeleton;
        Space = space;
        Right = right;
        Left = left;
        RightArm = new ArmChain(skeleton, ReachSide.Right);
        LeftArm = new ArmChain(skeleton, ReachSide.Left);
        foreach (var clip in right.Concat(left))
        {
            clip.PeakAngularSpeed = PeakSpeed(skeleton, clip);
        }

        RightBlender = new ClipBlender(right, RightArm.Driven);
        LeftBlender = new ClipBlender(left, LeftArm.Driven);
    }

    public SkeletonModel Skeleton { get; }

    private static double PeakSpeed(SkeletonModel skeleton, ReachClip clip)
    {
        var a = new QuaternionD[skeleton.Count];
        var b = new QuaternionD[skeleton.Count];
        var gp = new Vector3D[skeleton.Count];
        var max = 0.0;
        skeleton.Forward(clip.Frames[0], gp, a);
        for (var f = 1; f < clip.Frames.Count; f++)
        {
            skeleton.Forward(clip.Frames[f], gp, b);
            for (var j = 0; j < skeleton.Count; j++)
            {
                max = Math.Max(max, QuaternionD.AngleRadians(a[j], b[j]));
            }

            (a, b) = (b, a);
        }

        return max * 180 / Math.PI / clip.FrameTime;
    }

    public BlendSpace Space { get; }

    public IReadOnlyList<ReachClip> Right { get; }

    public IReadOnlyList<ReachClip> Left { get; }

    public ArmChain RightArm { get; }

    public ArmChain LeftArm { get; }

    public ClipBlender RightBlender { get; }

    public ClipBlender LeftBlender { get; }

    public ArmChain Arm(ReachSide side) => side == ReachSide.Left ? LeftArm : RightArm;

    public ClipBlender Blender(ReachSide side) => side == ReachSide.Left ? LeftBlender : RightBlender;

    public IReadOnlyList<ReachClip> Clips(ReachSide side) => side == ReachSide.Left ? Left : Right;

    /// <summary>Loads the clips listed in <c>blend-space.json</c> of <paramref name="folder"/> onto <paramref name="avatar"/>.</summary>
    public static ClipLibrary Load(string folder, MAvatarDescription avatar)
    {
        var manifest = BlendSpaceManifest.Read(Path.Combine(folder, BlendSpaceManifest.FileName));
        var skeleton = new SkeletonModel(avatar);
        var options = new BvhConversionOptions { UnitsPerMetre = manifest.UnitsPerMetre, RightHanded = manifest.RightHanded, JointMap = manifest.JointMap };
        var clips = new List<ReachClip>();
        foreach (var entry in manifest.Clips)
        {
            var document = BvhReader.ReadFile(Path.Combine(folder, entry.File));
            var postures = BvhSkeletonConverter.ToPostures(document, avatar, options);
            var frames = postures.Select(p => skeleton.FromValues(p.PostureData)).ToList();
            clips.Add(new ReachClip(entry.Name, frames, document.FrameTime, entry.X, entry.Y));
        }

        var space = new BlendSpace(clips.Select(c => (c.BlendX, c.BlendY)).ToList(), manifest.Mode, manifest.AngularWeight);
        var mirror = new PoseMirror(skeleton);
        var mirrored = clips.Select(c => new ReachClip(c.Name, c.Frames.Select(mirror.Mirror).ToList(), c.FrameTime, c.BlendX, c.BlendY)).ToList();
        var sourceIsLeft = string.Equals(manifest.Side, "Left", StringComparison.OrdinalIgnoreCase);
        return sourceIsLeft ? new ClipLibrary(skeleton, space, mirrored, clips) : new ClipLibrary(skeleton, space, clips, mirrored);
    }

    /// <summary>A library from clips already in memory (the generator and tests).</summary>
    public static ClipLibrary FromClips(SkeletonModel skeleton, IReadOnlyList<ReachClip> rightClips, BlendSpaceMode mode = BlendSpaceMode.FreeformDirectional)
    {
        var space = new BlendSpace(rightClips.Select(c => (c.BlendX, c.BlendY)).ToList(), mode);
        var mirror = new PoseMirror(skeleton);
        var left = rightClips.Select(c => new ReachClip(c.Name, c.Frames.Select(mirror.Mirror).ToList(), c.FrameTime, c.BlendX, c.BlendY)).ToList();
        return new ClipLibrary(skeleton, space, rightClips, left);
    }
}
