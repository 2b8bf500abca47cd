using System.Reflection;
using System.Runtime.Loader;

namespace MMIPackaging;

/// <summary>
/// The collectible load context of one MMU package: the MMU's own assemblies and private dependencies resolve from its
/// folder (through its <c>.deps.json</c> where present), the shared contract (<see cref="ContractAssemblies.SharedAssemblyNames"/>)
/// from the host, so an <c>IMotionModelUnitDev</c> made in the context is the host's type and casts hold.
/// </summary>
/// <remarks>Used by the C# adapter to serve MMUs and by the build tool and <c>mmi validate</c> to inspect them; call
/// <see cref="AssemblyLoadContext.Unload"/> when no instance of the MMU is referenced any more.</remarks>
public sealed class MmuLoadContext : AssemblyLoadContext
{
    private readonly AssemblyDependencyResolver _resolver;
    private readonly string _folder;
    private readonly IReadOnlySet<string> _shared;

    /// <summary>Creates the context for the MMU assembly at <paramref name="mainAssemblyPath"/>.</summary>
    /// <param name="name">A name for diagnostics (it appears in <see cref="AssemblyLoadContext.All"/>).</param>
    /// <param name="mainAssemblyPath">The MMU's dll; its folder holds the private dependencies.</param>
    /// <param name="sharedAssemblyNames">Simple names resolved by the host instead; defaults to <see cref="ContractAssemblies.SharedAssemblyNames"/>.</param>
    public MmuLoadContext(string name, string mainAssemblyPath, IReadOnlySet<string>? sharedAssemblyNames = null)
        : base(name, isCollectible: true)
    {
        ArgumentNullException.ThrowIfNull(mainAssemblyPath);
        _resolver = new AssemblyDependencyResolver(mainAssemblyPath);
        _folder = Path.GetDirectoryName(Path.GetFullPath(mainAssemblyPath))!;
        _shared = sharedAssemblyNames ?? ContractAssemblies.SharedAssemblyNames;
    }

    /// <inheritdoc />
    protected override Assembly? Load(AssemblyName assemblyName)
    {
        ArgumentNullException.ThrowIfNull(assemblyName);
        if (assemblyName.Name is null || _shared.Contains(assemblyName.Name))
        {
            return null;
        }

        var path = _resolver.ResolveAssemblyToPath(assemblyName);
        if (path is null)
        {
            // Packages copied without their .deps.json still carry their dependencies next to the MMU dll.
            var candidate = Path.Combine(_folder, assemblyName.Name + ".dll");
            path = File.Exists(candidate) ? candidate : null;
        }

        return path is null ? null : LoadFromAssemblyPath(path);
    }

    /// <inheritdoc />
    protected override IntPtr LoadUnmanagedDll(string unmanagedDllName)
    {
        var path = _resolver.ResolveUnmanagedDllToPath(unmanagedDllName);
        return path is null ? IntPtr.Zero : LoadUnmanagedDllFromPath(path);
    }
}
