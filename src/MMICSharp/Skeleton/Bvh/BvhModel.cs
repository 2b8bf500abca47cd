namespace MMICSharp.Skeleton.Bvh;

/// <summary>A channel of a BVH joint: a translation along or a rotation about one axis of the parent frame.</summary>
public enum BvhChannel
{
    /// <summary>Translation along X.</summary>
    Xposition,

    /// <summary>Translation along Y.</summary>
    Yposition,

    /// <summary>Translation along Z.</summary>
    Zposition,

    /// <summary>Rotation about X, in degrees.</summary>
    Xrotation,

    /// <summary>Rotation about Y, in degrees.</summary>
    Yrotation,

    /// <summary>Rotation about Z, in degrees.</summary>
    Zrotation,
}

/// <summary>A three-component vector of a BVH file (offsets, end sites), in the file's units.</summary>
/// <param name="X">X component.</param>
/// <param name="Y">Y component.</param>
/// <param name="Z">Z component.</param>
[System.Runtime.InteropServices.StructLayout(System.Runtime.InteropServices.LayoutKind.Auto)]
public readonly record struct BvhVector(double X, double Y, double Z);

/// <summary>One joint of a BVH hierarchy (<c>ROOT</c> or <c>JOINT</c> block).</summary>
public sealed class BvhJoint
{
    /// <summary>Creates a joint.</summary>
    /// <param name="name">The joint name as written after ROOT/JOINT.</param>
    /// <param name="offset">Offset from the parent joint in the rest pose (file units).</param>
    /// <param name="channels">The joint's channels in file order.</param>
    public BvhJoint(string name, BvhVector offset, IEnumerable<BvhChannel> channels)
    {
        ArgumentException.ThrowIfNullOrWhiteSpace(name);
        ArgumentNullException.ThrowIfNull(channels);
        if (name.Any(char.IsWhiteSpace))
        {
            throw new ArgumentException($"The BVH joint name '{name}' contains white space.", nameof(name));
        }

        Name = name;
        Offset = offset;
        Channels = [.. channels];
    }

    /// <summary>The joint name.</summary>
    public string Name { get; }

    /// <summary>Offset from the parent in the rest pose.</summary>
    public BvhVector Offset { get; set; }

    /// <summary>The channels, in the order their values appear in each frame.</summary>
    public List<BvhChannel> Channels { get; }

    /// <summary>The child joints in file order.</summary>
    public List<BvhJoint> Children { get; } = [];

    /// <summary>The <c>End Site</c> offset, if the block has one.</summary>
    public BvhVector? EndSite { get; set; }

    /// <summary>Adds <paramref name="child"/> and returns it.</summary>
    /// <param name="child">The child joint.</param>
    /// <returns><paramref name="child"/>.</returns>
    public BvhJoint Add(BvhJoint child)
    {
        ArgumentNullException.ThrowIfNull(child);
        Children.Add(child);
        return child;
    }

    /// <summary>This joint and all its descendants in depth-first pre-order, the order of the frame values.</summary>
    /// <returns>A new list.</returns>
    public List<BvhJoint> Flatten()
    {
        var list = new List<BvhJoint>();
        void Walk(BvhJoint j)
        {
            list.Add(j);
            foreach (var c in j.Children)
            {
                Walk(c);
            }
        }

        Walk(this);
        return list;
    }
}

/// <summary>A BVH motion file: a joint hierarchy and frames of channel values.</summary>
public sealed class BvhDocument
{
    /// <summary>Creates a document.</summary>
    /// <param name="root">The root joint.</param>
    /// <param name="frameTime">Seconds per frame; positive.</param>
    public BvhDocument(BvhJoint root, double frameTime)
    {
        ArgumentNullException.ThrowIfNull(root);
        if (!double.IsFinite(frameTime) || frameTime <= 0)
        {
            throw new ArgumentOutOfRangeException(nameof(frameTime), frameTime, "The frame time must be a positive number of seconds.");
        }

        Root = root;
        FrameTime = frameTime;
    }

    /// <summary>The root joint.</summary>
    public BvhJoint Root { get; }

    /// <summary>Seconds per frame.</summary>
    public double FrameTime { get; }

    /// <summary>The frames; each holds one value per channel of <see cref="Joints"/>, in that order (degrees for rotations).</summary>
    public List<double[]> Frames { get; } = [];

    /// <summary>All joints in depth-first pre-order.</summary>
    public IReadOnlyList<BvhJoint> Joints => Root.Flatten();

    /// <summary>The number of values in one frame.</summary>
    public int ChannelCount => Root.Flatten().Sum(j => j.Channels.Count);

    /// <summary>The joint called <paramref name="name"/>, or null.</summary>
    /// <param name="name">The joint name (ordinal comparison).</param>
    /// <returns>The joint or null.</returns>
    public BvhJoint? Find(string name) => Root.Flatten().FirstOrDefault(j => string.Equals(j.Name, name, StringComparison.Ordinal));
}
