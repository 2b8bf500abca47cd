using System.Reflection;
using Newtonsoft.Json;
using Newtonsoft.Json.Serialization;

namespace MMICSharp.Manifests;

/// <summary>
/// Maps the Thrift-generated MMIStandard classes to JSON the way MOSIM's files look: keys are the C# property
/// names, the generated <c>__isset</c> bookkeeping never appears, and an optional field is written only when its
/// <c>__isset</c> flag says it was set (which is exactly when the Thrift writer would send it).
/// </summary>
internal sealed class IdlContractResolver : DefaultContractResolver
{
    internal static readonly IdlContractResolver Instance = new();

    private const string IssetMemberName = "__isset";

    protected override List<MemberInfo> GetSerializableMembers(Type objectType)
    {
        // Public fields of generated classes are only the __isset struct; JSON keys come from properties alone.
        return base.GetSerializableMembers(objectType)
            .Where(m => m is PropertyInfo && !string.Equals(m.Name, IssetMemberName, StringComparison.Ordinal))
            .ToList();
    }

    protected override JsonProperty CreateProperty(MemberInfo member, MemberSerialization memberSerialization)
    {
        var property = base.CreateProperty(member, memberSerialization);
        var flag = FindIssetFlag(member.DeclaringType, member.Name);
        if (flag is not null)
        {
            var (issetField, flagField) = flag.Value;
            // Value-typed optionals (MVersion.Minor, WeightingFactor) have no null to skip, so the flag decides.
            property.ShouldSerialize = instance =>
            {
                var isset = issetField.GetValue(instance);
                return isset is not null && flagField.GetValue(isset) is true;
            };
        }

        return property;
    }

    /// <summary>Whether the property is an optional IDL field (it has an <c>__isset</c> flag).</summary>
    internal static bool IsOptionalField(Type type, string propertyName) => FindIssetFlag(type, propertyName) is not null;

    private static (FieldInfo Isset, FieldInfo Flag)? FindIssetFlag(Type? type, string propertyName)
    {
        var issetField = type?.GetField(IssetMemberName, BindingFlags.Public | BindingFlags.Instance);
        var flagField = issetField?.FieldType.GetField(propertyName, BindingFlags.Public | BindingFlags.Instance);
        return issetField is not null && flagField is not null && flagField.FieldType == typeof(bool)
            ? (issetField, flagField)
            : null;
    }
}
