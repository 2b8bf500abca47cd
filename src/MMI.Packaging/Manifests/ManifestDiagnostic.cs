namespace MMIPackaging.Manifests;

/// <summary>How serious a <see cref="ManifestDiagnostic"/> is.</summary>
public enum ManifestSeverity
{
    /// <summary>The manifest works but departs from a recommendation (for example a GUID as ID).</summary>
    Warning = 0,

    /// <summary>The manifest cannot be used: MOSIM tools would refuse it or the MMU could not be loaded.</summary>
    Error = 1,
}

/// <summary>Which rule a <see cref="ManifestDiagnostic"/> reports, so programs can tell findings apart without reading the message.</summary>
public enum ManifestRule
{
    /// <summary>A field the paper requires (Name, ID, AssemblyName, Language, MotionType, ExecutableName) is missing or blank.</summary>
    RequiredFieldMissing,

    /// <summary>A field the IDL requires but MMUs can do without (Author, Version) is blank.</summary>
    RecommendedFieldBlank,

    /// <summary>The ID has leading or trailing white space (the trimmed ID is used).</summary>
    IdWhiteSpace,

    /// <summary>The ID contains control characters.</summary>
    IdControlCharacters,

    /// <summary>The ID is a GUID instead of <c>vendor-domain:Name/Version</c>.</summary>
    IdIsGuid,

    /// <summary>The ID does not follow <c>vendor-domain-or-email:Name/Version</c>.</summary>
    IdNotInRecommendedForm,

    /// <summary>The name part of the ID differs from Name.</summary>
    IdNameMismatch,

    /// <summary>The version part of the ID differs from Version.</summary>
    IdVersionMismatch,

    /// <summary>A file name (AssemblyName, ExecutableName) is absolute, points outside the package or holds invalid characters.</summary>
    InvalidFilePath,

    /// <summary>A file name (AssemblyName, ExecutableName) has no extension.</summary>
    FileNameWithoutExtension,

    /// <summary>A C# MMU's AssemblyName is neither a .dll nor an .exe.</summary>
    UnusualAssemblyExtension,

    /// <summary>The Language is not one any adapter knows.</summary>
    UnknownLanguage,

    /// <summary>A dependency has no ID.</summary>
    DependencyWithoutId,

    /// <summary>A dependency has no MinVersion or MaxVersion.</summary>
    DependencyWithoutVersion,

    /// <summary>A dependency's MinVersion is above its MaxVersion.</summary>
    DependencyVersionsCrossed,

    /// <summary>A parameter has no Name.</summary>
    ParameterWithoutName,

    /// <summary>A parameter's Name has leading or trailing white space.</summary>
    ParameterNamePadded,

    /// <summary>A parameter Name is declared twice.</summary>
    DuplicateParameter,

    /// <summary>A parameter has no Type.</summary>
    ParameterWithoutType,

    /// <summary>A parameter Type is neither a known type nor an enumeration.</summary>
    UnknownParameterType,

    /// <summary>An enumeration Type (<c>{Left,Right}</c>) is malformed, has a blank option or repeats one.</summary>
    MalformedEnumeration,

    /// <summary>A prerequisite constraint has no ID.</summary>
    PrerequisiteWithoutId,

    /// <summary>An event, dependency or property key is blank.</summary>
    BlankEntry,

    /// <summary>A list entry is null.</summary>
    NullEntry,

    /// <summary>A URL is not an absolute http(s) address.</summary>
    InvalidUrl,
}

/// <summary>One finding of <see cref="ManifestValidator"/>.</summary>
/// <param name="Severity">Error or warning.</param>
/// <param name="Rule">Which rule the finding reports.</param>
/// <param name="Field">Where: the JSON path of the field concerned, for example <c>ID</c> or <c>Parameters[1].Name</c>.</param>
/// <param name="Message">What is wrong and what to do, for the person who edits the manifest.</param>
public sealed record ManifestDiagnostic(ManifestSeverity Severity, ManifestRule Rule, string Field, string Message)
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
