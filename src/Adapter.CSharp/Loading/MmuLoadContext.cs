using System.Reflection;
using System.Runtime.Loader;

namespace MMIAdapterCSharp.Loading;

/// <summary>
/// The collectible load context of one MMU package: the MMU's own assemblies and private dependencies resolve from its
/// folder (through its <c>.deps.json</c> where present), the shared contract from the host.
/// </summary>
internal sealed class MmuLoadContext : AssemblyLoadContext
{
    private readonly AssemblyDependencyResolver _resolver;
    private readonly string _folder;
    private readonly IReadOnlySet<string> _shared;

    public MmuLoadContext(string name, string mainAssemblyPath, IReadOnlySet<string> sharedAssemblyNames)
        : base(name, isCollectible: true)
    {
        _resolver = new AssemblyDependencyResolver(mainAssemblyPath);
        _folder = Path.GetDirectoryName(mainAssemblyPath)!;
        _shared = sharedAssemblyNames;
    }

    protected override Assembly? Load(AssemblyName assemblyName)
    {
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

    protected override IntPtr LoadUnmanagedDll(string unmanagedDllName)
    {
        var path = _resolver.ResolveUnmanagedDllToPath(unmanagedDllName);
        return path is null ? IntPtr.Zero : LoadUnmanagedDllFromPath(path);
    }
}
