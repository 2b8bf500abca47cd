using System.Globalization;
using System.Text;
using MMICSharp.Common;
using MMIStandard;

namespace MMUs.BlendReach;

/// <summary>The reach models (clips on the avatar and lookup tables) of the avatar shapes seen so far, shared by every
/// BlendReach instance in the process: the adapter loads one copy of the MMU's assembly per package version, so all
/// sessions' instances meet here, and a second avatar of the same proportions costs a lookup instead of loading the
/// clips and sampling a table again.</summary>
/// <remarks>
/// The key is what the model depends on: the clip folder (its path and the size and time stamp of each file in it,
/// so edited clips are loaded again) and the avatar's proportions that matter to a reach: the joint layout (IDs,
/// types, parents, channels, which decide the posture layout) and the offsets and offset rotations of the joints from
/// the root to both wrists. Legs, head and fingers do not take part, so avatars that differ only there share a model;
/// the avatar ID does not either. Thread-safe: concurrent requests for a new key build the model once, the others
/// wait for it. Bounded: the least recently used model is dropped beyond <see cref="Capacity"/> (each takes about
/// 3 MB). A model that fails to build is not kept, so the next request tries again.
/// </remarks>
internal sealed class ReachModelCache
{
    /// <summary>Default number of avatar shapes kept.</summary>
    public const int DefaultCapacity = 8;

    private static readonly Lazy<string> DefaultAvatarKey = new(() => ProportionsKey(DefaultAvatar.Create()));

    private readonly Lock _gate = new();
    private readonly LinkedList<(string Key, Lazy<ReachModel> Model)> _entries = new();
    private int _hits;
    private int _misses;

    public ReachModelCache(int capacity = DefaultCapacity)
    {
        ArgumentOutOfRangeException.ThrowIfLessThan(capacity, 1);
        Capacity = capacity;
    }

    /// <summary>The cache of the process.</summary>
    public static ReachModelCache Shared { get; } = new();

    public int Capacity { get; }

    public int Count
    {
        get
        {
            lock (_gate)
            {
                return _entries.Count;
            }
        }
    }

    public (int Hits, int Misses) Statistics
    {
        get
        {
            lock (_gate)
            {
                return (_hits, _misses);
            }
        }
    }

    /// <summary>The model for <paramref name="avatar"/> with the clips of <paramref name="clipsFolder"/>, built on the
    /// first request for its key.</summary>
    /// <param name="clipsFolder">Folder with blend-space.json and the BVH clips.</param>
    /// <param name="shippedTable">The packaged table of the default avatar, or null (own clips).</param>
    /// <param name="avatar">The avatar description.</param>
    /// <returns>The model, and whether it came from the cache.</returns>
    public (ReachModel Model, bool Cached) Get(string clipsFolder, string? shippedTable, MAvatarDescription avatar)
    {
        var proportions = ProportionsKey(avatar);
        var key = ClipsKey(clipsFolder) + "\n" + (shippedTable is null ? "own clips" : "package") + "\n" + proportions;
        Lazy<ReachModel> entry;
        bool cached;
        lock (_gate)
        {
            var node = _entries.First;
            while (node != null && !string.Equals(node.Value.Key, key, StringComparison.Ordinal))
            {
                node = node.Next;
            }

            cached = node != null;
            if (node != null)
            {
                _hits++;
                _entries.Remove(node);
                _entries.AddFirst(node);
                entry = node.Value.Model;
            }
            else
            {
                _misses++;
                var fits = shippedTable != null && string.Equals(proportions, DefaultAvatarKey.Value, StringComparison.Ordinal);
                entry = new Lazy<ReachModel>(() => ReachModel.Create(clipsFolder, shippedTable, avatar, fits), LazyThreadSafetyMode.ExecutionAndPublication);
                _entries.AddFirst((key, entry));
                while (_entries.Count > Capacity)
                {
                    _entries.RemoveLast();
                }
            }
        }

        try
        {
            return (entry.Value, cached);
        }
        catch
        {
            lock (_gate)
            {
                var node = _entries.First;
                while (node != null && !ReferenceEquals(node.Value.Model, entry))
                {
                    node = node.Next;
                }

                if (node != null)
                {
                    _entries.Remove(node);
                }
            }

            throw;
        }
    }

    /// <summary>The part of an avatar description a reach model depends on, as text.</summary>
    public static string ProportionsKey(MAvatarDescription avatar)
    {
        ArgumentNullException.ThrowIfNull(avatar);
        var joints = avatar.ZeroPosture?.Joints ?? throw new ArgumentException("The avatar description has no zero posture.", nameof(avatar));
        var byId = new Dictionary<string, MJoint>(StringComparer.Ordinal);
        foreach (var joint in joints)
        {
            byId.TryAdd(joint.ID ?? string.Empty, joint);
        }

        // The joints from the root to both wrists decide where a wrist goes and how the clips map onto the avatar.
        var chain = new HashSet<string>(StringComparer.Ordinal);
        foreach (var wrist in joints.Where(j => j.Type is MJointType.LeftWrist or MJointType.RightWrist))
        {
            for (var j = wrist; j != null && chain.Add(j.ID ?? string.Empty); j = j.Parent != null && byId.TryGetValue(j.Parent, out var p) ? p : null)
            {
            }
        }

        var text = new StringBuilder();
        foreach (var joint in joints)
        {
            text.Append(joint.ID).Append('|').Append((int)joint.Type).Append('|').Append(joint.Parent).Append('|')
                .Append(string.Join(',', (joint.Channels ?? []).Select(c => (int)c)));
            if (chain.Contains(joint.ID ?? string.Empty))
            {
                var p = joint.Position ?? new MVector3(0, 0, 0);
                var q = joint.Rotation ?? new MQuaternion(0, 0, 0, 1);
                text.Append('|').Append(string.Join(',', new[] { p.X, p.Y, p.Z, q.X, q.Y, q.Z, q.W }.Select(v => v.ToString("R", CultureInfo.InvariantCulture))));
            }

            text.Append('\n');
        }

        return text.ToString();
    }

    private static string ClipsKey(string folder)
    {
        var full = Path.GetFullPath(folder);
        var text = new StringBuilder(full);
        if (Directory.Exists(full))
        {
            foreach (var file in new DirectoryInfo(full).EnumerateFiles().OrderBy(f => f.Name, StringComparer.Ordinal))
            {
                text.Append('\n').Append(file.Name).Append('|').Append(file.Length.ToString(CultureInfo.InvariantCulture))
                    .Append('|').Append(file.LastWriteTimeUtc.Ticks.ToString(CultureInfo.InvariantCulture));
            }
        }

        return text.ToString();
    }
}
