using System.Globalization;
using MMICSharp.Common.Numerics;
using MMIStandard;

namespace MMIServices.InverseKinematics.Skeleton;

/// <summary>
/// An avatar's joint tree compiled for the solver: offsets, offset rotations, the PostureData channel layout and the
/// zero posture's global transforms, in PostureData (depth-first pre-order) order. Immutable and thread-safe; the
/// per-call state lives in <see cref="Pose"/>. Forward kinematics is that of mmi-wire.md B.4 (the same as
/// <c>IntermediateSkeleton</c>), in double precision.
/// </summary>
internal sealed class SkeletonModel
{
    private readonly Dictionary<MJointType, int> _byType;

    private SkeletonModel(MAvatarDescription description, List<MJoint> treeOrder, int[] parent)
    {
        Description = description;
        Count = treeOrder.Count;
        Types = new MJointType[Count];
        Ids = new string[Count];
        Parent = parent;
        Offset = new Vector3D[Count];
        OffsetRotation = new QuaternionD[Count];
        ValueStart = new int[Count];
        Channels = new MChannel[Count][];
        HasRotationChannels = new bool[Count];
        HasTranslationChannels = new bool[Count];
        _byType = [];
        var start = 0;
        for (var i = 0; i < Count; i++)
        {
            var joint = treeOrder[i];
            Types[i] = joint.Type;
            Ids[i] = joint.ID;
            Offset[i] = joint.Position == null ? Vector3D.Zero : Vector3D.From(joint.Position);
            OffsetRotation[i] = joint.Rotation == null ? QuaternionD.Identity : QuaternionD.From(joint.Rotation).Normalized();
            Channels[i] = (joint.Channels ?? []).ToArray();
            HasRotationChannels[i] = Channels[i].Any(c => c is MChannel.WRotation or MChannel.XRotation or MChannel.YRotation or MChannel.ZRotation);
            HasTranslationChannels[i] = Channels[i].Any(c => c is MChannel.XOffset or MChannel.YOffset or MChannel.ZOffset);
            ValueStart[i] = start;
            start += Channels[i].Length;

            // The first joint of a type wins, as IntermediateSkeleton resolves types.
            _byType.TryAdd(joint.Type, i);
        }

        ValueCount = start;
        SubtreeEnd = new int[Count];
        for (var i = 0; i < Count; i++)
        {
            // In pre-order a joint's subtree is the run after it whose parents are not before it.
            var end = i + 1;
            while (end < Count && Parent[end] >= i)
            {
                end++;
            }

            SubtreeEnd[i] = end;
        }

        Relevant = new bool[Count];
        Array.Fill(Relevant, true);
        ZeroPosition = new Vector3D[Count];
        ZeroRotation = new QuaternionD[Count];
        var zero = new Pose(Count);
        Forward(zero, ZeroPosition, ZeroRotation);
    }

    /// <summary>The description the model was built from (a private copy).</summary>
    public MAvatarDescription Description { get; }

    /// <summary>Number of joints.</summary>
    public int Count { get; }

    /// <summary>Joint types in tree order.</summary>
    public MJointType[] Types { get; }

    /// <summary>Joint IDs in tree order.</summary>
    public string[] Ids { get; }

    /// <summary>Parent index per joint; −1 for the root.</summary>
    public int[] Parent { get; }

    /// <summary>Offset position o (metres, in the parent's global frame).</summary>
    public Vector3D[] Offset { get; }

    /// <summary>Offset rotation R.</summary>
    public QuaternionD[] OffsetRotation { get; }

    /// <summary>Index of each joint's first PostureData value.</summary>
    public int[] ValueStart { get; }

    /// <summary>Each joint's channels in PostureData order.</summary>
    public MChannel[][] Channels { get; }

    /// <summary>Whether a joint has at least one rotation channel (only those can be driven by the solver).</summary>
    public bool[] HasRotationChannels { get; }

    /// <summary>Whether a joint has at least one translation channel.</summary>
    public bool[] HasTranslationChannels { get; }

    /// <summary>Exclusive end of each joint's subtree in tree order (the subtree of i is [i, SubtreeEnd[i])).</summary>
    public int[] SubtreeEnd { get; }

    /// <summary>Joints whose global transforms the solver reads; forward kinematics skips the others (fingers, toes, tips),
    /// which is safe because their values are only ever copied. All joints until <see cref="RestrictForwardTo"/>.</summary>
    public bool[] Relevant { get; }

    /// <summary>Number of PostureData values.</summary>
    public int ValueCount { get; }

    /// <summary>Global positions in the zero posture (metres).</summary>
    public Vector3D[] ZeroPosition { get; }

    /// <summary>Global rotations in the zero posture.</summary>
    public QuaternionD[] ZeroRotation { get; }

    /// <summary>The index of the first joint of <paramref name="type"/>, or −1.</summary>
    public int IndexOf(MJointType type) => _byType.TryGetValue(type, out var index) ? index : -1;

    /// <summary>Builds a model from an avatar description, refusing descriptions the layout rules of mmi-wire.md B.1
    /// cannot be applied to.</summary>
    /// <exception cref="IKException">The description is null or malformed.</exception>
    public static SkeletonModel Create(MAvatarDescription description)
    {
        if (description == null)
        {
            throw new IKException(IKErrorCode.MissingArgument, "The avatar description is null.");
        }

        if (string.IsNullOrEmpty(description.AvatarID))
        {
            throw new IKException(IKErrorCode.InvalidAvatar, "The avatar description has no AvatarID.");
        }

        var joints = description.ZeroPosture?.Joints;
        if (joints == null || joints.Count == 0)
        {
            throw new IKException(IKErrorCode.InvalidAvatar, $"The description of avatar '{description.AvatarID}' has no zero posture joints.");
        }

        var byId = new Dictionary<string, int>(StringComparer.Ordinal);
        var children = new List<int>[joints.Count];
        for (var i = 0; i < joints.Count; i++)
        {
            var joint = joints[i] ?? throw new IKException(IKErrorCode.InvalidAvatar, $"Joint {i} of avatar '{description.AvatarID}' is null.");
            if (string.IsNullOrEmpty(joint.ID) || byId.ContainsKey(joint.ID))
            {
                throw new IKException(IKErrorCode.InvalidAvatar, $"Joint {i} of avatar '{description.AvatarID}' has a missing or repeated ID '{joint.ID}'.");
            }

            CheckFinite(description.AvatarID, joint);
            children[i] = [];
            if (i > 0)
            {
                if (joint.Parent == null || !byId.TryGetValue(joint.Parent, out var parentIndex))
                {
                    throw new IKException(
                        IKErrorCode.InvalidAvatar,
                        $"Joint '{joint.ID}' of avatar '{description.AvatarID}' names parent '{joint.Parent}', which is not an earlier joint; only the first joint may be the root.");
                }

                children[parentIndex].Add(i);
            }

            byId.Add(joint.ID, i);
        }

        // PostureData follows a depth-first pre-order walk with children in list order (mmi-wire.md B.1.3).
        var order = new List<int>(joints.Count);
        var stack = new Stack<int>();
        stack.Push(0);
        while (stack.Count > 0)
        {
            var index = stack.Pop();
            order.Add(index);
            for (var c = children[index].Count - 1; c >= 0; c--)
            {
                stack.Push(children[index][c]);
            }
        }

        var position = new int[joints.Count];
        for (var k = 0; k < order.Count; k++)
        {
            position[order[k]] = k;
        }

        var parent = new int[order.Count];
        var treeOrder = new List<MJoint>(order.Count);
        for (var k = 0; k < order.Count; k++)
        {
            var joint = joints[order[k]];
            treeOrder.Add(CopyJoint(joint));
            parent[k] = k == 0 ? -1 : position[byId[joint.Parent]];
        }

        var copy = new MAvatarDescription(description.AvatarID, new MAvatarPosture(description.AvatarID, joints.Select(CopyJoint).ToList()));
        if (description.Properties != null)
        {
            copy.Properties = new Dictionary<string, string>(description.Properties, StringComparer.Ordinal);
        }

        return new SkeletonModel(copy, treeOrder, parent);
    }

    /// <summary>Reads PostureData into <paramref name="pose"/> (rotations normalised; a zero quaternion counts as identity).</summary>
    /// <exception cref="IKException">The data is null, has the wrong length or holds a value that is not finite.</exception>
    public void Read(MAvatarPostureValues posture, Pose pose)
    {
        var data = posture.PostureData ?? throw new IKException(IKErrorCode.MissingArgument, $"The PostureData of avatar '{posture.AvatarID}' is null.");
        if (data.Count != ValueCount)
        {
            throw new IKException(
                IKErrorCode.PostureLength,
                $"Avatar '{posture.AvatarID}' has {ValueCount} PostureData values in its skeleton, but the posture has {data.Count}. " +
                "Call Setup with the avatar's description if its skeleton is not MOSIM's default intermediate skeleton.");
        }

        for (var k = 0; k < data.Count; k++)
        {
            if (!double.IsFinite(data[k]))
            {
                var joint = Array.FindLastIndex(ValueStart, start => start <= k);
                throw new IKException(
                    IKErrorCode.InvalidNumber,
                    string.Create(CultureInfo.InvariantCulture, $"PostureData[{k}] ({Ids[joint]}, {Channels[joint][k - ValueStart[joint]]}) of avatar '{posture.AvatarID}' is {data[k]}, not a finite number."));
            }
        }

        for (var i = 0; i < Count; i++)
        {
            // Joints the solver never reads keep their values only in the original data, which is what is written back.
            if (!Relevant[i])
            {
                pose.Changed[i] = false;
                continue;
            }

            double qx = 0, qy = 0, qz = 0, qw = 1, tx = 0, ty = 0, tz = 0;
            var index = ValueStart[i];
            foreach (var channel in Channels[i])
            {
                var value = data[index];
                switch (channel)
                {
                    case MChannel.XOffset: tx = value; break;
                    case MChannel.YOffset: ty = value; break;
                    case MChannel.ZOffset: tz = value; break;
                    case MChannel.WRotation: qw = value; break;
                    case MChannel.XRotation: qx = value; break;
                    case MChannel.YRotation: qy = value; break;
                    case MChannel.ZRotation: qz = value; break;
                    default: break;
                }

                index++;
            }

            pose.Rotation[i] = new QuaternionD(qx, qy, qz, qw).Normalized();
            pose.Translation[i] = new Vector3D(tx, ty, tz);
            pose.Changed[i] = false;
        }
    }

    /// <summary>Limits <see cref="Relevant"/> to the given joints and their ancestors. Called once while building.</summary>
    public void RestrictForwardTo(IEnumerable<int> joints)
    {
        Array.Fill(Relevant, false);
        foreach (var joint in joints)
        {
            for (var j = joint; j >= 0 && !Relevant[j]; j = Parent[j])
            {
                Relevant[j] = true;
            }
        }
    }

    /// <summary>Forward kinematics of the relevant joints: <c>G = G_p·R·q</c>, <c>P = G_p·o + (G_p·R)·t + P_p</c>.</summary>
    public void Forward(Pose pose, Vector3D[] positions, QuaternionD[] rotations)
    {
        for (var i = 0; i < Count; i++)
        {
            if (Relevant[i])
            {
                ForwardJoint(i, pose, positions, rotations);
            }
        }
    }

    /// <summary>Recomputes one joint's global transform from its parent's (which must be current).</summary>
    public void ForwardJoint(int i, Pose pose, Vector3D[] positions, QuaternionD[] rotations)
    {
        var p = Parent[i];
        var parentRotation = p < 0 ? QuaternionD.Identity : rotations[p];
        var parentPosition = p < 0 ? Vector3D.Zero : positions[p];
        var frame = parentRotation * OffsetRotation[i];
        rotations[i] = frame * pose.Rotation[i];
        positions[i] = (parentRotation * Offset[i]) + (frame * pose.Translation[i]) + parentPosition;
    }

    /// <summary>Recomputes joint <paramref name="first"/> and every joint after it in tree order whose ancestor chain
    /// passes through it (its subtree), which is a contiguous range in pre-order.</summary>
    public void ForwardSubtree(int first, Pose pose, Vector3D[] positions, QuaternionD[] rotations)
    {
        ForwardJoint(first, pose, positions, rotations);
        var end = SubtreeEnd[first];
        for (var i = first + 1; i < end; i++)
        {
            if (Relevant[i])
            {
                ForwardJoint(i, pose, positions, rotations);
            }
        }
    }

    /// <summary>The frame a joint's local rotation is applied in: <c>G_p·R</c>.</summary>
    public QuaternionD Frame(int i, QuaternionD[] rotations)
    {
        var p = Parent[i];
        return (p < 0 ? QuaternionD.Identity : rotations[p]) * OffsetRotation[i];
    }

    /// <summary>The output PostureData: a copy of <paramref name="original"/> in which only the joints marked as changed
    /// get new values, so every other value is preserved bit for bit. A new rotation is written in the hemisphere of the
    /// old one (q and −q are the same rotation; keeping the sign keeps blending of consecutive postures smooth).</summary>
    public List<double> Write(List<double> original, Pose pose)
    {
        var data = new List<double>(original);
        for (var i = 0; i < Count; i++)
        {
            if (!pose.Changed[i])
            {
                continue;
            }

            var q = pose.Rotation[i].Normalized();
            var old = ReadStoredRotation(original, i);
            if (QuaternionD.Dot(q, old) < 0)
            {
                q = new QuaternionD(-q.X, -q.Y, -q.Z, -q.W);
            }

            var t = pose.Translation[i];
            var index = ValueStart[i];
            foreach (var channel in Channels[i])
            {
                data[index] = channel switch
                {
                    MChannel.XOffset => t.X,
                    MChannel.YOffset => t.Y,
                    MChannel.ZOffset => t.Z,
                    MChannel.WRotation => q.W,
                    MChannel.XRotation => q.X,
                    MChannel.YRotation => q.Y,
                    MChannel.ZRotation => q.Z,
                    _ => data[index],
                };
                index++;
            }
        }

        return data;
    }

    private QuaternionD ReadStoredRotation(List<double> data, int i)
    {
        double qx = 0, qy = 0, qz = 0, qw = 1;
        var index = ValueStart[i];
        foreach (var channel in Channels[i])
        {
            switch (channel)
            {
                case MChannel.WRotation: qw = data[index]; break;
                case MChannel.XRotation: qx = data[index]; break;
                case MChannel.YRotation: qy = data[index]; break;
                case MChannel.ZRotation: qz = data[index]; break;
                default: break;
            }

            index++;
        }

        return new QuaternionD(qx, qy, qz, qw);
    }

    private static void CheckFinite(string avatarId, MJoint joint)
    {
        var p = joint.Position;
        var r = joint.Rotation;
        if ((p != null && !(double.IsFinite(p.X) && double.IsFinite(p.Y) && double.IsFinite(p.Z)))
            || (r != null && !(double.IsFinite(r.X) && double.IsFinite(r.Y) && double.IsFinite(r.Z) && double.IsFinite(r.W))))
        {
            throw new IKException(IKErrorCode.InvalidNumber, $"Joint '{joint.ID}' of avatar '{avatarId}' has an offset that is not finite.");
        }

        if (r != null && ((r.X * r.X) + (r.Y * r.Y) + (r.Z * r.Z) + (r.W * r.W)) < 1e-12)
        {
            throw new IKException(IKErrorCode.InvalidNumber, $"Joint '{joint.ID}' of avatar '{avatarId}' has a zero offset rotation.");
        }
    }

    private static MJoint CopyJoint(MJoint joint)
    {
        var copy = new MJoint(
            joint.ID,
            joint.Type,
            joint.Position == null ? null : new MVector3(joint.Position.X, joint.Position.Y, joint.Position.Z),
            joint.Rotation == null ? null : new MQuaternion(joint.Rotation.X, joint.Rotation.Y, joint.Rotation.Z, joint.Rotation.W));
        if (joint.Channels != null)
        {
            copy.Channels = [.. joint.Channels];
        }

        if (joint.Parent != null)
        {
            copy.Parent = joint.Parent;
        }

        return copy;
    }
}
