using System.Reflection;
using System.Runtime.Loader;
using MMICSharp.Common;
using MMIStandard;

namespace MMIPackaging;

/// <summary>
/// The assemblies that make up the MMI contract between an MMU and its host. The host (adapter) supplies them; an MMU
/// package must not carry its own copies, because a second copy would load a second set of MMIStandard types and the
/// host's casts of the MMU to <c>MotionModelUnit.Iface</c> and of its structs would fail.
/// </summary>
/// <remarks>Used by <see cref="MmuPackage"/> to refuse such packages and by <see cref="MmuLoadContext"/> to share these
/// assemblies from the host.</remarks>
public static class ContractAssemblies
{
    private static readonly Lazy<IReadOnlySet<string>> LazySharedNames = new(ComputeSharedNames);

    /// <summary>File names of the contract assemblies: <c>MMIStandard.dll</c>, <c>MMICSharp.dll</c>, <c>Thrift.dll</c>. Compare them case-insensitively.</summary>
    public static IReadOnlyList<string> FileNames { get; } = ["MMIStandard.dll", "MMICSharp.dll", "Thrift.dll"];

    /// <summary>Assembly names (file names without extension) of the contract assemblies, for an AssemblyLoadContext that resolves them from the host.</summary>
    public static IReadOnlyList<string> AssemblyNames { get; } = FileNames.Select(Path.GetFileNameWithoutExtension).ToArray()!;

    /// <summary>
    /// Simple names (case-insensitive) of the contract assemblies and everything they depend on, as this process loads
    /// them: what an MMU's load context leaves to the host.
    /// </summary>
    public static IReadOnlySet<string> SharedAssemblyNames => LazySharedNames.Value;

    /// <summary>Whether a path or file name names one of the contract assemblies (case-insensitive; any folder; <c>/</c> or <c>\</c>).</summary>
    /// <param name="pathOrFileName">A file name, relative path or zip entry name.</param>
    /// <returns><see langword="true"/> for, e.g., <c>lib/thrift.DLL</c>.</returns>
    public static bool IsContractAssembly(string pathOrFileName)
    {
        ArgumentNullException.ThrowIfNull(pathOrFileName);
        var name = pathOrFileName.Replace('\\', '/');
        name = name[(name.LastIndexOf('/') + 1)..];
        return FileNames.Contains(name, StringComparer.OrdinalIgnoreCase);
    }

    private static IReadOnlySet<string> ComputeSharedNames()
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
