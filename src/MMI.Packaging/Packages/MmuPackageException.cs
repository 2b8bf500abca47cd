namespace MMIPackaging;

/// <summary>Why an MMU package was refused, so programs can tell refusals apart without reading the message.</summary>
public enum MmuPackageProblem
{
    /// <summary>No folder or file exists at the path.</summary>
    NotFound,

    /// <summary>The folder or file cannot be read.</summary>
    Unreadable,

    /// <summary>The file is not a readable zip archive.</summary>
    NotAZip,

    /// <summary>The package holds no description.json.</summary>
    NoDescription,

    /// <summary>The package holds more than one description.json.</summary>
    SeveralDescriptions,

    /// <summary>description.json is neither at the top nor in one root folder.</summary>
    DescriptionTooDeep,

    /// <summary>description.json is larger than a manifest may be.</summary>
    DescriptionTooLarge,

    /// <summary>With a root folder, files lie outside it.</summary>
    FilesOutsideRootFolder,

    /// <summary>The manifest has errors.</summary>
    InvalidManifest,

    /// <summary>The AssemblyName is not in the package.</summary>
    AssemblyMissing,

    /// <summary>The AssemblyName matches several files.</summary>
    AssemblyAmbiguous,

    /// <summary>The package carries its own MMIStandard, MMICSharp or Thrift.</summary>
    BundlesContractAssemblies,

    /// <summary>A zip entry occurs twice (names compared ignoring case).</summary>
    DuplicateEntry,

    /// <summary>A zip entry's name is absolute, climbs out with <c>..</c> or holds invalid characters.</summary>
    InvalidEntryName,

    /// <summary>A file would be written outside the destination (zip-slip).</summary>
    PathOutsidePackage,

    /// <summary>A link points outside the package (or is a folder link).</summary>
    LinkOutsidePackage,

    /// <summary>The extraction destination exists and is not empty.</summary>
    DestinationNotEmpty,

    /// <summary>The extraction destination lies inside the package folder.</summary>
    DestinationInsidePackage,

    /// <summary>A file changed or disappeared between opening the package and extracting it.</summary>
    ChangedSinceOpened,

    /// <summary>Extracting failed for another reason (I/O, permissions).</summary>
    ExtractionFailed,
}

/// <summary>
/// Thrown when an MMU package (folder or zip) is refused. The message names the package and says why, for example
/// an entry that would be written outside the target folder, a missing or second description.json, an AssemblyName
/// that is not in the package, or a bundled copy of a contract assembly.
/// </summary>
public sealed class MmuPackageException : Exception
{
    /// <summary>Creates the exception.</summary>
    /// <param name="packagePath">The folder or zip that was refused.</param>
    /// <param name="problem">Why, as a code.</param>
    /// <param name="reason">Why, for the person who built the package.</param>
    /// <param name="innerException">The underlying error, if any.</param>
    public MmuPackageException(string packagePath, MmuPackageProblem problem, string reason, Exception? innerException = null)
        : base($"MMU package '{packagePath}' refused: {reason}", innerException)
    {
        PackagePath = packagePath;
        Problem = problem;
        Reason = reason;
    }

    /// <summary>Why it was refused, as a code.</summary>
    public MmuPackageProblem Problem { get; }

    /// <summary>The folder or zip that was refused.</summary>
    public string PackagePath { get; }

    /// <summary>Why it was refused, without the package prefix.</summary>
    public string Reason { get; }
}
