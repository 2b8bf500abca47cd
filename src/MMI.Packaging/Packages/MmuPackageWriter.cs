using System.IO.Compression;

namespace MMIPackaging;

/// <summary>
/// Writes an MMU package folder (MMI paper §3.8) into a zip whose bytes depend only on the files' relative paths and
/// contents: the same package gives the same zip on every build, so hashes and signatures of a release can be checked.
/// </summary>
/// <remarks>
/// <para>Every file and folder below the package folder becomes one entry (the folder itself does not), named by its
/// relative path with <c>/</c> separators (folders end in <c>/</c>), in ordinal order of those names. Each entry gets
/// the timestamp <see cref="EntryTimestamp"/>, the Unix mode <c>0100644</c> for files and <c>040755</c> for folders in
/// the high 16 bits of its external attributes (folders also carry the MS-DOS directory bit), and
/// <see cref="Compression"/>; file modification times, owners, permissions and the order in which the file system
/// lists the files never reach the zip. The zip header's "version made by" is the platform's, so byte identity holds
/// between runs on the same platform and .NET version.</para>
/// <para>A link to a file inside the folder is written as a regular file with the target's content. A link that points
/// outside the folder (or does not resolve) and any link to a folder are refused: the first would pack files the
/// package does not contain, the second would duplicate or loop.</para>
/// <para>The zip is first written to a temporary file beside <c>zipPath</c> and then moved over it, so a failed write
/// never leaves a partial zip; an existing file at <c>zipPath</c> is replaced (callers that must not overwrite check
/// first).</para>
/// </remarks>
public static class MmuPackageWriter
{
    /// <summary>The timestamp of every entry: 2000-01-01 00:00 (the zip format cannot store times before 1980).</summary>
    public static readonly DateTimeOffset EntryTimestamp = new(2000, 1, 1, 0, 0, 0, TimeSpan.Zero);

    /// <summary>The compression of every entry.</summary>
    public const CompressionLevel Compression = CompressionLevel.Optimal;

    /// <summary>External attributes of a file entry: Unix regular file, mode 0644.</summary>
    public const int FileAttributes = unchecked((int)(0x81A4u << 16));

    /// <summary>External attributes of a folder entry: Unix directory, mode 0755, plus the MS-DOS directory bit.</summary>
    public const int FolderAttributes = unchecked((int)(0x41EDu << 16)) | 0x10;

    /// <summary>Writes the folder's content into a deterministic zip (see the remarks of <see cref="MmuPackageWriter"/>).</summary>
    /// <param name="packageFolder">The folder to pack: a package folder (description.json at the top) or a folder holding one root folder; the zip keeps that layout.</param>
    /// <param name="zipPath">The zip to write; must not lie inside <paramref name="packageFolder"/>. Replaced if it exists.</param>
    /// <exception cref="DirectoryNotFoundException"><paramref name="packageFolder"/> does not exist.</exception>
    /// <exception cref="ArgumentException"><paramref name="zipPath"/> lies inside <paramref name="packageFolder"/>.</exception>
    /// <exception cref="MmuPackageException">The folder holds a link that points outside it, does not resolve, or points to a folder.</exception>
    /// <exception cref="IOException">Reading a file or writing the zip failed; <paramref name="zipPath"/> is unchanged.</exception>
    public static void WriteZip(string packageFolder, string zipPath)
    {
        ArgumentNullException.ThrowIfNull(packageFolder);
        ArgumentNullException.ThrowIfNull(zipPath);
        var folder = Path.TrimEndingDirectorySeparator(Path.GetFullPath(packageFolder));
        var zip = Path.GetFullPath(zipPath);
        if (!Directory.Exists(folder))
        {
            throw new DirectoryNotFoundException($"The package folder '{folder}' does not exist.");
        }

        var prefix = folder + Path.DirectorySeparatorChar;
        // Windows and macOS file systems ignore case by default, so a differently spelt path may still be inside.
        var comparison = OperatingSystem.IsWindows() || OperatingSystem.IsMacOS() ? StringComparison.OrdinalIgnoreCase : StringComparison.Ordinal;
        if (zip.StartsWith(prefix, comparison) || string.Equals(zip, folder, comparison))
        {
            // The zip would be packed into itself, and every later pack would differ.
            throw new ArgumentException($"The zip '{zip}' lies inside the package folder '{folder}'; write it elsewhere.", nameof(zipPath));
        }

        var entries = List(folder, prefix);
        var targetFolder = Path.GetDirectoryName(zip)!;
        Directory.CreateDirectory(targetFolder);
        // Beside the target so that the final move is a rename on the same file system.
        var temp = Path.Combine(targetFolder, $".{Path.GetFileName(zip)}.{Guid.NewGuid():N}.tmp");
        try
        {
            using (var stream = new FileStream(temp, FileMode.CreateNew, FileAccess.ReadWrite))
            using (var archive = new ZipArchive(stream, ZipArchiveMode.Create))
            {
                foreach (var (name, location) in entries)
                {
                    var isFolder = location is null;
                    var entry = archive.CreateEntry(name, isFolder ? CompressionLevel.NoCompression : Compression);
                    entry.LastWriteTime = EntryTimestamp;
                    entry.ExternalAttributes = isFolder ? FolderAttributes : FileAttributes;
                    if (!isFolder)
                    {
                        using var input = new FileStream(location!, FileMode.Open, FileAccess.Read, FileShare.Read);
                        using var output = entry.Open();
                        input.CopyTo(output);
                    }
                }
            }

            File.Move(temp, zip, overwrite: true);
        }
        catch
        {
            TryDelete(temp);
            throw;
        }
    }

    /// <summary>The entries in ordinal order of their names; the location is <see langword="null"/> for folders.</summary>
    private static List<(string Name, string? Location)> List(string folder, string prefix)
    {
        var entries = new List<(string Name, string? Location)>();
        var options = new EnumerationOptions { RecurseSubdirectories = true, AttributesToSkip = System.IO.FileAttributes.None, IgnoreInaccessible = false, ReturnSpecialDirectories = false };
        foreach (var info in new DirectoryInfo(folder).EnumerateFileSystemInfos("*", options))
        {
            var relative = Path.GetRelativePath(folder, info.FullName).Replace(Path.DirectorySeparatorChar, '/');
            var location = info.FullName;
            if (info.LinkTarget is not null)
            {
                var target = info.ResolveLinkTarget(returnFinalTarget: true);
                if (target is null || !target.Exists || !target.FullName.StartsWith(prefix, StringComparison.Ordinal))
                {
                    throw new MmuPackageException(folder, MmuPackageProblem.LinkOutsidePackage, $"'{relative}' is a link to '{info.LinkTarget}', outside the package; copy the file in instead.");
                }

                if (target is DirectoryInfo)
                {
                    throw new MmuPackageException(folder, MmuPackageProblem.LinkOutsidePackage, $"'{relative}' is a link to the folder '{info.LinkTarget}'; a package cannot hold folder links, copy the folder in instead.");
                }

                location = target.FullName;
            }

            entries.Add(info is DirectoryInfo ? (relative + "/", null) : (relative, location));
        }

        entries.Sort((a, b) => string.CompareOrdinal(a.Name, b.Name));
        return entries;
    }

    private static void TryDelete(string path)
    {
        try
        {
            File.Delete(path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            // Best effort; the caller sees the original failure.
        }
    }
}
