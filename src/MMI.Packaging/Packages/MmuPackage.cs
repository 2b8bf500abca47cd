using System.IO.Compression;
using MMICSharp.Manifests;
using MMIPackaging.Manifests;
using MMIStandard;

namespace MMIPackaging;

/// <summary>
/// An MMU distribution package (MMI paper §3.8): a folder or a <c>.zip</c> holding one <c>description.json</c> and
/// the MMU's dll, either at the top (Fig. 1 a) or in one root folder (Fig. 1 b), optionally with images, a gif
/// thumbnail, an mp4 video and user files (Fig. 1 c).
/// </summary>
/// <remarks>
/// <para><see cref="Open"/> checks everything before anything is used or extracted and refuses with
/// <see cref="MmuPackageException"/>: entries with <c>..</c>, absolute paths, drive letters or <c>:</c> (zip-slip),
/// duplicate entries, links pointing out of a folder package, no or several description.json, a description.json
/// deeper than one root folder, files outside the root folder, a manifest with validation errors, an AssemblyName not
/// in the package (or found more than once), and bundled copies of <see cref="ContractAssemblies"/>. A description.json
/// that is not valid JSON throws <see cref="ManifestException"/> instead, naming the entry, line, column and field.</para>
/// <para>The object holds no open file; a zip is read again only by <see cref="ExtractTo"/>.</para>
/// </remarks>
public sealed class MmuPackage
{
    /// <summary>Largest description.json read (1 MiB); real manifests are a few KiB, so more means a wrong or hostile file.</summary>
    public const long MaxDescriptionBytes = 1024 * 1024;

    private static readonly Dictionary<string, MmuMediaKind> MediaExtensions = new(StringComparer.OrdinalIgnoreCase)
    {
        [".png"] = MmuMediaKind.Image,
        [".jpg"] = MmuMediaKind.Image,
        [".jpeg"] = MmuMediaKind.Image,
        [".bmp"] = MmuMediaKind.Image,
        [".webp"] = MmuMediaKind.Image,
        [".gif"] = MmuMediaKind.Thumbnail,
        [".mp4"] = MmuMediaKind.Video,
    };

    private MmuPackage(string sourcePath, bool isZip, string rootFolderName, MMUDescription description,
        ManifestValidationResult validation, IReadOnlyList<MmuPackageFile> files, IReadOnlyList<string> folders,
        MmuPackageFile descriptionFile, MmuPackageFile assemblyFile)
    {
        Folders = folders;
        SourcePath = sourcePath;
        IsZip = isZip;
        RootFolderName = rootFolderName;
        Description = description;
        Validation = validation;
        Files = files;
        DescriptionFile = descriptionFile;
        AssemblyFile = assemblyFile;
        MediaFiles = files.Where(f => f.MediaKind is not null).ToArray();
    }

    /// <summary>Full path of the folder or zip file that was opened.</summary>
    public string SourcePath { get; }

    /// <summary>Whether the package is a zip archive (else a folder).</summary>
    public bool IsZip { get; }

    /// <summary>Fig. 1 layout: <see cref="MmuPackageLayout.Flat"/> or <see cref="MmuPackageLayout.RootFolder"/>.</summary>
    public MmuPackageLayout Layout => RootFolderName.Length == 0 ? MmuPackageLayout.Flat : MmuPackageLayout.RootFolder;

    /// <summary>Name of the root folder (layout b/c), or <c>""</c> for the flat layout.</summary>
    public string RootFolderName { get; }

    /// <summary>
    /// The package root: for a folder package the full path of the folder holding description.json; for a zip the
    /// entry prefix of that folder (<c>""</c> or <c>"ReachMMU/"</c>).
    /// </summary>
    public string Root => IsZip
        ? (RootFolderName.Length == 0 ? string.Empty : RootFolderName + "/")
        : (RootFolderName.Length == 0 ? SourcePath : Path.Combine(SourcePath, RootFolderName));

    /// <summary>The manifest. Its ID is trimmed (the paper says MOSIM strips surrounding white space); <see cref="Validation"/> keeps the warning.</summary>
    public MMUDescription Description { get; }

    /// <summary>Validation of the manifest; only warnings, since a package with errors is refused.</summary>
    public ManifestValidationResult Validation { get; }

    /// <summary>Every file below the package root, in ordinal order of <see cref="MmuPackageFile.RelativePath"/>.</summary>
    public IReadOnlyList<MmuPackageFile> Files { get; }

    /// <summary>Every folder below the package root (relative, <c>/</c> separators), so empty user folders survive <see cref="ExtractTo"/>.</summary>
    public IReadOnlyList<string> Folders { get; }

    /// <summary>The description.json.</summary>
    public MmuPackageFile DescriptionFile { get; }

    /// <summary>The file named by <see cref="MMUDescription.AssemblyName"/>: the MMU to load.</summary>
    public MmuPackageFile AssemblyFile { get; }

    /// <summary>Images, gif thumbnails and mp4 videos found anywhere below the root.</summary>
    public IReadOnlyList<MmuPackageFile> MediaFiles { get; }

    /// <summary>The first gif thumbnail, or <see langword="null"/>.</summary>
    public MmuPackageFile? Thumbnail => MediaFiles.FirstOrDefault(f => f.MediaKind == MmuMediaKind.Thumbnail);

    /// <summary>The first mp4 video, or <see langword="null"/>.</summary>
    public MmuPackageFile? Video => MediaFiles.FirstOrDefault(f => f.MediaKind == MmuMediaKind.Video);

    /// <summary>Opens and checks a package.</summary>
    /// <param name="path">A folder (holding description.json or one root folder that does) or a zip file.</param>
    /// <returns>The checked package.</returns>
    /// <exception cref="MmuPackageException">The package is refused; the message says why.</exception>
    /// <exception cref="ManifestException">description.json is not valid JSON for an MMUDescription.</exception>
    public static MmuPackage Open(string path)
    {
        ArgumentNullException.ThrowIfNull(path);
        var full = Path.GetFullPath(path);
        if (Directory.Exists(full))
        {
            try
            {
                return FromEntries(full, isZip: false, ListFolder(full), entry => File.OpenRead(entry.Location));
            }
            catch (Exception e) when (e is IOException or UnauthorizedAccessException)
            {
                throw new MmuPackageException(full, MmuPackageProblem.Unreadable, $"the folder cannot be read ({e.Message}).", e);
            }
        }

        if (!File.Exists(full))
        {
            throw new MmuPackageException(full, MmuPackageProblem.NotFound, "no folder or file exists at this path.");
        }

        try
        {
            using var archive = ZipFile.OpenRead(full);
            var entries = ListZip(full, archive);
            return FromEntries(full, isZip: true, entries, entry => archive.GetEntry(entry.Location)!.Open());
        }
        catch (InvalidDataException e)
        {
            throw new MmuPackageException(full, MmuPackageProblem.NotAZip, $"it is not a readable zip archive ({e.Message}).", e);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new MmuPackageException(full, MmuPackageProblem.Unreadable, $"it cannot be read ({e.Message}).", e);
        }
    }

    /// <summary>
    /// Writes the package root's content (description.json at the top) into a folder so an adapter can load the MMU
    /// from disk, and opens the result. A folder package is copied.
    /// </summary>
    /// <param name="destinationFolder">A folder that does not exist yet or is empty; existing content is never overwritten.</param>
    /// <returns>The extracted package (layout <see cref="MmuPackageLayout.Flat"/>).</returns>
    /// <exception cref="MmuPackageException">The folder is not empty, or the source changed or cannot be read; whatever was written is removed again.</exception>
    public MmuPackage ExtractTo(string destinationFolder)
    {
        ArgumentNullException.ThrowIfNull(destinationFolder);
        var destination = Path.GetFullPath(destinationFolder);
        if (File.Exists(destination) || (Directory.Exists(destination) && Directory.EnumerateFileSystemEntries(destination).Any()))
        {
            throw new MmuPackageException(SourcePath, MmuPackageProblem.DestinationNotEmpty, $"the destination '{destination}' exists and is not an empty folder; nothing was extracted.");
        }

        var sourcePrefix = SourcePath.EndsWith(Path.DirectorySeparatorChar) ? SourcePath : SourcePath + Path.DirectorySeparatorChar;
        if (!IsZip && (destination + Path.DirectorySeparatorChar).StartsWith(sourcePrefix, StringComparison.Ordinal))
        {
            // The copy would become part of the package and make it hold two description.json files.
            throw new MmuPackageException(SourcePath, MmuPackageProblem.DestinationInsidePackage, $"the destination '{destination}' lies inside the package folder; nothing was copied.");
        }

        var created = !Directory.Exists(destination);
        try
        {
            Directory.CreateDirectory(destination);
            if (IsZip)
            {
                using var archive = ZipFile.OpenRead(SourcePath);
                CopyAll(destination, file =>
                {
                    var entry = archive.GetEntry(file.Location)
                        ?? throw new MmuPackageException(SourcePath, MmuPackageProblem.ChangedSinceOpened, $"the entry '{file.Location}' disappeared since the package was opened.");
                    return entry.Open();
                });
            }
            else
            {
                CopyAll(destination, file => File.OpenRead(file.Location));
            }
        }
        catch (MmuPackageException)
        {
            Cleanup(destination, created);
            throw;
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or InvalidDataException)
        {
            Cleanup(destination, created);
            throw new MmuPackageException(SourcePath, MmuPackageProblem.ExtractionFailed, $"extracting to '{destination}' failed ({e.Message}); nothing was kept.", e);
        }

        return Open(destination);
    }

    private void CopyAll(string destination, Func<MmuPackageFile, Stream> open)
    {
        foreach (var folder in Folders)
        {
            Directory.CreateDirectory(Target(destination, folder));
        }

        foreach (var file in Files)
        {
            var target = Target(destination, file.RelativePath);
            Directory.CreateDirectory(Path.GetDirectoryName(target)!);
            using var input = open(file);
            using var output = new FileStream(target, FileMode.CreateNew, FileAccess.Write);
            CopyExactly(input, output, file);
        }
    }

    private string Target(string destination, string relativePath)
    {
        // Open already refused unsafe names; this re-check guards against a path that only resolves badly on this OS.
        var prefix = destination.EndsWith(Path.DirectorySeparatorChar) ? destination : destination + Path.DirectorySeparatorChar;
        var target = Path.GetFullPath(Path.Combine(destination, relativePath.Replace('/', Path.DirectorySeparatorChar)));
        return target.StartsWith(prefix, StringComparison.Ordinal)
            ? target
            : throw new MmuPackageException(SourcePath, MmuPackageProblem.PathOutsidePackage, $"'{relativePath}' would be written outside '{destination}'.");
    }

    /// <summary>Copies the declared length and no more, so a zip whose data is larger than its header says cannot fill the disk.</summary>
    private void CopyExactly(Stream input, Stream output, MmuPackageFile file)
    {
        var total = CopyAtMost(input, output, file.Length,
            () => new MmuPackageException(SourcePath, MmuPackageProblem.ChangedSinceOpened, $"'{file.RelativePath}' holds more data than its declared {file.Length} bytes."));
        if (total != file.Length)
        {
            throw new MmuPackageException(SourcePath, MmuPackageProblem.ChangedSinceOpened, $"'{file.RelativePath}' changed since the package was opened ({total} bytes instead of {file.Length}).");
        }
    }

    /// <summary>Copies until the end of <paramref name="input"/> and returns the byte count; throws as soon as more than <paramref name="max"/> bytes arrive.</summary>
    private static long CopyAtMost(Stream input, Stream output, long max, Func<MmuPackageException> tooLong)
    {
        var buffer = new byte[81920];
        long total = 0;
        int read;
        while ((read = input.Read(buffer, 0, buffer.Length)) > 0)
        {
            total += read;
            if (total > max)
            {
                throw tooLong();
            }

            output.Write(buffer, 0, read);
        }

        return total;
    }

    private static void Cleanup(string destination, bool created)
    {
        try
        {
            if (created)
            {
                Directory.Delete(destination, recursive: true);
            }
            else
            {
                // The folder was empty before; only our own files are in it.
                foreach (var entry in Directory.EnumerateFileSystemEntries(destination))
                {
                    if (Directory.Exists(entry))
                    {
                        Directory.Delete(entry, recursive: true);
                    }
                    else
                    {
                        File.Delete(entry);
                    }
                }
            }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            // Cleanup is best effort; the caller sees the original failure.
        }
    }

    private sealed record Entry(string Path, string Location, long Length, bool IsFolder = false);

    private static List<Entry> ListFolder(string folder)
    {
        var entries = new List<Entry>();
        var prefix = folder.EndsWith(Path.DirectorySeparatorChar) ? folder : folder + Path.DirectorySeparatorChar;
        var options = new EnumerationOptions { RecurseSubdirectories = true, AttributesToSkip = FileAttributes.None, IgnoreInaccessible = false };
        foreach (var info in new DirectoryInfo(folder).EnumerateFileSystemInfos("*", options))
        {
            if (info.LinkTarget is not null)
            {
                // A link is the folder form of zip-slip: loading would read files the package does not contain.
                var target = info.ResolveLinkTarget(returnFinalTarget: true)?.FullName;
                if (target is null || !target.StartsWith(prefix, StringComparison.Ordinal))
                {
                    throw new MmuPackageException(folder, MmuPackageProblem.LinkOutsidePackage, $"'{Relative(folder, info.FullName)}' is a link to '{info.LinkTarget}', outside the package.");
                }
            }

            entries.Add(info is FileInfo file
                ? new Entry(Relative(folder, file.FullName), file.FullName, file.Length)
                : new Entry(Relative(folder, info.FullName), info.FullName, 0, IsFolder: true));
        }

        return entries;
    }

    private static string Relative(string folder, string full) => Path.GetRelativePath(folder, full).Replace(Path.DirectorySeparatorChar, '/');

    private static List<Entry> ListZip(string zipPath, ZipArchive archive)
    {
        var entries = new List<Entry>();
        var seen = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
        foreach (var entry in archive.Entries)
        {
            var name = entry.FullName;
            var normalized = Normalize(zipPath, name);
            var isFolder = name.EndsWith('/') || name.EndsWith('\\');
            if (normalized.Length == 0)
            {
                continue;
            }

            // Two entries for one path would silently overwrite each other on extraction (and differ by case on Windows).
            if (!seen.Add(normalized + (isFolder ? "/" : string.Empty)))
            {
                throw new MmuPackageException(zipPath, MmuPackageProblem.DuplicateEntry, $"the entry '{name}' occurs more than once (names are compared ignoring case).");
            }

            entries.Add(new Entry(normalized, name, entry.Length, isFolder));
        }

        return entries;
    }

    /// <summary>Refuses names that could escape the extraction folder and returns the name with <c>/</c> separators, without <c>.</c> or empty segments.</summary>
    private static string Normalize(string zipPath, string name) =>
        RelativeFilePath.Problem(name) is { } problem
            ? throw new MmuPackageException(zipPath, MmuPackageProblem.InvalidEntryName, $"the entry '{name}' {problem}.")
            : RelativeFilePath.Normalize(name);

    private static MmuPackage FromEntries(string source, bool isZip, List<Entry> allEntries, Func<Entry, Stream> open)
    {
        var entries = allEntries.Where(e => !e.IsFolder).ToList();
        var descriptions = entries.Where(e => string.Equals(FileName(e.Path), Manifest.FileName, StringComparison.OrdinalIgnoreCase)).ToList();
        if (descriptions.Count == 0)
        {
            throw new MmuPackageException(source, MmuPackageProblem.NoDescription, $"it contains no {Manifest.FileName}; put it at the top or in one root folder (paper §3.8, Fig. 1).");
        }

        if (descriptions.Count > 1)
        {
            throw new MmuPackageException(source, MmuPackageProblem.SeveralDescriptions, $"it contains {descriptions.Count} {Manifest.FileName} files ({string.Join(", ", descriptions.Select(d => d.Path))}); a package holds exactly one MMU.");
        }

        var descriptionEntry = descriptions[0];
        var slash = descriptionEntry.Path.LastIndexOf('/');
        var root = slash < 0 ? string.Empty : descriptionEntry.Path[..slash];
        if (root.Contains('/'))
        {
            throw new MmuPackageException(source, MmuPackageProblem.DescriptionTooDeep, $"{descriptionEntry.Path} is nested too deep; description.json must be at the top or in one root folder (paper §3.8, Fig. 1).");
        }

        var rootPrefix = root.Length == 0 ? string.Empty : root + "/";
        var outside = entries.Where(e => !e.Path.StartsWith(rootPrefix, StringComparison.Ordinal)).Select(e => e.Path).ToList();
        if (outside.Count > 0)
        {
            throw new MmuPackageException(source, MmuPackageProblem.FilesOutsideRootFolder, $"{string.Join(", ", outside)} lie outside the root folder '{root}'; with a root folder every file must be inside it (paper §3.8, Fig. 1 b, c).");
        }

        var contracts = entries.Where(e => ContractAssemblies.IsContractAssembly(e.Path)).Select(e => e.Path).ToList();
        if (contracts.Count > 0)
        {
            throw new MmuPackageException(source, MmuPackageProblem.BundlesContractAssemblies, $"it carries its own copy of the contract assemblies ({string.Join(", ", contracts)}). " +
                $"The adapter supplies {string.Join(", ", ContractAssemblies.FileNames)}; a second copy would load the MMI types twice and the MMU could not be used. Remove them from the package.");
        }

        var files = entries
            .Select(e => new MmuPackageFile(e.Path[rootPrefix.Length..], e.Location, e.Length,
                MediaExtensions.TryGetValue(Path.GetExtension(e.Path), out var kind) ? kind : null))
            .OrderBy(f => f.RelativePath, StringComparer.Ordinal)
            .ToArray();
        // Folder entries outside the root hold nothing (files there were refused above), so they are not kept.
        var folders = allEntries
            .Where(e => e.IsFolder && e.Path.StartsWith(rootPrefix, StringComparison.Ordinal) && e.Path.Length > rootPrefix.Length)
            .Select(e => e.Path[rootPrefix.Length..])
            .Order(StringComparer.Ordinal)
            .ToArray();
        var descriptionFile = files.Single(f => string.Equals(f.Location, descriptionEntry.Location, StringComparison.Ordinal));

        var description = ReadDescription(source, isZip, descriptionEntry, open);
        var validation = ManifestValidator.Validate(description);
        if (!validation.IsValid)
        {
            throw new MmuPackageException(source, MmuPackageProblem.InvalidManifest, $"{descriptionEntry.Path} has errors: {string.Join("; ", validation.Errors)}.");
        }

        description.ID = validation.Id;
        var assembly = FindAssembly(source, description.AssemblyName, files);
        return new MmuPackage(source, isZip, root, description, validation, files, folders, descriptionFile, assembly);
    }

    private static MMUDescription ReadDescription(string source, bool isZip, Entry entry, Func<Entry, Stream> open)
    {
        if (entry.Length > MaxDescriptionBytes)
        {
            throw new MmuPackageException(source, MmuPackageProblem.DescriptionTooLarge, $"{entry.Path} is {entry.Length} bytes; a manifest may have at most {MaxDescriptionBytes} bytes.");
        }

        var sourceName = isZip ? $"{source}!/{entry.Location}" : entry.Location;
        using var stream = open(entry);
        // The length check above trusts the zip header; the bounded copy makes the limit hold for the real data too.
        using var limited = new MemoryStream();
        CopyAtMost(stream, limited, MaxDescriptionBytes,
            () => new MmuPackageException(source, MmuPackageProblem.DescriptionTooLarge, $"{entry.Path} is larger than {MaxDescriptionBytes} bytes; a manifest may have at most that."));
        limited.Position = 0;
        return Manifest.ReadMmuDescription(limited, sourceName);
    }

    private static MmuPackageFile FindAssembly(string source, string assemblyName, IReadOnlyList<MmuPackageFile> files)
    {
        // The validator already refused unsafe names, so this only unifies separators.
        var wanted = RelativeFilePath.Normalize(assemblyName);
        // Exact spelling first; then ignoring case, because manifests are mostly written on Windows.
        var exact = files.Where(f => string.Equals(f.RelativePath, wanted, StringComparison.Ordinal)).ToList();
        var matches = exact.Count > 0 ? exact : files.Where(f => string.Equals(f.RelativePath, wanted, StringComparison.OrdinalIgnoreCase)).ToList();
        if (matches.Count == 0 && !wanted.Contains('/'))
        {
            // A bare file name may sit in a sub-folder (for example bin/); MOSIM's loader searches the MMU folder too.
            matches = files.Where(f => string.Equals(FileName(f.RelativePath), wanted, StringComparison.OrdinalIgnoreCase)).ToList();
        }

        return matches.Count switch
        {
            1 => matches[0],
            0 => throw new MmuPackageException(source, MmuPackageProblem.AssemblyMissing, $"AssemblyName '{assemblyName}' is not in the package. Files: {string.Join(", ", files.Select(f => f.RelativePath))}."),
            _ => throw new MmuPackageException(source, MmuPackageProblem.AssemblyAmbiguous, $"AssemblyName '{assemblyName}' matches several files ({string.Join(", ", matches.Select(f => f.RelativePath))}); give its path below the package root."),
        };
    }

    private static string FileName(string path) => path[(path.LastIndexOf('/') + 1)..];
}
