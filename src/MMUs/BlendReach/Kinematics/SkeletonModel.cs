using MMICSharp.Common.Numerics;
using MMIStandard;

namespace MMUs.BlendReach.Kinematics;

/// <summary>The joint tree of an avatar description, flattened into arrays for fast forward kinematics. It follows
/// the intermediate skeleton's rules exactly (docs/wire.md §7.1, §7.4): tree order = description order (parents first),
/// <c>G_j = G_p·R_j·q_j</c>, <c>P_j = G_p·o_j + (G_p·R_j)·t_j + P_p</c>, PostureData W first.</summary>
internal sealed class SkeletonModel
{
    private readonly Dictionary<MJointType, int> _byType = [];
    private readonly Dictionary<string, int> _byId = new(StringComparer.Ordinal);

    public SkeletonModel(MAvatarDescription description)
    {
        ArgumentNullException.ThrowIfNull(description);
        var joints = description.ZeroPosture?.Joints ?? throw new ArgumentException("The avatar description has no zero posture.", nameof(description));
        AvatarId = description.AvatarID;
        Count = joints.Count;
        Ids = new string[Count];
        Types = new MJointType[Count];
        Parent = new int[Count];
        Offset = new Vector3D[Count];
        OffsetRotation = new QuaternionD[Count];
        TranslationIndex = new int[Count];
        RotationIndex = new int[Count];
        var index = 0;
        for (var i = 0; i < Count; i++)
        {
            var j = joints[i];
            Ids[i] = j.ID;
            Types[i] = j.Type;
            Parent[i] = j.Parent != null && _byId.TryGetValue(j.Parent, out var p) ? p : -1;
            if (i > 0 && Parent[i] < 0)
            {
                throw new ArgumentException($"Joint {j.ID} names parent '{j.Parent}', which does not come before it.", nameof(description));
            }

            Offset[i] = j.Position is null ? Vector3D.Zero : Vector3D.From(j.Position);
            OffsetRotation[i] = j.Rotation is null ? QuaternionD.Identity : QuaternionD.From(j.Rotation);
            _byId[j.ID] = i;
            _byType.TryAdd(j.Type, i);
            TranslationIndex[i] = -1;
            RotationIndex[i] = -1;
            var channels = j.Channels ?? [];
            foreach (var (channel, k) in channels.Select((c, k) => (c, k)))
            {
                if (channel == MChannel.XOffset)
                {
                    TranslationIndex[i] = index + k;
                }
                else if (channel == MChannel.WRotation)
                {
                    RotationIndex[i] = index + k;
                }
            }

            ValidateChannels(j, channels);
            index += channels.Count;
        }

        ValueCount = index;
        var zero = NewPose();
        ZeroGlobalRotation = new QuaternionD[Count];
        ZeroGlobalPosition = new Vector3D[Count];
        Forward(zero, ZeroGlobalPosition, ZeroGlobalRotation);
    }

    public string AvatarId { get; }

    public int Count { get; }

    public int ValueCount { get; }

    public string[] Ids { get; }

    public MJointType[] Types { get; }

    public int[] Parent { get; }

    public Vector3D[] Offset { get; }

    public QuaternionD[] OffsetRotation { get; }

    /// <summary>PostureData index of the X translation channel, or −1 (the skeleton's layout is X, Y, Z then W, X, Y, Z).</summary>
    public int[] TranslationIndex { get; }

    /// <summary>PostureData index of the W rotation channel, or −1.</summary>
    public int[] RotationIndex { get; }

    public QuaternionD[] ZeroGlobalRotation { get; }

    public Vector3D[] ZeroGlobalPosition { get; }

    public bool Has(MJointType type) => _byType.ContainsKey(type);

    public int this[MJointType type] => _byType.TryGetValue(type, out var i) ? i : throw new ArgumentException($"The skeleton has no {type} joint.", nameof(type));

    public int IndexOfId(string id) => _byId.TryGetValue(id, out var i) ? i : -1;

    public Pose NewPose() => new(Count);

    public void Forward(Pose pose, Vector3D[] globalPosition, QuaternionD[] globalRotation)
    {
        for (var i = 0; i < Count; i++)
        {
            var p = Parent[i];
            var gp = p < 0 ? QuaternionD.Identity : globalRotation[p];
            var pp = p < 0 ? Vector3D.Zero : globalPosition[p];
            var frame = gp * OffsetRotation[i];
            globalRotation[i] = frame * pose.Rotation[i];
            globalPosition[i] = (gp * Offset[i]) + (frame * pose.Translation[i]) + pp;
        }
    }

    /// <summary>Global position of one joint only, walking its ancestor chain (cheaper than a full pass).</summary>
    public Vector3D GlobalPosition(Pose pose, int joint, Span<int> scratch)
    {
        var n = 0;
        for (var j = joint; j >= 0; j = Parent[j])
        {
            scratch[n++] = j;
        }

        var gr = QuaternionD.Identity;
        var gp = Vector3D.Zero;
        for (var k = n - 1; k >= 0; k--)
        {
            var i = scratch[k];
            var frame = gr * OffsetRotation[i];
            gp = (gr * Offset[i]) + (frame * pose.Translation[i]) + gp;
            gr = frame * pose.Rotation[i];
        }

        return gp;
    }

    public Pose FromValues(IReadOnlyList<double> values)
    {
        if (values.Count < ValueCount)
        {
            throw new ArgumentException($"The posture has {values.Count} values; the skeleton needs {ValueCount}.", nameof(values));
        }

        var pose = NewPose();
        for (var i = 0; i < Count; i++)
        {
            if (TranslationIndex[i] >= 0)
            {
                var t = TranslationIndex[i];
                pose.Translation[i] = new Vector3D(values[t], values[t + 1], values[t + 2]);
            }

            if (RotationIndex[i] >= 0)
            {
                var r = RotationIndex[i];
                pose.Rotation[i] = new QuaternionD(values[r + 1], values[r + 2], values[r + 3], values[r]);
            }
        }

        return pose;
    }

    public List<double> ToValues(Pose pose)
    {
        var values = new double[ValueCount];
        WriteValues(pose, values);
        return [.. values];
    }

    public void WriteValues(Pose pose, IList<double> values)
    {
        for (var i = 0; i < Count; i++)
        {
            if (TranslationIndex[i] >= 0)
            {
                var t = TranslationIndex[i];
                values[t] = pose.Translation[i].X;
                values[t + 1] = pose.Translation[i].Y;
                values[t + 2] = pose.Translation[i].Z;
            }

            if (RotationIndex[i] >= 0)
            {
                var r = RotationIndex[i];
                var q = pose.Rotation[i];
                values[r] = q.W;
                values[r + 1] = q.X;
                values[r + 2] = q.Y;
                values[r + 3] = q.Z;
            }
        }
    }

    /// <summary>The local rotation that gives joint <paramref name="joint"/> the global rotation <paramref name="global"/>
    /// under a parent with global rotation <paramref name="parentGlobal"/>: <c>q = R⁻¹·G_p⁻¹·G</c>.</summary>
    public QuaternionD LocalFromGlobal(int joint, QuaternionD parentGlobal, QuaternionD global) => (OffsetRotation[joint].Inverse * parentGlobal.Inverse * global).Normalized();

    private static void ValidateChannels(MJoint joint, List<MChannel> channels)
    {
        // Only the two MOSIM channel sets are supported: partial rotations or translations cannot be represented.
        var ok = channels.Count switch
        {
            0 => true,
            4 => channels[0] == MChannel.WRotation && channels[1] == MChannel.XRotation && channels[2] == MChannel.YRotation && channels[3] == MChannel.ZRotation,
            7 => channels[0] == MChannel.XOffset && channels[1] == MChannel.YOffset && channels[2] == MChannel.ZOffset && channels[3] == MChannel.WRotation
                && channels[4] == MChannel.XRotation && channels[5] == MChannel.YRotation && channels[6] == MChannel.ZRotation,
            _ => false,
        };
        if (!ok)
        {
            throw new ArgumentException($"Joint {joint.ID} has channels {string.Join(",", channels)}; only the intermediate skeleton's channel sets are supported.", nameof(joint));
        }
    }
}

/// <summary>Local joint state: animated rotations and translations (identity / zero by default).</summary>
internal sealed class Pose
{
    public Pose(int count)
    {
        Rotation = new QuaternionD[count];
        Translation = new Vector3D[count];
        Array.Fill(Rotation, QuaternionD.Identity);
    }

    public QuaternionD[] Rotation { get; }

    public Vector3D[] Translation { get; }

    public Pose Clone()
    {
        var copy = new Pose(Rotation.Length);
        Rotation.CopyTo(copy.Rotation, 0);
        Translation.CopyTo(copy.Translation, 0);
        return copy;
    }
}
