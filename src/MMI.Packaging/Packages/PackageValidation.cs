using System.Globalization;
using System.IO.Compression;
using System.Text;
using MMICSharp.Manifests;
using MMIPackaging.Manifests;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

namespace MMIPackaging;

/// <summary>One finding of <c>mmi validate</c>, located as precisely as the source allows.</summary>
/// <param name="Severity">Error or warning.</param>
/// <param name="File">The file concerned (a zip entry as <c>package.zip!entry</c>).</param>
/// <param name="Line">1-based line, when known.</param>
/// <param name="Column">1-based column, when known.</param>
/// <param name="Field">The manifest field (JSON path), when the finding concerns one.</param>
/// <param name="Message">What is wrong and what to do.</param>
public sealed record ValidationProblem(ManifestSeverity Severity, string File, int? Line, int? Column, string? Field, string Message)
{
    /// <summary>Compiler style, so editors and CI logs can jump to the place: <c>file:line:column: error Field: message</c>.</summary>
    public override string ToString()
    {
        var where = new StringBuilder(File);
        if (Line is { } line)
        {
            where.Append(CultureInfo.InvariantCulture, $":{line}");
            if (Column is { } column)
            {
                where.Append(CultureInfo.InvariantCulture, $":{column}");
            }
        }

        var field = string.IsNullOrEmpty(Field) ? "" : Field + ": ";
        return $"{where}: {(Severity == ManifestSeverity.Error ? "error" : "warning")} {field}{Message}";
    }
}

/// <summary>
/// The static rules of <c>mmi validate</c>: every error and warning of a description.json or an MMU package, in one
/// list: the manifest rules (<see cref="ManifestValidator"/>), the package rules (<see cref="MmuPackage.Open"/>) and
/// the media rules (<see cref="MediaChecks"/>). The load test (running the MMU) is the hosting library's.
/// </summary>
public static class PackageValidation
{
    /// <summary>Checks a description.json file, a package folder or a package zip.</summary>
    /// <param name="path">The file, folder or zip.</param>
    /// <returns>Every finding, in the order the rules ran; an empty list for a valid package.</returns>
    public static IReadOnlyList<ValidationProblem> Validate(string path)
    {
        if (File.Exists(path) && !path.EndsWith(".zip", StringComparison.OrdinalIgnoreCase))
        {
            return ValidateManifest(File.ReadAllText(path), path);
        }

        var problems = new List<ValidationProblem>();
        // The package reader stops at the first manifest error; reading the manifest first reports all of them.
        if (FindManifest(path) is { } manifest)
        {
            problems.AddRange(ValidateManifest(manifest.Text, manifest.Name));
        }

        if (problems.Any(p => p.Severity == ManifestSeverity.Error))
        {
            return problems;
        }

        MmuPackage package;
        try
        {
            package = MmuPackage.Open(path);
        }
        catch (MmuPackageException e)
        {
            problems.Add(new ValidationProblem(ManifestSeverity.Error, path, null, null, null, e.Reason));
            return problems;
        }
        catch (ManifestException e)
        {
            problems.Add(FromException(e));
            return problems;
        }

        try
        {
            problems.AddRange(MediaChecks.Check(package));
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or InvalidDataException)
        {
            problems.Add(new ValidationProblem(ManifestSeverity.Error, path, null, null, null, $"a media file cannot be read ({e.Message})."));
        }

        return problems;
    }

    /// <summary>Checks the text of a description.json.</summary>
    /// <param name="json">The manifest text.</param>
    /// <param name="sourceName">The file it came from, for the findings.</param>
    /// <returns>The findings, each with its line where the document has one.</returns>
    public static IReadOnlyList<ValidationProblem> ValidateManifest(string json, string sourceName)
    {
        MMIStandard.MMUDescription description;
        try
        {
            description = Manifest.ParseMmuDescription(json, sourceName);
        }
        catch (ManifestException e)
        {
            return [FromException(e)];
        }

        JToken? tree = null;
        try
        {
            tree = JToken.Parse(json, new JsonLoadSettings { LineInfoHandling = LineInfoHandling.Load });
        }
        catch (JsonReaderException)
        {
            // The manifest reader accepted it, so this cannot really happen; the findings then come without lines.
        }

        return ManifestValidator.Validate(description).Diagnostics
            .Select(d => Locate(d, tree, sourceName))
            .ToArray();
    }

    /// <summary>The findings one per line in compiler style, then a summary line.</summary>
    /// <param name="problems">The findings.</param>
    /// <param name="path">What was validated.</param>
    /// <returns>Text ending in a newline.</returns>
    public static string RenderText(IReadOnlyList<ValidationProblem> problems, string path)
    {
        var text = new StringBuilder();
        foreach (var problem in problems)
        {
            text.Append(problem.ToString()).Append('\n');
        }

        var errors = problems.Count(p => p.Severity == ManifestSeverity.Error);
        var warnings = problems.Count - errors;
        text.Append(errors == 0 ? $"{path}: valid" : $"{path}: invalid").Append(CultureInfo.InvariantCulture, $" ({Plural(errors, "error")}, {Plural(warnings, "warning")}).\n");
        return text.ToString();
    }

    /// <summary>The findings as an indented JSON document (<c>path</c>, <c>valid</c>, <c>errors</c>, <c>warnings</c>, <c>problems</c>).</summary>
    /// <param name="problems">The findings.</param>
    /// <param name="path">What was validated.</param>
    /// <returns>JSON text ending in a newline.</returns>
    public static string RenderJson(IReadOnlyList<ValidationProblem> problems, string path)
    {
        ArgumentNullException.ThrowIfNull(problems);
        var errors = problems.Count(p => p.Severity == ManifestSeverity.Error);
        var document = new JObject
        {
            ["path"] = path,
            ["valid"] = errors == 0,
            ["errors"] = errors,
            ["warnings"] = problems.Count - errors,
            ["problems"] = new JArray(problems.Select(p => new JObject
            {
                ["severity"] = p.Severity == ManifestSeverity.Error ? "error" : "warning",
                ["file"] = p.File,
                ["line"] = p.Line is { } line ? new JValue(line) : JValue.CreateNull(),
                ["column"] = p.Column is { } column ? new JValue(column) : JValue.CreateNull(),
                ["field"] = p.Field,
                ["message"] = p.Message,
            })),
        };
        return document.ToString(Formatting.Indented) + "\n";
    }

    private static string Plural(int count, string word) => $"{count} {word}{(count == 1 ? "" : "s")}";

    private static ValidationProblem FromException(ManifestException e) =>
        new(ManifestSeverity.Error, e.SourceName, e.LineNumber, e.Column, e.FieldPath, e.Reason);

    /// <summary>
    /// The validator names fields by JSON path only; the line comes from the document. A missing field is placed on its
    /// nearest existing parent (for a missing top-level field, the opening brace), which is where it has to be added.
    /// </summary>
    private static ValidationProblem Locate(ManifestDiagnostic diagnostic, JToken? tree, string sourceName)
    {
        int? line = null;
        var path = diagnostic.Field;
        while (tree != null)
        {
            var token = string.IsNullOrEmpty(path) ? tree : tree.SelectToken(path, errorWhenNoMatch: false);
            if (token is IJsonLineInfo info && info.HasLineInfo())
            {
                line = info.LineNumber;
                break;
            }

            if (string.IsNullOrEmpty(path))
            {
                break;
            }

            path = Parent(path);
        }

        return new ValidationProblem(diagnostic.Severity, sourceName, line, null, diagnostic.Field, diagnostic.Message);
    }

    private static string Parent(string path)
    {
        var cut = Math.Max(path.LastIndexOf('.'), path.LastIndexOf('['));
        return cut <= 0 ? "" : path[..cut];
    }

    /// <summary>The package's description.json (at the top or in one root folder, as the package reader looks for it).</summary>
    private static (string Text, string Name)? FindManifest(string path)
    {
        try
        {
            if (Directory.Exists(path))
            {
                var top = Path.Combine(path, Manifest.FileName);
                var candidates = File.Exists(top) ? [top] : Directory.EnumerateDirectories(path).Select(d => Path.Combine(d, Manifest.FileName)).Where(File.Exists).ToArray();
                return candidates.Length == 1 ? (File.ReadAllText(candidates[0]), candidates[0]) : null;
            }

            if (File.Exists(path))
            {
                using var zip = ZipFile.OpenRead(path);
                var entries = zip.Entries.Where(e => e.FullName.Split('/').Length <= 2 && string.Equals(e.Name, Manifest.FileName, StringComparison.OrdinalIgnoreCase)).ToArray();
                if (entries.Length != 1)
                {
                    return null;
                }

                using var reader = new StreamReader(entries[0].Open());
                return (reader.ReadToEnd(), $"{path}!{entries[0].FullName}");
            }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or InvalidDataException)
        {
            // The package reader reports the same problem in its own words.
        }

        return null;
    }
}
