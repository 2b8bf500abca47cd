namespace MMICSharp.Common.Attributes;

/// <summary>
/// Declares a parameter the MMU reads from instruction or initialisation properties
/// (usually placed on the <c>AssignInstruction</c> override).
/// </summary>
[AttributeUsage(AttributeTargets.Class | AttributeTargets.Struct | AttributeTargets.Method, AllowMultiple = true)]
public sealed class MParameterAttribute : Attribute
{
    /// <summary>Key of the parameter in the properties map.</summary>
    public string Name;

    /// <summary>Free-form type, e.g. <c>bool</c>, <c>float</c>, <c>ID</c> or <c>MGeometryConstraint</c>.</summary>
    public string Type;

    /// <summary>What the parameter does, including its unit and default.</summary>
    public string Description;

    /// <summary>Whether an instruction must provide it.</summary>
    public bool Required;

    /// <summary>Declares a parameter.</summary>
    public MParameterAttribute(string name, string type, string description, bool required)
    {
        Name = name;
        Type = type;
        Description = description;
        Required = required;
    }
}
