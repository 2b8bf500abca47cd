using MMICSharp.Common;
using MMICSharp.Common.Communication;
using MMIStandard;
using Thrift;
using Thrift.Protocol;
using Thrift.Transport.Client;

namespace MMICSharp.Tests.Communication;

public sealed class FixedBufferTransportTests
{
    /// <summary>A stream that records each write it gets, as a socket would see them.</summary>
    private sealed class RecordingStream : MemoryStream
    {
        public List<int> Writes { get; } = [];

        public override Task WriteAsync(byte[] buffer, int offset, int count, CancellationToken cancellationToken)
        {
            Writes.Add(count);
            return base.WriteAsync(buffer, offset, count, cancellationToken);
        }

        public override ValueTask WriteAsync(ReadOnlyMemory<byte> buffer, CancellationToken cancellationToken = default)
        {
            Writes.Add(buffer.Length);
            return base.WriteAsync(buffer, cancellationToken);
        }
    }

    /// <summary>What a DoStep call carries: two full-body postures (over 4 KiB, more than TBufferedTransport's shrunken 2 KiB).</summary>
    private static MSimulationState FullBodyState()
    {
        var avatar = DefaultAvatar.Create("a");
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var posture = skeleton.GetCurrentPostureValues("a");
        return new MSimulationState(posture, posture) { Events = [new MSimulationEvent("e", "end", "i")] };
    }

    [Fact]
    public async Task A_full_body_state_is_one_write_every_time_and_reads_back_equal()
    {
        var output = new RecordingStream();
        using var transport = new FixedBufferTransport(new TStreamTransport(null, output, new TConfiguration()));
        var protocol = new TCompactProtocol(transport);
        var result = FullBodyState();
        for (var message = 0; message < 3; message++)
        {
            await result.WriteAsync(protocol, default);
            await transport.FlushAsync(default);
        }

        Assert.Equal(3, output.Writes.Count);
        Assert.All(output.Writes, size => Assert.InRange(size, 4096, 8192));

        using var reader = new FixedBufferTransport(new TStreamTransport(new MemoryStream(output.ToArray()), null, new TConfiguration()));
        var input = new TCompactProtocol(reader);
        for (var message = 0; message < 3; message++)
        {
            var read = new MSimulationState();
            await read.ReadAsync(input, default);
            Assert.Equal(result.Current.PostureData, read.Current.PostureData);
            Assert.Equal("end", read.Events[0].Type);
        }
    }

    [Fact]
    public async Task Messages_larger_than_the_buffer_pass_through_intact()
    {
        var output = new RecordingStream();
        using var transport = new FixedBufferTransport(new TStreamTransport(null, output, new TConfiguration()), bufferSize: 1024);
        var payload = Enumerable.Range(0, 5000).Select(i => (byte)i).ToArray();
        await transport.WriteAsync(new byte[] { 1, 2, 3 }, default);
        await transport.WriteAsync(payload, default);
        await transport.FlushAsync(default);
        Assert.Equal([1, 2, 3, .. payload], output.ToArray());

        using var reader = new FixedBufferTransport(new TStreamTransport(new MemoryStream(output.ToArray()), null, new TConfiguration()), bufferSize: 1024);
        var back = new byte[5003];
        var read = await reader.ReadAllAsync(back, 0, back.Length, default);
        Assert.Equal(5003, read);
        Assert.Equal(output.ToArray(), back);
    }
}
