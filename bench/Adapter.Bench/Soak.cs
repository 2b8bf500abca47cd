using System.Diagnostics;
using System.Globalization;
using System.Text;
using System.Text.RegularExpressions;

namespace AdapterBench;

/// <summary>
/// Runs the adapter as its own process (so its memory is not mixed with the load generator's), drives it with
/// concurrent clients and samples its resident memory every second.
/// </summary>
internal static class Soak
{
    private const int WindowSeconds = 10;

    // The adapter's start line, "Adapter <id> serves <n> MMUs on <host>:<port>.", with the port it actually bound.
    private static readonly Regex Serving = new(@"serves \d+ MMUs on [^\s:]+:(?<port>\d+)\.", RegexOptions.CultureInvariant | RegexOptions.ExplicitCapture, TimeSpan.FromSeconds(1));

    [System.Runtime.InteropServices.StructLayout(System.Runtime.InteropServices.LayoutKind.Auto)]
    private readonly record struct Sample(double Second, long WorkingSet, long RssAnon);

    public static async Task<int> RunAsync(BenchSettings settings)
    {
        var dll = settings.AdapterDll?.FullName ?? FindAdapterDll(settings.RepositoryRoot);
        if (dll == null)
        {
            Console.Error.WriteLine("MMIAdapterCSharp.dll with its runtimeconfig.json was not found; pass --adapter-dll.");
            return 2;
        }

        // Port 0: the adapter binds a free port itself and names it in its start line (an Information entry; the
        // adapter logs little else at that level: a line per session and per connection that fails).
        var start = new ProcessStartInfo("dotnet") { UseShellExecute = false, RedirectStandardOutput = true, RedirectStandardError = true };
        foreach (var argument in new[] { dll, "-a", "127.0.0.1:0", "-m", settings.MmuRoot, "--no-register", "--log-level", "Information" })
        {
            start.ArgumentList.Add(argument);
        }

        Console.WriteLine($"Machine: {BenchSettings.Machine()}");
        Console.WriteLine($"Adapter process: dotnet {string.Join(' ', start.ArgumentList)}");
        using var adapter = Process.Start(start) ?? throw new InvalidOperationException("dotnet did not start.");
        var log = new StringBuilder();
        var listening = new TaskCompletionSource<int>(TaskCreationOptions.RunContinuationsAsynchronously);
        adapter.OutputDataReceived += (_, e) =>
        {
            if (e.Data == null)
            {
                listening.TrySetException(new InvalidOperationException("The adapter ended its output before it listened."));
                return;
            }

            lock (log)
            {
                log.AppendLine(e.Data);
            }

            if (Serving.Match(e.Data) is { Success: true } serving)
            {
                listening.TrySetResult(int.Parse(serving.Groups["port"].Value, CultureInfo.InvariantCulture));
            }
        };
        adapter.ErrorDataReceived += (_, e) => { if (e.Data != null) { lock (log) { log.AppendLine(e.Data); } } };
        adapter.BeginOutputReadLine();
        adapter.BeginErrorReadLine();
        try
        {
            var port = await listening.Task.WaitAsync(TimeSpan.FromSeconds(60)).ConfigureAwait(false);
            var clients = await Task.WhenAll(Enumerable.Range(0, settings.SoakClients).Select(i => ThriftDoStepClient.ConnectAdapterAsync(port, "soak", i))).ConfigureAwait(false);
            var warmup = TimeSpan.FromSeconds(Math.Max(5, settings.Warmup.TotalSeconds));
            var duration = TimeSpan.FromSeconds(settings.SoakSeconds);
            var samples = new List<Sample>();
            using var stop = new CancellationTokenSource();
            var sampler = Task.Run(async () =>
            {
                // Sampling starts after the warm-up: JIT, tiering and connection buffers settle in the first seconds and
                // are not what "flat over a run" asks about.
                await Task.Delay(warmup).ConfigureAwait(false);
                var origin = Stopwatch.GetTimestamp();
                using var timer = new PeriodicTimer(TimeSpan.FromSeconds(1));
                while (!stop.IsCancellationRequested && samples.Count < settings.SoakSeconds)
                {
                    if (!await timer.WaitForNextTickAsync().ConfigureAwait(false))
                    {
                        break;
                    }

                    adapter.Refresh();
                    samples.Add(new Sample(Stopwatch.GetElapsedTime(origin).TotalSeconds, adapter.WorkingSet64, RssAnon(adapter.Id)));
                }
            });
            var cell = await LoadRun.RunAsync("adapter process", clients, warmup, duration, () => clients.Sum(c => ((ThriftDoStepClient)c).FailedSteps)).ConfigureAwait(false);
            await stop.CancelAsync().ConfigureAwait(false);
            await sampler.ConfigureAwait(false);
            foreach (var client in clients)
            {
                await ((ThriftDoStepClient)client).CloseSessionAsync().ConfigureAwait(false);
                await client.DisposeAsync().ConfigureAwait(false);
            }

            var report = Report(settings, cell, samples, start);
            Console.WriteLine();
            Console.WriteLine(report);
            var path = settings.OutputPath("soak.md");
            Directory.CreateDirectory(Path.GetDirectoryName(path)!);
            await File.WriteAllTextAsync(path, report).ConfigureAwait(false);
            await File.WriteAllLinesAsync(Path.ChangeExtension(path, ".csv"),
                ["second,working_set_bytes,rss_anon_bytes", .. samples.Select(s => string.Create(CultureInfo.InvariantCulture, $"{s.Second:0.00},{s.WorkingSet},{s.RssAnon}"))]).ConfigureAwait(false);
            Console.WriteLine($"Written to {path} (samples in {Path.ChangeExtension(path, ".csv")}).");
            return cell.AllServed && cell.FailedSteps == 0 && Math.Abs(Change(samples, s => s.WorkingSet)) <= 10 ? 0 : 1;
        }
        finally
        {
            await StopAsync(adapter).ConfigureAwait(false);
            string text;
            lock (log)
            {
                text = log.ToString();
            }

            if (text.Length > 0)
            {
                Console.WriteLine("Adapter output:");
                Console.WriteLine(text);
            }
        }
    }

    private static string Report(BenchSettings settings, CellResult cell, List<Sample> samples, ProcessStartInfo start)
    {
        var c = CultureInfo.InvariantCulture;
        static double Mb(double bytes) => bytes / (1024 * 1024);
        var md = new StringBuilder();
        md.AppendLine(c, $"# Adapter memory soak ({DateTime.UtcNow:yyyy-MM-dd HH:mm} UTC)");
        md.AppendLine();
        md.AppendLine(c, $"- Machine: {BenchSettings.Machine()}");
        md.AppendLine(c, $"- Command: `{settings.Command}`");
        md.AppendLine(c, $"- Adapter process: `dotnet {Path.GetFileName(start.ArgumentList[0])} {string.Join(' ', start.ArgumentList.Skip(1).Select(a => a.Contains(' ') ? $"\"{a}\"" : a))}`");
        md.AppendLine(c, $"- {cell.Clients} clients, {cell.Seconds:0} s measured after a warm-up; resident memory of the adapter process sampled every second ({samples.Count} samples).");
        md.AppendLine();
        md.AppendLine("| | first 10 s avg MiB | last 10 s avg MiB | change | min MiB | max MiB |");
        md.AppendLine("| --- | ---: | ---: | ---: | ---: | ---: |");
        foreach (var (name, pick) in new (string, Func<Sample, long>)[] { ("working set (RSS)", s => s.WorkingSet), ("anonymous RSS (heaps)", s => s.RssAnon) })
        {
            var first = samples.Take(WindowSeconds).Average(s => (double)pick(s));
            var last = samples.TakeLast(WindowSeconds).Average(s => (double)pick(s));
            md.AppendLine(c, $"| {name} | {Mb(first):0.0} | {Mb(last):0.0} | {Change(samples, pick):+0.0;-0.0}% | {Mb(samples.Min(pick)):0.0} | {Mb(samples.Max(pick)):0.0} |");
        }

        md.AppendLine();
        md.AppendLine(c, $"- Throughput during the soak: {cell.StepsPerSecond:N0} DoStep/s, p50 {cell.P50Us:N1} µs, p99 {cell.P99Us:N1} µs; clients served: {(cell.AllServed ? "all" : "NOT all")} ({cell.MinCallsPerClient:N0}–{cell.MaxCallsPerClient:N0} calls each), failed steps {cell.FailedSteps}.");
        var change = Change(samples, s => s.WorkingSet);
        md.AppendLine(c, $"- Memory flat (±10%) over the run — {(Math.Abs(change) <= 10 ? "met" : "missed")} (working set {change:+0.0;-0.0}% first 10 s vs last 10 s).");
        return md.ToString();
    }

    private static double Change(List<Sample> samples, Func<Sample, long> pick)
    {
        var first = samples.Take(WindowSeconds).Average(s => (double)pick(s));
        var last = samples.TakeLast(WindowSeconds).Average(s => (double)pick(s));
        return (last - first) / first * 100;
    }

    /// <summary>RssAnon from /proc: resident anonymous memory, i.e. GC heap and native heaps without the mapped dlls.</summary>
    private static long RssAnon(int pid)
    {
        var path = $"/proc/{pid}/status";
        if (!File.Exists(path))
        {
            return 0;
        }

        var line = File.ReadLines(path).FirstOrDefault(l => l.StartsWith("RssAnon:", StringComparison.Ordinal));
        return line == null ? 0 : long.Parse(line.Split(' ', StringSplitOptions.RemoveEmptyEntries)[1], CultureInfo.InvariantCulture) * 1024;
    }

    /// <summary>The adapter dll next to this program runs only with its own runtimeconfig; else the adapter's build output.</summary>
    private static string? FindAdapterDll(string repositoryRoot)
    {
        var candidates = new List<string>();
        foreach (var configuration in new[] { BenchSettings.Configuration, "Release", "Debug" })
        {
            candidates.Add(Path.Combine(repositoryRoot, "src", "Adapter.CSharp", "bin", configuration, "net10.0", "MMIAdapterCSharp.dll"));
        }

        return candidates.FirstOrDefault(p => File.Exists(p) && File.Exists(Path.ChangeExtension(p, ".runtimeconfig.json")));
    }

    /// <summary>SIGTERM first so the adapter closes its sessions and removes its shadow copies; kill only if it hangs.</summary>
    private static async Task StopAsync(Process adapter)
    {
        if (adapter.HasExited)
        {
            return;
        }

        using (var term = Process.Start("kill", ["-TERM", adapter.Id.ToString(CultureInfo.InvariantCulture)]))
        {
            await term.WaitForExitAsync().ConfigureAwait(false);
        }

        using var grace = new CancellationTokenSource(TimeSpan.FromSeconds(10));
        try
        {
            await adapter.WaitForExitAsync(grace.Token).ConfigureAwait(false);
        }
        catch (OperationCanceledException)
        {
            adapter.Kill(entireProcessTree: true);
        }
    }
}
