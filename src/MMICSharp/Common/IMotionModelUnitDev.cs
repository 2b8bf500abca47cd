using MMIStandard;

namespace MMICSharp.Common;

/// <summary>
/// The contract an MMU implements to be hosted by an adapter: the MMI <see cref="MotionModelUnit.Iface"/>
/// plus the accessors the adapter injects before <c>Initialize</c>.
/// </summary>
/// <remarks>
/// The adapter finds the MMU class of a package as the type carrying <see cref="Attributes.MMUDescriptionAttribute"/>,
/// else the single type implementing this interface. Most MMUs derive from <see cref="MMUBase"/>, which gives
/// every member a working default.
/// </remarks>
public interface IMotionModelUnitDev : MotionModelUnit.Iface
{
    /// <summary>Services found through the MMI register (IK, path planning, retargeting, ...).</summary>
    IServiceAccess ServiceAccess { get; set; }

    /// <summary>Read access to the scene of the MMU's session, kept up to date by the adapter.</summary>
    MSceneAccess.Iface SceneAccess { get; set; }

    /// <summary>Skeleton access for the avatar the MMU animates.</summary>
    MSkeletonAccess.Iface SkeletonAccess { get; set; }

    /// <summary>The MMU's description ID (<c>MMUDescription.ID</c>).</summary>
    string ID { get; set; }

    /// <summary>The MMU's name (<c>MMUDescription.Name</c>).</summary>
    string Name { get; set; }

    /// <summary>The adapter hosting this MMU instance, for MMUs that load nested MMUs; null when hosted in-process.</summary>
    AdapterEndpoint? AdapterEndpoint { get; set; }
}
