using MMICSharp.Common;

namespace MmiFixture.BundlesContract;

/// A correct MMU whose package wrongly carries its own MMICSharp, MMIStandard and Thrift.
public sealed class BundlesContractMMU : MMUBase
{
}
