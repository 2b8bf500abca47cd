using MMICSharp.Common.Numerics;
using MMUs.BlendReach.Kinematics;

namespace MMUs.BlendReach.Blending;

/// <summary>A source motion on a specific avatar: the local values of the joints a reach drives, per frame, and the
/// clip's node in the blend space.</summary>
/// <remarks>Only the driven joints are kept (spine, reaching arm, hand; every other joint of a reach clip stays in its
/// rest values), and a joint that does not move in the clip is stored once: seventy-five clips of both arms then take
/// about 2 MB instead of 24 MB as whole poses, which matters because the models are cached per avatar shape.</remarks>
internal sealed class ReachClip
{
    private readonly QuaternionD[] _rotation;
    private readonly Vector3D[] _translation;
    private readonly int[] _offset;
    private readonly int[] _stride;

    public ReachClip(string name, IReadOnlyList<Pose> frames, double frameTime, double azimuth, double elevation, double reach, int[] joints)
    {
        if (frames.Count == 0)
        {
            throw new ArgumentException($"Clip {name} has no frames.", nameof(frames));
        }

        Name = name;
        FrameTime = frameTime;
        FrameCount = frames.Count;
        Azimuth = azimuth;
        Elevation = elevation;
        Reach = reach;
        Joints = joints;
        _offset = new int[joints.Length];
        _stride = new int[joints.Length];
        var rotations = new List<QuaternionD>();
        var translations = new List<Vector3D>();
        for (var slot = 0; slot < joints.Length; slot++)
        {
            var j = joints[slot];
            // Rounding noise does not count as motion (mirrored clips compute even their still fingers anew each frame).
            var moves = frames.Any(f => QuaternionD.AngleRadians(f.Rotation[j], frames[0].Rotation[j]) > 1e-7 || Vector3D.Distance(f.Translation[j], frames[0].Translation[j]) > 1e-12);
            _offset[slot] = rotations.Count;
            _stride[slot] = moves ? 1 : 0;
            foreach (var frame in moves ? frames : frames.Take(1))
            {
                rotations.Add(frame.Rotation[j]);
                translations.Add(frame.Translation[j]);
            }
        }

        _rotation = [.. rotations];
        _translation = [.. translations];
    }

    public string Name { get; }

    public int FrameCount { get; }

    public double FrameTime { get; }

    public double Duration => Math.Max(FrameTime, (FrameCount - 1) * FrameTime);

    /// <summary>Grid azimuth of the clip in degrees (where the clip is meant to reach, not necessarily exactly where it does).</summary>
    public double Azimuth { get; }

    /// <summary>Grid elevation of the clip in degrees.</summary>
    public double Elevation { get; }

    /// <summary>Grid reach distance of the clip, fraction of the arm length.</summary>
    public double Reach { get; }

    /// <summary>The skeleton indices of the stored joints; the clips of one arm share this array.</summary>
    public int[] Joints { get; }

    /// <summary>The fastest any joint's global rotation turns in this clip, degrees per second (set by the library).</summary>
    public double PeakAngularSpeed { get; set; }

    public QuaternionD Rotation(int frame, int slot) => _rotation[_offset[slot] + (_stride[slot] * frame)];

    public Vector3D Translation(int frame, int slot) => _translation[_offset[slot] + (_stride[slot] * frame)];

    /// <summary>Writes frame <paramref name="frame"/> into the stored joints of <paramref name="into"/>.</summary>
    public void WriteFrame(int frame, Pose into)
    {
        for (var slot = 0; slot < Joints.Length; slot++)
        {
            into.Rotation[Joints[slot]] = Rotation(frame, slot);
            into.Translation[Joints[slot]] = Translation(frame, slot);
        }
    }

    /// <summary>Frame index and fraction for normalised time <paramref name="t"/> in [0, 1].</summary>
    public (int Frame, double Fraction) Locate(double t)
    {
        var x = Math.Clamp(t, 0, 1) * (FrameCount - 1);
        var f = Math.Min((int)Math.Floor(x), Math.Max(0, FrameCount - 2));
        return (f, FrameCount == 1 ? 0 : x - f);
    }
}

/// <summary>Blends some of the stored joints of weighted clips at a common normalised time.</summary>
internal sealed class ClipBlender
{
    /// <summary>Fastest joint rotation a blend may ask for, degrees per second (10° per frame at 30 Hz, with margin).</summary>
    public const double MaxAngularSpeed = 250;

    private readonly IReadOnlyList<ReachClip> _clips;
    private readonly int[] _joints;
    private readonly int[] _slots;

    public ClipBlender(IReadOnlyList<ReachClip> clips, int[] joints)
    {
        _clips = clips;
        _joints = joints;
        var stored = clips[0].Joints;
        if (clips.Any(c => !ReferenceEquals(c.Joints, stored)))
        {
            throw new ArgumentException("The clips of one blender must store the same joints.", nameof(clips));
        }

        _slots = joints.Select(j => Array.IndexOf(stored, j)).ToArray();
        if (_slots.Any(s => s < 0))
        {
            throw new ArgumentException("A blended joint is not stored in the clips.", nameof(joints));
        }
    }

    /// <summary>Writes the blend into the blended joints of <paramref name="into"/>; other joints are left alone.</summary>
    /// <remarks>Per joint, the clips' rotations are averaged as quaternions: each is brought into the hemisphere of the
    /// first (q and −q are the same rotation), weighted, summed and normalised. For rotations as close as those of
    /// neighbouring clips this is the weighted mean on the rotation group to well under a degree, independent of the
    /// order of the clips, and several times cheaper than folding the clips in one by one with slerps (the table
    /// evaluates sixteen thousand blends). Translations are averaged. Only the clips with a weight take part (eight at
    /// most in the grid blend space).</remarks>
    public void Evaluate(ReadOnlySpan<double> weights, double t, Pose into)
    {
        Span<int> active = stackalloc int[_clips.Count];
        var n = 0;
        for (var c = 0; c < _clips.Count; c++)
        {
            if (weights[c] > 0)
            {
                active[n++] = c;
            }
        }

        Span<int> frame = stackalloc int[n];
        Span<double> fraction = stackalloc double[n];
        for (var a = 0; a < n; a++)
        {
            (frame[a], fraction[a]) = _clips[active[a]].Locate(t);
        }

        for (var k = 0; k < _joints.Length; k++)
        {
            var slot = _slots[k];
            double x = 0, y = 0, z = 0, qw = 0, acc = 0;
            var reference = QuaternionD.Identity;
            var tr = Vector3D.Zero;
            for (var a = 0; a < n; a++)
            {
                var clip = _clips[active[a]];
                var w = weights[active[a]];
                var f = frame[a];
                var next = Math.Min(f + 1, clip.FrameCount - 1);
                var s = fraction[a];
                var cq = s == 0 ? clip.Rotation(f, slot) : s == 1 ? clip.Rotation(next, slot) : QuaternionD.Slerp(clip.Rotation(f, slot), clip.Rotation(next, slot), s);
                var ct = s == 0 ? clip.Translation(f, slot) : s == 1 ? clip.Translation(next, slot) : Vector3D.Lerp(clip.Translation(f, slot), clip.Translation(next, slot), s);
                if (a == 0)
                {
                    reference = cq;
                }
                else if (QuaternionD.Dot(reference, cq) < 0)
                {
                    w = -w;
                }

                x += w * cq.X;
                y += w * cq.Y;
                z += w * cq.Z;
                qw += w * cq.W;
                acc += Math.Abs(w);
                tr += ct * Math.Abs(w);
            }

            into.Rotation[_joints[k]] = n == 0 ? QuaternionD.Identity : new QuaternionD(x, y, z, qw).Normalized();
            into.Translation[_joints[k]] = acc > 0 ? tr / acc : Vector3D.Zero;
        }
    }

    /// <summary>Duration of the blend: the weighted mean of the clip durations, as in Unity's blend trees, lengthened
    /// where that would play a clip's share faster than <see cref="MaxAngularSpeed"/>. Playing every clip at a common
    /// normalised time compresses the long clips of a blend, and their peak speed with them.</summary>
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
