using Thrift.Protocol;
using Thrift.Transport.Client;

namespace MMICSharp.Common.Communication;

/// <summary>
/// Thrift structs as bytes and back (compact protocol, as on the wire), and deep copies built on that,
/// since the generated types have no copy constructor.
/// </summary>
public static class ThriftSerialization
{
    /// <summary>The compact-protocol bytes of <paramref name="value"/>.</summary>
    public static byte[] ToBytes<T>(T value)
        where T : TBase
    {
        ArgumentNullException.ThrowIfNull(value);
        using var buffer = new TMemoryBufferTransport(ThriftConnection.CreateConfiguration());
        using var protocol = new TCompactProtocol(buffer);
        // Memory transports complete synchronously, so blocking here cannot deadlock.
#pragma warning disable VSTHRD002
        value.WriteAsync(protocol, CancellationToken.None).GetAwaiter().GetResult();
#pragma warning restore VSTHRD002
        return buffer.GetBuffer();
    }

    /// <summary>Reads a <typeparamref name="T"/> from compact-protocol bytes.</summary>
    /// <exception cref="Thrift.Protocol.TProtocolException">The bytes are not a valid <typeparamref name="T"/>.</exception>
    public static T FromBytes<T>(byte[] data)
        where T : TBase, new()
    {
        ArgumentNullException.ThrowIfNull(data);
        using var buffer = new TMemoryBufferTransport(data, ThriftConnection.CreateConfiguration());
        using var protocol = new TCompactProtocol(buffer);
        var value = new T();
        // Memory transports complete synchronously, so blocking here cannot deadlock.
#pragma warning disable VSTHRD002
        value.ReadAsync(protocol, CancellationToken.None).GetAwaiter().GetResult();
#pragma warning restore VSTHRD002
        return value;
    }

    /// <summary>A deep copy of <paramref name="value"/> that shares no object with it.</summary>
    public static T DeepCopy<T>(T value)
        where T : TBase, new()
    {
        return FromBytes<T>(ToBytes(value));
    }
}
