namespace MMIPackaging;

/// <summary>
/// Thrown when an MMU package (folder or zip) is refused. The message names the package and says why, for example
/// an entry that would be written outside the target folder, a missing or second description.json, an AssemblyName
/// that is not in the package, or a bundled copy of a contract assembly.
/// </summary>
public sealed class MmuPackageException : Exception
{
    /// <summary>Creates the exception.</summary>
    /// <param name="packagePath">The folder or zip that was refused.</param>
    /// <param name="reason">Why, for the person who built the package.</param>
    /// <param name="innerException">The underlying error, if any.</param>
    public MmuPackageException(string packagePath, string reason, Exception? innerException = null)
        : base($"MMU package '{packagePath}' refused: {reason}", innerException)
    {
        PackagePath = packagePath;
        Reason = reason;
    }

    /// <summary>The folder or zip that was refused.</summary>
    public string PackagePath { get; }

    /// <summary>Why it was refused, without the package prefix.</summary>
    public string Reason { get; }
}
