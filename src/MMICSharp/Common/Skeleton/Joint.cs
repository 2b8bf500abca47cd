using MMIStandard;

namespace MMICSharp.Common;

/// <summary>
/// One joint of an <see cref="IntermediateSkeleton"/>: its fixed zero-posture offset (from the avatar description), its
/// animated local state (the PostureData channels) and the global transform that forward kinematics derives from them.
/// Positions are in metres in the Unity world frame. Getters return copies, so changing them does not change the joint;
/// use the skeleton's Set* methods instead.
/// </summary>
/// <remarks>Forward kinematics (docs/wire.md §7.4), with parent p, offset position o, offset rotation R, animated rotation q
/// and animated translation t: <c>globalRot = globalRot_p·R·q</c>,
/// <c>globalPos = globalRot_p·o + (globalRot_p·R)·t + globalPos_p</c>.</remarks>
public sealed class Joint
{
    private readonly List<Joint> _children = [];
    private readonly MVector3 _offsetPosition;
    private readonly MQuaternion _offsetRotation;
    private MQuaternion _localRotation = MQuaternionExtensions.Identity();
    private MVector3 _localTranslation = new(0, 0, 0);
    private MQuaternion _globalRotation = MQuaternionExtensions.Identity();
    private MVector3 _globalPosition = new(0, 0, 0);

    internal Joint(MJoint description, Joint? parent)
    {
        ID = description.ID;
        Type = description.Type;
        Parent = parent;
        _offsetPosition = description.Position.Clone() ?? new MVector3(0, 0, 0);
        _offsetRotation = description.Rotation.Clone() ?? MQuaternionExtensions.Identity();
        Channels = (description.Channels ?? []).ToArray();
        parent?._children.Add(this);
    }

    /// <summary>The joint ID from the avatar description (e.g. "PelvisCenter").</summary>
    public string ID { get; }

    /// <summary>The joint type (e.g. <see cref="MJointType.PelvisCentre"/>).</summary>
    public MJointType Type { get; }

    /// <summary>The parent joint; null for the root.</summary>
    public Joint? Parent { get; }

    /// <summary>The child joints in avatar-description order.</summary>
    public IReadOnlyList<Joint> Children => _children;

    /// <summary>The PostureData channels of this joint, in the order their values appear.</summary>
    public IReadOnlyList<MChannel> Channels { get; }

    /// <summary>Whether <see cref="IntermediateSkeleton.SetChannelData"/> reads values for this joint (see <see cref="IntermediateSkeleton.SetAnimatedJoints"/>).</summary>
    public bool IsAnimated { get; internal set; } = true;

    /// <summary>Offset position from the parent joint, in the parent's global frame (metres).</summary>
    public MVector3 OffsetPosition => _offsetPosition.Clone();

    /// <summary>Fixed rotation of the joint relative to its parent in the zero posture.</summary>
    public MQuaternion OffsetRotation => _offsetRotation.Clone();

    /// <summary>Animated local rotation q (the rotation channels; identity in the zero posture).</summary>
    public MQuaternion LocalRotation => _localRotation.Clone();

    /// <summary>Animated local translation t (the translation channels, metres, in the joint's offset frame; zero in the zero posture).</summary>
    public MVector3 LocalTranslation => _localTranslation.Clone();

    /// <summary>Global rotation in the world frame.</summary>
    public MQuaternion GlobalRotation => _globalRotation.Clone();

    /// <summary>Global position in the world frame (metres).</summary>
    public MVector3 GlobalPosition => _globalPosition.Clone();

    /// <summary>Number of PostureData values this joint carries.</summary>
    public int ChannelCount => Channels.Count;

    internal MQuaternion ParentGlobalRotation => Parent?._globalRotation ?? MQuaternionExtensions.Identity();

    internal MVector3 ParentGlobalPosition => Parent?._globalPosition ?? new MVector3(0, 0, 0);

    internal MQuaternion RawOffsetRotation => _offsetRotation;

    internal MVector3 RawOffsetPosition => _offsetPosition;

    internal MQuaternion RawLocalRotation => _localRotation;

    internal MVector3 RawLocalTranslation => _localTranslation;

    internal MQuaternion RawGlobalRotation => _globalRotation;

    internal MVector3 RawGlobalPosition => _globalPosition;

    internal void SetLocal(MQuaternion? rotation, MVector3? translation)
    {
        if (rotation != null)
        {
            _localRotation = rotation.Clone();
        }

        if (translation != null)
        {
            _localTranslation = translation.Clone();
        }
    }

    internal void ResetLocal()
    {
        _localRotation = MQuaternionExtensions.Identity();
        _localTranslation = new MVector3(0, 0, 0);
    }

    /// <summary>Reads this joint's channels from <paramref name="values"/> at <paramref name="index"/> (and advances it).</summary>
    internal void ReadChannels(IReadOnlyList<double> values, ref int index, bool roundTranslationsToSingle)
    {
        var q = MQuaternionExtensions.Identity();
        var t = new MVector3(0, 0, 0);
        foreach (var channel in Channels)
        {
            var value = values[index++];
            if (roundTranslationsToSingle && channel is MChannel.XOffset or MChannel.YOffset or MChannel.ZOffset)
            {
                value = (float)value;
            }

            switch (channel)
            {
                case MChannel.XOffset: t.X = value; break;
                case MChannel.YOffset: t.Y = value; break;
                case MChannel.ZOffset: t.Z = value; break;
                case MChannel.WRotation: q.W = value; break;
                case MChannel.XRotation: q.X = value; break;
                case MChannel.YRotation: q.Y = value; break;
                case MChannel.ZRotation: q.Z = value; break;
                default: break;
            }
        }

        _localRotation = q;
        _localTranslation = t;
    }

    internal void WriteChannels(List<double> values)
    {
        foreach (var channel in Channels)
        {
            values.Add(channel switch
            {
                MChannel.XOffset => _localTranslation.X,
                MChannel.YOffset => _localTranslation.Y,
                MChannel.ZOffset => _localTranslation.Z,
                MChannel.WRotation => _localRotation.W,
                MChannel.XRotation => _localRotation.X,
                MChannel.YRotation => _localRotation.Y,
                MChannel.ZRotation => _localRotation.Z,
                _ => 0.0,
            });
        }
    }

    /// <summary>Recomputes the global transform of this joint and its whole subtree from the local state.</summary>
    internal void UpdateGlobal()
    {
        var parentRotation = ParentGlobalRotation;
        var frame = parentRotation.Multiply(_offsetRotation);
        _globalRotation = frame.Multiply(_localRotation);
        _globalPosition = parentRotation.Multiply(_offsetPosition).Add(frame.Multiply(_localTranslation)).Add(ParentGlobalPosition);
        foreach (var child in _children)
        {
            child.UpdateGlobal();
        }
    }
}
