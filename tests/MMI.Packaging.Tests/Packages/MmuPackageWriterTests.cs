using System.IO.Compression;
using MMIPackaging;
using static MMI.Packaging.Tests.Packages.PackageScratch;

namespace MMI.Packaging.Tests.Packages;

public sealed class MmuPackageWriterTests : IDisposable
{
    private readonly PackageScratch scratch = new();

    public void Dispose() => scratch.Dispose();

    private static (string, byte[])[] Files() =>
    [
        ("ReachMMU/description.json", Json(Description("bin/ReachMMU.dll"))),
        ("ReachMMU/bin/ReachMMU.dll", Dll("ReachMMU")),
        ("ReachMMU/bin/Helper.dll", Dll("Helper")),
        ("ReachMMU/images/shop.png", [0x89, 0x50, 0x4E, 0x47, 1, 2, 3]),
        ("ReachMMU/user/notes.txt", "some notes"u8.ToArray()),
        ("ReachMMU/user/a-b.txt", [42]),
    ];

    private string Pack(string folder, string name)
    {
        var zip = Path.Combine(scratch.Folder, name);
        MmuPackageWriter.WriteZip(folder, zip);
        return zip;
    }

    [Fact]
    public void Entries_are_sorted_with_fixed_metadata_and_the_zip_opens_as_a_package()
    {
        var folder = scratch.Tree("tree", Files());
        Directory.CreateDirectory(Path.Combine(folder, "ReachMMU", "user", "empty"));

        var zip = Pack(folder, "out.zip");

        using (var archive = ZipFile.OpenRead(zip))
        {
            var names = archive.Entries.Select(e => e.FullName).ToArray();
            Assert.Equal(names.Order(StringComparer.Ordinal), names, StringComparer.Ordinal);
            Assert.Contains("ReachMMU/", names, StringComparer.Ordinal);
            Assert.Contains("ReachMMU/user/empty/", names, StringComparer.Ordinal);
            Assert.Equal(11, names.Length);
            Assert.All(archive.Entries, e => Assert.Equal(new DateTime(2000, 1, 1), e.LastWriteTime.DateTime));
            Assert.All(archive.Entries, e => Assert.Equal(
                e.FullName.EndsWith('/') ? MmuPackageWriter.FolderAttributes : MmuPackageWriter.FileAttributes, e.ExternalAttributes));
            Assert.Equal(0x81A4, (archive.GetEntry("ReachMMU/bin/ReachMMU.dll")!.ExternalAttributes >> 16) & 0xFFFF);
        }

        var package = MmuPackage.Open(zip);
        Assert.Equal(MmuPackageLayout.RootFolder, package.Layout);
        Assert.Equal("bin/ReachMMU.dll", package.AssemblyFile.RelativePath);
        Assert.Contains("user/empty", package.Folders, StringComparer.Ordinal);

        // Round trip: extracting and packing again gives the same bytes.
        var extracted = package.ExtractTo(Path.Combine(scratch.Folder, "extracted"));
        var flat = Pack(extracted.SourcePath, "flat.zip");
        Assert.Equal(MmuPackageLayout.Flat, MmuPackage.Open(flat).Layout);
        foreach (var (relative, content) in Files())
        {
            Assert.Equal(content, File.ReadAllBytes(Path.Combine(extracted.SourcePath, relative["ReachMMU/".Length..])));
        }
    }

    [Fact]
    public void Same_files_give_the_same_bytes_whatever_the_mtimes_and_creation_order()
    {
        var first = scratch.Tree("first", Files());
        var second = scratch.Tree("second", Files().Reverse());
        foreach (var file in Directory.EnumerateFileSystemEntries(second, "*", SearchOption.AllDirectories))
        {
            File.SetLastWriteTimeUtc(file, new DateTime(2031, 5, 6, 7, 8, 9, DateTimeKind.Utc));
        }

        var a = File.ReadAllBytes(Pack(first, "a.zip"));
        var b = File.ReadAllBytes(Pack(second, "b.zip"));
        var again = File.ReadAllBytes(Pack(first, "a.zip"));

        Assert.Equal(a, b);
        Assert.Equal(a, again);
    }

    [Fact]
    public void A_changed_file_changes_the_bytes()
    {
        var folder = scratch.Tree("tree", Files());
        var before = File.ReadAllBytes(Pack(folder, "a.zip"));
        File.WriteAllBytes(Path.Combine(folder, "ReachMMU", "user", "notes.txt"), "other notes"u8.ToArray());

        Assert.NotEqual(before, File.ReadAllBytes(Pack(folder, "a.zip")));
    }

    [Fact]
    public void A_zip_inside_the_folder_is_refused_and_nothing_is_written()
    {
        var folder = scratch.Tree("tree", Files());
        var inside = Path.Combine(folder, "ReachMMU", "self.zip");

        var e = Assert.Throws<ArgumentException>(() => MmuPackageWriter.WriteZip(folder, inside));

        Assert.Contains("inside the package folder", e.Message);
        Assert.False(File.Exists(inside));
        Assert.Empty(Directory.EnumerateFiles(folder, "*.tmp", SearchOption.AllDirectories));
    }

    [Fact]
    public void A_link_pointing_outside_is_refused_and_the_old_zip_is_kept()
    {
        var folder = scratch.Tree("tree", Files());
        var zip = Path.Combine(scratch.Folder, "out.zip");
        File.WriteAllBytes(zip, [1, 2, 3]);
        var secret = Path.Combine(scratch.Folder, "secret.txt");
        File.WriteAllText(secret, "not part of the package");
        File.CreateSymbolicLink(Path.Combine(folder, "ReachMMU", "user", "link.txt"), secret);

        var e = Assert.Throws<MmuPackageException>(() => MmuPackageWriter.WriteZip(folder, zip));

        Assert.Contains("outside the package", e.Message);
        Assert.Equal(new byte[] { 1, 2, 3 }, File.ReadAllBytes(zip));
        Assert.Equal(2, Directory.EnumerateFiles(scratch.Folder).Count()); // out.zip and secret.txt, no temp file
    }

    [Fact]
    public void A_link_to_a_folder_is_refused()
    {
        var folder = scratch.Tree("tree", Files());
        Directory.CreateSymbolicLink(Path.Combine(folder, "ReachMMU", "more"), Path.Combine(folder, "ReachMMU", "user"));

        var e = Assert.Throws<MmuPackageException>(() => MmuPackageWriter.WriteZip(folder, Path.Combine(scratch.Folder, "out.zip")));

        Assert.Contains("link to the folder", e.Message);
    }

    [Fact]
    public void A_link_to_a_file_inside_is_packed_as_its_content()
    {
        var folder = scratch.Tree("tree", Files());
        File.CreateSymbolicLink(Path.Combine(folder, "ReachMMU", "user", "copy.txt"), Path.Combine(folder, "ReachMMU", "user", "notes.txt"));

        var zip = Pack(folder, "out.zip");

        using var archive = ZipFile.OpenRead(zip);
        using var reader = new StreamReader(archive.GetEntry("ReachMMU/user/copy.txt")!.Open());
        Assert.Equal("some notes", reader.ReadToEnd());
    }

    [Fact]
    public void A_missing_folder_is_refused()
    {
        Assert.Throws<DirectoryNotFoundException>(() => MmuPackageWriter.WriteZip(Path.Combine(scratch.Folder, "none"), Path.Combine(scratch.Folder, "out.zip")));
    }
}
