using System.Globalization;
using System.Text;
using Thrift.Protocol;
using Thrift.Protocol.Entities;
using Thrift.Protocol.Utilities;

namespace MMI.Tests.Wire;

/// <summary>
/// Reads Thrift data without knowing its schema and renders what is on the wire (field ids, wire types,
/// values) as text, so tests can compare structure independently of the generated types.
/// </summary>
internal static class WireWalker
{
    /// <summary>Renders one struct. <paramref name="redact"/> replaces the value at a field path (e.g. "1") by its type only.</summary>
    public static async Task<string> RenderStructAsync(byte[] bytes, WireProtocol protocol, Func<string, bool>? redact = null)
    {
        var text = new StringBuilder();
        await ThriftCodec.ReadAsync(bytes, protocol, (p, ct) => RenderAsync(p, TType.Struct, "", redact ?? (_ => false), text, ct));
        return text.ToString();
    }

    /// <summary>Renders a whole message: header, then the body struct.</summary>
    public static async Task<string> RenderMessageAsync(byte[] bytes, WireProtocol protocol, Func<string, bool>? redact = null)
    {
        var text = new StringBuilder();
        await ThriftCodec.DecodeMessageAsync(bytes, protocol, async (p, ct) =>
            await RenderAsync(p, TType.Struct, "", redact ?? (_ => false), text, ct));
        return text.ToString();
    }

    /// <summary>The ids of the top-level fields of a struct, in wire order.</summary>
    public static async Task<IReadOnlyList<short>> TopLevelFieldIdsAsync(byte[] bytes, WireProtocol protocol)
    {
        var ids = new List<short>();
        await ThriftCodec.ReadAsync(bytes, protocol, async (p, ct) =>
        {
            await p.ReadStructBeginAsync(ct);
            while (true)
            {
                var field = await p.ReadFieldBeginAsync(ct);
                if (field.Type == TType.Stop)
                {
                    break;
                }

                ids.Add(field.ID);
                await TProtocolUtil.SkipAsync(p, field.Type, ct);
                await p.ReadFieldEndAsync(ct);
            }

            await p.ReadStructEndAsync(ct);
        });
        return ids;
    }

    private static async Task RenderAsync(TProtocol p, TType type, string path, Func<string, bool> redact, StringBuilder text, CancellationToken ct)
    {
        switch (type)
        {
            case TType.Struct:
                await p.ReadStructBeginAsync(ct);
                text.Append('{');
                while (true)
                {
                    var field = await p.ReadFieldBeginAsync(ct);
                    if (field.Type == TType.Stop)
                    {
                        break;
                    }

                    var fieldPath = path.Length == 0 ? field.ID.ToString(CultureInfo.InvariantCulture) : $"{path}.{field.ID}";
                    text.Append(CultureInfo.InvariantCulture, $"{field.ID}:{field.Type}=");
                    if (redact(fieldPath))
                    {
                        await TProtocolUtil.SkipAsync(p, field.Type, ct);
                        text.Append('…');
                    }
                    else
                    {
                        await RenderAsync(p, field.Type, fieldPath, redact, text, ct);
                    }

                    text.Append(';');
                    await p.ReadFieldEndAsync(ct);
                }

                await p.ReadStructEndAsync(ct);
                text.Append('}');
                break;
            case TType.List:
            {
                var list = await p.ReadListBeginAsync(ct);
                text.Append(CultureInfo.InvariantCulture, $"list<{list.ElementType}>[{list.Count}](");
                for (var i = 0; i < list.Count; i++)
                {
                    await RenderAsync(p, list.ElementType, $"{path}[{i}]", redact, text, ct);
                    text.Append(',');
                }

                await p.ReadListEndAsync(ct);
                text.Append(')');
                break;
            }
            case TType.Set:
            {
                var set = await p.ReadSetBeginAsync(ct);
                text.Append(CultureInfo.InvariantCulture, $"set<{set.ElementType}>[{set.Count}](");
                for (var i = 0; i < set.Count; i++)
                {
                    await RenderAsync(p, set.ElementType, $"{path}[{i}]", redact, text, ct);
                    text.Append(',');
                }

                await p.ReadSetEndAsync(ct);
                text.Append(')');
                break;
            }
            case TType.Map:
            {
                var map = await p.ReadMapBeginAsync(ct);
                text.Append(CultureInfo.InvariantCulture, $"map<{map.KeyType},{map.ValueType}>[{map.Count}](");
                for (var i = 0; i < map.Count; i++)
                {
                    await RenderAsync(p, map.KeyType, $"{path}[{i}].key", redact, text, ct);
                    text.Append("=>");
                    await RenderAsync(p, map.ValueType, $"{path}[{i}].value", redact, text, ct);
                    text.Append(',');
                }

                await p.ReadMapEndAsync(ct);
                text.Append(')');
                break;
            }
            case TType.Bool:
                text.Append(await p.ReadBoolAsync(ct) ? "true" : "false");
                break;
            case TType.Byte:
                text.Append((await p.ReadByteAsync(ct)).ToString(CultureInfo.InvariantCulture));
                break;
            case TType.I16:
                text.Append((await p.ReadI16Async(ct)).ToString(CultureInfo.InvariantCulture));
                break;
            case TType.I32:
                text.Append((await p.ReadI32Async(ct)).ToString(CultureInfo.InvariantCulture));
                break;
            case TType.I64:
                text.Append((await p.ReadI64Async(ct)).ToString(CultureInfo.InvariantCulture));
                break;
            case TType.Double:
                // Bits, not digits: -0.0 and denormals must not collapse into 0.
                text.Append(CultureInfo.InvariantCulture, $"0x{BitConverter.DoubleToInt64Bits(await p.ReadDoubleAsync(ct)):X16}");
                break;
            case TType.String:
                text.Append(Convert.ToHexString(await p.ReadBinaryAsync(ct)));
                break;
            default:
                throw new InvalidDataException($"Unexpected wire type {type} at {path}.");
        }
    }
}
