using MMICSharp.Manifests;
using MMIStandard;

namespace MMIPackaging.Build;

/// <summary>What <c>MMI.Build package</c> is asked to do.</summary>
/// <param name="AssemblyPath">The built MMU dll in the project's output folder.</param>
/// <param name="PackageDir">The package folder to (re)create.</param>
/// <param name="HandWrittenDescription">A description.json from the project folder, used instead of the attributes.</param>
/// <param name="ClassName">The class to describe when several carry [MMUDescription].</param>
/// <param name="ZipPath">Where the deterministic zip goes; none when null.</param>
/// <param name="IncludeContractAssemblies">Keep the contract assemblies (only for a fixture that must be refused).</param>
/// <param name="Excluded">Output files (relative to the output folder) left out besides the contract: the files of the NuGet packages the host provides.</param>
public sealed record PackageRequest(string AssemblyPath, string PackageDir, string? HandWrittenDescription, string? ClassName, string? ZipPath, bool IncludeContractAssemblies, IReadOnlyCollection<string> Excluded);

/// <summary>
/// Lays out an MMU package from a project's build output: description.json (checked hand-written one, or generated
/// from the attributes), every output file except the assemblies the adapter shares from the host, and the zip.
/// </summary>
public static class MmuPackageBuilder
{
    private static readonly string[] AssemblyCompanionExtensions = [".dll", ".pdb", ".xml"];

    /// <summary>Builds the package; returns whether it succeeded (problems go to <paramref name="diagnostics"/>).</summary>
    /// <param name="request">What to build.</param>
    /// <param name="diagnostics">Where errors and warnings are written.</param>
    /// <returns><see langword="true"/> when the package (and the zip, if asked) was written.</returns>
    public static bool Build(PackageRequest request, BuildDiagnostics diagnostics)
    {
        var outputDir = Path.GetDirectoryName(Path.GetFullPath(request.AssemblyPath))!;
        var packageDir = Path.GetFullPath(request.PackageDir);
        if (IsSameOrInside(outputDir, packageDir))
        {
            diagnostics.Error(packageDir, BuildDiagnostics.UsageError, $"the package folder must not be the build output folder {outputDir} or hold it, because it is emptied first.");
            return false;
        }

        var text = DescriptionText(request, diagnostics);
        if (text is null)
        {
            return false;
        }

        try
        {
            if (Directory.Exists(packageDir))
            {
                Directory.Delete(packageDir, recursive: true);
            }

            Directory.CreateDirectory(packageDir);
            foreach (var file in PackageFiles(outputDir, packageDir, request))
            {
                var target = Path.Combine(packageDir, Path.GetRelativePath(outputDir, file));
                Directory.CreateDirectory(Path.GetDirectoryName(target)!);
                File.Copy(file, target, overwrite: true);
            }

            File.WriteAllText(Path.Combine(packageDir, Manifest.FileName), text);
            // Beside the dll too, so tests and `mmi simulate` run from the output folder see the same manifest.
            File.WriteAllText(Path.Combine(outputDir, Manifest.FileName), text);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            diagnostics.Error(packageDir, BuildDiagnostics.UsageError, $"cannot lay out the package: {e.Message}");
            return false;
        }

        if (request.ZipPath is not { Length: > 0 } zip)
        {
            return true;
        }

        try
        {
            Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(zip))!);
            MmuPackageWriter.WriteZip(packageDir, zip);
            return true;
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException or InvalidOperationException)
        {
            diagnostics.Error(zip, BuildDiagnostics.ZipFailure, e.Message);
            return false;
        }
    }

    private static string? DescriptionText(PackageRequest request, BuildDiagnostics diagnostics)
    {
        if (request.HandWrittenDescription is { Length: > 0 } handWritten)
        {
            MMUDescription written;
            try
            {
                written = Manifest.ReadMmuDescription(handWritten);
            }
            catch (ManifestException e)
            {
                var where = e.LineNumber is { } line ? $"{handWritten}({line},{e.Column ?? 1})" : handWritten;
                diagnostics.Error(where, BuildDiagnostics.ManifestError, (e.FieldPath is { Length: > 0 } field ? field + ": " : "") + e.Reason);
                return null;
            }

            // The vendor's file goes in byte for byte; only its content is checked.
            return MmuDescriber.Check(written, handWritten, Path.GetFileName(request.AssemblyPath), diagnostics) ? File.ReadAllText(handWritten) : null;
        }

        var description = MmuDescriber.Describe(request.AssemblyPath, request.ClassName, diagnostics);
        return description is not null && MmuDescriber.Check(description, request.AssemblyPath, null, diagnostics) ? Manifest.Write(description) : null;
    }

    /// <summary>
    /// The output files that belong in the package. Left out: a stale description.json (the new one is written), and
    /// every assembly the adapter shares from the host — the contract and everything it depends on, by simple name,
    /// whether it came from a NuGet package, a project or a plain reference — with its pdb and xml documentation.
    /// </summary>
    private static IEnumerable<string> PackageFiles(string outputDir, string packageDir, PackageRequest request)
    {
        var shared = ContractAssemblies.SharedAssemblyNames;
        var excluded = new HashSet<string>(request.Excluded.Select(Normalize), StringComparer.OrdinalIgnoreCase);
        return Directory.EnumerateFiles(outputDir, "*", SearchOption.AllDirectories)
            .Where(file => !IsSameOrInside(file, packageDir))
            .Where(file => !string.Equals(Path.GetRelativePath(outputDir, file), Manifest.FileName, StringComparison.OrdinalIgnoreCase))
            .Where(file => request.IncludeContractAssemblies || !(excluded.Contains(Normalize(Path.GetRelativePath(outputDir, file)))
                || (AssemblyCompanionExtensions.Contains(Path.GetExtension(file), StringComparer.OrdinalIgnoreCase) && shared.Contains(Path.GetFileNameWithoutExtension(file)))))
            .Order(StringComparer.Ordinal);
    }

    private static string Normalize(string relativePath) => relativePath.Trim().Replace('\\', '/');

    private static bool IsSameOrInside(string path, string folder)
    {
        var relative = Path.GetRelativePath(folder, path);
        return string.Equals(relative, ".", StringComparison.Ordinal) || (!relative.StartsWith("..", StringComparison.Ordinal) && !Path.IsPathRooted(relative));
    }
}
