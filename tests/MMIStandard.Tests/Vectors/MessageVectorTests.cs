using System.Reflection;
using System.Text.Json;
using MMIStandard;
using Thrift;
using Thrift.Protocol;
using Thrift.Protocol.Entities;
using Thrift.Protocol.Utilities;
using Thrift.Transport.Client;

namespace MMI.Tests.Wire.Vectors;

/// <summary>
/// The msg_* vectors: a whole RPC message (header, the method's argument or result struct, or a
/// TApplicationException) against the generated service structs of the C# code.
/// </summary>
public sealed class MessageVectorTests
{
    public static TheoryData<string> MessageVectors() => new(WireVector.Names().Where(IsMessage));

    [Theory]
    [MemberData(nameof(MessageVectors))]
    public async Task Decoding_the_message_gives_the_json(string vectorName)
    {
        using var vector = WireVector.Load(vectorName);
        foreach (var protocol in Enum.GetValues<WireProtocol>())
        {
            var what = $"{vectorName} ({protocol})";
            object? body = null;
            var bodyType = BodyType(vector);
            var header = await ThriftCodec.DecodeMessageAsync(vector.Bytes(protocol), protocol, async (p, ct) =>
            {
                body = bodyType == null
                    ? await TApplicationException.ReadAsync(p, ct)
                    : await ReadStructAsync(bodyType, p, ct);
            });

            Assert.Equal(vector.Root.GetProperty("method").GetString(), header.Name);
            Assert.Equal(vector.Root.GetProperty("message_type").GetProperty("value").GetInt32(), (int)header.Type);
            Assert.Equal(vector.Root.GetProperty("seqid").GetInt32(), header.SeqID);

            if (bodyType == null)
            {
                var exception = Assert.IsType<TApplicationException>(body);
                var expected = vector.Root.GetProperty("exception");
                Assert.Equal(JsonThrift.ReadEnumValue(expected.GetProperty("type"), what), (int)exception.Type);
                Assert.Equal(expected.GetProperty("message").GetString(), exception.Message);
            }
            else
            {
                var differences = JsonThriftComparer.Compare(BodyJson(vector), body, bodyType);
                Assert.True(differences.Count == 0, what + ":\n" + string.Join("\n", differences.Take(20)));
            }
        }
    }

    [Theory]
    [MemberData(nameof(MessageVectors))]
    public async Task Encoding_the_json_gives_the_message(string vectorName)
    {
        using var vector = WireVector.Load(vectorName);
        var header = new TMessage(
            vector.Root.GetProperty("method").GetString()!,
            (TMessageType)vector.Root.GetProperty("message_type").GetProperty("value").GetInt32(),
            vector.Root.GetProperty("seqid").GetInt32());
        var bodyType = BodyType(vector);
        foreach (var protocol in Enum.GetValues<WireProtocol>())
        {
            var what = $"{vectorName} ({protocol})";
            var expectedBytes = vector.Bytes(protocol);
            if (bodyType == null)
            {
                // The message text is free-form (README), so the structure is compared with the text blanked out.
                var expected = vector.Root.GetProperty("exception");
                var type = (TApplicationException.ExceptionType)JsonThrift.ReadEnumValue(expected.GetProperty("type"), what);
                var encoded = await ThriftCodec.EncodeMessageAsync(header,
                    (p, ct) => new TApplicationException(type, "some other text").WriteAsync(p, ct), protocol);
                Assert.Equal(
                    await WireWalker.RenderMessageAsync(expectedBytes, protocol, RedactMessageText),
                    await WireWalker.RenderMessageAsync(encoded, protocol, RedactMessageText));
                Assert.Equal(await MessageHeaderOfAsync(expectedBytes, protocol), await MessageHeaderOfAsync(encoded, protocol));
            }
            else
            {
                var body = (TBase)JsonThrift.Build(BodyJson(vector), bodyType)!;
                var encoded = await ThriftCodec.EncodeMessageAsync(header, body.WriteAsync, protocol);
                Bytes.AssertEqual(expectedBytes, encoded, what);
            }
        }
    }

    [Theory]
    [InlineData(WireProtocol.Compact)]
    [InlineData(WireProtocol.Binary)]
    public async Task Our_processor_answers_an_unknown_method_like_the_vector(WireProtocol protocol)
    {
        // What an MMIAdapter peer sees from our generated processor when it calls a method it does not have.
        using var vector = WireVector.Load("msg_MMIAdapter_unknown_method_exception");
        var call = await ThriftCodec.EncodeMessageAsync(
            new TMessage(vector.Root.GetProperty("method").GetString()!, TMessageType.Call, vector.Root.GetProperty("seqid").GetInt32()),
            (p, ct) => new MMIStandard.MMIAdapter.InternalStructs.GetStatus_args().WriteAsync(p, ct),
            protocol);

        var configuration = new TConfiguration();
        using var input = new TMemoryBufferTransport(call, configuration);
        using var output = new TMemoryBufferTransport(configuration, 256);
        var processor = new MMIAdapter.AsyncProcessor(DispatchProxy.Create<MMIAdapter.IAsync, UnusedHandler>());
        Assert.True(await processor.ProcessAsync(ThriftCodec.CreateProtocol(protocol, input), ThriftCodec.CreateProtocol(protocol, output), CancellationToken.None));
        var reply = output.GetBuffer().AsSpan(0, output.Length).ToArray();

        var expectedBytes = vector.Bytes(protocol);
        Assert.Equal(
            await WireWalker.RenderMessageAsync(expectedBytes, protocol, RedactMessageText),
            await WireWalker.RenderMessageAsync(reply, protocol, RedactMessageText));
        Assert.Equal(await MessageHeaderOfAsync(expectedBytes, protocol), await MessageHeaderOfAsync(reply, protocol));
    }

    private static bool RedactMessageText(string fieldPath) => string.Equals(fieldPath, "1", StringComparison.Ordinal);

    private static async Task<string> MessageHeaderOfAsync(byte[] bytes, WireProtocol protocol)
    {
        var header = await ThriftCodec.DecodeMessageAsync(bytes, protocol, async (p, ct) => await TProtocolUtil.SkipAsync(p, TType.Struct, ct));
        return $"{header.Name}/{header.Type}/{header.SeqID}";
    }

    private static async Task<TBase> ReadStructAsync(Type type, TProtocol protocol, CancellationToken ct)
    {
        var value = (TBase)Activator.CreateInstance(type)!;
        await value.ReadAsync(protocol, ct);
        return value;
    }

    private static bool IsMessage(string name)
    {
        using var vector = WireVector.Load(name);
        return vector.IsMessage;
    }

    private static JsonElement BodyJson(WireVector vector) =>
        vector.Root.TryGetProperty("args", out var args) ? args : vector.Root.GetProperty("result");

    /// <summary>The generated InternalStructs.&lt;Method&gt;_args or _result, or null for an exception reply.</summary>
    private static Type? BodyType(WireVector vector)
    {
        if (vector.Root.TryGetProperty("exception", out _))
        {
            return null;
        }

        var service = vector.Root.GetProperty("service").GetString();
        var method = vector.Root.GetProperty("method").GetString();
        var suffix = vector.Root.TryGetProperty("args", out _) ? "args" : "result";
        var name = $"MMIStandard.{service}+InternalStructs+{method}_{suffix}";
        var type = ThriftFields.StandardAssembly.GetType(name);
        Assert.True(type != null, $"{vector.Name}: no generated {name}.");
        return type!;
    }

    /// <summary>Never called: the processor must refuse an unknown method before it reaches the handler.</summary>
    public class UnusedHandler : DispatchProxy
    {
        protected override object? Invoke(MethodInfo? targetMethod, object?[]? args) =>
            throw new InvalidOperationException($"The handler was called for {targetMethod?.Name}.");
    }
}
