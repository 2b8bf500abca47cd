using System.Collections;
using Thrift.Protocol;

namespace MMI.Tests.Wire.RoundTrip;

/// <summary>
/// Builds instances of generated structs with every field set to a value that is easy to get wrong
/// on the wire: non-ASCII strings, non-zero enums, negative integers, awkward doubles, two-entry collections.
/// </summary>
internal sealed class SampleFactory
{
    // -0.0 and the denormal only survive if doubles travel as raw bits; the generated Equals cannot see the sign of zero.
    private static readonly double[] Doubles = [-0.0, 5e-324, 1e-300, -1.7976931348623157e308, 1.0 / 3.0, 0.7071067811865476, -2.5e-8, double.PositiveInfinity];

    // A struct type may nest in itself (MInstruction.Instructions, MCollider.Colliders) once; deeper it gets empty lists.
    private const int MaxNesting = 2;

    private readonly List<Type> _building = [];
    private int _counter;

    /// <summary>A struct with all fields set, or with only the required ones.</summary>
    public TBase Create(Type structType, bool withOptionalFields = true)
    {
        _building.Add(structType);
        try
        {
            var value = (TBase)Activator.CreateInstance(structType)!;
            foreach (var field in ThriftFields.Of(structType))
            {
                if (field.HasIssetFlag && !withOptionalFields)
                {
                    continue;
                }

                field.SetValue(value, Value(field.Type, field.Name));
            }

            return value;
        }
        finally
        {
            _building.RemoveAt(_building.Count - 1);
        }
    }

    private object Value(Type type, string hint)
    {
        var n = ++_counter;
        type = Nullable.GetUnderlyingType(type) ?? type;
        if (ThriftFields.IsStruct(type))
        {
            return Create(type);
        }

        if (type == typeof(string))
        {
            return $"{hint}-{n}-Grüße ß Łódź 日本 🤖";
        }

        if (type == typeof(double))
        {
            return Doubles[n % Doubles.Length];
        }

        if (type == typeof(bool))
        {
            // false is the C# default, so true shows that the field really went through.
            return true;
        }

        if (type == typeof(sbyte))
        {
            return (sbyte)(-n % 100);
        }

        if (type == typeof(short))
        {
            return (short)(-1000 - n);
        }

        if (type == typeof(int))
        {
            return -100_000 - n;
        }

        if (type == typeof(long))
        {
            return -10_000_000_000L - n;
        }

        if (type.IsEnum)
        {
            var nonZero = Enum.GetValues(type).Cast<object>().Where(v => Convert.ToInt32(v, System.Globalization.CultureInfo.InvariantCulture) != 0).ToArray();
            return nonZero[n % nonZero.Length];
        }

        if (type == typeof(byte[]))
        {
            return new byte[] { 0, 1, 0x7F, 0x80, 0xFF, (byte)n };
        }

        if (IsList(type))
        {
            var list = (IList)Activator.CreateInstance(type)!;
            var elementType = type.GetGenericArguments()[0];
            if (ThriftFields.IsStruct(elementType) && _building.Count(t => t == elementType) >= MaxNesting)
            {
                return list;
            }

            list.Add(Value(elementType, hint));
            list.Add(Value(elementType, hint));
            return list;
        }

        if (type.IsGenericType && type.GetGenericTypeDefinition() == typeof(Dictionary<,>))
        {
            var map = (IDictionary)Activator.CreateInstance(type)!;
            var keyType = type.GetGenericArguments()[0];
            var valueType = type.GetGenericArguments()[1];
            for (var attempt = 0; map.Count < 2 && attempt < 10; attempt++)
            {
                var key = Value(keyType, hint + "Key");
                if (!map.Contains(key))
                {
                    map.Add(key, Value(valueType, hint));
                }
            }

            return map;
        }

        throw new NotSupportedException($"No sample value for {type} ({hint}).");
    }

    private static bool IsList(Type type) => type.IsGenericType && type.GetGenericTypeDefinition() == typeof(List<>);
}
