using MMICSharp.Common.Communication;
using MMIStandard;

namespace MMICSharp.Common;

/// <summary>
/// An in-process copy of a scene, updated with <see cref="MSceneUpdate"/> deltas and read through the
/// <see cref="MSceneAccess.Iface"/> contract. Adapters keep one per scene; MMUs read it through
/// <see cref="MMUBase.SceneAccess"/>.
/// </summary>
/// <remarks>
/// <para>Every part of an update is applied: added, changed and removed scene objects and avatars, transform
/// deltas, colliders, meshes, physics, properties (an unset value removes the key), attachments, constraints and
/// the hand poses of a scene object (which <see cref="MSceneObject"/> cannot hold, so they are kept beside it and
/// read with <see cref="GetHandPoses"/>). MOSIM's scene ignored several of these.</para>
/// <para>Queries return the stored objects, as MOSIM's did: an MMU that changes a returned transform changes the
/// scene copy. All members are thread-safe.</para>
/// </remarks>
public class MMIScene : MSceneAccess.Iface
{
    private readonly Lock _gate = new();
    private readonly Dictionary<string, MSceneObject> _objects = new(StringComparer.Ordinal);
    private readonly List<string> _objectOrder = new();
    private readonly Dictionary<string, MAvatar> _avatars = new(StringComparer.Ordinal);
    private readonly List<string> _avatarOrder = new();
    private readonly Dictionary<string, List<MHandPose>> _handPoses = new(StringComparer.Ordinal);
    private MSceneUpdate _lastUpdate = new();

    /// <summary>The last applied updates with their frame numbers, oldest first, at most <see cref="HistoryBufferSize"/>.</summary>
    public Queue<Tuple<int, MSceneUpdate>> SceneHistory = new();

    /// <summary>Number of the last applied update (0 before the first).</summary>
    public int FrameID;

    /// <summary>How many updates <see cref="SceneHistory"/> keeps. Defaults to 20.</summary>
    public int HistoryBufferSize = 20;

    /// <summary>Simulation time of the scene in seconds, as set by its owner.</summary>
    public double SimulationTime;

    /// <summary>The scene's navigation mesh, if its owner provides one.</summary>
    public MNavigationMesh? NavigationMesh { get; set; }

    /// <summary>Replaces this scene's content with a deep copy of <paramref name="original"/>'s full scene.</summary>
    public virtual void CopyScene(MSceneAccess.Iface original)
    {
        ArgumentNullException.ThrowIfNull(original);
        var full = ThriftSerialization.DeepCopy(original.GetFullScene() ?? new MSceneUpdate());
        lock (_gate)
        {
            ClearLocked();
            ApplyLocked(full);
        }
    }

    /// <summary>Removes every scene object, avatar and hand pose and forgets the history.</summary>
    public virtual void Clear()
    {
        lock (_gate)
        {
            ClearLocked();
            SceneHistory.Clear();
            FrameID = 0;
            _lastUpdate = new MSceneUpdate();
        }
    }

    /// <summary>
    /// Applies a scene delta: removals first, then additions, then changes, so an update may replace an object by
    /// removing and re-adding its ID.
    /// </summary>
    /// <param name="sceneUpdate">The delta.</param>
    /// <param name="deepCopy">Store copies instead of the caller's objects, so later changes by the caller do not leak in.</param>
    /// <returns>Success; or failure with the reasons when parts of the update referred to unknown objects or were malformed (the rest is still applied).</returns>
    public virtual MBoolResponse Apply(MSceneUpdate sceneUpdate, bool deepCopy = false)
    {
        if (sceneUpdate == null)
        {
            return new MBoolResponse(false) { LogData = new List<string> { "No scene update given." } };
        }

        var update = deepCopy ? ThriftSerialization.DeepCopy(sceneUpdate) : sceneUpdate;
        lock (_gate)
        {
            var problems = ApplyLocked(update);
            FrameID++;
            _lastUpdate = update;
            SceneHistory.Enqueue(Tuple.Create(FrameID, update));
            while (SceneHistory.Count > Math.Max(0, HistoryBufferSize))
            {
                SceneHistory.Dequeue();
            }

            var response = new MBoolResponse(problems.Count == 0);
            if (problems.Count > 0)
            {
                response.LogData = problems;
            }

            return response;
        }
    }

    /// <summary>The update applied as frame <paramref name="frameID"/>, if it is still in <see cref="SceneHistory"/>; otherwise null.</summary>
    public virtual MSceneUpdate? GetSceneUpdate(int frameID)
    {
        lock (_gate)
        {
            return SceneHistory.FirstOrDefault(entry => entry.Item1 == frameID)?.Item2;
        }
    }

    /// <summary>The mesh of the scene object named <paramref name="name"/>, or null.</summary>
    public virtual MMesh? GetMesh(string name) => GetSceneObject(name)?.Mesh;

    /// <summary>The scene object named <paramref name="name"/>, or null.</summary>
    public virtual MSceneObject? GetSceneObject(string name) => GetSceneObjectByName(name);

    /// <summary>The transform of the scene object named <paramref name="name"/>, or null.</summary>
    public virtual MTransform? GetTransform(string name) => GetSceneObject(name)?.Transform;

    /// <summary>The hand poses last sent for the scene object <paramref name="id"/> (empty when none).</summary>
    public virtual List<MHandPose> GetHandPoses(string id)
    {
        lock (_gate)
        {
            return _handPoses.TryGetValue(id ?? string.Empty, out var poses) ? new List<MHandPose>(poses) : new List<MHandPose>();
        }
    }

    /// <inheritdoc/>
    public virtual List<MSceneObject> GetSceneObjects()
    {
        lock (_gate)
        {
            return _objectOrder.Select(id => _objects[id]).ToList();
        }
    }

    /// <inheritdoc/>
    /// <remarks>Returns null for an unknown ID.</remarks>
    public virtual MSceneObject GetSceneObjectByID(string id)
    {
        lock (_gate)
        {
            return id != null && _objects.TryGetValue(id, out var sceneObject) ? sceneObject : null!;
        }
    }

    /// <inheritdoc/>
    /// <remarks>Returns the first object with that name in insertion order, or null.</remarks>
    public virtual MSceneObject GetSceneObjectByName(string name)
    {
        lock (_gate)
        {
            return _objectOrder.Select(id => _objects[id]).FirstOrDefault(o => string.Equals(o.Name, name, StringComparison.Ordinal))!;
        }
    }

    /// <inheritdoc/>
    /// <remarks>Objects whose transform position lies within <paramref name="range"/> metres of <paramref name="position"/>.</remarks>
    public virtual List<MSceneObject> GetSceneObjectsInRange(MVector3 position, double range)
    {
        ArgumentNullException.ThrowIfNull(position);
        return GetSceneObjects().Where(o => o.Transform?.Position != null && MVector3Extensions.Distance(o.Transform.Position, position) <= range).ToList();
    }

    /// <inheritdoc/>
    public virtual List<MCollider> GetColliders()
    {
        return GetSceneObjects().Where(o => o.Collider != null).Select(o => o.Collider!).ToList();
    }

    /// <inheritdoc/>
    /// <remarks>The collider whose own ID matches, else the collider of the scene object with that ID, else null.</remarks>
    public virtual MCollider GetColliderById(string id)
    {
        var colliders = GetColliders();
        return colliders.FirstOrDefault(c => string.Equals(c.ID, id, StringComparison.Ordinal)) ?? GetSceneObjectByID(id)?.Collider!;
    }

    /// <inheritdoc/>
    public virtual List<MCollider> GetCollidersInRange(MVector3 position, double range)
    {
        return GetSceneObjectsInRange(position, range).Where(o => o.Collider != null).Select(o => o.Collider!).ToList();
    }

    /// <inheritdoc/>
    public virtual List<MMesh> GetMeshes()
    {
        return GetSceneObjects().Where(o => o.Mesh != null).Select(o => o.Mesh!).ToList();
    }

    /// <inheritdoc/>
    /// <remarks>The mesh whose own ID matches, else the mesh of the scene object with that ID, else null.</remarks>
    public virtual MMesh GetMeshByID(string id)
    {
        return GetMeshes().FirstOrDefault(m => string.Equals(m.ID, id, StringComparison.Ordinal)) ?? GetSceneObjectByID(id)?.Mesh!;
    }

    /// <inheritdoc/>
    public virtual List<MTransform> GetTransforms()
    {
        return GetSceneObjects().Where(o => o.Transform != null).Select(o => o.Transform!).ToList();
    }

    /// <inheritdoc/>
    /// <remarks>The stored transform of the scene object (relative to its <c>Parent</c> if one is set), or null.</remarks>
    public virtual MTransform GetTransformByID(string id)
    {
        return GetSceneObjectByID(id)?.Transform!;
    }

    /// <inheritdoc/>
    public virtual List<MAvatar> GetAvatars()
    {
        lock (_gate)
        {
            return _avatarOrder.Select(id => _avatars[id]).ToList();
        }
    }

    /// <inheritdoc/>
    public virtual MAvatar GetAvatarByID(string id)
    {
        lock (_gate)
        {
            return id != null && _avatars.TryGetValue(id, out var avatar) ? avatar : null!;
        }
    }

    /// <inheritdoc/>
    public virtual MAvatar GetAvatarByName(string name)
    {
        return GetAvatars().FirstOrDefault(a => string.Equals(a.Name, name, StringComparison.Ordinal))!;
    }

    /// <inheritdoc/>
    /// <remarks>Avatars whose root position (PostureData 0..2) lies within <paramref name="distance"/> metres.</remarks>
    public virtual List<MAvatar> GetAvatarsInRange(MVector3 position, double distance)
    {
        ArgumentNullException.ThrowIfNull(position);
        return GetAvatars().Where(a =>
        {
            var data = a.PostureValues?.PostureData;
            return data != null && data.Count >= 3 && MVector3Extensions.Distance(new MVector3(data[0], data[1], data[2]), position) <= distance;
        }).ToList();
    }

    /// <inheritdoc/>
    public virtual double GetSimulationTime() => SimulationTime;

    /// <inheritdoc/>
    /// <remarks>The last applied update (empty before the first).</remarks>
    public virtual MSceneUpdate GetSceneChanges()
    {
        lock (_gate)
        {
            return _lastUpdate;
        }
    }

    /// <inheritdoc/>
    /// <remarks>Every scene object and avatar as an update that adds them, in insertion order.</remarks>
    public virtual MSceneUpdate GetFullScene()
    {
        lock (_gate)
        {
            var full = new MSceneUpdate
            {
                AddedSceneObjects = _objectOrder.Select(id => _objects[id]).ToList(),
                AddedAvatars = _avatarOrder.Select(id => _avatars[id]).ToList(),
            };
            var poses = _handPoses.Where(p => p.Value.Count > 0).ToList();
            if (poses.Count > 0)
            {
                full.ChangedSceneObjects = poses.Select(p => new MSceneObjectUpdate { ID = p.Key, HandPoses = new List<MHandPose>(p.Value) }).ToList();
            }

            return full;
        }
    }

    /// <inheritdoc/>
    /// <remarks>The <see cref="NavigationMesh"/> set by the scene's owner, or an empty mesh.</remarks>
    public virtual MNavigationMesh GetNavigationMesh()
    {
        return NavigationMesh ?? new MNavigationMesh(new List<MVector3>(), new List<int>());
    }

    /// <summary>The file format <see cref="GetData"/> supports: the full scene in the Thrift compact protocol.</summary>
    public const string CompactDataFormat = "thrift-compact";

    /// <inheritdoc/>
    /// <remarks>
    /// Supports <see cref="CompactDataFormat"/>: the <see cref="GetFullScene"/> update as compact-protocol bytes;
    /// <paramref name="selection"/> is ignored. Other formats throw <see cref="NotSupportedException"/>.
    /// </remarks>
    public virtual byte[] GetData(string fileFormat, string selection)
    {
        if (!string.Equals(fileFormat, CompactDataFormat, StringComparison.OrdinalIgnoreCase))
        {
            throw new NotSupportedException($"Scene data format '{fileFormat}' is not supported; use '{CompactDataFormat}'.");
        }

        lock (_gate)
        {
            return ThriftSerialization.ToBytes(GetFullScene());
        }
    }

    /// <inheritdoc/>
    public virtual List<MAttachment> GetAttachments()
    {
        return GetSceneObjects().Where(o => o.Attachments != null).SelectMany(o => o.Attachments!).ToList();
    }

    /// <inheritdoc/>
    /// <remarks>Attachments in which the scene object <paramref name="id"/> is parent or child.</remarks>
    public virtual List<MAttachment> GetAttachmentsByID(string id)
    {
        return GetAttachments().Where(a => string.Equals(a.Parent, id, StringComparison.Ordinal) || string.Equals(a.Child, id, StringComparison.Ordinal)).ToList();
    }

    /// <inheritdoc/>
    public virtual List<MAttachment> GetAttachmentsByName(string name)
    {
        var sceneObject = GetSceneObjectByName(name);
        return sceneObject == null ? new List<MAttachment>() : GetAttachmentsByID(sceneObject.ID);
    }

    /// <inheritdoc/>
    /// <remarks>Every attachment below <paramref name="id"/>: its children, their children, and so on (cycles are followed once).</remarks>
    public virtual List<MAttachment> GetAttachmentsChildrenRecursive(string id)
    {
        return Walk(id, a => a.Parent, a => a.Child);
    }

    /// <inheritdoc/>
    /// <remarks>Every attachment above <paramref name="id"/>: its parents, their parents, and so on (cycles are followed once).</remarks>
    public virtual List<MAttachment> GetAttachmentsParentsRecursive(string id)
    {
        return Walk(id, a => a.Child, a => a.Parent);
    }

    /// <inheritdoc/>
    public virtual Dictionary<string, string> GetStatus() => new(StringComparer.Ordinal) { ["Running"] = "True" };

    /// <inheritdoc/>
    public virtual MServiceDescription GetDescription() =>
        new("MMIScene", "MMIScene", "C#", new List<MIPAddress>());

    /// <inheritdoc/>
    public virtual MBoolResponse Setup(MAvatarDescription avatar, Dictionary<string, string> properties) => new(true);

    /// <inheritdoc/>
    public virtual Dictionary<string, string> Consume(Dictionary<string, string> properties) => new(StringComparer.Ordinal);

    /// <inheritdoc/>
    public virtual MBoolResponse Dispose(Dictionary<string, string> properties)
    {
        Clear();
        return new MBoolResponse(true);
    }

    /// <inheritdoc/>
    public virtual MBoolResponse Restart(Dictionary<string, string> properties)
    {
        Clear();
        return new MBoolResponse(true);
    }

    private List<MAttachment> Walk(string id, Func<MAttachment, string> from, Func<MAttachment, string> to)
    {
        var all = GetAttachments();
        var result = new List<MAttachment>();
        var visited = new HashSet<string>(StringComparer.Ordinal) { id };
        var frontier = new Queue<string>();
        frontier.Enqueue(id);
        while (frontier.Count > 0)
        {
            var current = frontier.Dequeue();
            foreach (var attachment in all.Where(a => string.Equals(from(a), current, StringComparison.Ordinal)))
            {
                result.Add(attachment);
                if (visited.Add(to(attachment)))
                {
                    frontier.Enqueue(to(attachment));
                }
            }
        }

        return result;
    }

    private void ClearLocked()
    {
        _objects.Clear();
        _objectOrder.Clear();
        _avatars.Clear();
        _avatarOrder.Clear();
        _handPoses.Clear();
    }

    private List<string> ApplyLocked(MSceneUpdate update)
    {
        var problems = new List<string>();
        foreach (var id in update.RemovedSceneObjects ?? Enumerable.Empty<string>())
        {
            if (id == null || !_objects.Remove(id))
            {
                problems.Add($"Cannot remove scene object '{id}': it is not in the scene.");
                continue;
            }

            _objectOrder.Remove(id);
            _handPoses.Remove(id);
        }

        foreach (var id in update.RemovedAvatars ?? Enumerable.Empty<string>())
        {
            if (id == null || !_avatars.Remove(id))
            {
                problems.Add($"Cannot remove avatar '{id}': it is not in the scene.");
                continue;
            }

            _avatarOrder.Remove(id);
        }

        foreach (var sceneObject in update.AddedSceneObjects ?? Enumerable.Empty<MSceneObject>())
        {
            if (sceneObject?.ID == null)
            {
                problems.Add("Cannot add a scene object without an ID.");
                continue;
            }

            if (!_objects.ContainsKey(sceneObject.ID))
            {
                _objectOrder.Add(sceneObject.ID);
            }

            _objects[sceneObject.ID] = sceneObject;
        }

        foreach (var avatar in update.AddedAvatars ?? Enumerable.Empty<MAvatar>())
        {
            if (avatar?.ID == null)
            {
                problems.Add("Cannot add an avatar without an ID.");
                continue;
            }

            if (!_avatars.ContainsKey(avatar.ID))
            {
                _avatarOrder.Add(avatar.ID);
            }

            _avatars[avatar.ID] = avatar;
        }

        foreach (var change in update.ChangedSceneObjects ?? Enumerable.Empty<MSceneObjectUpdate>())
        {
            if (change?.ID == null || !_objects.TryGetValue(change.ID, out var target))
            {
                problems.Add($"Cannot change scene object '{change?.ID}': it is not in the scene.");
                continue;
            }

            ApplyChange(target, change, problems);
        }

        foreach (var change in update.ChangedAvatars ?? Enumerable.Empty<MAvatarUpdate>())
        {
            if (change?.ID == null || !_avatars.TryGetValue(change.ID, out var avatar))
            {
                problems.Add($"Cannot change avatar '{change?.ID}': it is not in the scene.");
                continue;
            }

            if (change.__isset.PostureValues && change.PostureValues != null)
            {
                avatar.PostureValues = change.PostureValues;
            }

            if (change.__isset.SceneObjects && change.SceneObjects != null)
            {
                avatar.SceneObjects = change.SceneObjects;
            }

            if (change.__isset.Description && change.Description != null)
            {
                avatar.Description = change.Description;
            }

            if (change.__isset.Properties && change.Properties != null)
            {
                avatar.Properties = ApplyProperties(avatar.__isset.Properties ? avatar.Properties : null, change.Properties);
            }
        }

        return problems;
    }

    private void ApplyChange(MSceneObject target, MSceneObjectUpdate change, List<string> problems)
    {
        if (change.__isset.Name && change.Name != null)
        {
            target.Name = change.Name;
        }

        if (change.__isset.Transform && change.Transform != null)
        {
            ApplyTransform(target, change.Transform, problems);
        }

        if (change.__isset.Collider)
        {
            target.Collider = change.Collider;
        }

        if (change.__isset.Mesh)
        {
            target.Mesh = change.Mesh;
        }

        if (change.__isset.PhysicsProperties)
        {
            target.PhysicsProperties = change.PhysicsProperties;
        }

        if (change.__isset.HandPoses && change.HandPoses != null)
        {
            _handPoses[target.ID] = new List<MHandPose>(change.HandPoses);
        }

        if (change.__isset.Properties && change.Properties != null)
        {
            target.Properties = ApplyProperties(target.__isset.Properties ? target.Properties : null, change.Properties);
        }

        if (change.__isset.Attachments && change.Attachments != null)
        {
            target.Attachments = change.Attachments;
        }

        if (change.__isset.Constraints && change.Constraints != null)
        {
            target.Constraints = change.Constraints;
        }
    }

    private static void ApplyTransform(MSceneObject target, MTransformUpdate delta, List<string> problems)
    {
        var transform = target.Transform ??= new MTransform(target.ID, new MVector3(0, 0, 0), new MQuaternion(0, 0, 0, 1));
        if (delta.__isset.Position && delta.Position != null)
        {
            if (delta.Position.Count >= 3)
            {
                transform.Position = new MVector3(delta.Position[0], delta.Position[1], delta.Position[2]);
            }
            else
            {
                problems.Add($"Transform update of '{target.ID}' has {delta.Position.Count} position values; 3 are needed (x, y, z).");
            }
        }

        if (delta.__isset.Rotation && delta.Rotation != null)
        {
            if (delta.Rotation.Count >= 4)
            {
                transform.Rotation = new MQuaternion(delta.Rotation[0], delta.Rotation[1], delta.Rotation[2], delta.Rotation[3]);
            }
            else
            {
                problems.Add($"Transform update of '{target.ID}' has {delta.Rotation.Count} rotation values; 4 are needed (x, y, z, w).");
            }
        }

        if (delta.__isset.Parent)
        {
            transform.Parent = delta.Parent;
        }
    }

    private static Dictionary<string, string> ApplyProperties(Dictionary<string, string>? current, List<MPropertyUpdate> updates)
    {
        var properties = current ?? new Dictionary<string, string>(StringComparer.Ordinal);
        foreach (var update in updates)
        {
            if (update?.Key == null)
            {
                continue;
            }

            if (update.__isset.Value && update.Value != null)
            {
                properties[update.Key] = update.Value;
            }
            else
            {
                properties.Remove(update.Key);
            }
        }

        return properties;
    }
}
