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
        DefaultIgnoreCondition = JsonIgnoreCondition.WhenWritingNull,
        Converters = { new JsonStringEnumConverter() },
    };

    /// <summary>BVH units per metre.</summary>
    public double UnitsPerMetre { get; set; } = 100;

    /// <summary>Whether the BVH files use right-handed axes.</summary>
    public bool RightHanded { get; set; } = true;

    /// <summary>The arm the clips move; the other arm is obtained by mirroring.</summary>
    public string Side { get; set; } = "Right";

    /// <summary>BVH joint name → intermediate skeleton joint type; null when the BVH names are the skeleton's joint IDs.</summary>
    public Dictionary<string, MJointType>? JointMap { get; set; }

    public List<ClipEntry> Clips { get; set; } = [];

    /// <summary>Reads and checks a manifest; the exceptions' messages say which entry is wrong.</summary>
    public static BlendSpaceManifest Read(string path)
    {
        var manifest = JsonSerializer.Deserialize<BlendSpaceManifest>(File.ReadAllText(path), JsonOptions)
            ?? throw new InvalidDataException($"{path} is empty.");
        if (manifest.Clips.Count < 8)
        {
            throw new InvalidDataException($"{path} lists {manifest.Clips.Count} clips; a blend space over direction × height × distance needs a grid of at least 2 × 2 × 2.");
        }

        foreach (var clip in manifest.Clips)
        {
            if (clip.Azimuth is null || clip.Elevation is null || clip.Reach is null)
            {
                var old = clip.X is not null || clip.Y is not null ? " It has the 2D positions x, y of the old direction × height blend space; place every clip on the grid of the 3D one instead (see the MMU's README)." : string.Empty;
                throw new InvalidDataException($"{path}: clip '{clip.Name}' needs azimuth and elevation (degrees) and reach (fraction of the arm length).{old}");
            }
        }

        return manifest;
    }

    public void Write(string path) => File.WriteAllText(path, JsonSerializer.Serialize(this, JsonOptions) + "\n");

    internal sealed class ClipEntry
    {
        public string Name { get; set; } = "";

        public string File { get; set; } = "";

        /// <summary>Grid azimuth in degrees: 0 forward, positive to the clip arm's side, negative across the body.</summary>
        public double? Azimuth { get; set; }

        /// <summary>Grid elevation in degrees: −90 straight down, 0 at shoulder height.</summary>
        public double? Elevation { get; set; }

        /// <summary>Grid reach distance, fraction of the arm length (shoulder to wrist).</summary>
        public double? Reach { get; set; }

        /// <summary>Only read, to recognise a manifest of the old 2D blend space.</summary>
        public double? X { get; set; }

        /// <summary>Only read, to recognise a manifest of the old 2D blend space.</summary>
        public double? Y { get; set; }
    }
}

/// <summary>One clip's frames before they are stored: whole poses and the clip's grid node.</summary>
internal sealed record ClipSource(string Name, IReadOnlyList<Pose> Frames, double FrameTime, double Azimuth, double Elevation, double Reach);

/// <summary>The source clips of both arms on one avatar, with their blend space and blenders. Immutable once built, so
/// MMU instances of avatars of the same proportions can share one.</summary>
internal sealed class ClipLibrary
{
    private ClipLibrary(SkeletonModel skeleton, IReadOnlyList<ClipSource> right, IReadOnlyList<ClipSource> left)
    {
        Skeleton = skeleton;
        RightArm = new ArmChain(skeleton, ReachSide.Right);
        LeftArm = new ArmChain(skeleton, ReachSide.Left);
        Space = new BlendSpace(right.Select(c => (c.Azimuth, c.Elevation, c.Reach)).ToList());

        // A clip and its mirror image turn their joints equally fast.
        var peaks = new double[right.Count];
        Parallel.For(0, right.Count, Parallelism, n => peaks[n] = PeakSpeed(skeleton, right[n]));
        Right = right.Select((c, n) => Store(c, RightArm, peaks[n])).ToList();
        Left = left.Select((c, n) => Store(c, LeftArm, peaks[n])).ToList();
        RightBlender = new ClipBlender(Right, RightArm.Driven);
        LeftBlender = new ClipBlender(Left, LeftArm.Driven);
        RightChainBlender = new ClipBlender(Right, RightArm.ChainToWrist[1..]);
        LeftChainBlender = new ClipBlender(Left, LeftArm.ChainToWrist[1..]);
    }

    public SkeletonModel Skeleton { get; }

    public BlendSpace Space { get; }

    public IReadOnlyList<ReachClip> Right { get; }

    public IReadOnlyList<ReachClip> Left { get; }

    public ArmChain RightArm { get; }

    public ArmChain LeftArm { get; }

    /// <summary>Blenders of every driven joint (spine, arm, hand).</summary>
    public ClipBlender RightBlender { get; }

    public ClipBlender LeftBlender { get; }

    /// <summary>Blenders of the joints between pelvis and wrist only: all that decides where the wrist ends up.</summary>
    public ClipBlender RightChainBlender { get; }

    public ClipBlender LeftChainBlender { get; }

    public ArmChain Arm(ReachSide side) => side == ReachSide.Left ? LeftArm : RightArm;

    public ClipBlender Blender(ReachSide side) => side == ReachSide.Left ? LeftBlender : RightBlender;

    public ClipBlender ChainBlender(ReachSide side) => side == ReachSide.Left ? LeftChainBlender : RightChainBlender;

    public IReadOnlyList<ReachClip> Clips(ReachSide side) => side == ReachSide.Left ? Left : Right;

    /// <summary>Both arms at rest: every clip starts there (frame 0), the spine upright.</summary>
    public Pose RestPose()
    {
        var pose = Skeleton.NewPose();
        Right[0].WriteFrame(0, pose);
        foreach (var (j, slot) in LeftArm.Driven.Select((j, slot) => (j, slot)))
        {
            if (!LeftArm.Spine.Contains(j))
            {
                pose.Rotation[j] = Left[0].Rotation(0, slot);
                pose.Translation[j] = Left[0].Translation(0, slot);
            }
        }

        return pose;
    }

    /// <summary>Loads the clips listed in <c>blend-space.json</c> of <paramref name="folder"/> onto <paramref name="avatar"/>.</summary>
    public static ClipLibrary Load(string folder, MAvatarDescription avatar)
    {
        var manifest = BlendSpaceManifest.Read(Path.Combine(folder, BlendSpaceManifest.FileName));
        var skeleton = new SkeletonModel(avatar);
        var options = new BvhConversionOptions { UnitsPerMetre = manifest.UnitsPerMetre, RightHanded = manifest.RightHanded, JointMap = manifest.JointMap };
        var clips = new ClipSource[manifest.Clips.Count];
        var mirrored = new ClipSource[manifest.Clips.Count];
        Parallel.For(0, clips.Length, Parallelism, n =>
        {
            var entry = manifest.Clips[n];
            var document = BvhReader.ReadFile(Path.Combine(folder, entry.File));
            var postures = BvhSkeletonConverter.ToPostures(document, avatar, options);
            var frames = postures.Select(p => skeleton.FromValues(p.PostureData)).ToList();
            clips[n] = new ClipSource(entry.Name, frames, document.FrameTime, entry.Azimuth!.Value, entry.Elevation!.Value, entry.Reach!.Value);
            mirrored[n] = Mirror(skeleton, clips[n]);
        });

        var sourceIsLeft = string.Equals(manifest.Side, "Left", StringComparison.OrdinalIgnoreCase);
        return sourceIsLeft ? new ClipLibrary(skeleton, mirrored, clips) : new ClipLibrary(skeleton, clips, mirrored);
    }

    /// <summary>A library from right-arm clips already in memory (the clip generator and tests).</summary>
    public static ClipLibrary FromClips(SkeletonModel skeleton, IReadOnlyList<ClipSource> rightClips) => new(skeleton, rightClips, rightClips.Select(c => Mirror(skeleton, c)).ToList());

    // Loading is mostly independent work per clip, and the first avatar of a shape waits for it; the build machines
    // have two cores.
    private static ParallelOptions Parallelism => new() { MaxDegreeOfParallelism = Math.Min(Environment.ProcessorCount, 4) };

    private static ClipSource Mirror(SkeletonModel skeleton, ClipSource clip)
    {
        var mirror = new PoseMirror(skeleton);
        return clip with { Frames = clip.Frames.Select(mirror.Mirror).ToList() };
    }

    private static ReachClip Store(ClipSource source, ArmChain arm, double peakSpeed) => new(source.Name, source.Frames, source.FrameTime, source.Azimuth, source.Elevation, source.Reach, arm.Driven)
    {
        PeakAngularSpeed = peakSpeed,
    };

    private static double PeakSpeed(SkeletonModel skeleton, ClipSource clip)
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
}
