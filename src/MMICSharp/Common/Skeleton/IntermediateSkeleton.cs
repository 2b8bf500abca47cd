using MMIStandard;

namespace MMICSharp.Common;

/// <summary>
/// The in-process MMI skeleton service (<see cref="MSkeletonAccess.Iface"/>): it holds one joint tree per avatar ID,
/// reads and writes <see cref="MAvatarPostureValues.PostureData"/> in the layout the avatar description defines
/// (docs/wire.md §7.1) and answers global and local joint queries by forward kinematics (§7.4). Positions are in metres
/// in the Unity world frame (left-handed, Y up). Instances are thread-safe; calls are serialised.
/// </summary>
/// <remarks>
/// Deviations from MOSIM, all deliberate:
/// <list type="bullet">
/// <item><description><c>Set*Joint*</c> and the root setters change the joint tree at once, so a following Get* call and
/// <see cref="RecomputeCurrentPostureValues"/> reflect them (MOSIM's <c>SetGlobalJointRotation</c>/<c>Position</c> only
/// overwrite a cache and are lost on the next recomputation). Calling <see cref="RecomputeCurrentPostureValues"/> after a
/// set, as MOSIM MMUs do, still works.</description></item>
/// <item><description>Translation channels keep full double precision by default. MOSIM casts them to float when
/// PostureData is applied, and testdata/skeleton-fk/skeleton_fk.json was generated that way; set
/// <see cref="RoundTranslationsToSingle"/> to reproduce MOSIM bit for bit.</description></item>
/// <item><description><see cref="GetCurrentLocalPosture"/> is implemented (MOSIM throws).</description></item>
/// <item><description>Invalid input (null description, unknown avatar or joint, too short PostureData) throws
/// <see cref="ArgumentException"/> with a message instead of a NullReference/KeyNotFound/IndexOutOfRange exception.</description></item>
/// </list>
/// </remarks>
public class IntermediateSkeleton : MSkeletonAccess.Iface
{
    /// <summary>The service name MOSIM reports in <see cref="GetDescription"/>.</summary>
    public const string ServiceName = "remoteSkeletonAccess";

    private readonly Dictionary<string, AvatarSkeleton> _avatars = new(StringComparer.Ordinal);
    private readonly Lock _sync = new();
    private readonly string _serviceId = Guid.NewGuid().ToString();

    /// <summary>When true, translation channel values are rounded to single precision as PostureData is applied, exactly
    /// like MOSIM (<c>Joint.SetAvatarPostureValues</c> casts them to float). Default false: translations keep full double
    /// precision, so a translation of 0.1 m reads back as 0.1 rather than 0.10000000149.</summary>
    public bool RoundTranslationsToSingle { get; set; }

    /// <summary>The default 64-joint avatar description (<see cref="ISDescription.GetDefaultJointList"/>, unit offsets) for
    /// <paramref name="avatarID"/>. Despite MOSIM's name no file is read.</summary>
    /// <param name="avatarID">The avatar ID of the description and its zero posture.</param>
    /// <returns>A new description. For realistic segment lengths use <see cref="DefaultAvatar.Create"/>.</returns>
    public static MAvatarDescription GenerateFromDescriptionFile(string avatarID) => ISDescription.CreateDefaultDescription(avatarID);

    /// <summary>Maps channel tokens of the <c>.mos</c> skeleton format (<c>XTranslation</c>, <c>Wrotation</c>, ...) or
    /// <see cref="MChannel"/> names (<c>XOffset</c>, <c>WRotation</c>, ...) to channels; case is ignored.</summary>
    /// <param name="channels">The tokens.</param>
    /// <returns>A new list in token order.</returns>
    /// <exception cref="ArgumentException">A token is not a known channel name.</exception>
    public static List<MChannel> MapChannels(string[] channels)
    {
        ArgumentNullException.ThrowIfNull(channels);
        return channels.Select(token => token.Trim().ToUpperInvariant() switch
        {
            "XTRANSLATION" or "XOFFSET" or "XPOSITION" => MChannel.XOffset,
            "YTRANSLATION" or "YOFFSET" or "YPOSITION" => MChannel.YOffset,
            "ZTRANSLATION" or "ZOFFSET" or "ZPOSITION" => MChannel.ZOffset,
            "WROTATION" => MChannel.WRotation,
            "XROTATION" => MChannel.XRotation,
            "YROTATION" => MChannel.YRotation,
            "ZROTATION" => MChannel.ZRotation,
            _ => throw new ArgumentException($"'{token}' is not a skeleton channel.", nameof(channels)),
        }).ToList();
    }

    /// <summary>Creates (or replaces) the joint tree of <c>description.AvatarID</c> from its zero posture. Every joint
    /// becomes animated and the zero posture values (identity rotations, zero translations) are applied. The offsets,
    /// i.e. the avatar's segment lengths, come from the description as given; it is copied, not kept.</summary>
    /// <param name="description">The avatar description; parents must come before their children.</param>
    /// <exception cref="ArgumentException">The description is null, has no joints, repeats a joint ID or names an
    /// unknown or later parent.</exception>
    public void InitializeAnthropometry(MAvatarDescription description)
    {
        var skeleton = AvatarSkeleton.Create(description);
        lock (_sync)
        {
            _avatars[skeleton.AvatarId] = skeleton;
        }
    }

    /// <summary>A copy of the description the avatar was initialised with.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>A new description.</returns>
    public MAvatarDescription GetAvatarDescription(string avatarID)
    {
        lock (_sync)
        {
            return CopyDescription(Avatar(avatarID).Description);
        }
    }

    /// <summary>Restricts the joints <see cref="SetChannelData"/> reads values for. Non-animated joints consume no values
    /// and keep their state; <see cref="GetCurrentPostureValues"/> still writes all joints (docs/wire.md §7.1, item 5).</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <param name="joints">The joint types to animate; types the skeleton does not have are ignored.</param>
    public void SetAnimatedJoints(string avatarID, List<MJointType> joints)
    {
        if (joints == null)
        {
            throw new ArgumentException("The list of animated joints is null.", nameof(joints));
        }

        var animated = new HashSet<MJointType>(joints);
        lock (_sync)
        {
            foreach (var joint in Avatar(avatarID).TreeOrder)
            {
                joint.IsAnimated = animated.Contains(joint.Type);
            }
        }
    }

    /// <summary>Applies PostureData to the avatar <c>values.AvatarID</c>: for each animated joint in tree order, the joint
    /// is reset to the zero posture and then takes one value per channel (rotations W first). Extra values are ignored.</summary>
    /// <param name="values">The posture values; not changed or kept.</param>
    /// <exception cref="ArgumentException">Null values, unknown avatar, or fewer values than the animated channels need.</exception>
    public void SetChannelData(MAvatarPostureValues values)
    {
        if (values == null)
        {
            throw new ArgumentException("The posture values are null.", nameof(values));
        }

        lock (_sync)
        {
            var avatar = Avatar(values.AvatarID);
            avatar.Apply(values.PostureData, nameof(values), RoundTranslationsToSingle);
            avatar.LastValues = new List<double>(values.PostureData!);
        }
    }

    /// <summary>Every joint's global transform, in zero-posture order.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>A new posture whose joints carry ID, type, parent, channels and the <b>global</b> position (metres) and rotation.</returns>
    public MAvatarPosture GetCurrentGlobalPosture(string avatarID)
    {
        lock (_sync)
        {
            var avatar = Avatar(avatarID);
            return new MAvatarPosture(avatar.AvatarId, avatar.DescriptionOrder.Select(j => ToMJoint(j, j.RawGlobalPosition, j.RawGlobalRotation)).ToList());
        }
    }

    /// <summary>Every joint's transform relative to its parent joint, in zero-posture order.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>A new posture whose joint positions are <c>o + R·t</c> (in the parent's frame, metres) and rotations
    /// <c>R·q</c>, so that composing them from the root reproduces the global posture.</returns>
    /// <remarks>MOSIM throws <see cref="NotImplementedException"/> here.</remarks>
    public MAvatarPosture GetCurrentLocalPosture(string avatarID)
    {
        lock (_sync)
        {
            var avatar = Avatar(avatarID);
            return new MAvatarPosture(avatar.AvatarId, avatar.DescriptionOrder.Select(j => ToMJoint(
                j,
                j.RawOffsetPosition.Add(j.RawOffsetRotation.Multiply(j.RawLocalTranslation)),
                j.RawOffsetRotation.Multiply(j.RawLocalRotation))).ToList());
        }
    }

    /// <summary>The PostureData of the current joint state: every joint in tree order, one value per channel.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>New posture values (258 values for the default skeleton).</returns>
    public MAvatarPostureValues GetCurrentPostureValues(string avatarID)
    {
        lock (_sync)
        {
            return Avatar(avatarID).ReadValues(null);
        }
    }

    /// <summary>The PostureData values of only the listed joints, in <b>tree order</b> (not argument order). As in MOSIM,
    /// PartialJointList of the result is not filled.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <param name="joints">The joint types to include.</param>
    /// <returns>New posture values.</returns>
    public MAvatarPostureValues GetCurrentPostureValuesPartial(string avatarID, List<MJointType> joints)
    {
        if (joints == null)
        {
            throw new ArgumentException("The joint list is null.", nameof(joints));
        }

        lock (_sync)
        {
            return Avatar(avatarID).ReadValues(new HashSet<MJointType>(joints));
        }
    }

    /// <summary>Global positions (metres) of all joints in zero-posture order.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>A new list of new vectors.</returns>
    public List<MVector3> GetCurrentJointPositions(string avatarID)
    {
        lock (_sync)
        {
            return Avatar(avatarID).DescriptionOrder.Select(j => j.GlobalPosition).ToList();
        }
    }

    /// <summary>Global position of the root joint (metres): its offset plus its translation channels.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>A new vector.</returns>
    public MVector3 GetRootPosition(string avatarID)
    {
        lock (_sync)
        {
            return Avatar(avatarID).Root.GlobalPosition;
        }
    }

    /// <summary>Global rotation of the root joint.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>A new quaternion.</returns>
    public MQuaternion GetRootRotation(string avatarID)
    {
        lock (_sync)
        {
            return Avatar(avatarID).Root.GlobalRotation;
        }
    }

    /// <summary>Global position of a joint (metres).</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <param name="joint">The joint type.</param>
    /// <returns>A new vector.</returns>
    public MVector3 GetGlobalJointPosition(string avatarId, MJointType joint)
    {
        lock (_sync)
        {
            return Avatar(avatarId).Find(joint).GlobalPosition;
        }
    }

    /// <summary>Global rotation of a joint.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <param name="joint">The joint type.</param>
    /// <returns>A new quaternion.</returns>
    public MQuaternion GetGlobalJointRotation(string avatarId, MJointType joint)
    {
        lock (_sync)
        {
            return Avatar(avatarId).Find(joint).GlobalRotation;
        }
    }

    /// <summary>The joint's animated translation t, i.e. its translation channels (metres), as in MOSIM.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <param name="joint">The joint type.</param>
    /// <returns>A new vector; zero for joints without translation channels unless set with <see cref="SetLocalJointPosition"/>.</returns>
    public MVector3 GetLocalJointPosition(string avatarId, MJointType joint)
    {
        lock (_sync)
        {
            return Avatar(avatarId).Find(joint).LocalTranslation;
        }
    }

    /// <summary>The joint's animated rotation q, i.e. its rotation channels.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <param name="joint">The joint type.</param>
    /// <returns>A new quaternion.</returns>
    public MQuaternion GetLocalJointRotation(string avatarId, MJointType joint)
    {
        lock (_sync)
        {
            return Avatar(avatarId).Find(joint).LocalRotation;
        }
    }

    /// <summary>Moves the root so that its global position is <paramref name="position"/> and, as in MOSIM, zeroes the
    /// pelvis translation. The values stored by the last <see cref="SetChannelData"/> are not changed.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <param name="position">Target root position (metres).</param>
    public void SetRootPosition(string avatarId, MVector3 position)
    {
        RequireNotNull(position, nameof(position));
        lock (_sync)
        {
            var avatar = Avatar(avatarId);
            var root = avatar.Root;
            root.SetLocal(null, SolveRotation(root.RawOffsetRotation, position.Subtract(root.RawOffsetPosition)));
            avatar.Pelvis?.SetLocal(null, new MVector3(0, 0, 0));
            root.UpdateGlobal();
        }
    }

    /// <summary>Turns the root so that its global rotation is <paramref name="rotation"/> and, as in MOSIM, resets the
    /// pelvis rotation to identity.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <param name="rotation">Target root rotation.</param>
    public void SetRootRotation(string avatarId, MQuaternion rotation)
    {
        RequireNotNull(rotation, nameof(rotation));
        lock (_sync)
        {
            var avatar = Avatar(avatarId);
            var root = avatar.Root;
            root.SetLocal(MQuaternionExtensions.Inverse(root.RawOffsetRotation).Multiply(rotation), null);
            avatar.Pelvis?.SetLocal(MQuaternionExtensions.Identity(), null);
            root.UpdateGlobal();
        }
    }

    /// <summary>Sets the joint's translation t so that its global position becomes <paramref name="position"/>; its
    /// children move with it. A joint without translation channels keeps the translation in the tree (Get* calls see it)
    /// but PostureData cannot carry it.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <param name="joint">The joint type.</param>
    /// <param name="position">Target global position (metres).</param>
    public void SetGlobalJointPosition(string avatarId, MJointType joint, MVector3 position)
    {
        RequireNotNull(position, nameof(position));
        lock (_sync)
        {
            var j = Avatar(avatarId).Find(joint);
            var parentRotation = j.ParentGlobalRotation;
            var relative = position.Subtract(j.ParentGlobalPosition).Subtract(parentRotation.Multiply(j.RawOffsetPosition));
            j.SetLocal(null, SolveRotation(parentRotation.Multiply(j.RawOffsetRotation), relative));
            j.UpdateGlobal();
        }
    }

    /// <summary>Sets the joint's rotation q so that its global rotation becomes <paramref name="rotation"/>; its children
    /// turn with it.</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <param name="joint">The joint type.</param>
    /// <param name="rotation">Target global rotation.</param>
    public void SetGlobalJointRotation(string avatarId, MJointType joint, MQuaternion rotation)
    {
        RequireNotNull(rotation, nameof(rotation));
        lock (_sync)
        {
            var j = Avatar(avatarId).Find(joint);
            var frame = j.ParentGlobalRotation.Multiply(j.RawOffsetRotation);
            j.SetLocal(MQuaternionExtensions.Inverse(frame).Multiply(rotation), null);
            j.UpdateGlobal();
        }
    }

    /// <summary>Sets the joint's translation t (its translation channels, metres, in its offset frame).</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <param name="joint">The joint type.</param>
    /// <param name="position">The new translation.</param>
    public void SetLocalJointPosition(string avatarId, MJointType joint, MVector3 position)
    {
        RequireNotNull(position, nameof(position));
        lock (_sync)
        {
            var j = Avatar(avatarId).Find(joint);
            j.SetLocal(null, position);
            j.UpdateGlobal();
        }
    }

    /// <summary>Sets the joint's rotation q (its rotation channels).</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <param name="joint">The joint type.</param>
    /// <param name="rotation">The new local rotation.</param>
    public void SetLocalJointRotation(string avatarId, MJointType joint, MQuaternion rotation)
    {
        RequireNotNull(rotation, nameof(rotation));
        lock (_sync)
        {
            var j = Avatar(avatarId).Find(joint);
            j.SetLocal(rotation, null);
            j.UpdateGlobal();
        }
    }

    /// <summary>The PostureData of the current joint state, including every Set* call made since the last
    /// <see cref="SetChannelData"/> (same as <see cref="GetCurrentPostureValues"/>).</summary>
    /// <param name="avatarId">The avatar ID.</param>
    /// <returns>New posture values.</returns>
    public MAvatarPostureValues RecomputeCurrentPostureValues(string avatarId) => GetCurrentPostureValues(avatarId);

    /// <summary>The values of the last <see cref="SetChannelData"/> call (the zero posture values right after
    /// <see cref="InitializeAnthropometry"/>); root setters do not change them.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>New posture values (a copy).</returns>
    public MAvatarPostureValues GetLastPostureValues(string avatarID)
    {
        lock (_sync)
        {
            var avatar = Avatar(avatarID);
            return new MAvatarPostureValues(avatar.AvatarId, new List<double>(avatar.LastValues));
        }
    }

    /// <summary>The animated local rotation q of every joint, in zero-posture (description) order.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>A new list of new quaternions.</returns>
    public List<MQuaternion> GetLocalJointRotations(string avatarID)
    {
        lock (_sync)
        {
            return Avatar(avatarID).DescriptionOrder.Select(j => j.LocalRotation).ToList();
        }
    }

    /// <summary>The root joint of the avatar's tree (live object: it reflects later changes, but cannot change them).</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>The root joint.</returns>
    public Joint GetRoot(string avatarID)
    {
        lock (_sync)
        {
            return Avatar(avatarID).Root;
        }
    }

    /// <summary>The joints of the avatar in zero-posture (description) order (live objects).</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>A new list.</returns>
    public List<Joint> GetJoints(string avatarID)
    {
        lock (_sync)
        {
            return [.. Avatar(avatarID).DescriptionOrder];
        }
    }

    /// <summary>Sets the local rotation q and translation t of every joint at once, in zero-posture order (used by
    /// blending, where joint types need not be unique).</summary>
    internal void SetLocalJointStates(string avatarID, IReadOnlyList<(MQuaternion Rotation, MVector3 Translation)> states)
    {
        lock (_sync)
        {
            var avatar = Avatar(avatarID);
            if (states.Count != avatar.DescriptionOrder.Count)
            {
                throw new ArgumentException($"Avatar '{avatarID}' has {avatar.DescriptionOrder.Count} joints, got {states.Count} states.", nameof(states));
            }

            for (var i = 0; i < states.Count; i++)
            {
                avatar.DescriptionOrder[i].SetLocal(states[i].Rotation, states[i].Translation);
            }

            avatar.Root.UpdateGlobal();
        }
    }

    /// <summary>Whether an avatar with this ID has been initialised.</summary>
    /// <param name="avatarID">The avatar ID.</param>
    /// <returns>True when <see cref="InitializeAnthropometry"/> was called for it.</returns>
    public bool HasAvatar(string avatarID)
    {
        lock (_sync)
        {
            return avatarID != null && _avatars.ContainsKey(avatarID);
        }
    }

    /// <summary>Service status, as MOSIM reports it.</summary>
    /// <returns><c>{"Running": "True"}</c>.</returns>
    public Dictionary<string, string> GetStatus() => new(StringComparer.Ordinal) { ["Running"] = "True" };

    /// <summary>Service description with the name <see cref="ServiceName"/>, a per-instance ID and language "C#".</summary>
    /// <returns>A new description without addresses (the skeleton runs in-process).</returns>
    public MServiceDescription GetDescription() => new(ServiceName, _serviceId, "C#", []);

    /// <summary>Nothing to set up.</summary>
    /// <param name="avatar">Ignored.</param>
    /// <param name="properties">Ignored.</param>
    /// <returns>Success.</returns>
    public MBoolResponse Setup(MAvatarDescription avatar, Dictionary<string, string> properties) => new(true);

    /// <summary>Nothing to consume.</summary>
    /// <param name="properties">Ignored.</param>
    /// <returns>An empty map.</returns>
    public Dictionary<string, string> Consume(Dictionary<string, string> properties) => [];

    /// <summary>Nothing to release; the avatars stay available.</summary>
    /// <param name="properties">Ignored.</param>
    /// <returns>Success.</returns>
    public MBoolResponse Dispose(Dictionary<string, string> properties) => new(true);

    /// <summary>Restarting is not supported (as in MOSIM).</summary>
    /// <param name="properties">Ignored.</param>
    /// <returns>Failure.</returns>
    public MBoolResponse Restart(Dictionary<string, string> properties) => new(false);

    /// <summary>Solves <c>q·x = v</c> for x, with q·v the (possibly non-unit) Unity rotation formula, so that set-then-get
    /// of positions round-trips exactly even for MOSIM's slightly non-unit offset rotations.</summary>
    internal static MVector3 SolveRotation(MQuaternion q, MVector3 v)
    {
        var c0 = q.Multiply(new MVector3(1, 0, 0));
        var c1 = q.Multiply(new MVector3(0, 1, 0));
        var c2 = q.Multiply(new MVector3(0, 0, 1));
        var det = c0.Dot(c1.Cross(c2));
        if (!(System.Math.Abs(det) > 1e-12) || !double.IsFinite(det))
        {
            return MQuaternionExtensions.Inverse(q).Multiply(v);
        }

        // Cramer's rule with the columns c0, c1, c2.
        return new MVector3(v.Dot(c1.Cross(c2)) / det, c0.Dot(v.Cross(c2)) / det, c0.Dot(c1.Cross(v)) / det);
    }

    private static void RequireNotNull(object? value, string name)
    {
        if (value == null)
        {
            throw new ArgumentException($"{name} is null.", name);
        }
    }

    private static MJoint ToMJoint(Joint joint, MVector3 position, MQuaternion rotation)
    {
        var result = new MJoint(joint.ID, joint.Type, position.Clone(), rotation.Clone()) { Channels = [.. joint.Channels] };
        if (joint.Parent != null)
        {
            result.Parent = joint.Parent.ID;
        }

        return result;
    }

    private static MAvatarDescription CopyDescription(MAvatarDescription description)
    {
        var copy = new MAvatarDescription(
            description.AvatarID,
            new MAvatarPosture(description.ZeroPosture!.AvatarID, description.ZeroPosture.Joints!.Select(j => j.Clone()).ToList()));
        if (description.Properties != null)
        {
            copy.Properties = new Dictionary<string, string>(description.Properties, StringComparer.Ordinal);
        }

        return copy;
    }

    private AvatarSkeleton Avatar(string avatarId)
    {
        if (avatarId == null)
        {
            throw new ArgumentException("The avatar ID is null.", nameof(avatarId));
        }

        if (!_avatars.TryGetValue(avatarId, out var avatar))
        {
            throw new ArgumentException($"No avatar '{avatarId}' is known; call InitializeAnthropometry with its description first.", nameof(avatarId));
        }

        return avatar;
    }

    /// <summary>The joint tree and state of one avatar.</summary>
    private sealed class AvatarSkeleton
    {
        private readonly Dictionary<MJointType, Joint> _byType = [];

        private AvatarSkeleton(MAvatarDescription description, List<Joint> descriptionOrder)
        {
            Description = description;
            AvatarId = description.AvatarID;
            DescriptionOrder = descriptionOrder;
            Root = descriptionOrder[0];
            TreeOrder = [];
            AddPreOrder(Root, TreeOrder);
            foreach (var joint in descriptionOrder)
            {
                _byType.TryAdd(joint.Type, joint);
            }

            Pelvis = _byType.GetValueOrDefault(MJointType.PelvisCentre) ?? Root.Children.FirstOrDefault();
            ChannelCount = TreeOrder.Sum(j => j.ChannelCount);
            LastValues = [];
        }

        public MAvatarDescription Description { get; }

        public string AvatarId { get; }

        public List<Joint> DescriptionOrder { get; }

        public List<Joint> TreeOrder { get; }

        public Joint Root { get; }

        public Joint? Pelvis { get; }

        public int ChannelCount { get; }

        public List<double> LastValues { get; set; }

        public static AvatarSkeleton Create(MAvatarDescription description)
        {
            if (description == null)
            {
                throw new ArgumentException("The avatar description is null.", nameof(description));
            }

            if (description.AvatarID == null)
            {
                throw new ArgumentException("The avatar description has no AvatarID.", nameof(description));
            }

            var mJoints = description.ZeroPosture?.Joints;
            if (mJoints == null || mJoints.Count == 0)
            {
                throw new ArgumentException($"The description of avatar '{description.AvatarID}' has no zero posture joints.", nameof(description));
            }

            var byId = new Dictionary<string, Joint>(StringComparer.Ordinal);
            var order = new List<Joint>(mJoints.Count);
            for (var i = 0; i < mJoints.Count; i++)
            {
                var mJoint = mJoints[i] ?? throw new ArgumentException($"Joint {i} of avatar '{description.AvatarID}' is null.", nameof(description));
                if (mJoint.ID == null || byId.ContainsKey(mJoint.ID))
                {
                    throw new ArgumentException($"Joint {i} of avatar '{description.AvatarID}' has a missing or repeated ID '{mJoint.ID}'.", nameof(description));
                }

                Joint? parent = null;
                if (i > 0 && !byId.TryGetValue(mJoint.Parent ?? string.Empty, out parent))
                {
                    throw new ArgumentException(
                        $"Joint '{mJoint.ID}' names parent '{mJoint.Parent}', which is not an earlier joint; only the first joint may be the root.",
                        nameof(description));
                }

                var joint = new Joint(mJoint, parent);
                byId.Add(joint.ID, joint);
                order.Add(joint);
            }

            var skeleton = new AvatarSkeleton(CopyDescription(description), order);
            skeleton.Root.UpdateGlobal();
            skeleton.LastValues = skeleton.ReadValues(null).PostureData!;
            return skeleton;
        }

        public Joint Find(MJointType type)
        {
            return _byType.TryGetValue(type, out var joint)
                ? joint
                : throw new ArgumentException($"Avatar '{AvatarId}' has no joint of type {type}.", nameof(type));
        }

        public void Apply(List<double>? values, string parameterName, bool roundTranslationsToSingle)
        {
            if (values == null)
            {
                throw new ArgumentException($"The PostureData for avatar '{AvatarId}' is null.", parameterName);
            }

            var needed = TreeOrder.Where(j => j.IsAnimated).Sum(j => j.ChannelCount);
            if (values.Count < needed)
            {
                throw new ArgumentException($"Avatar '{AvatarId}' needs {needed} PostureData values for its animated joints, got {values.Count}.", parameterName);
            }

            var index = 0;
            foreach (var joint in TreeOrder)
            {
                if (joint.IsAnimated)
                {
                    joint.ReadChannels(values, ref index, roundTranslationsToSingle);
                }
            }

            Root.UpdateGlobal();
        }

        public MAvatarPostureValues ReadValues(HashSet<MJointType>? only)
        {
            var data = new List<double>(ChannelCount);
            foreach (var joint in TreeOrder)
            {
                if (only == null || only.Contains(joint.Type))
                {
                    joint.WriteChannels(data);
                }
            }

            return new MAvatarPostureValues(AvatarId, data);
        }

        private static void AddPreOrder(Joint joint, List<Joint> order)
        {
            order.Add(joint);
            foreach (var child in joint.Children)
            {
                AddPreOrder(child, order);
            }
        }
    }
}
