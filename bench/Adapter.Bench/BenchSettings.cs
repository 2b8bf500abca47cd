using System.Runtime.InteropServices;

namespace AdapterBench;

/// <summary>The parsed command line.</summary>
internal sealed record BenchSettings(
    TimeSpan Duration,
    TimeSpan Warmup,
    IReadOnlyList<int> ClientCounts,
    IReadOnlyList<string> Targets,
    int Repeat,
    int SoakSeconds,
    int SoakClients,
    FileInfo? Output,
    DirectoryInfo? Mmus,
    FileInfo? AdapterDll,
    string Command)
{
    public string RepositoryRoot { get; } = FindRoot();

    public string MmuRoot => Mmus?.FullName ?? Path.Combine(RepositoryRoot, "artifacts", Configuration, "fixtures", "mmus");

    /// <summary>The configuration this program was built in; the fixture packages of the same build are used.</summary>
    public static string Configuration { get; } =
        typeof(BenchSettings).Assembly.GetCustomAttributes(typeof(System.Reflection.AssemblyConfigurationAttribute), false)
            .OfType<System.Reflection.AssemblyConfigurationAttribute>().FirstOrDefault()?.Configuration ?? "Release";

    public string OutputPath(string defaultName) => Output?.FullName ?? Path.Combine(RepositoryRoot, "artifacts", "bench", defaultName);

    /// <summary>The machine line of the report: the figures mean little without it.</summary>
    public static string Machine()
    {
        var cpu = "unknown CPU";
        if (File.Exists("/proc/cpuinfo"))
        {
            cpu = File.ReadLines("/proc/cpuinfo").FirstOrDefault(l => l.StartsWith("model name", StringComparison.Ordinal))?.Split(':', 2)[1].Trim() ?? cpu;
        }

        return $"{Environment.ProcessorCount} cores ({cpu}), {RuntimeInformation.OSDescription}, {RuntimeInformation.FrameworkDescription}, GC {(System.Runtime.GCSettings.IsServerGC ? "server" : "workstation")}";
    }

    private static string FindRoot()
    {
        for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
        {
            if (File.Exists(Path.Combine(dir.FullName, "MMI.sln")))
            {
                return dir.FullName;
            }
        }

        return Directory.GetCurrentDirectory();
    }
}
