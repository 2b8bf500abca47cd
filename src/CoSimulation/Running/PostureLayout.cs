using MMIStandard;

namespace MMICoSimulation.Running;

/// <summary>
/// Where each joint's values sit in <c>MAvatarPostureValues.PostureData</c> for one avatar description: a depth-first,
/// pre-order walk of the zero posture's joints with one value per channel (docs/wire.md §7.1), so postures can be merged
/// and blended joint by joint rather than value by value (a quaternion must be slerped as a whole).
/// </summary>
internal sealed class PostureLayout
{
    private readonly JointSlot[] _joints;

    public PostureLayout(MAvatarDescription description)
    {
        var joints = description.ZeroPosture?.Joints ?? throw new ArgumentException("The avatar description has no zero posture.", nameof(description));
        var children = new Dictionary<string, List<MJoint>>(StringComparer.Ordinal);
        foreach (var joint in joints.Skip(1))
        {
            var parent = joint.Parent ?? string.Empty;
            if (!children.TryGetValue(parent, out var list))
            {
                children[parent] = list = [];
            }

            list.Add(joint);
        }

        var slots = new List<JointSlot>();
        var index = 0;
        void Walk(MJoint joint)
        {
            int? x = null, y = null, z = null, qw = null, qx = null, qy = null, qz = null;
            var start = index;
            foreach (var channel in joint.Channels ?? [])
            {
                switch (channel)
                {
                    case MChannel.XOffset: x = index; break;
                    case MChannel.YOffset: y = index; break;
                    case MChannel.ZOffset: z = index; break;
                    case MChannel.WRotation: qw = index; break;
                    case MChannel.XRotation: qx = index; break;
                    case MChannel.YRotation: qy = index; break;
                    case MChannel.ZRotation: qz = index; break;
                }

                index++;
            }

            slots.Add(new JointSlot(joint.ID, joint.Type, start, index - start, x, y, z,
                qw is { } w && qx is { } a && qy is { } b && qz is { } c ? [w, a, b, c] : null));
            if (children.TryGetValue(joint.ID, out var list))
            {
                foreach (var child in list)
                {
                    Walk(child);
                }
            }
        }

        if (joints.Count > 0)
        {
            Walk(joints[0]);
        }

        _joints = [.. slots];
        ValueCount = index;
    }

    /// <summary>PostureData length of this layout.</summary>
    public int ValueCount { get; }

    /// <summary>The joints in PostureData order.</summary>
    public IReadOnlyList<JointSlot> Joints => _joints;

    /// <summary>
    /// <paramref name="input"/> with every joint replaced by <paramref name="output"/>'s where the MMU changed any of
    /// its values: a joint the MMU passed through stays the lower-priority one's (exact comparison, since MMUs that do
    /// not touch a joint copy its values bit for bit).
    /// </summary>
    public List<double> TakeChangedJoints(IReadOnlyList<double> input, IReadOnlyList<double> output)
    {
        var result = new List<double>(input);
        foreach (var joint in _joints)
        {
            var changed = false;
            for (var i = joint.Start; i < joint.Start + joint.Count && !changed; i++)
            {
                changed = i < output.Count && i < input.Count && !input[i].Equals(output[i]);
            }

            if (changed)
            {
                for (var i = joint.Start; i < joint.Start + joint.Count; i++)
                {
                    result[i] = output[i];
                }
            }
        }

        return result;
    }

    /// <summary>
    /// The cross-fade of an instruction that is starting: every joint the MMU changed (its output differs from its
    /// input <paramref name="current"/>) is blended from <paramref name="from"/>, the posture when the instruction
    /// started, to the MMU's output with <paramref name="weight"/>; every other joint stays <paramref name="current"/>.
    /// Blending from the fixed start posture rather than from the previous frame makes the fade linear in time
    /// (a jump of J degrees turns by J × dt / CrossFade per frame) instead of an ever-slower chase.
    /// </summary>
    public List<double> FadeIn(IReadOnlyList<double> current, IReadOnlyList<double> output, IReadOnlyList<double> from, double weight)
    {
        var merged = TakeChangedJoints(current, output);
        if (weight >= 1)
        {
            return merged;
        }

        var faded = Blend(from, merged, weight);
        var result = new List<double>(current);
        foreach (var joint in _joints)
        {
            var changed = false;
            for (var i = joint.Start; i < joint.Start + joint.Count && !changed; i++)
            {
                changed = !merged[i].Equals(current[i]);
            }

            if (changed)
            {
                for (var i = joint.Start; i < joint.Start + joint.Count; i++)
                {
                    result[i] = faded[i];
                }
            }
        }

        return result;
    }

    /// <summary>Blends joint by joint: translations linearly, rotations by slerp; weight 0 gives <paramref name="from"/>, 1 <paramref name="to"/>.</summary>
    public List<double> Blend(IReadOnlyList<double> from, IReadOnlyList<double> to, double weight)
    {
        if (weight >= 1)
        {
            return [.. to];
        }

        var result = new List<double>(from);
        if (weight <= 0)
        {
            return result;
        }

        foreach (var joint in _joints)
        {
            for (var i = joint.Start; i < joint.Start + joint.Count; i++)
            {
                if (joint.Rotation is null || !joint.Rotation.Contains(i))
                {
                    result[i] = from[i] + ((to[i] - from[i]) * weight);
                }
            }

            if (joint.Rotation is { } r)
            {
                var q = Quaternion(from, r).Slerp(Quaternion(to, r), (float)weight);
                result[r[0]] = q.W;
                result[r[1]] = q.X;
                result[r[2]] = q.Y;
                result[r[3]] = q.Z;
            }
        }

        return result;
    }

    /// <summary>The largest rotation, in degrees, of any joint's local rotation between two postures.</summary>
    public double MaxJointTurnDegrees(IReadOnlyList<double> a, IReadOnlyList<double> b) => MaxJointTurn(a, b).Degrees;

    /// <summary>The joint that turns most between two postures and by how many degrees.</summary>
    public (string Joint, double Degrees) MaxJointTurn(IReadOnlyList<double> a, IReadOnlyList<double> b)
    {
        var best = (Joint: string.Empty, Degrees: 0.0);
        foreach (var joint in _joints)
        {
            if (joint.Rotation is not { } r)
            {
                continue;
            }

            var qa = Quaternion(a, r).Normalized();
            var qb = Quaternion(b, r).Normalized();
            var dot = Math.Abs((qa.W * qb.W) + (qa.X * qb.X) + (qa.Y * qb.Y) + (qa.Z * qb.Z));
            var degrees = 2 * Math.Acos(Math.Min(1, dot)) * 180 / Math.PI;
            if (degrees > best.Degrees)
            {
                best = (joint.Id, degrees);
            }
        }

        return best;
    }

    private static MQuaternion Quaternion(IReadOnlyList<double> values, int[] r) => new(values[r[1]], values[r[2]], values[r[3]], values[r[0]]);
}

/// <summary>One joint's values in PostureData.</summary>
/// <param name="Id">Joint ID.</param>
/// <param name="Type">Joint type.</param>
/// <param name="Start">Index of its first value.</param>
/// <param name="Count">Number of its values (its channels).</param>
/// <param name="X">Index of XOffset, if any.</param>
/// <param name="Y">Index of YOffset, if any.</param>
/// <param name="Z">Index of ZOffset, if any.</param>
/// <param name="Rotation">Indices of W, X, Y, Z rotation when the joint has all four.</param>
internal sealed record JointSlot(string Id, MJointType Type, int Start, int Count, int? X, int? Y, int? Z, int[]? Rotation);
