using System.Collections.Concurrent;
using MMIServices.InverseKinematics.Solving;
using MMIStandard;

namespace MMIServices.InverseKinematics.Service;

/// <summary>
/// The IK's per-avatar state, keyed by avatar ID: the solver built from the avatar's description and the option
/// defaults its Setup gave. MOSIM's MMUs each open their own connection and several never call Setup, so this state
/// must outlive one connection and one service instance: every <see cref="InverseKinematicsService"/> made without an
/// explicit registry shares <see cref="Shared"/>. Thread-safe; Setup replaces an avatar's entry atomically, so a call
/// in flight finishes with the entry it started with.
/// </summary>
public sealed class IKAvatarRegistry
{
    private readonly ConcurrentDictionary<string, Entry> _avatars = new(StringComparer.Ordinal);

    /// <summary>The process-wide registry the service uses by default.</summary>
    public static IKAvatarRegistry Shared { get; } = new();

    /// <summary>Number of avatars set up.</summary>
    public int Count => _avatars.Count;

    /// <summary>Sets up (or replaces) an avatar from its description.</summary>
    /// <param name="description">The avatar description.</param>
    /// <param name="options">Defaults for this avatar's solves; null = <see cref="IKOptions.Default"/>.</param>
    /// <exception cref="IKException">The description is null or malformed.</exception>
    public void Setup(MAvatarDescription description, IKOptions? options = null)
    {
        var solver = new IKSolver(description);
        _avatars[solver.AvatarId] = new Entry(solver, options ?? IKOptions.Default);
    }

    /// <summary>The solver and option defaults for an avatar; for one never set up, MOSIM's default skeleton
    /// (<see cref="IKSolver.MosimDefault"/>) with the default options.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <returns>The entry.</returns>
    public (IKSolver Solver, IKOptions Options) Resolve(string avatarId)
    {
        if (avatarId != null && _avatars.TryGetValue(avatarId, out var entry))
        {
            return (entry.Solver, entry.Options);
        }

        return (IKSolver.MosimDefault, IKOptions.Default);
    }

    /// <summary>Whether an avatar was set up.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <returns>True after <see cref="Setup"/> for that ID and before <see cref="Forget"/> or <see cref="Clear"/>.</returns>
    public bool IsSetUp(string avatarId) => avatarId != null && _avatars.ContainsKey(avatarId);

    /// <summary>Forgets one avatar; later calls for it use MOSIM's default skeleton again.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <returns>Whether the avatar was set up.</returns>
    public bool Forget(string avatarId) => avatarId != null && _avatars.TryRemove(avatarId, out _);

    /// <summary>Forgets every avatar.</summary>
    public void Clear() => _avatars.Clear();

    private sealed record Entry(IKSolver Solver, IKOptions Options);
}
