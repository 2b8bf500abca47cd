using System.Diagnostics;

namespace AdapterBench;

/// <summary>Figures of one cell of the table: one target at one number of concurrent clients.</summary>
internal sealed record CellResult(
    string Target,
    int Clients,
    long Calls,
    double Seconds,
    double P50Us,
    double P99Us,
    long MinCallsPerClient,
    long MaxCallsPerClient,
    int FailedClients,
    long FailedSteps,
    double AllocatedBytesPerStep,
    int Gen0Collections,
    int Gen2Collections,
    double CpuUsPerStep)
{
    public double StepsPerSecond => Calls / Seconds;

    /// <summary>Every client completed calls in the measured window and none failed.</summary>
    public bool AllServed => FailedClients == 0 && MinCallsPerClient > 0;
}

/// <summary>Drives concurrent clients in closed loops (each sends its next call when the reply arrives) and measures.</summary>
internal static class LoadRun
{
    public static async Task<CellResult> RunAsync(string target, IReadOnlyList<IBenchClient> clients, TimeSpan warmup, TimeSpan duration, Func<long>? failedSteps = null)
    {
        var count = clients.Count;
        var samples = new long[count][];
        var sampleCounts = new long[count];
        var finished = new long[count];
        var failures = new Exception?[count];
        var go = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        long warmEnd = 0;
        long end = 0;

        // Sized for the fastest loop seen so far (raw echo alone, ~30k/s) so the hot loop never grows a list.
        var capacity = (int)Math.Min(int.MaxValue / 2, Math.Max(1024, 40_000 * duration.TotalSeconds / Math.Max(1, count / 2)));
        var loops = new Task[count];
        for (var i = 0; i < count; i++)
        {
            var index = i;
            loops[i] = Task.Run(async () =>
            {
                var client = clients[index];
                var own = new long[capacity];
                var n = 0L;
                await go.Task.ConfigureAwait(false);
                try
                {
                    while (Stopwatch.GetTimestamp() < warmEnd)
                    {
                        await client.StepAsync().ConfigureAwait(false);
                    }

                    while (true)
                    {
                        var started = Stopwatch.GetTimestamp();
                        if (started >= end)
                        {
                            break;
                        }

                        await client.StepAsync().ConfigureAwait(false);
                        var elapsed = Stopwatch.GetTimestamp() - started;
                        if (n == own.Length)
                        {
                            Array.Resize(ref own, own.Length * 2);
                        }

                        own[n++] = elapsed;
                    }
                }
                catch (Exception e)
                {
                    failures[index] = e;
                }

                finished[index] = Stopwatch.GetTimestamp();
                samples[index] = own;
                sampleCounts[index] = n;
            });
        }

        // Settle the heap the setup left behind, so the first cell's figures do not pay for it.
        GC.Collect();
        GC.WaitForPendingFinalizers();
        var failedBefore = failedSteps?.Invoke() ?? 0;
        var now = Stopwatch.GetTimestamp();
        warmEnd = now + (long)(warmup.TotalSeconds * Stopwatch.Frequency);
        end = warmEnd + (long)(duration.TotalSeconds * Stopwatch.Frequency);
        go.SetResult();

        // Allocation and GC counts over the measured window only (process-wide: clients and in-process server together).
        while (Stopwatch.GetTimestamp() < warmEnd)
        {
            await Task.Delay(TimeSpan.FromMilliseconds(20)).ConfigureAwait(false);
        }

        var allocatedBefore = GC.GetTotalAllocatedBytes(precise: false);
        var gen0Before = GC.CollectionCount(0);
        var gen2Before = GC.CollectionCount(2);
        // CPU time of this process per step: far less disturbed by other load on the machine than wall-clock latency.
        var cpuBefore = System.Diagnostics.Process.GetCurrentProcess().TotalProcessorTime;
        await Task.WhenAll(loops).ConfigureAwait(false);
        var cpu = System.Diagnostics.Process.GetCurrentProcess().TotalProcessorTime - cpuBefore;
        var allocated = GC.GetTotalAllocatedBytes(precise: false) - allocatedBefore;
        var gen0 = GC.CollectionCount(0) - gen0Before;
        var gen2 = GC.CollectionCount(2) - gen2Before;

        var total = sampleCounts.Sum();
        var all = new long[total];
        var at = 0L;
        for (var i = 0; i < count; i++)
        {
            Array.Copy(samples[i], 0, all, at, sampleCounts[i]);
            at += sampleCounts[i];
        }

        Array.Sort(all);
        var seconds = (finished.Max() - warmEnd) / (double)Stopwatch.Frequency;
        foreach (var failure in failures.Where(f => f != null))
        {
            Console.Error.WriteLine($"  {target}: a client failed: {failure!.GetType().Name}: {failure.Message}");
        }

        return new CellResult(
            target,
            count,
            total,
            seconds,
            Percentile(all, 0.50),
            Percentile(all, 0.99),
            sampleCounts.Min(),
            sampleCounts.Max(),
            failures.Count(f => f != null),
            (failedSteps?.Invoke() ?? 0) - failedBefore,
            total == 0 ? 0 : allocated / (double)total,
            gen0,
            gen2,
            total == 0 ? 0 : cpu.TotalMicroseconds / total);
    }

    /// <summary>Nearest-rank percentile of sorted Stopwatch tick samples, in microseconds.</summary>
    private static double Percentile(long[] sorted, double p)
    {
        if (sorted.Length == 0)
        {
            return double.NaN;
        }

        var rank = (int)Math.Ceiling(p * sorted.Length) - 1;
        return sorted[Math.Clamp(rank, 0, sorted.Length - 1)] * 1e6 / Stopwatch.Frequency;
    }
}
