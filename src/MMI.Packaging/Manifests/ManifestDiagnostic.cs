namespace MMIPackaging.Manifests;

/// <summary>How serious a <see cref="ManifestDiagnostic"/> is.</summary>
public enum ManifestSeverity
{
    /// <summary>The manifest works but departs from a recommendation (for example a GUID as ID).</summary>
    Warning = 0,

    /// <summary>The manifest cannot be used: MOSIM tools would refuse it or the MMU could not be loaded.</summary>
    Error = 1,
}

/// <summary>One finding of <see cref="ManifestValidator"/>.</summary>
/// <param name="Severity">Error or warning.</param>
/// <param name="Field">JSON path of the field concerned, for example <c>ID</c> or <c>Parameters[1].Name</c>.</param>
/// <param name="Message">What is wrong and what to do, for the person who edits the manifest.</param>
public sealed record ManifestDiagnostic(ManifestSeverity Severity, string Field, string Message)
{
    /// <summary>Formats the finding as <c>error ID: message</c>.</summary>
    /// <returns>A single line for logs and command-line output.</returns>
    public override string ToString() => $"{(Severity == ManifestSeverity.Error ? "error" : "warning")} {Field}: {Message}";
}

/// <summary>The outcome of validating a manifest.</summary>
public sealed class ManifestValidationResult
{
    internal ManifestValidationResult(IReadOnlyList<ManifestDiagnostic> diagnostics, string id)
    {
        Diagnostics = diagnostics;
        Id = id;
    }

    /// <summary>All findings in the order the fields were checked.</summary>
    public IReadOnlyList<ManifestDiagnostic> Diagnostics { get; }

    /// <summary>The findings with <see cref="ManifestSeverity.Error"/>.</summary>
    public IEnumerable<ManifestDiagnostic> Errors => Diagnostics.Where(d => d.Severity == ManifestSeverity.Error);

    /// <summary>The findings with <see cref="ManifestSeverity.Warning"/>.</summary>
    public IEnumerable<ManifestDiagnostic> Warnings => Diagnostics.Where(d => d.Severity == ManifestSeverity.Warning);

    /// <summary><see langword="true"/> when there is no error (warnings allowed).</summary>
    public bool IsValid => !Errors.Any();

    /// <summary>
    /// The ID to use: the manifest's ID with leading and trailing white space removed, because the paper says
    /// MOSIM strips it while processing (a warning is reported when that changed the value).
    /// </summary>
    public string Id { get; }
}
