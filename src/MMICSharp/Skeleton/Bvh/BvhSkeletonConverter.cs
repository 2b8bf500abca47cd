using MMICSharp.Common.Numerics;
using MMIStandard;

namespace MMICSharp.Skeleton.Bvh;

/// <summary>How <see cref="BvhSkeletonConverter"/> maps between a BVH file and an intermediate-skeleton avatar.</summary>
public sealed class BvhConversionOptions
{
    /// <summary>BVH length units per metre; default 100 (centimetres, what most BVH tools expect).</summary>
    public double UnitsPerMetre { get; init; } = 100;

    /// <summary>When true (default) the file uses the usual right-handed BVH axes (Y up, the character facing +Z, its
    /// right towards −X); the avatar's left-handed Unity axes are mirrored in X on the way. When false the file keeps
    /// the avatar's axes unchanged.</summary>
    public bool RightHanded { get; init; } = true;

    /// <summary>For reading: BVH joint name → intermediate-skeleton joint type. Null (default) matches BVH names to the
    /// avatar's joint IDs and then to <see cref="MJointType"/> names. BVH joints not in the map are ignored (their
    /// rotations still carry their children).</summary>
    public IReadOnlyDictionary<string, MJointType>? JointMap { get; init; }
}

/// <summary>Converts intermediate-skeleton postures to BVH motion and back.</summary>
/// <remarks>
/// The BVH rest pose (all channels zero) is the avatar's zero posture, written with identity joint frames: each
/// joint's OFFSET is the world vector from its parent in the zero posture, and a joint's channels hold its rotation
/// relative to that rest pose, <c>D_j = G_j·G0_j⁻¹</c>, expressed in its parent's rest-relative frame. This is the
/// usual motion-capture convention (a T-pose rest with identity rotations), so reading a mocap file whose rest pose is
/// a T-pose facing +Z works with the same code: a mapped avatar joint gets the global rotation <c>D·G0</c> of its BVH
/// joint, unmapped joints follow their parent rigidly. Tips (joints without channels or children) become End Sites.
/// Translation channels of joints other than the root carry the displacement from the rest offset; writing then
/// reading the same avatar restores every PostureData value to within about 1e-12 (rotations as the same rotation;
/// a quaternion and its negation are equal here).
/// </remarks>
public static class BvhSkeletonConverter
{
    /// <summary>Builds a BVH document from postures of <paramref name="avatar"/>.</summary>
    /// <param name="avatar">The avatar description the postures belong to.</param>
    /// <param name="frames">The postures, one per frame (PostureData in the description's layout).</param>
    /// <param name="frameTime">Seconds per frame.</param>
    /// <param name="options">Units and axes; null for the defaults.</param>
    /// <returns>A new document whose joint names are the avatar's joint IDs.</returns>
    public static BvhDocument FromPostures(MAvatarDescription avatar, IEnumerable<MAvatarPostureValues> frames, double frameTime, BvhConversionOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(avatar);
        ArgumentNullException.ThrowIfNull(frames);
        options ??= new BvhConversionOptions();
        var s = new AvatarTree(avatar);
        var scale = options.UnitsPerMetre;
        Vector3D Out(Vector3D v) => (options.RightHanded ? v.MirrorX() : v) * scale;
        QuaternionD OutQ(QuaternionD q) => options.RightHanded ? q.MirrorX() : q;

        var bvhJoints = new BvhJoint?[s.Count];
        BvhJoint? root = null;
        for (var i = 0; i < s.Count; i++)
        {
            var p = s.Parent[i];
            var offset = p < 0 ? s.ZeroPosition[i] : s.ZeroPosition[i] - s.ZeroPosition[p];
            if (p >= 0 && s.IsTip(i) && s.Children[p].Count == 1)
            {
                bvhJoints[p]!.EndSite = Out(offset).ToBvh();
                continue;
            }

            var channels = new List<BvhChannel>();
            if (s.HasTranslation[i] || p < 0)
            {
                channels.AddRange([BvhChannel.Xposition, BvhChannel.Yposition, BvhChannel.Zposition]);
            }

            if (s.HasRotation[i] || p < 0)
            {
                channels.AddRange([BvhChannel.Zrotation, BvhChannel.Xrotation, BvhChannel.Yrotation]);
            }

            var joint = new BvhJoint(s.Ids[i], Out(offset).ToBvh(), channels);
            if (s.IsTip(i))
            {
                joint.EndSite = new BvhVector(0, 0, 0);
            }

            bvhJoints[i] = joint;
            if (p < 0)
            {
                root = joint;
            }
            else
            {
                bvhJoints[p]!.Add(joint);
            }
        }

        var document = new BvhDocument(root!, frameTime);
        var order = root!.Flatten().Select(j => s.IndexOf(j.Name)).ToArray();
        var gp = new Vector3D[s.Count];
        var gr = new QuaternionD[s.Count];
        foreach (var posture in frames)
        {
            ArgumentNullException.ThrowIfNull(posture, nameof(frames));
            s.Forward(posture.PostureData, gp, gr);
            var values = new List<double>(document.ChannelCount);
            foreach (var i in order)
            {
                var p = s.Parent[i];
                var delta = (gr[i] * s.ZeroRotation[i].Inverse).Normalized();
                var parentDelta = p < 0 ? QuaternionD.Identity : (gr[p] * s.ZeroRotation[p].Inverse).Normalized();
                var joint = bvhJoints[i]!;
                if (joint.Channels.Contains(BvhChannel.Xposition))
                {
                    var local = parentDelta.Inverse * (p < 0 ? gp[i] : gp[i] - gp[p]);
                    var v = Out(local);
                    values.AddRange([v.X, v.Y, v.Z]);
                }

                if (joint.Channels.Contains(BvhChannel.Zrotation))
                {
                    var (z, x, y) = OutQ((parentDelta.Inverse * delta).Normalized()).ToEulerZxy();
                    values.AddRange([z, x, y]);
                }
            }

            document.Frames.Add([.. values]);
        }

        return document;
    }

    /// <summary>Converts the frames of <paramref name="document"/> to postures of <paramref name="avatar"/>.</summary>
    /// <param name="document">The BVH document; its rest pose must be the avatar's zero posture shape (a T-pose facing +Z).</param>
    /// <param name="avatar">The target avatar description.</param>
    /// <param name="options">Units, axes and the joint-name map; null for the defaults.</param>
    /// <returns>One posture per frame, AvatarID from the description.</returns>
    /// <exception cref="ArgumentException">No BVH joint maps to an avatar joint.</exception>
    public static List<MAvatarPostureValues> ToPostures(BvhDocument document, MAvatarDescription avatar, BvhConversionOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(document);
        ArgumentNullException.ThrowIfNull(avatar);
        options ??= new BvhConversionOptions();
        var s = new AvatarTree(avatar);
        var joints = document.Joints;
        var parentOf = new int[joints.Count];
        var indexOf = new Dictionary<BvhJoint, int>();
        for (var k = 0; k < joints.Count; k++)
        {
            indexOf[joints[k]] = k;
        }

        parentOf[0] = -1;
        for (var k = 0; k < joints.Count; k++)
        {
            foreach (var c in joints[k].Children)
            {
                parentOf[indexOf[c]] = k;
            }
        }

        // Avatar joint → BVH joint index.
        var source = new int[s.Count];
        Array.Fill(source, -1);
        for (var k = 0; k < joints.Count; k++)
        {
            var target = MapName(joints[k].Name, s, options.JointMap);
            if (target >= 0 && source[target] < 0)
            {
                source[target] = k;
            }
        }

        if (source.All(k => k < 0))
        {
            throw new ArgumentException("No joint of the BVH hierarchy maps to a joint of the avatar; pass a JointMap.", nameof(options));
        }

        var inv = 1.0 / options.UnitsPerMetre;
        Vector3D In(Vector3D v) => (options.RightHanded ? v.MirrorX() : v) * inv;
        QuaternionD InQ(QuaternionD q) => options.RightHanded ? q.MirrorX() : q;

        var result = new List<MAvatarPostureValues>(document.Frames.Count);
        var bd = new QuaternionD[joints.Count];
        var bp = new Vector3D[joints.Count];
        var disp = new Vector3D[joints.Count];
        var hasPos = new bool[joints.Count];
        var gr = new QuaternionD[s.Count];
        var gp = new Vector3D[s.Count];
        foreach (var frame in document.Frames)
        {
            // BVH forward kinematics, in avatar axes and metres.
            var c = 0;
            for (var k = 0; k < joints.Count; k++)
            {
                var j = joints[k];
                var pos = j.Offset.ToVector3D();
                var rot = QuaternionD.Identity;
                hasPos[k] = false;
                foreach (var ch in j.Channels)
                {
                    var v = frame[c++];
                    switch (ch)
                    {
                        case BvhChannel.Xposition: pos = pos with { X = v }; hasPos[k] = true; break;
                        case BvhChannel.Yposition: pos = pos with { Y = v }; hasPos[k] = true; break;
                        case BvhChannel.Zposition: pos = pos with { Z = v }; hasPos[k] = true; break;
                        case BvhChannel.Xrotation: rot *= QuaternionD.FromCoordinateAxisDegrees(0, v); break;
                        case BvhChannel.Yrotation: rot *= QuaternionD.FromCoordinateAxisDegrees(1, v); break;
                        default: rot *= QuaternionD.FromCoordinateAxisDegrees(2, v); break;
                    }
                }

                var local = InQ(rot.Normalized());
                var offset = In(pos);
                disp[k] = In(pos - j.Offset.ToVector3D());
                var p = parentOf[k];
                bd[k] = p < 0 ? local : (bd[p] * local).Normalized();
                bp[k] = p < 0 ? offset : bp[p] + (bd[p] * offset);
            }

            // Avatar joints, parents first: rotation from the BVH delta, translation from the BVH position channels.
            var values = new List<double>(new double[s.ValueCount]);
            for (var i = 0; i < s.Count; i++)
            {
                var p = s.Parent[i];
                var pr = p < 0 ? QuaternionD.Identity : gr[p];
                var pp = p < 0 ? Vector3D.Zero : gp[p];
                var k = source[i];
                var parentDelta = p < 0 ? QuaternionD.Identity : (gr[p] * s.ZeroRotation[p].Inverse).Normalized();
                var delta = k >= 0 ? bd[k] : parentDelta;
                var global = (delta * s.ZeroRotation[i]).Normalized();
                var frameRot = pr * s.OffsetRotation[i];
                var q = (frameRot.Inverse * global).Normalized();
                var t = Vector3D.Zero;
                if (k >= 0 && hasPos[k] && s.HasTranslation[i])
                {
                    var world = parentOf[k] < 0 ? bp[k] - pp - (pr * s.Offset[i]) : bd[parentOf[k]] * disp[k];
                    t = frameRot.Inverse * world;
                }

                gr[i] = frameRot * q;
                gp[i] = (pr * s.Offset[i]) + (frameRot * t) + pp;
                s.Write(values, i, q, t);
            }

            result.Add(new MAvatarPostureValues(avatar.AvatarID, values));
        }

        return result;
    }

    private static int MapName(string name, AvatarTree s, IReadOnlyDictionary<string, MJointType>? map)
    {
        if (map != null)
        {
            return map.TryGetValue(name, out var type) ? s.IndexOf(type) : -1;
        }

        var byId = s.IndexOf(name);
        if (byId >= 0)
        {
            return byId;
        }

        return Enum.TryParse<MJointType>(name, ignoreCase: false, out var t) ? s.IndexOf(t) : -1;
    }

    // The joint tree of a description with the intermediate skeleton's forward kinematics (docs/wire.md §7.4).
    private sealed class AvatarTree
    {
        private readonly Dictionary<string, int> _byId = new(StringComparer.Ordinal);
        private readonly Dictionary<MJointType, int> _byType = [];
        private readonly int[] _translationIndex;
        private readonly int[] _rotationIndex;

        public AvatarTree(MAvatarDescription avatar)
        {
            var joints = avatar.ZeroPosture?.Joints ?? throw new ArgumentException("The avatar description has no zero posture.", nameof(avatar));
            Count = joints.Count;
            Ids = new string[Count];
            Parent = new int[Count];
            Offset = new Vector3D[Count];
            OffsetRotation = new QuaternionD[Count];
            HasTranslation = new bool[Count];
            HasRotation = new bool[Count];
            Children = new List<int>[Count];
            _translationIndex = new int[Count];
            _rotationIndex = new int[Count];
            var index = 0;
            for (var i = 0; i < Count; i++)
            {
                var j = joints[i];
                Ids[i] = j.ID;
                Children[i] = [];
                Parent[i] = j.Parent != null && _byId.TryGetValue(j.Parent, out var p) ? p : -1;
                if (i > 0 && Parent[i] < 0)
                {
                    throw new ArgumentException($"Joint {j.ID} names parent '{j.Parent}', which does not come before it.", nameof(avatar));
                }

                if (Parent[i] >= 0)
                {
                    Children[Parent[i]].Add(i);
                }

                Offset[i] = j.Position is null ? Vector3D.Zero : Vector3D.From(j.Position);
                OffsetRotation[i] = j.Rotation is null ? QuaternionD.Identity : QuaternionD.From(j.Rotation);
                _byId[j.ID] = i;
                _byType.TryAdd(j.Type, i);
                _translationIndex[i] = -1;
                _rotationIndex[i] = -1;
                var channels = j.Channels ?? [];
                for (var k = 0; k < channels.Count; k++)
                {
                    switch (channels[k])
                    {
                        case MChannel.XOffset: _translationIndex[i] = index + k; break;
                        case MChannel.WRotation: _rotationIndex[i] = index + k; break;
                    }
                }

                HasTranslation[i] = _translationIndex[i] >= 0;
                HasRotation[i] = _rotationIndex[i] >= 0;
                index += channels.Count;
            }

            ValueCount = index;
            ZeroPosition = new Vector3D[Count];
            ZeroRotation = new QuaternionD[Count];
            Forward(null, ZeroPosition, ZeroRotation);
        }

        public int Count { get; }

        public int ValueCount { get; }

        public string[] Ids { get; }

        public int[] Parent { get; }

        public List<int>[] Children { get; }

        public Vector3D[] Offset { get; }

        public QuaternionD[] OffsetRotation { get; }

        public bool[] HasTranslation { get; }

        public bool[] HasRotation { get; }

        public Vector3D[] ZeroPosition { get; }

        public QuaternionD[] ZeroRotation { get; }

        public bool IsTip(int i) => !HasTranslation[i] && !HasRotation[i] && Children[i].Count == 0;

        public int IndexOf(string id) => _byId.TryGetValue(id, out var i) ? i : -1;

        public int IndexOf(MJointType type) => _byType.TryGetValue(type, out var i) ? i : -1;

        public void Forward(List<double>? values, Vector3D[] gp, QuaternionD[] gr)
        {
            if (values != null && values.Count < ValueCount)
            {
                throw new ArgumentException($"A posture has {values.Count} values; the avatar needs {ValueCount}.", nameof(values));
            }

            for (var i = 0; i < Count; i++)
            {
                var p = Parent[i];
                var pr = p < 0 ? QuaternionD.Identity : gr[p];
                var pp = p < 0 ? Vector3D.Zero : gp[p];
                var q = QuaternionD.Identity;
                var t = Vector3D.Zero;
                if (values != null)
                {
                    if (_rotationIndex[i] >= 0)
                    {
                        var r = _rotationIndex[i];
                        q = new QuaternionD(values[r + 1], values[r + 2], values[r + 3], values[r]);
                    }

                    if (_translationIndex[i] >= 0)
                    {
                        var ti = _translationIndex[i];
                        t = new Vector3D(values[ti], values[ti + 1], values[ti + 2]);
                    }
                }

                var frame = pr * OffsetRotation[i];
                gr[i] = frame * q;
                gp[i] = (pr * Offset[i]) + (frame * t) + pp;
            }
        }

        public void Write(List<double> values, int i, QuaternionD q, Vector3D t)
        {
            if (_translationIndex[i] >= 0)
            {
                var ti = _translationIndex[i];
                values[ti] = t.X;
                values[ti + 1] = t.Y;
                values[ti + 2] = t.Z;
            }

            if (_rotationIndex[i] >= 0)
            {
                var r = _rotationIndex[i];
                values[r] = q.W;
                values[r + 1] = q.X;
                values[r + 2] = q.Y;
                values[r + 3] = q.Z;
            }
        }
    }
}
