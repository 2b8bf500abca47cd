using System.IO.Compression;
using MMIPackaging.Manifests;

namespace MMIPackaging;

/// <summary>
/// The media rules of <c>mmi validate</c> (paper §3.8: images, a gif thumbnail and an mp4 video are optional).
/// </summary>
/// <remarks>
/// A media file's content must match its extension by its first bytes, because shops and libraries pick the viewer by
/// the extension: <c>.png</c> starts with the PNG signature <c>89 50 4E 47 0D 0A 1A 0A</c>, <c>.jpg</c>/<c>.jpeg</c>
/// with <c>FF D8 FF</c>, <c>.bmp</c> with <c>BM</c>, <c>.webp</c> with <c>RIFF</c> and <c>WEBP</c> at offset 8,
/// <c>.gif</c> with <c>GIF87a</c> or <c>GIF89a</c>, <c>.mp4</c> with an <c>ftyp</c> box at offset 4; a mismatch is an
/// error. More than one gif or more than one mp4 is a warning: the paper names one animated thumbnail and one video,
/// and a tool shows only the first (in ordinal path order).
/// </remarks>
internal static class MediaChecks
{
    private const int HeaderBytes = 12;

    public static IReadOnlyList<ValidationProblem> Check(MmuPackage package)
    {
        var problems = new List<ValidationProblem>();
        if (package.MediaFiles.Count == 0)
        {
            return problems;
        }

        using var archive = package.IsZip ? ZipFile.OpenRead(package.SourcePath) : null;
        foreach (var file in package.MediaFiles)
        {
            var name = package.IsZip ? $"{package.SourcePath}!/{file.Location}" : file.Location;
            var header = ReadHeader(archive, file);
            var extension = Path.GetExtension(file.RelativePath).ToLowerInvariant();
            if (!Matches(extension, header))
            {
                problems.Add(new ValidationProblem(ManifestSeverity.Error, name, null, null, null,
                    $"the content is not {Expected(extension)}, although the extension {extension} says so; a shop or library would show a broken file. Convert it or fix the extension."));
            }
        }

        Several(problems, package, MmuMediaKind.Thumbnail, "gif thumbnails", "thumbnail");
        Several(problems, package, MmuMediaKind.Video, "mp4 videos", "video");
        return problems;
    }

    private static void Several(List<ValidationProblem> problems, MmuPackage package, MmuMediaKind kind, string what, string single)
    {
        var files = package.MediaFiles.Where(f => f.MediaKind == kind).Select(f => f.RelativePath).ToArray();
        if (files.Length > 1)
        {
            problems.Add(new ValidationProblem(ManifestSeverity.Warning, package.SourcePath, null, null, null,
                $"the package holds {files.Length} {what} ({string.Join(", ", files)}); the paper names one {single}, and tools show only {files[0]}."));
        }
    }

    private static byte[] ReadHeader(ZipArchive? archive, MmuPackageFile file)
    {
        using var stream = archive is null ? File.OpenRead(file.Location) : archive.GetEntry(file.Location)!.Open();
        var header = new byte[HeaderBytes];
        var total = 0;
        int read;
        while (total < header.Length && (read = stream.Read(header, total, header.Length - total)) > 0)
        {
            total += read;
        }

        return header[..total];
    }

    private static bool Matches(string extension, byte[] h) => extension switch
    {
        ".png" => StartsWith(h, 0, [0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A]),
        ".jpg" or ".jpeg" => StartsWith(h, 0, [0xFF, 0xD8, 0xFF]),
        ".bmp" => StartsWith(h, 0, "BM"u8),
        ".webp" => StartsWith(h, 0, "RIFF"u8) && StartsWith(h, 8, "WEBP"u8),
        ".gif" => StartsWith(h, 0, "GIF87a"u8) || StartsWith(h, 0, "GIF89a"u8),
        ".mp4" => StartsWith(h, 4, "ftyp"u8),
        _ => true,
    };

    private static string Expected(string extension) => extension switch
    {
        ".png" => "a PNG image",
        ".jpg" or ".jpeg" => "a JPEG image",
        ".bmp" => "a BMP image",
        ".webp" => "a WebP image",
        ".gif" => "a GIF image",
        ".mp4" => "an MP4 video",
        _ => "what it should be",
    };

    private static bool StartsWith(byte[] data, int offset, ReadOnlySpan<byte> signature) =>
        data.Length >= offset + signature.Length && data.AsSpan(offset, signature.Length).SequenceEqual(signature);
}
