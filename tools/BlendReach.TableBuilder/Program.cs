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

        var assemblyPath = Path.GetFullPath(args[0]);
        var resolver = new AssemblyDependencyResolver(assemblyPath);
        var context = new AssemblyLoadContext("BlendReach");
        context.Resolving += (ctx, name) => resolver.ResolveAssemblyToPath(name) is { } path ? ctx.LoadFromAssemblyPath(path) : null;
        var assembly = context.LoadFromAssemblyPath(assemblyPath);
        var builder = assembly.GetType("MMUs.BlendReach.ReachTableBuilder", throwOnError: true)!;
        var build = builder.GetMethod("BuildFromClips", BindingFlags.Public | BindingFlags.Static, [typeof(string), typeof(string)])
            ?? throw new MissingMethodException("MMUs.BlendReach.ReachTableBuilder", "BuildFromClips");
        var watch = Stopwatch.StartNew();
        build.Invoke(null, [args[1], args[2]]);
        Console.WriteLine($"BlendReach lookup table -> {args[2]} ({watch.Elapsed.TotalSeconds:F2} s)");
        return 0;
    }
}
