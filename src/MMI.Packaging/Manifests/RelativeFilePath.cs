namespace MMIPackaging.Manifests;

/// <summary>
/// The one rule for paths inside an MMU package, shared by the manifest validator (AssemblyName, ExecutableName) and
/// the package reader (zip entry names), so a name the validator accepts is never refused when the package is opened.
/// </summary>
internal static class RelativeFilePath
{
    /// <summary>Says why a path cannot name a file inside a package, or returns <see langword="null"/> when it can.</summary>
    /// <remarks>Both separators count, since zips built on Windows use <c>\</c>; a drive letter counts as absolute on every OS.</remarks>
    internal static string? Problem(string path)
    {
        var unified = path.Trim().Replace('\\', '/');
        if (unified.StartsWith('/') || (unified.Length >= 2 && unified[1] == ':'))
        {
            return "is an absolute path; paths must be relative to the top of the package";
        }

        var segments = Segments(unified);
        if (segments.Contains(".."))
        {
            return "contains '..' and points outside the package (zip-slip)";
        }

        return segments.Any(s => s.Contains(':') || s.Any(char.IsControl))
            ? "contains ':' or control characters, which are not valid in file names"
            : null;
    }

    /// <summary>The path with <c>/</c> separators and without empty or <c>.</c> segments; call only when <see cref="Problem"/> is <see langword="null"/>.</summary>
    internal static string Normalize(string path) => string.Join('/', Segments(path.Trim().Replace('\\', '/')));

    private static string[] Segments(string unified) =>
        unified.Split('/', StringSplitOptions.RemoveEmptyEntries).Where(s => !string.Equals(s, ".", StringComparison.Ordinal)).ToArray();
}
