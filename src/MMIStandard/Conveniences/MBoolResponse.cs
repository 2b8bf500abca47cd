namespace MMIStandard;

/// <summary>Generic success flag of the MMI with optional log lines (IDL: core.thrift).</summary>
public partial class MBoolResponse
{
    /// <summary>A response with log lines, e.g. <c>new MBoolResponse(false, "target not found")</c>.</summary>
    /// <param name="Successful">Whether the call succeeded.</param>
    /// <param name="logData">Human-readable lines explaining the outcome.</param>
    public MBoolResponse(bool Successful, params string[] logData)
        : this(Successful)
    {
        LogData = new List<string>(logData ?? Array.Empty<string>());
    }
}
