using System.Diagnostics;
using System.Reflection;
using System.Runtime.Loader;

namespace BlendReach.TableBuilder;

/// <summary>Usage: BlendReach.TableBuilder path/to/BlendReach.dll clipsFolder output.csv</summary>
internal static class Program
{
    public static int Main(string[] args)
    {
        if (args.Length != 3)
        {
            Console.Error.WriteLine("usage: BlendReach.TableBuilder <BlendReach.dll> <clips folder> <output.csv>");
            return 2;
        }

        // Its own context, so the assembly is loaded from the given path even though a BlendReach.dll may sit next to
        // this runner; everything it references (MMICSharp, CsvHelper, ...) falls through to the default context.
        var assemblyPath = Path.GetFullPath(args[0]);
        var context = new AssemblyLoadContext("BlendReach");
        var assembly = context.LoadFromAssemblyPath(assemblyPath);
        var builder = assembly.GetType("MMUs.BlendReach.ReachTableBuilder", throwOnError: true)!;
        var build = builder.GetMethod("BuildFromClips", BindingFlags.Public | BindingFlags.Static, [typeof(string), typeof(string)])
            ?? throw new MissingMethodException("MMUs.BlendReach.ReachTableBuilder", "BuildFromClips");
        var watch = Stopwatch.StartNew();
        try
        {
            build.Invoke(null, [args[1], args[2]]);
        }
        catch (TargetInvocationException e) when (e.InnerException is not null)
        {
            Console.Error.WriteLine($"BlendReach.TableBuilder: error: could not sample the reach table from {args[1]}: {e.InnerException.Message}");
            return 1;
        }

        Console.WriteLine($"BlendReach lookup table -> {args[2]} ({watch.Elapsed.TotalSeconds:F2} s)");
        return 0;
    }
}
