using MMICSharp.Manifests;

namespace MMIBuild;

/// <summary>
/// Findings written in MSBuild's canonical format (<c>origin: error CODE: text</c>), which the <c>Exec</c> task turns
/// into build errors and warnings that editors and CI logs show against the file.
/// </summary>
internal sealed class BuildDiagnostics(TextWriter output)
{
    /// <summary>Codes, so a project can silence one warning with <c>NoWarn</c>-style filtering in its logs.</summary>
    public const string UsageError = "MMI0001";
    public const string NoMmuClass = "MMI0101";
    public const string SeveralMmuClasses = "MMI0102";
    public const string LoadFailure = "MMI0103";
    public const string NotDescribable = "MMI0104";
    public const string ManifestError = "MMI0201";
    public const string ManifestWarning = "MMI0202";
    public const string AssemblyNameMismatch = "MMI0203";
    public const string ZipFailure = "MMI0301";

    public int ErrorCount { get; private set; }

    public void Error(string origin, string code, string message)
    {
        ErrorCount++;
        output.WriteLine($"{origin}: error {code}: {OneLine(message)}");
    }

    public void Warning(string origin, string code, string message) =>
        output.WriteLine($"{origin}: warning {code}: {OneLine(message)}");

    /// <summary>Reports every finding of a manifest validation; returns whether it had no error.</summary>
    public bool Report(string origin, ManifestValidationResult validation)
    {
        foreach (var diagnostic in validation.Diagnostics)
        {
            var text = $"{diagnostic.Field}: {diagnostic.Message}";
            if (diagnostic.Severity == ManifestSeverity.Error)
            {
                Error(origin, ManifestError, text);
            }
            else
            {
                Warning(origin, ManifestWarning, text);
            }
        }

        return validation.IsValid;
    }

    // MSBuild reads one diagnostic per line; a multi-line exception message would lose everything after the first line.
    private static string OneLine(string text) => string.Join(" ", text.Split(['\r', '\n'], StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries));
}
