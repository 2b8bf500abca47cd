namespace MMI.Tests.Wire;

/// <summary>The two Thrift protocols the vectors are given in; MOSIM itself speaks compact.</summary>
public enum WireProtocol
{
    Compact,
    Binary,
}
