using MMIHosting.Inspection;
using MMIPackaging;
using MMIPackaging.Manifests;

namespace MMICli.Commands;

/// <summary>What <c>mmi validate</c> and <c>mmi pack</c> check beyond the manifest and the package structure.</summary>
/// <param name="Load">Whether to run the <see cref="LoadTest"/> (<c>--no-load</c> turns it off).</param>
/// <param name="Timeout">How long the load test may take (<c>--timeout</c>).</param>
internal sealed record ValidationOptions(bool Load, TimeSpan Timeout)
{
    public static readonly TimeSpan DefaultTimeout = TimeSpan.FromSeconds(10);

    public static ValidationOptions Default { get; } = new(true, DefaultTimeout);
}

/// <summary>
/// <c>mmi validate</c>: the packaging library's rules (<see cref="PackageValidation"/>) and, when those found no error,
/// the hosting library's <see cref="LoadTest"/>.
/// </summary>
internal static class ValidateCommand
{
    public static Task<IReadOnlyList<ValidationProblem>> ValidateAsync(string path) => ValidateAsync(path, ValidationOptions.Default);

    public static async Task<IReadOnlyList<ValidationProblem>> ValidateAsync(string path, ValidationOptions options)
    {
        var problems = PackageValidation.Validate(path).ToList();
        var isPackage = Directory.Exists(path) || path.EndsWith(".zip", StringComparison.OrdinalIgnoreCase);

        // Loading a package with known errors would only repeat them in other words.
        if (isPackage && options.Load && !problems.Any(p => p.Severity == ManifestSeverity.Error))
        {
            problems.AddRange(await LoadTest.RunAsync(path, options.Timeout).ConfigureAwait(false));
        }

        return problems;
    }
}
