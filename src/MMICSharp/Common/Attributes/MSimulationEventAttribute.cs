namespace MMICSharp.Common.Attributes;

/// <summary>Declares an event type the MMU raises (usually placed on the <c>DoStep</c> override).</summary>
[AttributeUsage(AttributeTargets.Class | AttributeTargets.Struct | AttributeTargets.Method, AllowMultiple = true)]
public sealed class MSimulationEventAttribute : Attribute
{
    /// <summary>Name of the event.</summary>
    public string Name;

    /// <summary>Event type, e.g. <c>mmiConstants.MSimulationEvent_End</c> or a custom string.</summary>
    public string Type;

    /// <summary>Declares an event.</summary>
    public MSimulationEventAttribute(string name, string type)
    {
        Name = name;
        Type = type;
    }
}
