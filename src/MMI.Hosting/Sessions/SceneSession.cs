using System.Collections.Concurrent;
using System.Diagnostics;
using MMICSharp.Common;
using MMIHosting.Instances;

namespace MMIHosting.Sessions;

/// <summary>
/// One scene of a co-simulation: the host's copy of the scene, shared by every avatar of the scene and changed only by
/// <see cref="TryWrite"/> (PushScene), and the avatars with their MMU instances. MMUs read it through
/// <see cref="Access"/>, which hands out copies.
/// </summary>
public sealed class SceneSession
{
    private readonly ReaderWriterLockSlim _sceneLock = new(LockRecursionPolicy.SupportsRecursion);
    private long _lastAccess = Stopwatch.GetTimestamp();

    /// <summary>Creates an empty scene.</summary>
    /// <param name="sceneId">The scene part of the session ids (<c>"&lt;scene&gt;:&lt;avatar&gt;"</c>).</param>
    public SceneSession(string sceneId)
    {
        SceneId = sceneId;
        Access = new SceneCopyAccess(this);
    }

    /// <summary>The scene part of the session ids.</summary>
    public string SceneId { get; }

    /// <summary>The scene copy; read it with <see cref="Read"/> and change it with <see cref="TryWrite"/>.</summary>
    internal MMIScene Scene { get; } = new();

    /// <summary>The view MMUs get as <c>SceneAccess</c>: every object it returns is a copy.</summary>
    public SceneCopyAccess Access { get; }

    internal ConcurrentDictionary<string, AvatarSession> Avatars { get; } = new(StringComparer.Ordinal);

    /// <summary>When the scene was created.</summary>
    public DateTime CreatedUtc { get; } = DateTime.UtcNow;

    /// <summary>Time since the last call for this scene.</summary>
    public TimeSpan IdleTime => Stopwatch.GetElapsedTime(Interlocked.Read(ref _lastAccess));

    /// <summary>Marks the scene as used now (for the idle timeout).</summary>
    public void Touch() => Interlocked.Exchange(ref _lastAccess, Stopwatch.GetTimestamp());

    /// <summary>Enters the read lock: an MMU call holds it, so a PushScene never changes the scene during the call.</summary>
    internal void EnterRead() => _sceneLock.EnterReadLock();

    /// <summary>Leaves the read lock.</summary>
    internal void ExitRead() => _sceneLock.ExitReadLock();

    /// <summary>
    /// Changes the scene while no MMU of the scene runs; false if that did not happen within <paramref name="timeout"/>
    /// or before <paramref name="cancellation"/>.
    /// </summary>
    /// <param name="timeout">How long to wait for running MMU calls to leave the scene.</param>
    /// <param name="change">The change, applied under the write lock.</param>
    /// <param name="cancellation">Stops waiting (the caller hung up or the host stops).</param>
    /// <returns>Whether the change was applied.</returns>
    public bool TryWrite(TimeSpan timeout, Action<MMIScene> change, CancellationToken cancellation = default)
    {
        ArgumentNullException.ThrowIfNull(change);
        // The lock cannot take a token, so the wait is sliced to notice cancellation.
        var watch = Stopwatch.StartNew();
        var slice = TimeSpan.FromMilliseconds(50);
        while (true)
        {
            cancellation.ThrowIfCancellationRequested();
            var remaining = timeout == Timeout.InfiniteTimeSpan ? slice : timeout - watch.Elapsed;
            if (remaining <= TimeSpan.Zero)
            {
                return false;
            }

            if (_sceneLock.TryEnterWriteLock(remaining < slice ? remaining : slice))
            {
                break;
            }
        }

        try
        {
            change(Scene);
            return true;
        }
        finally
        {
            _sceneLock.ExitWriteLock();
        }
    }

    /// <summary>Reads the scene while no PushScene runs.</summary>
    /// <typeparam name="T">What is read.</typeparam>
    /// <param name="read">The read, under the read lock.</param>
    /// <returns>What <paramref name="read"/> returned.</returns>
    public T Read<T>(Func<MMIScene, T> read)
    {
        ArgumentNullException.ThrowIfNull(read);
        _sceneLock.EnterReadLock();
        try
        {
            return read(Scene);
        }
        finally
        {
            _sceneLock.ExitReadLock();
        }
    }
}

/// <summary>
/// One avatar of a scene: the MMU instances loaded for it, by MMU ID. Once closed it takes no new instance, so an
/// instance whose creation finishes after its session was closed is disposed instead of being kept by nobody.
/// </summary>
internal sealed class AvatarSession
{
    private readonly Lock _sync = new();
    private readonly Dictionary<string, MmuInstance> _instances = new(StringComparer.Ordinal);
    private bool _closed;

    public AvatarSession(SessionId id, SceneSession scene)
    {
        Id = id;
        Scene = scene;
    }

    public SessionId Id { get; }

    /// <summary>The scene the avatar is part of (still valid after the session was closed, for disposing its MMUs).</summary>
    public SceneSession Scene { get; }

    /// <summary>Serialises LoadMMUs for this avatar (without blocking a thread), so one MMU is never instantiated twice.</summary>
    public SemaphoreSlim LoadGate { get; } = new(1, 1);

    public bool IsClosed
    {
        get
        {
            lock (_sync)
            {
                return _closed;
            }
        }
    }

    public IReadOnlyList<MmuInstance> Instances
    {
        get
        {
            lock (_sync)
            {
                return [.. _instances.Values];
            }
        }
    }

    public IReadOnlyList<string> MmuIds
    {
        get
        {
            lock (_sync)
            {
                return [.. _instances.Keys];
            }
        }
    }

    public bool TryGet(string mmuId, [System.Diagnostics.CodeAnalysis.NotNullWhen(true)] out MmuInstance? instance)
    {
        lock (_sync)
        {
            return _instances.TryGetValue(mmuId, out instance);
        }
    }

    /// <summary>Adds a new instance; false when the session was closed meanwhile (the caller then disposes it).</summary>
    public bool TryAdd(string mmuId, MmuInstance instance)
    {
        lock (_sync)
        {
            if (_closed)
            {
                return false;
            }

            _instances[mmuId] = instance;
            return true;
        }
    }

    /// <summary>Closes the avatar: no instance can be added any more; returns the instances to dispose.</summary>
    public IReadOnlyList<MmuInstance> Close()
    {
        lock (_sync)
        {
            _closed = true;
            var all = _instances.Values.ToArray();
            _instances.Clear();
            return all;
        }
    }
}
