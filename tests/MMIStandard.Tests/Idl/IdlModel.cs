namespace MMI.Tests.Wire.Idl;

/// <summary>A struct field or method argument. Requiredness is "required", "optional" or "default" (no keyword), as in the spec tables.</summary>
internal sealed record IdlField(int Id, string Requiredness, string Type, string Name)
{
    public override string ToString() => $"{Id}: {Requiredness} {Type} {Name}";
}

internal sealed record IdlStruct(string Name, IReadOnlyList<IdlField> Fields);

internal sealed record IdlEnumMember(string Name, int Value)
{
    public override string ToString() => $"{Name}={Value}";
}

internal sealed record IdlEnum(string Name, IReadOnlyList<IdlEnumMember> Members);

internal sealed record IdlMethod(string Name, string ReturnType, IReadOnlyList<IdlField> Arguments);

internal sealed record IdlService(string Name, string? Extends, IReadOnlyList<IdlMethod> Methods);

internal sealed record IdlConstant(string Name, string Type, string Value);

/// <summary>The contents of one .thrift file (named by its stem, e.g. "math"), from either source.</summary>
internal sealed class IdlFile(string name)
{
    public string Name { get; } = name;

    public List<IdlStruct> Structs { get; } = [];

    public List<IdlEnum> Enums { get; } = [];

    public List<IdlService> Services { get; } = [];

    public List<IdlConstant> Constants { get; } = [];
}
