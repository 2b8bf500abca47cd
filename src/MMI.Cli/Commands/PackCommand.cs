using System.Globalization;
using System.IO.Compression;
using System.Text;
using MMIPackaging;
using MMIPackaging.Manifests;

namespace MMICli.Commands;

/// <summary>
/// <c>mmi pack</c>: validates a package folder with every check of <c>mmi validate</c> and, only when there is no
/// error, writes it as a deterministic zip (<see cref="MmuPackageWriter"/>).
/// </summary>
internal static class PackCommand
{
    /// <returns>The number of errors (0 when the zip was written); 1 when the zip may not or cannot be written.</returns>
    public static async Task<int> RunAsync(string folder, string? output, bool force, ValidationOptions options, TextWriter console, TextWriter error)
    {
        if (!Directory.Exists(folder))
        {
            await error.WriteLineAsync(File.Exists(folder)
                ? $"{folder}: mmi pack needs the package folder, not a file; `mmi validate` checks a zip."
                : $"{folder}: no such folder.").ConfigureAwait(false);
            return 1;
        }

        var problems = await ValidateCommand.ValidateAsync(folder, options).ConfigureAwait(false);
        var errors = problems.Count(p => p.Severity == ManifestSeverity.Error);
        if (problems.Count > 0)
        {
            await console.WriteAsync(PackageValidation.RenderText(problems, folder)).ConfigureAwait(false);
        }

        if (errors > 0)
        {
            await error.WriteLineAsync($"{folder}: not packed, because of {errors} error{(errors == 1 ? "" : "s")}; nothing was written.").ConfigureAwait(false);
            return errors;
        }

        var zip = Path.GetFullPath(output ?? DefaultName(MmuPackage.Open(folder).Description));
        if (File.Exists(zip) && !force)
        {
            await error.WriteLineAsync($"{zip} exists; give --force to replace it, or --out for another file.").ConfigureAwait(false);
            return 1;
        }

        if (Directory.Exists(zip))
        {
            await error.WriteLineAsync($"{zip} is a folder; give --out with a file name.").ConfigureAwait(false);
            return 1;
        }

        try
        {
            MmuPackageWriter.WriteZip(folder, zip);
        }
        catch (Exception e) when (e is ArgumentException or MmuPackageException or IOException or UnauthorizedAccessException)
        {
            await error.WriteLineAsync($"{folder}: not packed: {e.Message}").ConfigureAwait(false);
            return 1;
        }

        int entries;
        var archive = await ZipFile.OpenReadAsync(zip).ConfigureAwait(false);
        await using (archive.ConfigureAwait(false))
        {
            entries = archive.Entries.Count;
        }

        var size = new FileInfo(zip).Length;
        await console.WriteLineAsync(string.Create(CultureInfo.InvariantCulture, $"Packed {zip}: {entries} entries, {size} bytes.")).ConfigureAwait(false);
        return 0;
    }

    /// <summary><c>Name-Version.zip</c> in the current folder, with every character that is unsafe in file names on some system replaced by <c>_</c>.</summary>
    internal static string DefaultName(MMIStandard.MMUDescription description)
    {
        var name = Safe(description.Name) is { Length: > 0 } safeName ? safeName : "mmu";
        var version = Safe(description.Version);
        return (version.Length == 0 ? name : $"{name}-{version}") + ".zip";
    }

    private static string Safe(string? text)
    {
        var safe = new StringBuilder();
        foreach (var c in (text ?? "").Trim())
        {
            safe.Append(char.IsLetterOrDigit(c) || c is '-' or '_' or '.' or '+' ? c : '_');
        }

        // A name of dots only would be the current or parent folder.
        return safe.ToString().Trim('.');
    }
}
