using System.CommandLine;
using AdapterBench;

var duration = new Option<int>("--duration") { Description = "Measured seconds per cell (target × clients).", DefaultValueFactory = _ => 5 };
var warmup = new Option<int>("--warmup") { Description = "Unmeasured seconds before each cell (JIT, tiering, connection buffers).", DefaultValueFactory = _ => 1 };
var clients = new Option<string>("--clients") { Description = "Comma-separated numbers of concurrent clients.", DefaultValueFactory = _ => "1,4,16,64" };
var targets = new Option<string>("--targets")
{
    Description = "Comma-separated targets: raw (TCP echo of the same bytes), thrift (bare Thrift echo), adapter (default step budget), adapter-inline (StepBudget = infinite: the MMU runs on the connection's thread).",
    DefaultValueFactory = _ => "raw,thrift,adapter,adapter-inline",
};
var repeat = new Option<int>("--repeat") { Description = "Run the whole table this many times and report medians (single runs on a shared machine are noisy).", DefaultValueFactory = _ => 1 };
var soak = new Option<int>("--soak") { Description = "Instead of the table: run the adapter as its own process for this many seconds and sample its memory every second (0 = no soak).", DefaultValueFactory = _ => 0 };
var soakClients = new Option<int>("--soak-clients") { Description = "Concurrent clients during the soak.", DefaultValueFactory = _ => 16 };
var output = new Option<FileInfo?>("--out") { Description = "Markdown report; defaults to artifacts/bench/adapter.md (soak: artifacts/bench/soak.md) in the repository." };
var mmus = new Option<DirectoryInfo?>("--mmus") { Description = "MMU root holding the Scripted fixture; defaults to artifacts/<configuration>/fixtures/mmus in the repository." };
var profile = new Option<bool>("--codec-profile") { Description = "Instead of the table: time the Thrift encode/decode steps of one DoStep on memory buffers (no sockets)." };
var adapterDll = new Option<FileInfo?>("--adapter-dll") { Description = "MMIAdapterCSharp.dll to run for the soak; defaults to src/Adapter.CSharp's build output." };

var root = new RootCommand("DoStep round trips over loopback: raw TCP echo, bare Thrift echo and the C# adapter at 1/4/16/64 clients; or a memory soak of the adapter process.");
foreach (var option in new Option[] { duration, warmup, clients, targets, repeat, soak, soakClients, output, mmus, adapterDll, profile })
{
    root.Options.Add(option);
}

root.SetAction((parse, cancel) =>
{
    var settings = new BenchSettings(
        TimeSpan.FromSeconds(parse.GetValue(duration)),
        TimeSpan.FromSeconds(parse.GetValue(warmup)),
        [.. parse.GetValue(clients)!.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries).Select(int.Parse)],
        [.. parse.GetValue(targets)!.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries)],
        Math.Max(1, parse.GetValue(repeat)),
        parse.GetValue(soak),
        parse.GetValue(soakClients),
        parse.GetValue(output),
        parse.GetValue(mmus),
        parse.GetValue(adapterDll),
        "dotnet run -c Release --project bench/Adapter.Bench -- " + string.Join(' ', args));
    return parse.GetValue(profile) ? CodecProfile.RunAsync(settings) : settings.SoakSeconds > 0 ? Soak.RunAsync(settings) : Matrix.RunAsync(settings);
});
return await root.Parse(args).InvokeAsync();
