using MMIStandard;

namespace MMICSharp.Common.Attributes;

/// <summary>Declares something the MMU depends on: a service, another MMU, a library.</summary>
[AttributeUsage(AttributeTargets.Class, AllowMultiple = true)]
public sealed class MDependencyAttribute : Attribute
{
    /// <summary>ID of the dependency.</summary>
    public string ID;

    /// <summary>Kind of dependency.</summary>
    public MDependencyType Type;

    /// <summary>Name of the dependency.</summary>
    public string Name;

    /// <summary>Lowest accepted version, as major.minor (e.g. 1.2).</summary>
    public float MinVersion;

    /// <summary>Highest accepted version, as major.minor.</summary>
    public float MaxVersion;

    /// <summary>Declares a dependency.</summary>
    public MDependencyAttribute(string id, MDependencyType type, string name, float minVersion, float maxVersion)
    {
        ID = id;
        Type = type;
        Name = name;
        MinVersion = minVersion;
        MaxVersion = maxVersion;
    }
}
