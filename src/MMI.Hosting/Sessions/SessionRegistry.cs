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

/// <summary>The open sessions: scenes by scene id, each with its avatars.</summary>
internal sealed class SessionRegistry
{
    private readonly ConcurrentDictionary<string, SceneSession> _scenes = new(StringComparer.Ordinal);
    private readonly object _structureLock = new();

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
    public AvatarSession? FindOrAddAvatar(SessionId id)
    {
        lock (_structureLock)
        {
            var scene = FindScene(id);
            return scene?.Avatars.GetOrAdd(id.Avatar, _ => new AvatarSession(id, scene));
        }
    }

    /// <summary>Removes an avatar, and its scene when it was the last one; returns the removed avatars.</summary>
    public IReadOnlyList<AvatarSession> Close(SessionId id)
    {
        lock (_structureLock)
        {
            if (!_scenes.TryGetValue(id.Scene, out var scene) || !scene.Avatars.TryRemove(id.Avatar, out var avatar))
            {
                return [];
            }

            if (scene.Avatars.IsEmpty)
            {
                _scenes.TryRemove(id.Scene, out _);
            }

            return [avatar];
        }
    }

    /// <summary>Removes every scene idle for longer than <paramref name="timeout"/>; returns the removed scenes.</summary>
    public IReadOnlyList<SceneSession> RemoveIdle(TimeSpan timeout)
    {
        lock (_structureLock)
        {
            var idle = _scenes.Values.Where(s => s.IdleTime > timeout).ToArray();
            foreach (var scene in idle)
            {
                _scenes.TryRemove(scene.SceneId, out _);
            }

            return idle;
        }
    }

    /// <summary>Removes everything (adapter shutdown).</summary>
    public IReadOnlyList<SceneSession> RemoveAll()
    {
        lock (_structureLock)
        {
            var all = _scenes.Values.ToArray();
            _scenes.Clear();
            return all;
        }
    }
}
