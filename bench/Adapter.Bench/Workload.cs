using MMICSharp.Common;
using MMIStandard;
using Thrift;
using Thrift.Protocol;
using Thrift.Transport.Client;

namespace AdapterBench;

/// <summary>What every client sends: a DoStep with a full-body posture of the default avatar.</summary>
internal static class Workload
{
    /// <summary>ID of the test fixture MMU that echoes the posture (value [0] = step count).</summary>
    public const string MmuId = "fixtures.mmi.net:Scripted/1.0";

    /// <summary>The simulation time step every client sends (30 fps, as a co-simulator would).</summary>
    public const double TimeStep = 1 / 30.0;

    public static string SessionId(string run, int client) => $"bench-scene-{run}-{client}:avatar-{client}";

    public static string AvatarId(int client) => $"avatar-{client}";

    /// <summary>The zero posture of the default avatar, as a co-simulator sends it in every DoStep.</summary>
    public static MSimulationState State(string avatarId)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(DefaultAvatar.Create(avatarId));
        var posture = skeleton.GetCurrentPostureValues(avatarId);
        return new MSimulationState(posture, posture);
    }

    /// <summary>
    /// The exact bytes of one DoStep call and of the bare echo's reply to it, so the raw TCP echo moves the same number
    /// of bytes each way as the Thrift measurements without any Thrift code on the path.
    /// </summary>
    public static async Task<(byte[] Request, byte[] Reply)> SerializedRoundTripAsync()
    {
        var configuration = new TConfiguration();
        using var requestBuffer = new TMemoryBufferTransport(configuration);
        using (var writer = new MMIAdapter.Client(new TCompactProtocol(requestBuffer)))
        {
            await writer.send_DoStep(TimeStep, State(AvatarId(0)), MmuId, SessionId("0", 0)).ConfigureAwait(false);
        }

        var request = requestBuffer.GetBuffer();

        // The reply is produced by the same processor and handler the bare Thrift echo server runs.
        using var input = new TMemoryBufferTransport(request, configuration);
        using var replyBuffer = new TMemoryBufferTransport(configuration);
        var processor = new MMIAdapter.AsyncProcessor(new EchoService());
        if (!await processor.ProcessAsync(new TCompactProtocol(input), new TCompactProtocol(replyBuffer)).ConfigureAwait(false))
        {
            throw new InvalidOperationException("The echo processor did not answer the serialized DoStep call.");
        }

        return (request, replyBuffer.GetBuffer());
    }

    /// <summary>Size of a result struct in the compact protocol, to show how much more the adapter's reply carries.</summary>
    public static async Task<int> SerializedSizeAsync(MSimulationResult result)
    {
        using var buffer = new TMemoryBufferTransport(new TConfiguration());
        await result.WriteAsync(new TCompactProtocol(buffer), CancellationToken.None).ConfigureAwait(false);
        return buffer.GetBuffer().Length;
    }
}
