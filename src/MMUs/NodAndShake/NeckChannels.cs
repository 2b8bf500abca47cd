using MMIStandard;

namespace MMUs.NodAndShake;

/// <summary>
/// Where the neck's four rotation values sit in PostureData, found from the avatar description alone (docs/wire.md
/// §7.1: depth-first pre-order from the first joint, children in list order, one value per channel). Writing the
/// output through these indices, instead of through a skeleton round trip, is what keeps every other value of the
/// posture bit-identical to the input.
/// </summary>
internal sealed class NeckChannels
{
    private NeckChannels(int w, int x, int y, int z, int valueCount)
    {
        W = w;
        X = x;
        Y = y;
        Z = z;
        ValueCount = valueCount;
    }

    public int W { get; }

    public int X { get; }

    public int Y { get; }

    public int Z { get; }

    /// <summary>Number of values the whole layout has (a shorter PostureData cannot be an input for this avatar).</summary>
    public int ValueCount { get; }

    /// <summary>Finds the rotation channels of <paramref name="joint"/>, or explains why it cannot.</summary>
    public static NeckChannels? Find(MAvatarDescription description, MJointType joint, out string? problem)
    {
        var joints = description.ZeroPosture?.Joints;
        if (joints == null || joints.Count == 0)
        {
            problem = "the avatar description has no joints.";
            return null;
        }

        var children = new Dictionary<string, List<MJoint>>(StringComparer.Ordinal);
        foreach (var j in joints.Skip(1))
        {
            if (j?.Parent == null)
            {
                continue;
            }

            if (!children.TryGetValue(j.Parent, out var list))
            {
                children[j.Parent] = list = [];
            }

            list.Add(j);
        }

        int? w = null, x = null, y = null, z = null;
        var index = 0;
        var found = false;
        var stack = new Stack<MJoint>();
        stack.Push(joints[0]);
        while (stack.Count > 0)
        {
            var current = stack.Pop();
            var channels = current.Channels ?? [];
            if (current.Type == joint && !found)
            {
                found = true;
                for (var c = 0; c < channels.Count; c++)
                {
                    switch (channels[c])
                    {
                        case MChannel.WRotation: w = index + c; break;
                        case MChannel.XRotation: x = index + c; break;
                        case MChannel.YRotation: y = index + c; break;
                        case MChannel.ZRotation: z = index + c; break;
                    }
                }
            }

            index += channels.Count;
            if (current.ID != null && children.TryGetValue(current.ID, out var kids))
            {
                for (var k = kids.Count - 1; k >= 0; k--)
                {
                    stack.Push(kids[k]);
                }
            }
        }

        if (!found)
        {
            problem = $"the avatar has no {joint} joint.";
            return null;
        }

        if (w == null || x == null || y == null || z == null)
        {
            problem = $"the {joint} joint lacks one of the rotation channels W, X, Y, Z.";
            return null;
        }

        problem = null;
        return new NeckChannels(w.Value, x.Value, y.Value, z.Value, index);
    }

    public MQuaternion Read(IReadOnlyList<double> values) => new(values[X], values[Y], values[Z], values[W]);

    public void Write(List<double> values, MQuaternion rotation)
    {
        values[W] = rotation.W;
        values[X] = rotation.X;
        values[Y] = rotation.Y;
        values[Z] = rotation.Z;
    }
}
