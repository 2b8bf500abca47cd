namespace MMICSharp.Manifests;

/// <summary>
/// Thrown when a description.json (or any other JSON form of an MMI IDL struct) cannot be read or written:
/// broken JSON, a bad escape, a value of the wrong JSON type (a number given as a string or the reverse),
/// an unknown enum value, or a file that cannot be opened.
/// </summary>
/// <remarks>
/// The message always names the source, and where the JSON reader knows them, the line, the column and the
/// field path (for example <c>Dependencies[0].MinVersion.Major</c>), so a person can fix the file without a debugger.
/// The same facts are available as properties for tools that show them differently.
/// </remarks>
public sealed class ManifestException : Exception
{
    /// <summary>Creates the exception from its parts; the message is composed from them.</summary>
    /// <param name="sourceName">File path or other name of the JSON text (for example <c>(string)</c>).</param>
    /// <param name="lineNumber">1-based line of the problem, or <see langword="null"/> when unknown.</param>
    /// <param name="column">1-based column of the problem, or <see langword="null"/> when unknown.</param>
    /// <param name="fieldPath">JSON path of the field, <c>""</c> for the root, or <see langword="null"/> when unknown.</param>
    /// <param name="reason">What is wrong, in words for the person who edits the file.</param>
    /// <param name="innerException">The underlying parser or I/O error, if any.</param>
    public ManifestException(string sourceName, int? lineNumber, int? column, string? fieldPath, string reason, Exception? innerException = null)
        : base(Compose(sourceName, lineNumber, column, fieldPath, reason), innerException)
    {
        SourceName = sourceName;
        LineNumber = lineNumber;
        Column = column;
        FieldPath = fieldPath;
        Reason = reason;
    }

    /// <summary>File path or other name of the JSON text that failed.</summary>
    public string SourceName { get; }

    /// <summary>1-based line number of the problem; <see langword="null"/> when the problem has no position (for example a missing file).</summary>
    public int? LineNumber { get; }

    /// <summary>1-based column of the problem (the JSON reader reports the position just after the offending token); <see langword="null"/> when unknown.</summary>
    public int? Column { get; }

    /// <summary>JSON path of the offending field (for example <c>Dependencies[0].MinVersion.Major</c>); <c>""</c> means the root object; <see langword="null"/> when unknown.</summary>
    public string? FieldPath { get; }

    /// <summary>The problem without the position prefix.</summary>
    public string Reason { get; }

    private static string Compose(string sourceName, int? line, int? column, string? fieldPath, string reason)
    {
        var where = sourceName;
        if (line is not null)
        {
            where += $", line {line}";
        }

        if (column is not null)
        {
            where += $", column {column}";
        }

        if (fieldPath is not null)
        {
            where += fieldPath.Length == 0 ? ", field (root)" : $", field '{fieldPath}'";
        }

        return $"{where}: {reason}";
    }
}
