using System.Collections.Concurrent;
using System.Diagnostics;
using MMICSharp.Common;

namespace MMIHosting.Sessions;

/// <summary>
/// One scene of a co-simulation: the adapter's copy of the scene, shared by every avatar of the scene and updated by
/// PushScene, and the avatars with their MMU instances.
/// </summary>
internal sealed class SceneSession
{
    private readonly ReaderWriterLockSlim _sceneLock = new(LockRecursionPolicy.SupportsRecursion);
    private long _lastAccess = Stopwatch.GetTimestamp();

    public SceneSession(string sceneId)
    {
        SceneId = sceneId;
    }

    public string SceneId { get; }

    public MMIScene Scene { get; } = new();

    public ConcurrentDictionary<string, AvatarSession> Avatars { get; } = new(StringComparer.Ordinal);

    public DateTime CreatedUtc { get; } = DateTime.UtcNow;

    /// <summary>Time since the last call for this scene.</summary>
    public TimeSpan IdleTime => Stopwatch.GetElapsedTime(Interlocked.Read(ref _lastAccess));

    public void Touch() => Interlocked.Exchange(ref _lastAccess, Stopwatch.GetTimestamp());

    public void EnterRead() => _sceneLock.EnterReadLock();

    public void ExitRead() => _sceneLock.ExitReadLock();

    /// <summary>Changes the scene while no MMU of the scene runs; false if that did not happen within <paramref name="timeout"/>.</summary>
    public bool TryWrite(TimeSpan timeout, Action<MMIScene> change)
    {
        if (!_sceneLock.TryEnterWriteLock(timeout))
        {
            return false;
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
    public T Read<T>(Func<MMIScene, T> read)
    {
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

/// <summary>One avatar of a scene: the MMU instances loaded for it, by MMU ID.</summary>
internal sealed class AvatarSession
{
    public AvatarSession(SessionId id, SceneSession scene)
    {
        Id = id;
        Scene = scene;
    }

    public SessionId Id { get; }

    /// <summary>The scene the avatar is part of (still valid after the session was closed, for disposing its MMUs).</summary>
    public SceneSession Scene { get; }

    public ConcurrentDictionary<string, MmuInstance> Instances { get; } = new(StringComparer.Ordinal);

    /// <summary>Serialises LoadMMUs for this avatar, so one MMU is never instantiated twice.</summary>
    public object LoadLock { get; } = new();
}
