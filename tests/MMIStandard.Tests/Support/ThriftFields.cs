using System.Collections.Concurrent;
using System.Reflection;
using Thrift.Protocol;

namespace MMI.Tests.Wire;

/// <summary>
/// One field of a generated struct as seen through reflection: the C# property and, for optional
/// and default-requiredness fields, the <c>__isset</c> flag that decides whether it goes on the wire.
/// </summary>
internal sealed class ThriftField
{
    private readonly FieldInfo? _issetHolder;
    private readonly FieldInfo? _issetFlag;

    public ThriftField(PropertyInfo property, FieldInfo? issetHolder, FieldInfo? issetFlag)
    {
        Property = property;
        _issetHolder = issetHolder;
        _issetFlag = issetFlag;
    }

    public PropertyInfo Property { get; }

    public string Name => Property.Name;

    public Type Type => Property.PropertyType;

    /// <summary>Required fields have no flag: netstd always writes them.</summary>
    public bool HasIssetFlag => _issetFlag != null;

    public object? GetValue(object owner) => Property.GetValue(owner);

    public void SetValue(object owner, object? value) => Property.SetValue(owner, value);

    /// <summary>Whether the generated writer would emit this field (flag set and, for references, non-null).</summary>
    public bool IsWritten(object owner)
    {
        if (_issetFlag == null || _issetHolder == null)
        {
            return true;
        }

        var isset = _issetHolder.GetValue(owner)!;
        return (bool)_issetFlag.GetValue(isset)! && (Type.IsValueType || GetValue(owner) != null);
    }

    public bool IssetFlag(object owner)
    {
        if (_issetFlag == null || _issetHolder == null)
        {
            throw new InvalidOperationException($"{Property.DeclaringType?.Name}.{Name} is required and has no __isset flag.");
        }

        return (bool)_issetFlag.GetValue(_issetHolder.GetValue(owner)!)!;
    }
}

internal static class ThriftFields
{
    private static readonly ConcurrentDictionary<Type, IReadOnlyList<ThriftField>> Cache = new();

    public static Assembly StandardAssembly => typeof(MMIStandard.MBoolResponse).Assembly;

    public static bool IsStruct(Type type) => typeof(TBase).IsAssignableFrom(type) && type.IsClass && !type.IsAbstract;

    /// <summary>The generated struct types of the standard (service argument/result structs excluded).</summary>
    public static IReadOnlyList<Type> StandardStructs() => StandardAssembly.GetTypes()
        .Where(t => IsStruct(t) && !string.Equals(t.DeclaringType?.Name, "InternalStructs", StringComparison.Ordinal))
        .OrderBy(t => t.Name, StringComparer.Ordinal)
        .ToList();

    /// <summary>
    /// The Thrift fields of a generated struct: its public read/write properties. Hand-written partial
    /// members of MMIStandard are computed and get-only, so they do not show up here.
    /// </summary>
    public static IReadOnlyList<ThriftField> Of(Type structType) => Cache.GetOrAdd(structType, static t =>
    {
        var issetHolder = t.GetField("__isset", BindingFlags.Public | BindingFlags.Instance);
        var flags = issetHolder?.FieldType.GetFields(BindingFlags.Public | BindingFlags.Instance) ?? [];
        return t.GetProperties(BindingFlags.Public | BindingFlags.Instance | BindingFlags.DeclaredOnly)
            .Where(p => p.CanRead && p.SetMethod?.IsPublic == true && p.GetIndexParameters().Length == 0)
            .Select(p =>
            {
                // Struct flags use the property name, argument-struct flags the IDL spelling (time vs Time).
                var flag = flags.FirstOrDefault(f => string.Equals(f.Name, p.Name, StringComparison.Ordinal))
                    ?? flags.FirstOrDefault(f => string.Equals(f.Name, p.Name, StringComparison.OrdinalIgnoreCase));
                return new ThriftField(p, flag == null ? null : issetHolder, flag);
            })
            .ToList();
    });

    /// <summary>The C# property for an IDL field name: netstd capitalises the first letter (posture → Posture).</summary>
    public static ThriftField? ByIdlName(Type structType, string idlName)
    {
        var fields = Of(structType);
        return fields.FirstOrDefault(f => string.Equals(f.Name, idlName, StringComparison.Ordinal))
            ?? fields.FirstOrDefault(f => string.Equals(f.Name, Capitalise(idlName), StringComparison.Ordinal));
    }

    public static string Capitalise(string name) => name.Length == 0 ? name : char.ToUpperInvariant(name[0]) + name[1..];
}
