using System.Reflection;
using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMIPackaging.Manifests;
using MMIStandard;

namespace MMIPackaging.Build;

/// <summary>
/// Writes an MMU's description.json from the attributes of its class: the built assembly is loaded into a throw-away
/// collectible <see cref="MmuLoadContext"/> (the contract shared from this tool, exactly as the adapter will load it),
/// the class carrying <see cref="MMUDescriptionAttribute"/> is found, and <see cref="MMUDescriptionGenerator"/> turns
/// it into the manifest with its stable <c>vendor-domain:Name/Version</c> ID.
/// </summary>
internal static class MmuDescriber
{
    /// <summary>Describes the MMU in <paramref name="assemblyPath"/>; null (with errors reported) when it cannot.</summary>
    /// <param name="assemblyPath">The built MMU dll, beside its private dependencies and .deps.json.</param>
    /// <param name="className">The full name of the class to describe when the assembly holds several MMUs.</param>
    /// <param name="diagnostics">Where problems go.</param>
    public static MMUDescription? Describe(string assemblyPath, string? className, BuildDiagnostics diagnostics)
    {
        var origin = assemblyPath;
        if (!File.Exists(assemblyPath))
        {
            diagnostics.Error(origin, BuildDiagnostics.UsageError, "the MMU assembly does not exist; build the project first.");
            return null;
        }

        var context = new MmuLoadContext("describe " + Path.GetFileName(assemblyPath), assemblyPath);
        try
        {
            var assembly = context.LoadFromAssemblyPath(Path.GetFullPath(assemblyPath));
            var type = FindMmuClass(assembly, className, origin, diagnostics);
            if (type is null)
            {
                return null;
            }

            try
            {
                return MMUDescriptionGenerator.FromType(type, Path.GetFileName(assemblyPath));
            }
            catch (ArgumentException e)
            {
                diagnostics.Error(origin, BuildDiagnostics.NotDescribable, e.Message);
                return null;
            }
        }
        catch (Exception e) when (e is FileNotFoundException or FileLoadException or BadImageFormatException)
        {
            diagnostics.Error(origin, BuildDiagnostics.LoadFailure, $"the assembly cannot be loaded: {e.Message}");
            return null;
        }
        finally
        {
            context.Unload();
        }
    }

    private static Type? FindMmuClass(Assembly assembly, string? className, string origin, BuildDiagnostics diagnostics)
    {
        Type[] types;
        try
        {
            types = assembly.GetTypes();
        }
        catch (ReflectionTypeLoadException e)
        {
            var reasons = e.LoaderExceptions.Where(x => x != null).Select(x => x!.Message).Distinct(StringComparer.Ordinal);
            diagnostics.Error(origin, BuildDiagnostics.LoadFailure, "a dependency of the MMU cannot be loaded: " + string.Join("; ", reasons));
            return null;
        }

        if (!string.IsNullOrWhiteSpace(className))
        {
            var named = types.FirstOrDefault(t => string.Equals(t.FullName, className.Trim(), StringComparison.Ordinal));
            if (named is null)
            {
                diagnostics.Error(origin, BuildDiagnostics.NoMmuClass, $"MmuClass names '{className}', which is not a class of {assembly.GetName().Name}.");
            }

            return named;
        }

        var described = types
            .Where(t => t is { IsClass: true, IsAbstract: false } && t.GetCustomAttribute<MMUDescriptionAttribute>(inherit: false) != null)
            .OrderBy(t => t.FullName, StringComparer.Ordinal)
            .ToArray();
        switch (described.Length)
        {
            case 1:
                return described[0];
            case 0:
                var units = types.Where(t => t is { IsClass: true, IsAbstract: false } && typeof(IMotionModelUnitDev).IsAssignableFrom(t)).Select(t => t.FullName);
                var hint = units.Any() ? $" ({string.Join(", ", units)} implement{(units.Count() == 1 ? "s" : "")} IMotionModelUnitDev)" : "";
                diagnostics.Error(origin, BuildDiagnostics.NoMmuClass,
                    $"no class of {assembly.GetName().Name} carries [MMUDescription]{hint}; add the attribute to the MMU class, or put a hand-written description.json in the project folder.");
                return null;
            default:
                diagnostics.Error(origin, BuildDiagnostics.SeveralMmuClasses,
                    $"several classes carry [MMUDescription] ({string.Join(", ", described.Select(t => t.FullName))}); an MMU package holds one MMU, so set <MmuClass> in the project to the one to describe.");
                return null;
        }
    }

    /// <summary>Checks a manifest against the assembly the build produced; returns whether it has no error.</summary>
    public static bool Check(MMUDescription description, string origin, string? builtAssemblyFileName, BuildDiagnostics diagnostics)
    {
        var valid = diagnostics.Report(origin, ManifestValidator.Validate(description));
        if (!string.IsNullOrEmpty(builtAssemblyFileName) && !string.IsNullOrWhiteSpace(description.AssemblyName)
            && !string.Equals(description.AssemblyName.Trim().Replace('\\', '/'), builtAssemblyFileName, StringComparison.OrdinalIgnoreCase))
        {
            diagnostics.Error(origin, BuildDiagnostics.AssemblyNameMismatch,
                $"AssemblyName: \"{description.AssemblyName}\" is not the assembly this project builds (\"{builtAssemblyFileName}\"), so the package would not hold it.");
            valid = false;
        }

        return valid;
    }
}
