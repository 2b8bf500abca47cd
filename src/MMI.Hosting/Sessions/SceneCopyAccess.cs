using MMICSharp.Common;
using MMICSharp.Common.Communication;
using MMIStandard;
using Thrift.Protocol;

namespace MMIHosting.Sessions;

/// <summary>
/// What an MMU sees as its <c>SceneAccess</c>: the session's scene, read under the scene's lock, with every object
/// handed out as a copy. The generated types are mutable, and MMUs of one scene run in parallel; an MMU that changes
/// what it read (MOSIM's MMUs do, e.g. to move a target) therefore changes only its own copy, never the adapter's scene
/// or what another MMU reads. Scene changes go through the co-simulator (scene manipulations, PushScene).
/// </summary>
public sealed class SceneCopyAccess : MSceneAccess.Iface
{
    private readonly SceneSession _session;

    /// <summary>Creates the view of <paramref name="session"/>'s scene.</summary>
    /// <param name="session">The scene the view reads.</param>
    public SceneCopyAccess(SceneSession session)
    {
        _session = session ?? throw new ArgumentNullException(nameof(session));
    }

    private static T? Copy<T>(T? value)
        where T : class, TBase, new() => value is null ? null : ThriftSerialization.DeepCopy(value);

    private static List<T> CopyAll<T>(List<T>? values)
        where T : class, TBase, new() => values is null ? [] : values.ConvertAll(v => Copy(v)!);

    private TResult Read<TResult>(Func<MMIScene, TResult> read) => _session.Read(read);

    /// <inheritdoc/>
    public List<MSceneObject> GetSceneObjects() => CopyAll(Read(s => s.GetSceneObjects()));

    /// <inheritdoc/>
    public MSceneObject GetSceneObjectByID(string id) => Copy(Read(s => s.GetSceneObjectByID(id)))!;

    /// <inheritdoc/>
    public MSceneObject GetSceneObjectByName(string name) => Copy(Read(s => s.GetSceneObjectByName(name)))!;

    /// <inheritdoc/>
    public List<MSceneObject> GetSceneObjectsInRange(MVector3 position, double range) => CopyAll(Read(s => s.GetSceneObjectsInRange(position, range)));

    /// <inheritdoc/>
    public List<MCollider> GetColliders() => CopyAll(Read(s => s.GetColliders()));

    /// <inheritdoc/>
    public MCollider GetColliderById(string id) => Copy(Read(s => s.GetColliderById(id)))!;

    /// <inheritdoc/>
    public List<MCollider> GetCollidersInRange(MVector3 position, double range) => CopyAll(Read(s => s.GetCollidersInRange(position, range)));

    /// <inheritdoc/>
    public List<MMesh> GetMeshes() => CopyAll(Read(s => s.GetMeshes()));

    /// <inheritdoc/>
    public MMesh GetMeshByID(string id) => Copy(Read(s => s.GetMeshByID(id)))!;

    /// <inheritdoc/>
    public List<MTransform> GetTransforms() => CopyAll(Read(s => s.GetTransforms()));

    /// <inheritdoc/>
    public MTransform GetTransformByID(string id) => Copy(Read(s => s.GetTransformByID(id)))!;

    /// <inheritdoc/>
    public List<MAvatar> GetAvatars() => CopyAll(Read(s => s.GetAvatars()));

    /// <inheritdoc/>
    public MAvatar GetAvatarByID(string id) => Copy(Read(s => s.GetAvatarByID(id)))!;

    /// <inheritdoc/>
    public MAvatar GetAvatarByName(string name) => Copy(Read(s => s.GetAvatarByName(name)))!;

    /// <inheritdoc/>
    public List<MAvatar> GetAvatarsInRange(MVector3 position, double distance) => CopyAll(Read(s => s.GetAvatarsInRange(position, distance)));

    /// <inheritdoc/>
    public double GetSimulationTime() => Read(s => s.GetSimulationTime());

    /// <inheritdoc/>
    public MSceneUpdate GetSceneChanges() => Copy(Read(s => s.GetSceneChanges()))!;

    /// <inheritdoc/>
    public MSceneUpdate GetFullScene() => Copy(Read(s => s.GetFullScene()))!;

    /// <inheritdoc/>
    public MNavigationMesh GetNavigationMesh() => Copy(Read(s => s.GetNavigationMesh()))!;

    /// <inheritdoc/>
    public byte[] GetData(string fileFormat, string selection) => Read(s => s.GetData(fileFormat, selection)) is { } data ? [.. data] : [];

    /// <inheritdoc/>
    public List<MAttachment> GetAttachments() => CopyAll(Read(s => s.GetAttachments()));

    /// <inheritdoc/>
    public List<MAttachment> GetAttachmentsByID(string id) => CopyAll(Read(s => s.GetAttachmentsByID(id)));

    /// <inheritdoc/>
    public List<MAttachment> GetAttachmentsByName(string name) => CopyAll(Read(s => s.GetAttachmentsByName(name)));

    /// <inheritdoc/>
    public List<MAttachment> GetAttachmentsChildrenRecursive(string id) => CopyAll(Read(s => s.GetAttachmentsChildrenRecursive(id)));

    /// <inheritdoc/>
    public List<MAttachment> GetAttachmentsParentsRecursive(string id) => CopyAll(Read(s => s.GetAttachmentsParentsRecursive(id)));

    /// <inheritdoc/>
    public Dictionary<string, string> GetStatus() => Read(s => s.GetStatus());

    /// <inheritdoc/>
    public MServiceDescription GetDescription() => Copy(Read(s => s.GetDescription()))!;

    /// <summary>Accepted and ignored: the scene belongs to the session, not to one MMU.</summary>
    /// <returns>Success.</returns>
    public MBoolResponse Setup(MAvatarDescription avatar, Dictionary<string, string> properties) => new(true);

    /// <summary>Answers an empty map: the scene copy offers no functions.</summary>
    /// <returns>An empty map.</returns>
    public Dictionary<string, string> Consume(Dictionary<string, string> properties) => [];

    /// <summary>Refused: an MMU cannot dispose the scene it shares with the session's other MMUs.</summary>
    /// <returns>A failed response saying so.</returns>
    public MBoolResponse Dispose(Dictionary<string, string> properties) => new(false, "The scene belongs to the session; an MMU cannot dispose it.");

    /// <summary>Refused: an MMU cannot restart the scene it shares with the session's other MMUs.</summary>
    /// <returns>A failed response saying so.</returns>
    public MBoolResponse Restart(Dictionary<string, string> properties) => new(false, "The scene belongs to the session; an MMU cannot restart it.");
}
