using MMIPackaging.Manifests;

namespace MMIPackaging.Build;

/// <summary>
/// Findings written in MSBuild's canonical format (<c>origin: error CODE: text</c>), which the <c>Exec</c> task turns
/// into build errors and warnings that editors and CI logs show against the file.
/// </summary>
/// <param name="output">Where the lines go (the tool's standard output, which MSBuild's Exec task reads).</param>
public sealed class BuildDiagnostics(TextWriter output)
{
    // Codes, so a project can silence one warning with NoWarn-style filtering in its logs.
    /// <summary>The tool was called wrongly (a missing assembly, a package folder that would swallow the output).</summary>
    public const string UsageError = "MMI0001";
    /// <summary>No class carries [MMUDescription], or MmuClass names none.</summary>
    public const string NoMmuClass = "MMI0101";
    /// <summary>Several classes carry [MMUDescription] and MmuClass does not pick one.</summary>
    public const string SeveralMmuClasses = "MMI0102";
    /// <summary>The MMU assembly or a dependency cannot be loaded.</summary>
    public const string LoadFailure = "MMI0103";
    /// <summary>The attributes cannot be turned into a manifest.</summary>
    public const string NotDescribable = "MMI0104";
    /// <summary>The manifest breaks a rule of the MMI paper §3.5.</summary>
    public const string ManifestError = "MMI0201";
    /// <summary>The manifest departs from a recommendation.</summary>
    public const string ManifestWarning = "MMI0202";
    /// <summary>A hand-written manifest names another assembly than the one built.</summary>
    public const string AssemblyNameMismatch = "MMI0203";
    /// <summary>The zip cannot be written.</summary>
    public const string ZipFailure = "MMI0301";

    /// <summary>Number of errors written so far.</summary>
    public int ErrorCount { get; private set; }

    /// <summary>Writes an error line.</summary>
    /// <param name="origin">The file the error concerns.</param>
    /// <param name="code">One of the <c>MMI0xxx</c> codes of this class.</param>
    /// <param name="message">What is wrong; folded into one line.</param>
    public void Error(string origin, string code, string message)
    {
        ErrorCount++;
        output.WriteLine($"{origin}: error {code}: {OneLine(message)}");
    }

    /// <summary>Writes a warning line.</summary>
    /// <param name="origin">The file the warning concerns.</param>
    /// <param name="code">One of the <c>MMI0xxx</c> codes of this class.</param>
    /// <param name="message">What departs from the recommendation; folded into one line.</param>
    public void Warning(string origin, string code, string message) =>
        output.WriteLine($"{origin}: warning {code}: {OneLine(message)}");

    /// <summary>Reports every finding of a manifest validation; returns whether it had no error.</summary>
    /// <param name="origin">The manifest file.</param>
    /// <param name="validation">The findings.</param>
    /// <returns><see langword="true"/> when there was no error.</returns>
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
