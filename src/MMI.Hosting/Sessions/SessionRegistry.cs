using System.Collections.Concurrent;

namespace MMIHosting.Sessions;

/// <summary>What <see cref="SessionRegistry.Create"/> did.</summary>
internal enum SessionCreation
{
    /// <summary>A new scene with this avatar.</summary>
    NewScene,

    /// <summary>A new avatar in a scene that existed.</summary>
    NewAvatar,

    /// <summary>The scene already had this avatar; nothing changed.</summary>
    AlreadyExists,
}

/// <summary>
/// The open sessions: scenes by scene id, each with its avatars. Every change of the structure (a scene or avatar added
/// or removed, an avatar closed) happens under one lock, so a close can never miss an avatar that is being added.
/// </summary>
internal sealed class SessionRegistry
{
    private readonly ConcurrentDictionary<string, SceneSession> _scenes = new(StringComparer.Ordinal);
    private readonly Lock _structureLock = new();

    public int SceneCount => _scenes.Count;

    public int AvatarCount => _scenes.Values.Sum(s => s.Avatars.Count);

    public IReadOnlyCollection<SceneSession> Scenes => _scenes.Values.ToArray();

    public SessionCreation Create(SessionId id)
    {
        lock (_structureLock)
        {
            var created = false;
            var scene = _scenes.GetOrAdd(id.Scene, sceneId =>
            {
                created = true;
                return new SceneSession(sceneId);
            });
            scene.Touch();
            if (!scene.Avatars.TryAdd(id.Avatar, new AvatarSession(id, scene)))
            {
                return SessionCreation.AlreadyExists;
            }

            return created ? SessionCreation.NewScene : SessionCreation.NewAvatar;
        }
    }

    public SceneSession? FindScene(SessionId id)
    {
        if (_scenes.TryGetValue(id.Scene, out var scene))
        {
            scene.Touch();
            return scene;
        }

        return null;
    }

    public (SceneSession Scene, AvatarSession Avatar)? Find(SessionId id)
    {
        if (FindScene(id) is { } scene && scene.Avatars.TryGetValue(id.Avatar, out var avatar))
        {
            return (scene, avatar);
        }

        return null;
    }

    /// <summary>Adds the avatar to an existing scene if it is missing (MOSIM clients load MMUs for avatars whose CreateSession they ignored).</summary>
    public (SceneSession Scene, AvatarSession Avatar)? FindOrAddAvatar(SessionId id)
    {
        lock (_structureLock)
        {
            if (!_scenes.TryGetValue(id.Scene, out var scene))
            {
                return null;
            }

            scene.Touch();
            return (scene, scene.Avatars.GetOrAdd(id.Avatar, _ => new AvatarSession(id, scene)));
        }
    }

    /// <summary>Removes and closes an avatar, and its scene when it was the last one; returns the instances to dispose, or null for an unknown session.</summary>
    public IReadOnlyList<Instances.MmuInstance>? Close(SessionId id)
    {
        lock (_structureLock)
        {
            if (!_scenes.TryGetValue(id.Scene, out var scene) || !scene.Avatars.TryRemove(id.Avatar, out var avatar))
            {
                return null;
            }

            if (scene.Avatars.IsEmpty)
            {
                _scenes.TryRemove(id.Scene, out _);
            }

            return avatar.Close();
        }
    }

    /// <summary>Removes and closes every scene idle for longer than <paramref name="timeout"/>; returns them with the instances to dispose.</summary>
    public IReadOnlyList<(SceneSession Scene, IReadOnlyList<Instances.MmuInstance> Instances)> RemoveIdle(TimeSpan timeout)
    {
        lock (_structureLock)
        {
            var idle = _scenes.Values.Where(s => s.IdleTime > timeout).ToArray();
            return idle.Select(scene => (scene, RemoveLocked(scene))).ToArray();
        }
    }

    /// <summary>Removes and closes everything (host shutdown); returns the instances to dispose.</summary>
    public IReadOnlyList<Instances.MmuInstance> RemoveAll()
    {
        lock (_structureLock)
        {
            return _scenes.Values.ToArray().SelectMany(RemoveLocked).ToArray();
        }
    }

    private IReadOnlyList<Instances.MmuInstance> RemoveLocked(SceneSession scene)
    {
        _scenes.TryRemove(scene.SceneId, out _);
        var instances = new List<Instances.MmuInstance>();
        foreach (var avatar in scene.Avatars.Values)
        {
            instances.AddRange(avatar.Close());
        }

        scene.Avatars.Clear();
        return instances;
    }
}
