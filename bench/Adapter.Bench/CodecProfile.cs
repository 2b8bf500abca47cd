using System.Diagnostics;
using System.Reflection;
using MMIHosting.Adapter;
using MMIStandard;
using Thrift;
using Thrift.Protocol;
using Thrift.Transport.Client;

namespace AdapterBench;

/// <summary>
/// Where a Thrift round trip spends its CPU without any socket: the three codec steps of one DoStep (client encodes the
/// call, server decodes it and encodes the echo reply, client decodes the reply), each timed alone on memory buffers.
/// </summary>
internal static class CodecProfile
{
    public static async Task<int> RunAsync(BenchSettings settings)
    {
        var (request, reply) = await Workload.SerializedRoundTripAsync().ConfigureAwait(false);
        var configuration = new TConfiguration();
        var state = Workload.State(Workload.AvatarId(0));
        var session = Workload.SessionId("0", 0);
        var processor = new MMIAdapter.AsyncProcessor(new EchoService());
        var seconds = Math.Max(1, settings.Duration.TotalSeconds / 2);
        Console.WriteLine($"Machine: {BenchSettings.Machine()}");
        Console.WriteLine($"In-memory codec cost of one DoStep (request {request.Length} B, reply {reply.Length} B), {seconds:0} s each, CPU µs per operation:");

        var encodeCall = await TimeAsync(seconds, async () =>
        {
            using var buffer = new TMemoryBufferTransport(configuration);
            using var client = new MMIAdapter.Client(new TCompactProtocol(buffer));
            await client.send_DoStep(Workload.TimeStep, state, Workload.MmuId, session).ConfigureAwait(false);
        }).ConfigureAwait(false);
        var serve = await TimeAsync(seconds, async () =>
        {
            using var input = new TMemoryBufferTransport(request, configuration);
            using var output = new TMemoryBufferTransport(configuration);
            await processor.ProcessAsync(new TCompactProtocol(input), new TCompactProtocol(output)).ConfigureAwait(false);
        }).ConfigureAwait(false);
        var decodeReply = await TimeAsync(seconds, async () =>
        {
            using var input = new TMemoryBufferTransport(reply, configuration);
            using var client = new MMIAdapter.Client(new TCompactProtocol(input));
            await client.recv_DoStep().ConfigureAwait(false);
        }).ConfigureAwait(false);

        var adapterOptions = new AdapterOptions { Address = new MIPAddress("127.0.0.1", 0), MmuRoots = [settings.MmuRoot], Register = false };
        var served = new List<(string Name, (double Cpu, double Bytes) Cost)>();
        foreach (var (name, options) in new[] { ("server decodes + adapter steps the MMU + encodes (step budget 2 s)", adapterOptions), ("same, StepBudget = infinite (inline)", adapterOptions with { StepBudget = Timeout.InfiniteTimeSpan }) })
        {
            await using var host = AdapterHost.Start(options);
            // The session is set up over a socket like every client's; only the measured DoSteps bypass it.
            await using var setup = (ThriftDoStepClient)await ThriftDoStepClient.ConnectAdapterAsync(host.Address.Port, "0", 0).ConfigureAwait(false);
            // AdapterHost.Service is internal; reflection reaches the handler so the adapter's own cost can be timed
            // with the same processor and buffers as the echo, without socket noise.
            var service = (MMIAdapter.IAsync)typeof(AdapterHost).GetProperty("Service", BindingFlags.NonPublic | BindingFlags.Instance)!.GetValue(host)!;
            var adapterProcessor = new MMIAdapter.AsyncProcessor(service);
            served.Add((name, await TimeAsync(seconds, async () =>
            {
                using var input = new TMemoryBufferTransport(request, configuration);
                using var output = new TMemoryBufferTransport(configuration);
                await adapterProcessor.ProcessAsync(new TCompactProtocol(input), new TCompactProtocol(output)).ConfigureAwait(false);
            }).ConfigureAwait(false)));
            await setup.CloseSessionAsync().ConfigureAwait(false);
        }

        Console.WriteLine($"  client encodes the call          {encodeCall.Cpu,7:N1} µs  {encodeCall.Bytes,7:N0} B allocated");
        Console.WriteLine($"  server decodes + encodes echo    {serve.Cpu,7:N1} µs  {serve.Bytes,7:N0} B allocated");
        Console.WriteLine($"  client decodes the reply         {decodeReply.Cpu,7:N1} µs  {decodeReply.Bytes,7:N0} B allocated");
        Console.WriteLine($"  total per round trip             {encodeCall.Cpu + serve.Cpu + decodeReply.Cpu,7:N1} µs  {encodeCall.Bytes + serve.Bytes + decodeReply.Bytes,7:N0} B allocated");
        foreach (var (name, cost) in served)
        {
            Console.WriteLine($"  {name}: {cost.Cpu:N1} µs, {cost.Bytes:N0} B allocated (echo: {serve.Cpu:N1} µs, {serve.Bytes:N0} B)");
        }

        return 0;
    }

    private static async Task<(double Cpu, double Bytes)> TimeAsync(double seconds, Func<Task> operation)
    {
        var warm = Stopwatch.StartNew();
        while (warm.Elapsed.TotalSeconds < 1)
        {
            await operation().ConfigureAwait(false);
        }

        var process = Process.GetCurrentProcess();
        process.Refresh();
        var cpuBefore = process.TotalProcessorTime;
        var allocatedBefore = GC.GetTotalAllocatedBytes(precise: true);
        var runs = 0L;
        var clock = Stopwatch.StartNew();
        while (clock.Elapsed.TotalSeconds < seconds)
        {
            await operation().ConfigureAwait(false);
            runs++;
        }

        process.Refresh();
        var cpu = process.TotalProcessorTime - cpuBefore;
        var allocated = GC.GetTotalAllocatedBytes(precise: true) - allocatedBefore;
        return (cpu.TotalMicroseconds / runs, allocated / (double)runs);
    }
}
