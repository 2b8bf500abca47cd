using System.Collections.Concurrent;
using MMICSharp.Common;
using MMIStandard;

namespace MMIServices.PostureBlending;

/// <summary>
/// The PostureData layout of one kind of avatar and a pool of skeletons initialised with it. Blending works on the
/// channel values only, so the segment lengths of the description do not change the result; what matters is which
/// joints carry which channels, in which order.
/// </summary>
internal sealed class SkeletonLayout
{
    /// <summary>The avatar ID the pooled skeletons know; postures are relabelled to it for the blend.</summary>
    public const string PooledAvatarId = "posture-blending";

    private readonly MAvatarDescription _description;
    private readonly ConcurrentBag<IntermediateSkeleton> _pool = [];

    private SkeletonLayout(MAvatarDescription description, int channelCount, string source)
    {
        _description = description;
        ChannelCount = channelCount;
        Source = source;
    }

    /// <summary>Number of PostureData values of a full posture.</summary>
    public int ChannelCount { get; }

    /// <summary>Where the layout comes from, for messages (e.g. "the default intermediate skeleton").</summary>
    public string Source { get; }

    /// <summary>The layout of MOSIM's 64-joint intermediate skeleton (258 values).</summary>
    public static SkeletonLayout Default() =>
        Create(ISDescription.CreateDefaultDescription(PooledAvatarId), "the default intermediate skeleton");

    /// <summary>The layout of an avatar description given to Setup.</summary>
    /// <exception cref="ArgumentException">The description cannot initialise a skeleton.</exception>
    public static SkeletonLayout FromDescription(MAvatarDescription description)
    {
        var zero = description.ZeroPosture ?? throw new ArgumentException($"The description of avatar '{description.AvatarID}' has no zero posture.", nameof(description));
        // Copied, so a caller changing its description later does not change the skeletons created from it.
        var joints = zero.Joints?.Select(j => j?.Clone()!).ToList() ?? [];
        var relabelled = new MAvatarDescription(PooledAvatarId, new MAvatarPosture(PooledAvatarId, joints));
        return Create(relabelled, $"the description given to Setup for avatar '{description.AvatarID}'");
    }

    /// <summary>A skeleton of this layout for one blend; give it back with <see cref="Return"/>.</summary>
    public IntermediateSkeleton Rent()
    {
        if (_pool.TryTake(out var skeleton))
        {
            return skeleton;
        }

        skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(_description);
        return skeleton;
    }

    /// <summary>Puts a skeleton back; the next blend overwrites its whole state with SetChannelData.</summary>
    public void Return(IntermediateSkeleton skeleton) => _pool.Add(skeleton);

    private static SkeletonLayout Create(MAvatarDescription description, string source)
    {
        var probe = new IntermediateSkeleton();
        probe.InitializeAnthropometry(description);
        var layout = new SkeletonLayout(description, probe.GetCurrentPostureValues(PooledAvatarId).PostureData!.Count, source);
        layout.Return(probe);
        return layout;
    }
}
