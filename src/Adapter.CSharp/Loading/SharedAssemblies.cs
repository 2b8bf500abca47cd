using System.Reflection;
using System.Runtime.Loader;
using MMICSharp.Common;
using MMIStandard;

namespace MMIAdapterCSharp.Loading;

/// <summary>
/// The names of the assemblies every MMU shares with the adapter: the contract (MMIStandard, MMICSharp, Thrift) and
/// everything they depend on. An MMU's load context defers these to the host, so an <see cref="IMotionModelUnitDev"/>
/// made in an MMU's context is the host's type and casts hold.
/// </summary>
internal static class SharedAssemblies
{
    private static readonly Lazy<IReadOnlySet<string>> LazyNames = new(Compute);

    /// <summary>Simple names, compared case-insensitively.</summary>
    public static IReadOnlySet<string> Names => LazyNames.Value;

    private static IReadOnlySet<string> Compute()
    {
        var names = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
        var pending = new Stack<Assembly>([typeof(MMUBase).Assembly, typeof(MInstruction).Assembly, typeof(Thrift.TApplicationException).Assembly]);
        while (pending.Count > 0)
        {
            var assembly = pending.Pop();
            if (assembly.GetName().Name is not { } name || !names.Add(name))
            {
                continue;
            }

            foreach (var reference in assembly.GetReferencedAssemblies())
            {
                if (reference.Name is null || names.Contains(reference.Name))
                {
                    continue;
                }

                try
                {
                    pending.Push(AssemblyLoadContext.Default.LoadFromAssemblyName(reference));
                }
                catch (Exception e) when (e is FileNotFoundException or FileLoadException or BadImageFormatException)
                {
                    // A reference the host itself cannot load is never used by the contract at run time; share its name anyway
                    // so an MMU cannot slip in a second copy of it.
                    names.Add(reference.Name);
                }
            }
        }

        return names;
    }
}
