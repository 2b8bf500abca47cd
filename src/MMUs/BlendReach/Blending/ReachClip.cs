using MMICSharp.Common.Numerics;
using MMUs.BlendReach.Kinematics;

namespace MMUs.BlendReach.Blending;

/// <summary>A source motion on a specific avatar: its frames as local joint values and its place in the blend space.</summary>
internal sealed class ReachClip
{
    public ReachClip(string name, IReadOnlyList<Pose> frames, double frameTime, double blendX, double blendY)
    {
        if (frames.Count == 0)
        {
            throw new ArgumentException($"Clip {name} has no frames.", nameof(frames));
        }

        Name = name;
        Frames = frames;
        FrameTime = frameTime;
        BlendX = blendX;
        BlendY = blendY;
    }

    public string Name { get; }

    public IReadOnlyList<Pose> Frames { get; }

    public double FrameTime { get; }

    public double Duration => Math.Max(FrameTime, (Frames.Count - 1) * FrameTime);

    public double BlendX { get; }

    /// <summary>The fastest any joint's global rotation turns in this clip, degrees per second (set by the library).</summary>
    public double PeakAngularSpeed { get; set; }

    public double BlendY { get; }

    /// <summary>Frame index and fraction for normalised time <paramref name="t"/> in [0, 1].</summary>
    public (int Frame, double Fraction) Locate(double t)
    {
        var x = Math.Clamp(t, 0, 1) * (Frames.Count - 1);
        var f = Math.Min((int)Math.Floor(x), Math.Max(0, Frames.Count - 2));
        return (f, Frames.Count == 1 ? 0 : x - f);
    }
}

/// <summary>Blends the driven joints of weighted clips at a common normalised time.</summary>
internal sealed class ClipBlender
{
    private readonly IReadOnlyList<ReachClip> _clips;
    private readonly int[] _joints;

    public ClipBlender(IReadOnlyList<ReachClip> clips, int[] joints)
    {
        _clips = clips;
        _joints = joints;
    }

    /// <summary>Writes the blend into the driven joints of <paramref name="into"/>; other joints are left alone.</summary>
    /// <remarks>Per joint, the clips are folded in one after the other with a slerp weighted by the new clip's share
    /// of the weight so far, the usual way to average more than two rotations by slerp; translations are averaged.</remarks>
    public void Evaluate(ReadOnlySpan<double> weights, double t, Pose into)
    {
        Span<int> frame = stackalloc int[_clips.Count];
        Span<double> fraction = stackalloc double[_clips.Count];
        for (var c = 0; c < _clips.Count; c++)
        {
            (frame[c], fraction[c]) = weights[c] > 0 ? _clips[c].Locate(t) : (0, 0);
        }

        foreach (var j in _joints)
        {
            var acc = 0.0;
            var q = QuaternionD.Identity;
            var tr = Vector3D.Zero;
            for (var c = 0; c < _clips.Count; c++)
            {
                var w = weights[c];
                if (w <= 0)
                {
                    continue;
                }

                var frames = _clips[c].Frames;
                var f = frame[c];
                var a = frames[f];
                var b = frames[Math.Min(f + 1, frames.Count - 1)];
                var cq = fraction[c] == 0 ? a.Rotation[j] : fraction[c] == 1 ? b.Rotation[j] : QuaternionD.Slerp(a.Rotation[j], b.Rotation[j], fraction[c]);
                var ct = Vector3D.Lerp(a.Translation[j], b.Translation[j], fraction[c]);
                acc += w;
                q = acc == w ? cq : QuaternionD.Slerp(q, cq, w / acc);
                tr += ct * w;
            }

            into.Rotation[j] = q;
            into.Translation[j] = acc > 0 ? tr / acc : Vector3D.Zero;
        }
    }

    /// <summary>Fastest joint rotation a blend may ask for, degrees per second (10° per frame at 30 Hz, with margin).</summary>
    public const double MaxAngularSpeed = 250;

    /// <summary>Duration of the blend: the weighted mean of the clip durations, as in Unity's blend trees, lengthened
    /// where that would play a clip's share faster than <see cref="MaxAngularSpeed"/>. Playing every clip at a common
    /// normalised time compresses the long clips of a blend (the big reaches up and behind), and their peak speed with them.</summary>
    public double Duration(ReadOnlySpan<double> weights)
    {
        var mean = 0.0;
        var paced = 0.0;
        for (var c = 0; c < _clips.Count; c++)
        {
            mean += weights[c] * _clips[c].Duration;
            paced += weights[c] * _clips[c].Duration * _clips[c].PeakAngularSpeed / MaxAngularSpeed;
        }

        return Math.Max(mean, paced);
    }
}
