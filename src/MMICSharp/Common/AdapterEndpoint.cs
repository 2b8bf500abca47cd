using MMIStandard;

namespace MMICSharp.Common;

/// <summary>
/// The adapter an MMU instance runs in: its service implementation, its description and the register it reports to.
/// MMUs that drive nested MMUs use it to reach their own adapter without a network round trip.
/// </summary>
public class AdapterEndpoint
{
    /// <summary>The adapter's MMIAdapter implementation.</summary>
    public MMIAdapter.Iface? Instance;

    /// <summary>The adapter's registration record.</summary>
    public MAdapterDescription? Description;

    /// <summary>Address of the MMI register the adapter is registered at.</summary>
    public MIPAddress? MMIRegisterAddress;
}
