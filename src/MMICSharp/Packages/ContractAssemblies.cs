namespace MMICSharp.Packages;

/// <summary>
/// The assemblies that make up the MMI contract between an MMU and its host. The host (adapter) supplies them; an MMU
/// package must not carry its own copies, because a second copy would load a second set of MMIStandard types and the
/// host's casts of the MMU to <c>MotionModelUnit.Iface</c> and of its structs would fail.
/// </summary>
/// <remarks>Used by <see cref="MmuPackage"/> to refuse such packages and by the adapter's loader to share these
/// assemblies from the host.</remarks>
public static class ContractAssemblies
{
    /// <summary>File names of the contract assemblies: <c>MMIStandard.dll</c>, <c>MMICSharp.dll</c>, <c>Thrift.dll</c>. Compare them case-insensitively.</summary>
    public static IReadOnlyList<string> FileNames { get; } = ["MMIStandard.dll", "MMICSharp.dll", "Thrift.dll"];

    /// <summary>Assembly names (file names without extension) of the contract assemblies, for an AssemblyLoadContext that resolves them from the host.</summary>
    public static IReadOnlyList<string> AssemblyNames { get; } = FileNames.Select(Path.GetFileNameWithoutExtension).ToArray()!;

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
}
