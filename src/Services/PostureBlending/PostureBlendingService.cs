using System.Collections.Concurrent;
using System.Globalization;
using MMICSharp.Common;
using MMICSharp.Common.Tools;
using MMIServices.Common;
using MMIStandard;

namespace MMIServices.PostureBlending;

/// <summary>
/// MOSIM's posture blending services, <see cref="MPostureBlendingService.Iface"/> (a mask per call, one or many weights)
/// and the older <see cref="MBlendingService.Iface"/> (a mask stored per avatar), registered as
/// <see cref="ServiceNames.PostureBlending"/>. Both delegate to MMICSharp's
/// <see cref="Blending.PerformBlend(IntermediateSkeleton, MAvatarPostureValues, MAvatarPostureValues, double, IReadOnlyDictionary{MJointType, double})"/>,
/// the very blend MMUs run in-process, so a service answer is bit for bit the in-process result.
/// </summary>
/// <remarks>
/// <para><b>Blend.</b> Per joint, the local rotation is slerped and the translation (the root's included) lerped from
/// <c>startPosture</c> toward <c>targetPosture</c> by <c>weight × mask[joint]</c>. A joint missing from the mask, or
/// every joint when the mask is null or empty, uses factor 1 (as a missing joint of an MMICSharp
/// <see cref="BlendingMask"/> does). Weights are not clamped. The effective weight is rounded once to single
/// precision, the precision of MMICSharp's slerp and lerp; effective weights of exactly 0 and 1 return the input values
/// bit for bit. The answer carries <c>startPosture.AvatarID</c>. <c>properties</c> are ignored.</para>
/// <para><b>No Setup needed.</b> MOSIM's service had to be set up per avatar first (a Blend before Setup answered an
/// empty struct that cannot be serialised). This one answers from the postures alone: a posture of any avatar is read in
/// the layout of MOSIM's intermediate skeleton (<see cref="ISDescription.DefaultPostureValueCount"/> values). Setup with
/// an avatar description is only needed for an avatar whose skeleton has another PostureData layout; it makes the
/// service read that avatar's postures in the described layout.</para>
/// <para><b>Refusals</b> (an <see cref="ArgumentException"/> with the reason): null postures or PostureData, postures of
/// two different avatars, of two different lengths, or of a length other than the avatar's layout, postures with a
/// PartialJointList (only full postures are blended), NaN or infinite values, weights or mask factors, and a null
/// weight list. <see cref="SetBlendingMask"/> and <see cref="Setup"/> answer <c>Successful = false</c> with the reason
/// instead.</para>
/// <para>Thread-safe; concurrent calls are served in parallel, each on its own pooled skeleton.</para>
/// </remarks>
public sealed class PostureBlendingService : ServiceBase, MPostureBlendingService.Iface, MBlendingService.Iface
{
    /// <summary>Property of <see cref="Dispose"/> naming the avatar whose Setup description and stored mask are dropped.</summary>
    public const string AvatarIdProperty = "AvatarID";

    private readonly SkeletonLayout _defaultLayout = SkeletonLayout.Default();
    private readonly ConcurrentDictionary<string, SkeletonLayout> _layouts = new(StringComparer.Ordinal);
    private readonly ConcurrentDictionary<string, Dictionary<MJointType, double>> _masks = new(StringComparer.Ordinal);

    /// <summary>Creates the service with no stored descriptions or masks.</summary>
    /// <param name="serviceId">The service ID for <see cref="MMIServiceBase.Iface.GetDescription"/>; default null, a new GUID.</param>
    public PostureBlendingService(string? serviceId = null)
        : base(ServiceNames.PostureBlending, serviceId)
    {
    }

    /// <summary>Blends two postures of one avatar (see the class remarks).</summary>
    /// <param name="startPosture">Posture at weight 0.</param>
    /// <param name="targetPosture">Posture at weight 1, of the same avatar and length.</param>
    /// <param name="weight">Blend weight (0 = start, 1 = target); not clamped.</param>
    /// <param name="mask">Per-joint factors of the weight; null or empty blends every joint fully.</param>
    /// <param name="properties">Ignored; may be null.</param>
    /// <returns>New posture values for <c>startPosture.AvatarID</c>.</returns>
    /// <exception cref="ArgumentException">Bad input; the message says which.</exception>
    public MAvatarPostureValues Blend(MAvatarPostureValues startPosture, MAvatarPostureValues targetPosture, double weight, Dictionary<MJointType, double> mask, Dictionary<string, string> properties)
    {
        var layout = Check(startPosture, targetPosture);
        CheckMask(mask);
        return BlendChecked(layout, startPosture, targetPosture, Require.Finite(weight, nameof(weight)), mask);
    }

    /// <summary>One <see cref="Blend(MAvatarPostureValues, MAvatarPostureValues, double, Dictionary{MJointType, double}, Dictionary{string, string})"/>
    /// per weight, in the order of <paramref name="weights"/>; each answer is exactly what that single call answers.</summary>
    /// <param name="startPosture">Posture at weight 0.</param>
    /// <param name="targetPosture">Posture at weight 1, of the same avatar and length.</param>
    /// <param name="weights">The blend weights; an empty list gives an empty answer.</param>
    /// <param name="mask">Per-joint factors of every weight; null or empty blends every joint fully.</param>
    /// <param name="properties">Ignored; may be null.</param>
    /// <returns>A new list with one posture per weight.</returns>
    /// <exception cref="ArgumentException">Bad input, including any non-finite weight; nothing is blended then.</exception>
    public List<MAvatarPostureValues> BlendMany(MAvatarPostureValues startPosture, MAvatarPostureValues targetPosture, List<double> weights, Dictionary<MJointType, double> mask, Dictionary<string, string> properties)
    {
        var layout = Check(startPosture, targetPosture);
        CheckMask(mask);
        if (weights == null)
        {
            throw new ArgumentException("The list of weights is null.", nameof(weights));
        }

        for (var i = 0; i < weights.Count; i++)
        {
            Require.Finite(weights[i], string.Create(CultureInfo.InvariantCulture, $"weights[{i}]"));
        }

        return weights.Select(weight => BlendChecked(layout, startPosture, targetPosture, weight, mask)).ToList();
    }

    /// <summary>Stores the mask <see cref="Blend(MAvatarPostureValues, MAvatarPostureValues, double)"/> uses for
    /// <paramref name="avatarID"/> (a copy; it replaces the previous one). A null or empty mask removes it, so every
    /// joint blends fully again.</summary>
    /// <param name="mask">Per-joint factors of the weight.</param>
    /// <param name="avatarID">The avatar the mask is for.</param>
    /// <returns>Success, or a refusal (no avatar ID, a NaN or infinite factor) with the reason in LogData.</returns>
    public MBoolResponse SetBlendingMask(Dictionary<MJointType, double> mask, string avatarID)
    {
        if (string.IsNullOrEmpty(avatarID))
        {
            return Refusal("SetBlendingMask needs an avatar ID.");
        }

        try
        {
            CheckMask(mask);
        }
        catch (ArgumentException error)
        {
            return Refusal(error.Message);
        }

        if (mask == null || mask.Count == 0)
        {
            _masks.TryRemove(avatarID, out _);
        }
        else
        {
            _masks[avatarID] = new Dictionary<MJointType, double>(mask);
        }

        return new MBoolResponse(true);
    }

    /// <summary>Blends with the mask stored for <c>startPosture.AvatarID</c> by <see cref="SetBlendingMask"/> (none:
    /// every joint blends fully); otherwise the same as the per-call <c>Blend</c>.</summary>
    /// <param name="startPosture">Posture at weight 0.</param>
    /// <param name="targetPosture">Posture at weight 1, of the same avatar and length.</param>
    /// <param name="weight">Blend weight (0 = start, 1 = target); not clamped.</param>
    /// <returns>New posture values for <c>startPosture.AvatarID</c>.</returns>
    /// <exception cref="ArgumentException">Bad input; the message says which.</exception>
    public MAvatarPostureValues Blend(MAvatarPostureValues startPosture, MAvatarPostureValues targetPosture, double weight)
    {
        var layout = Check(startPosture, targetPosture);
        return BlendChecked(layout, startPosture, targetPosture, Require.Finite(weight, nameof(weight)), _masks.GetValueOrDefault(startPosture.AvatarID));
    }

    /// <summary>Makes the service read the postures of <c>avatar.AvatarID</c> in the PostureData layout of this
    /// description. Not needed for avatars of MOSIM's intermediate skeleton (see the class remarks).</summary>
    /// <param name="avatar">The avatar's description.</param>
    /// <param name="properties">Ignored; may be null.</param>
    /// <returns>Success, or a refusal (null or malformed description) with the reason in LogData.</returns>
    public override MBoolResponse Setup(MAvatarDescription avatar, Dictionary<string, string> properties)
    {
        if (avatar == null || string.IsNullOrEmpty(avatar.AvatarID))
        {
            return Refusal("Setup needs an avatar description with an AvatarID.");
        }

        try
        {
            _layouts[avatar.AvatarID] = SkeletonLayout.FromDescription(avatar);
            return new MBoolResponse(true);
        }
        catch (ArgumentException error)
        {
            return Refusal($"The description of avatar '{avatar.AvatarID}' cannot be used: {error.Message}");
        }
    }

    /// <summary>Drops the Setup description and the stored mask of the avatar named by <see cref="AvatarIdProperty"/>;
    /// without it, keeps everything.</summary>
    /// <param name="properties">Optional <c>{"AvatarID": id}</c>; may be null.</param>
    /// <returns>Success.</returns>
    public override MBoolResponse Dispose(Dictionary<string, string> properties)
    {
        if (properties != null && properties.TryGetValue(AvatarIdProperty, out var avatarId) && avatarId != null)
        {
            _layouts.TryRemove(avatarId, out _);
            _masks.TryRemove(avatarId, out _);
        }

        return new MBoolResponse(true);
    }

    /// <inheritdoc/>
    protected override void AddStatus(Dictionary<string, string> status)
    {
        status["AvatarsSetUp"] = _layouts.Count.ToString(CultureInfo.InvariantCulture);
        status["StoredMasks"] = _masks.Count.ToString(CultureInfo.InvariantCulture);
    }

    /// <inheritdoc/>
    protected override void Reset()
    {
        _layouts.Clear();
        _masks.Clear();
    }

    private static void CheckMask(Dictionary<MJointType, double>? mask)
    {
        foreach (var (joint, factor) in mask ?? [])
        {
            Require.Finite(factor, $"The mask factor of joint {joint}");
        }
    }

    private static MAvatarPostureValues BlendChecked(SkeletonLayout layout, MAvatarPostureValues start, MAvatarPostureValues target, double weight, Dictionary<MJointType, double>? mask)
    {
        var skeleton = layout.Rent();
        try
        {
            var result = Blending.PerformBlend(
                skeleton,
                new MAvatarPostureValues(SkeletonLayout.PooledAvatarId, start.PostureData),
                new MAvatarPostureValues(SkeletonLayout.PooledAvatarId, target.PostureData),
                weight,
                mask);
            result.AvatarID = start.AvatarID;
            return result;
        }
        finally
        {
            layout.Return(skeleton);
        }
    }

    private SkeletonLayout Check(MAvatarPostureValues startPosture, MAvatarPostureValues targetPosture)
    {
        Require.PostureValues(startPosture, nameof(startPosture));
        Require.PostureValues(targetPosture, nameof(targetPosture));
        if (!string.Equals(startPosture.AvatarID, targetPosture.AvatarID, StringComparison.Ordinal))
        {
            throw new ArgumentException($"startPosture is of avatar '{startPosture.AvatarID}' and targetPosture of avatar '{targetPosture.AvatarID}'; a blend needs two postures of one avatar.", nameof(targetPosture));
        }

        foreach (var (posture, name) in new[] { (startPosture, nameof(startPosture)), (targetPosture, nameof(targetPosture)) })
        {
            if (posture.PartialJointList is { Count: > 0 })
            {
                throw new ArgumentException($"{name} is a partial posture (PartialJointList with {posture.PartialJointList.Count} joints); only full postures are blended.", name);
            }
        }

        if (startPosture.PostureData.Count != targetPosture.PostureData.Count)
        {
            throw new ArgumentException(string.Create(CultureInfo.InvariantCulture,
                $"startPosture has {startPosture.PostureData.Count} PostureData values and targetPosture {targetPosture.PostureData.Count}; both must have the same length."), nameof(targetPosture));
        }

        var layout = _layouts.GetValueOrDefault(startPosture.AvatarID) ?? _defaultLayout;
        if (startPosture.PostureData.Count != layout.ChannelCount)
        {
            throw new ArgumentException(string.Create(CultureInfo.InvariantCulture,
                $"The postures of avatar '{startPosture.AvatarID}' have {startPosture.PostureData.Count} PostureData values, but {layout.Source} has {layout.ChannelCount}; for another skeleton, call Setup with the avatar's description first."),
                nameof(startPosture));
        }

        return layout;
    }
}
