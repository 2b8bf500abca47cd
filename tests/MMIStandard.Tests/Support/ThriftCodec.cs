using Thrift;
using Thrift.Protocol;
using Thrift.Protocol.Entities;
using Thrift.Transport;
using Thrift.Transport.Client;

namespace MMI.Tests.Wire;

/// <summary>Encodes and decodes structs and whole RPC messages in memory, without transport framing.</summary>
internal static class ThriftCodec
{
    private static readonly TConfiguration Configuration = new();

    /// <summary>The vector file suffix of a protocol (<c>name.compact.bin</c>, <c>name.binary.bin</c>).</summary>
    public static string FileTag(WireProtocol protocol) => protocol == WireProtocol.Compact ? "compact" : "binary";

    public static TProtocol CreateProtocol(WireProtocol protocol, TTransport transport) => protocol switch
    {
        WireProtocol.Compact => new TCompactProtocol(transport),
        // The vectors are strict binary: versioned message header on write, and we insist on it on read too.
        WireProtocol.Binary => new TBinaryProtocol(transport, strictRead: true, strictWrite: true),
        _ => throw new ArgumentOutOfRangeException(nameof(protocol)),
    };

    public static async Task<byte[]> EncodeAsync(TBase value, WireProtocol protocol)
    {
        return await WriteAsync(protocol, (p, ct) => value.WriteAsync(p, ct));
    }

    public static async Task<byte[]> EncodeMessageAsync(TMessage header, Func<TProtocol, CancellationToken, Task> writeBody, WireProtocol protocol)
    {
        return await WriteAsync(protocol, async (p, ct) =>
        {
            await p.WriteMessageBeginAsync(header, ct);
            await writeBody(p, ct);
            await p.WriteMessageEndAsync(ct);
        });
    }

    public static async Task<TBase> DecodeAsync(Type structType, byte[] bytes, WireProtocol protocol)
    {
        var value = (TBase)(Activator.CreateInstance(structType)
            ?? throw new InvalidOperationException($"Cannot create {structType}."));
        await ReadAsync(bytes, protocol, (p, ct) => value.ReadAsync(p, ct));
        return value;
    }

    public static async Task<T> DecodeAsync<T>(byte[] bytes, WireProtocol protocol)
        where T : TBase, new()
    {
        return (T)await DecodeAsync(typeof(T), bytes, protocol);
    }

    /// <summary>Reads a message header, lets <paramref name="readBody"/> read the body, and checks nothing is left over.</summary>
    public static async Task<TMessage> DecodeMessageAsync(byte[] bytes, WireProtocol protocol, Func<TProtocol, CancellationToken, Task> readBody)
    {
        TMessage header = default;
        await ReadAsync(bytes, protocol, async (p, ct) =>
        {
            header = await p.ReadMessageBeginAsync(ct);
            await readBody(p, ct);
            await p.ReadMessageEndAsync(ct);
        });
        return header;
    }

    /// <summary>Runs a reader over <paramref name="bytes"/> and fails if it did not consume every byte.</summary>
    public static async Task ReadAsync(byte[] bytes, WireProtocol protocol, Func<TProtocol, CancellationToken, Task> read)
    {
        using var transport = new TMemoryBufferTransport(bytes, Configuration);
        using var p = CreateProtocol(protocol, transport);
        await read(p, CancellationToken.None);

        // A reader that stops early would hide trailing fields the C# types do not know about.
        if (transport.Position != bytes.Length)
        {
            throw new InvalidDataException($"{protocol}: read {transport.Position} of {bytes.Length} bytes.");
        }
    }

    private static async Task<byte[]> WriteAsync(WireProtocol protocol, Func<TProtocol, CancellationToken, Task> write)
    {
        using var transport = new TMemoryBufferTransport(Configuration, 1024);
        using var p = CreateProtocol(protocol, transport);
        await write(p, CancellationToken.None);
        await transport.FlushAsync(CancellationToken.None);
        return transport.GetBuffer().AsSpan(0, transport.Length).ToArray();
    }
}
