using System.Globalization;
using System.Text;
using MMICSharp.Common.Communication;
using MMIHosting.Adapter;
using MMIHosting.Server;
using MMIStandard;
using Thrift.Transport.Client;

namespace AdapterBench;

/// <summary>The table: every target at every number of clients, in one process and one run.</summary>
internal static class Matrix
{
    public const string Raw = "raw";
    public const string Thrift = "thrift";
    public const string Adapter = "adapter";
    public const string AdapterInline = "adapter-inline";

    public static async Task<int> RunAsync(BenchSettings settings)
    {
        var unknown = settings.Targets.Except([Raw, Thrift, Adapter, AdapterInline], StringComparer.Ordinal).ToList();
        if (unknown.Count > 0)
        {
            Console.Error.WriteLine($"Unknown target(s): {string.Join(", ", unknown)}.");
            return 2;
        }

        if (!Directory.Exists(Path.Combine(settings.MmuRoot, "Scripted")))
        {
            Console.Error.WriteLine($"The Scripted fixture MMU is not in {settings.MmuRoot}; build bench/Adapter.Bench (it builds the fixture).");
            return 2;
        }

        var (request, reply) = await Workload.SerializedRoundTripAsync().ConfigureAwait(false);
        var posture = Workload.State(Workload.AvatarId(0)).Current.PostureData.Count;
        Console.WriteLine($"Machine: {BenchSettings.Machine()}");
        Console.WriteLine($"Posture: {posture} doubles; DoStep request {request.Length} B, bare echo reply {reply.Length} B.");

        await using var raw = new RawEchoServer(request.Length, reply);
        await using var thrift = new ThriftServer(new MMIAdapter.AsyncProcessor(new EchoService()));
        thrift.Start();
        var thriftPort = thrift.LocalEndpoint.Port;
        var noDelay = await ThriftConnectionNoDelayAsync(thriftPort).ConfigureAwait(false);
        Console.WriteLine($"A client socket opened as ThriftConnection.OpenAsync does has TcpClient.NoDelay = {noDelay}; the bench sets it to true itself for every target.");

        var adapterOptions = new AdapterOptions { Address = new MIPAddress("127.0.0.1", 0), MmuRoots = [settings.MmuRoot], Register = false };
        await using var adapter = AdapterHost.Start(adapterOptions);
        await using var adapterInline = AdapterHost.Start(adapterOptions with { StepBudget = Timeout.InfiniteTimeSpan });

        var runs = new List<List<CellResult>>();
        var adapterReplyBytes = 0;
        for (var repeat = 1; repeat <= settings.Repeat; repeat++)
        {
            Console.WriteLine($"Run {repeat} of {settings.Repeat}:");
            var results = new List<CellResult>();
            foreach (var count in settings.ClientCounts)
            {
                // All targets at one client count back to back, so a burst of other load on the machine hits them alike.
                foreach (var target in settings.Targets)
                {
                    CellResult cell;
                    switch (target)
                    {
                        case Raw:
                            cell = await MeasureAsync(target, count, settings, i => RawEchoClient.ConnectAsync(raw.Port, request, reply.Length)).ConfigureAwait(false);
                            break;
                        case Thrift:
                            cell = await MeasureAsync(target, count, settings, i => ThriftDoStepClient.ConnectEchoAsync(thriftPort, i)).ConfigureAwait(false);
                            break;
                        default:
                            var host = string.Equals(target, Adapter, StringComparison.Ordinal) ? adapter : adapterInline;
                            var run = $"{target}-{count}-{repeat}";
                            cell = await MeasureAsync(target, count, settings, i => ThriftDoStepClient.ConnectAdapterAsync(host.Address.Port, run, i)).ConfigureAwait(false);
                            if (adapterReplyBytes == 0)
                            {
                                adapterReplyBytes = await AdapterReplySizeAsync(host.Address.Port).ConfigureAwait(false);
                            }

                            break;
                    }

                    Console.WriteLine($"  {cell.Target,-15} {cell.Clients,3} clients: {cell.StepsPerSecond,9:N0} steps/s  p50 {cell.P50Us,7:N1} µs  p99 {cell.P99Us,8:N1} µs  calls/client {cell.MinCallsPerClient}–{cell.MaxCallsPerClient}  failed clients {cell.FailedClients} steps {cell.FailedSteps}  {cell.AllocatedBytesPerStep:N0} B/step  {cell.CpuUsPerStep:N1} CPU µs/step  gen0 {cell.Gen0Collections} gen2 {cell.Gen2Collections}");
                    results.Add(cell);
                }
            }

            runs.Add(results);
        }

        var report = Report(settings, runs, posture, request.Length, reply.Length, adapterReplyBytes, noDelay);
        Console.WriteLine();
        Console.WriteLine(report);
        var path = settings.OutputPath("adapter.md");
        Directory.CreateDirectory(Path.GetDirectoryName(path)!);
        await File.WriteAllTextAsync(path, report).ConfigureAwait(false);
        Console.WriteLine($"Written to {path}.");
        return runs.SelectMany(r => r).All(r => r.AllServed && r.FailedSteps == 0) ? 0 : 1;
    }

    private static async Task<CellResult> MeasureAsync(string target, int count, BenchSettings settings, Func<int, Task<IBenchClient>> connect)
    {
        // Connect and set up every client before the clock starts: setup is not what is measured.
        var clients = await Task.WhenAll(Enumerable.Range(0, count).Select(connect)).ConfigureAwait(false);
        try
        {
            Func<long>? failed = clients[0] is ThriftDoStepClient ? () => clients.Sum(c => ((ThriftDoStepClient)c).FailedSteps) : null;
            return await LoadRun.RunAsync(target, clients, settings.Warmup, settings.Duration, failed).ConfigureAwait(false);
        }
        finally
        {
            foreach (var client in clients)
            {
                if (target is Adapter or AdapterInline)
                {
                    try
                    {
                        await ((ThriftDoStepClient)client).CloseSessionAsync().ConfigureAwait(false);
                    }
                    catch (Exception e)
                    {
                        Console.Error.WriteLine($"  CloseSession failed: {e.Message}");
                    }
                }

                await client.DisposeAsync().ConfigureAwait(false);
            }
        }
    }

    /// <summary>Opens a client exactly as <see cref="ThriftConnection.OpenAsync"/> does and reports whether Nagle is off.</summary>
    private static async Task<bool> ThriftConnectionNoDelayAsync(int port)
    {
        using var socket = new TSocketTransport("127.0.0.1", port, connectClient: false, ThriftConnection.CreateConfiguration(), 5000);
        await socket.OpenAsync(CancellationToken.None).ConfigureAwait(false);
        return socket.TcpClient.NoDelay;
    }

    /// <summary>Size of the MSimulationResult the adapter returns (the Scripted MMU adds a LogData line and an empty event list).</summary>
    private static async Task<int> AdapterReplySizeAsync(int port)
    {
        await using var probe = (ThriftDoStepClient)await ThriftDoStepClient.ConnectAdapterAsync(port, "probe", 0).ConfigureAwait(false);
        var result = await probe.Client.DoStep(Workload.TimeStep, Workload.State(Workload.AvatarId(0)), Workload.MmuId, Workload.SessionId("probe", 0)).ConfigureAwait(false);
        await probe.CloseSessionAsync().ConfigureAwait(false);
        return await Workload.SerializedSizeAsync(result).ConfigureAwait(false);
    }

    /// <summary>One cell over all runs: medians, because single runs on a shared 2-core machine swing widely.</summary>
    private sealed record Summary(string Target, int Clients, double StepsPerSecond, double P50Us, double P99Us, double? Ratio, double? RatioMin, double? RatioMax,
        bool AllServed, long FewestCalls, long FailedSteps, double AllocatedBytesPerStep, double CpuUsPerStep);

    private static List<Summary> Summarize(List<List<CellResult>> runs)
    {
        var summaries = new List<Summary>();
        foreach (var first in runs[0])
        {
            var cells = runs.Select(run => run.First(r => string.Equals(r.Target, first.Target, StringComparison.Ordinal) && r.Clients == first.Clients)).ToList();
            var ratios = string.Equals(first.Target, Thrift
, StringComparison.Ordinal) ? []
                : runs.Select(run => (cell: run.First(r => string.Equals(r.Target, first.Target, StringComparison.Ordinal) && r.Clients == first.Clients), echo: run.FirstOrDefault(r => string.Equals(r.Target, Thrift, StringComparison.Ordinal) && r.Clients == first.Clients)))
                    .Where(x => x.echo != null).Select(x => x.cell.P50Us / x.echo!.P50Us).ToList();
            summaries.Add(new Summary(first.Target, first.Clients, Median(cells.Select(c => c.StepsPerSecond)), Median(cells.Select(c => c.P50Us)), Median(cells.Select(c => c.P99Us)),
                ratios.Count > 0 ? Median(ratios) : null, ratios.Count > 0 ? ratios.Min() : null, ratios.Count > 0 ? ratios.Max() : null,
                cells.All(c => c.AllServed), cells.Min(c => c.MinCallsPerClient), cells.Sum(c => c.FailedSteps),
                Median(cells.Select(c => c.AllocatedBytesPerStep)), Median(cells.Select(c => c.CpuUsPerStep))));
        }

        return summaries;
    }

    private static double Median(IEnumerable<double> values)
    {
        var sorted = values.Order().ToArray();
        return sorted.Length % 2 == 1 ? sorted[sorted.Length / 2] : (sorted[(sorted.Length / 2) - 1] + sorted[sorted.Length / 2]) / 2;
    }

    private static string Report(BenchSettings settings, List<List<CellResult>> runs, int posture, int requestBytes, int echoReplyBytes, int adapterReplyBytes, bool noDelay)
    {
        var c = CultureInfo.InvariantCulture;
        var summaries = Summarize(runs);
        var md = new StringBuilder();
        md.AppendLine(c, $"# Adapter benchmark ({DateTime.UtcNow:yyyy-MM-dd HH:mm} UTC)");
        md.AppendLine();
        md.AppendLine(c, $"- Machine: {BenchSettings.Machine()}; load average at the end: {LoadAverage()}");
        md.AppendLine(c, $"- Command: `{settings.Command}`");
        md.AppendLine(c, $"- {runs.Count} run(s); per cell {settings.Warmup.TotalSeconds:0} s warm-up, {settings.Duration.TotalSeconds:0} s measured; closed loop (each client sends its next DoStep when the reply arrives); one connection and, for the adapter, one session per client. Figures are medians over the runs; the ratio column gives the median and range of the per-run ratios.");
        md.AppendLine(c, $"- Payload: {posture} doubles in and out; DoStep call {requestBytes} B, bare echo reply message {echoReplyBytes} B{(adapterReplyBytes > 0 ? $", adapter's result struct {adapterReplyBytes} B (the Scripted MMU adds a LogData line and an empty event list)" : "")}.");
        md.AppendLine(c, $"- FixedBufferTransport 64 KiB (MMICSharp; wire-identical to TBufferedTransport) + TCompactProtocol both ends, TCP_NODELAY on both ends (a socket opened as `ThriftConnection.OpenAsync` does has NoDelay = {(noDelay ? "true" : "false")} too).");
        md.AppendLine("- Servers and clients in this one process; `alloc/step` and `CPU µs/step` (process CPU time over the measured window / steps) count both sides.");
        md.AppendLine();
        md.AppendLine("| target | clients | steps/s | p50 µs | p99 µs | p50 / bare Thrift echo | all clients served (fewest calls of one client) | alloc/step B | CPU µs/step |");
        md.AppendLine("| --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: |");
        foreach (var r in summaries)
        {
            var ratio = r.Ratio is { } median ? (runs.Count > 1 ? $"{median:0.00}× ({r.RatioMin:0.00}–{r.RatioMax:0.00})" : $"{median:0.00}×") : "";
            md.AppendLine(c, $"| {Describe(r.Target)} | {r.Clients} | {r.StepsPerSecond:N0} | {r.P50Us:N1} | {r.P99Us:N1} | {ratio} | {(r.AllServed ? "yes" : "NO")} ({r.FewestCalls:N0}){(r.FailedSteps > 0 ? $", {r.FailedSteps} failed steps" : "")} | {r.AllocatedBytesPerStep:N0} | {r.CpuUsPerStep:N1} |");
        }

        md.AppendLine();
        md.AppendLine("## Targets");
        md.AppendLine();
        foreach (var target in new[] { Adapter, AdapterInline }.Where(settings.Targets.Contains))
        {
            var rows = summaries.Where(r => string.Equals(r.Target, target, StringComparison.Ordinal) && r.Ratio != null).ToList();
            if (rows.Count > 0)
            {
                var worst = rows.MaxBy(r => r.Ratio!.Value)!;
                md.AppendLine(c, $"- {Describe(target)}: p50 ≤ 1.25× bare Thrift echo — {(worst.Ratio <= 1.25 ? "met" : "missed")} on the medians (worst {worst.Ratio:0.00}× at {worst.Clients} clients; {string.Join(", ", rows.Select(r => $"{r.Clients}: {r.Ratio:0.00}×"))}); single runs ranged {rows.Min(r => r.RatioMin):0.00}–{rows.Max(r => r.RatioMax):0.00}×");
            }

            var at16 = summaries.FirstOrDefault(r => string.Equals(r.Target, target, StringComparison.Ordinal) && r.Clients == 16);
            if (at16 != null)
            {
                var echo16 = summaries.FirstOrDefault(r => string.Equals(r.Target, Thrift, StringComparison.Ordinal) && r.Clients == 16);
                md.AppendLine(c, $"- {Describe(target)}: ≥ 10,000 DoStep/s at 16 clients — {(at16.StepsPerSecond >= 10_000 ? "met" : "missed")} ({at16.StepsPerSecond:N0}/s{(echo16 != null ? $"; the bare Thrift echo: {echo16.StepsPerSecond:N0}/s" : "")})");
            }

            var at64 = summaries.FirstOrDefault(r => string.Equals(r.Target, target, StringComparison.Ordinal) && r.Clients == 64);
            if (at64 != null)
            {
                md.AppendLine(c, $"- {Describe(target)}: 64 clients all served — {(at64.AllServed && at64.FailedSteps == 0 ? "met" : "missed")} (fewest calls of one client in any run: {at64.FewestCalls:N0})");
            }
        }

        if (runs.Count > 1)
        {
            md.AppendLine();
            md.AppendLine("## Each run");
            for (var i = 0; i < runs.Count; i++)
            {
                md.AppendLine();
                md.AppendLine(c, $"Run {i + 1}:");
                md.AppendLine();
                md.AppendLine("| target | clients | steps/s | p50 µs | p99 µs | p50 / echo | calls per client | CPU µs/step |");
                md.AppendLine("| --- | ---: | ---: | ---: | ---: | ---: | --- | ---: |");
                foreach (var r in runs[i])
                {
                    var echo = runs[i].FirstOrDefault(b => string.Equals(b.Target, Thrift, StringComparison.Ordinal) && b.Clients == r.Clients);
                    var ratio = echo == null || string.Equals(r.Target, Thrift, StringComparison.Ordinal) ? "" : (r.P50Us / echo.P50Us).ToString("0.00×", c);
                    md.AppendLine(c, $"| {Describe(r.Target)} | {r.Clients} | {r.StepsPerSecond:N0} | {r.P50Us:N1} | {r.P99Us:N1} | {ratio} | {r.MinCallsPerClient:N0}–{r.MaxCallsPerClient:N0}{(r.AllServed ? "" : $", {r.FailedClients} clients failed")} | {r.CpuUsPerStep:N1} |");
                }
            }
        }

        return md.ToString();
    }

    private static string LoadAverage() => File.Exists("/proc/loadavg") ? string.Join(' ', File.ReadAllText("/proc/loadavg").Split(' ').Take(3)) : "unknown";

    private static string Describe(string target) => target switch
    {
        Raw => "raw TCP echo",
        Thrift => "bare Thrift echo",
        Adapter => "adapter",
        AdapterInline => "adapter, StepBudget ∞ (inline)",
        _ => target,
    };
}
