namespace MMIPackaging;

/// <summary>How a package is laid out (MMI paper §3.8, Fig. 1).</summary>
public enum MmuPackageLayout
{
    /// <summary>Fig. 1 a): description.json and the MMU at the top of the zip or folder.</summary>
    Flat = 0,

    /// <summary>Fig. 1 b) and c): everything inside one root folder, possibly with media and user files.</summary>
    RootFolder = 1,
}

/// <summary>The kind of a presentation file in a package (paper §3.8), recognised by extension.</summary>
public enum MmuMediaKind
{
    /// <summary>A still image for web shops and libraries: .png, .jpg, .jpeg, .bmp, .webp.</summary>
    Image = 0,

    /// <summary>An animated thumbnail: .gif.</summary>
    Thumbnail = 1,

    /// <summary>A video showing the MMU: .mp4.</summary>
    Video = 2,
}

/// <summary>A file inside an MMU package.</summary>
/// <param name="RelativePath">Path below the package root with <c>/</c> separators, for example <c>media/preview.png</c>.</param>
/// <param name="Location">Where it is: the full path on disk for a folder package, the zip entry name for a zip package.</param>
/// <param name="Length">Size in bytes (uncompressed for zip entries).</param>
/// <param name="MediaKind">The media kind when the file is an image, gif thumbnail or mp4 video; otherwise <see langword="null"/>.</param>
public sealed record MmuPackageFile(string RelativePath, string Location, long Length, MmuMediaKind? MediaKind);
