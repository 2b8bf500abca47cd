using MMIPackaging;
using static MMI.Packaging.Tests.Packages.PackageScratch;

namespace MMI.Packaging.Tests.Packages;

public sealed class MmuPackageTests : IDisposable
{
    private readonly PackageScratch scratch = new();

    public void Dispose() => scratch.Dispose();

    private static (string, byte[]?)[] FlatEntries() =>
        [("description.json", Json(Description())), ("ReachMMU.dll", Dll("ReachMMU"))];

    private static (string, byte[]?)[] LayoutCEntries() =>
    [
        ("ReachMMU/", null),
        ("ReachMMU/description.json", Json(Description())),
        ("ReachMMU/bin/ReachMMU.dll", Dll("ReachMMU")),
        ("ReachMMU/bin/Helper.dll", Dll("Helper")),
        ("ReachMMU/images/shop.png", [1, 2, 3]),
        ("ReachMMU/images/library.JPG", [4]),
        ("ReachMMU/thumbnail.gif", [5, 6]),
        ("ReachMMU/video.mp4", [7, 8, 9, 10]),
        ("ReachMMU/user/notes.txt", [11]),
        ("ReachMMU/user/empty/", null),
    ];

    [Fact]
    public void Zip_layout_a_files_at_the_top()
    {
        var zip = scratch.Zip("a.zip", FlatEntries());

        var package = MmuPackage.Open(zip);

        Assert.True(package.IsZip);
        Assert.Equal(MmuPackageLayout.Flat, package.Layout);
        Assert.Equal(string.Empty, package.Root);
        Assert.Equal("ReachMMU", package.Description.Name);
        Assert.Equal("ReachMMU.dll", package.AssemblyFile.Location);
        Assert.Equal("description.json", package.DescriptionFile.RelativePath);
        Assert.Empty(package.MediaFiles);
        Assert.Null(package.Thumbnail);
    }

    [Fact]
    public void Zip_layout_b_one_root_folder()
    {
        var zip = scratch.Zip("b.zip", [("ReachMMU/description.json", Json(Description())), ("ReachMMU/ReachMMU.dll", Dll("ReachMMU"))]);

        var package = MmuPackage.Open(zip);

        Assert.Equal(MmuPackageLayout.RootFolder, package.Layout);
        Assert.Equal("ReachMMU", package.RootFolderName);
        Assert.Equal("ReachMMU/", package.Root);
        Assert.Equal("ReachMMU/ReachMMU.dll", package.AssemblyFile.Location);
        Assert.Equal("ReachMMU.dll", package.AssemblyFile.RelativePath);
    }

    [Fact]
    public void Zip_layout_c_root_folder_with_media_and_user_files()
    {
        var zip = scratch.Zip("c.zip", LayoutCEntries());

        var package = MmuPackage.Open(zip);

        Assert.Equal(MmuPackageLayout.RootFolder, package.Layout);
        Assert.Equal("ReachMMU/bin/ReachMMU.dll", package.AssemblyFile.Location);
        Assert.Equal(Dll("ReachMMU").Length, package.AssemblyFile.Length);
        Assert.Equal(
            new[] { ("images/library.JPG", MmuMediaKind.Image), ("images/shop.png", MmuMediaKind.Image), ("thumbnail.gif", MmuMediaKind.Thumbnail), ("video.mp4", MmuMediaKind.Video) },
            package.MediaFiles.Select(m => (m.RelativePath, m.MediaKind!.Value)));
        Assert.Equal("ReachMMU/thumbnail.gif", package.Thumbnail!.Location);
        Assert.Equal(4, package.Video!.Length);
        Assert.Contains(package.Files, f => string.Equals(f.RelativePath, "user/notes.txt", StringComparison.Ordinal) && f.MediaKind is null);
        Assert.Equal(8, package.Files.Count);
    }

    [Fact]
    public void Folder_layouts_a_b_and_c()
    {
        var flat = scratch.Tree("flat", [("description.json", Json(Description())), ("ReachMMU.dll", Dll("ReachMMU"))]);
        var rooted = scratch.Tree("rooted", [("ReachMMU/description.json", Json(Description())), ("ReachMMU/ReachMMU.dll", Dll("ReachMMU"))]);
        var withMedia = scratch.Tree("media", LayoutCEntries().Where(e => e.Item2 is not null).Select(e => (e.Item1, e.Item2!)));
        Directory.CreateDirectory(Path.Combine(withMedia, "ReachMMU", "user", "empty"));

        var a = MmuPackage.Open(flat);
        var b = MmuPackage.Open(rooted);
        var c = MmuPackage.Open(withMedia);

        Assert.False(a.IsZip);
        Assert.Equal(MmuPackageLayout.Flat, a.Layout);
        Assert.Equal(flat, a.Root);
        Assert.Equal(Path.Combine(flat, "ReachMMU.dll"), a.AssemblyFile.Location);
        Assert.Equal(MmuPackageLayout.RootFolder, b.Layout);
        Assert.Equal(Path.Combine(rooted, "ReachMMU"), b.Root);
        Assert.True(File.Exists(b.AssemblyFile.Location));
        Assert.Equal(4, c.MediaFiles.Count);
        Assert.Equal(["bin", "images", "user", "user/empty"], c.Folders);
        Assert.Equal(Path.Combine(withMedia, "ReachMMU", "bin", "ReachMMU.dll"), c.AssemblyFile.Location);
    }

    [Fact]
    public void Extracting_a_zip_gives_a_flat_folder_ready_for_loading()
    {
        var zip = scratch.Zip("c.zip", LayoutCEntries());
        var destination = Path.Combine(scratch.Folder, "out", "ReachMMU");

        var extracted = MmuPackage.Open(zip).ExtractTo(destination);

        Assert.False(extracted.IsZip);
        Assert.Equal(MmuPackageLayout.Flat, extracted.Layout);
        Assert.Equal(Path.Combine(destination, "description.json"), extracted.DescriptionFile.Location);
        Assert.Equal(Dll("ReachMMU"), File.ReadAllBytes(extracted.AssemblyFile.Location));
        Assert.Equal(new byte[] { 7, 8, 9, 10 }, File.ReadAllBytes(Path.Combine(destination, "video.mp4")));
        Assert.Equal(8, Directory.GetFiles(destination, "*", SearchOption.AllDirectories).Length);
        Assert.True(Directory.Exists(Path.Combine(destination, "user", "empty")));
        Assert.Equal(["bin", "images", "user", "user/empty"], extracted.Folders);
    }

    [Fact]
    public void Extracting_into_a_folder_with_content_is_refused_and_keeps_it()
    {
        var zip = scratch.Zip("a.zip", FlatEntries());
        var destination = scratch.Tree("busy", [("keep.txt", [42])]);

        var e = Assert.Throws<MmuPackageException>(() => MmuPackage.Open(zip).ExtractTo(destination));

        Assert.Contains("not an empty folder", e.Message);
        Assert.Equal([42], File.ReadAllBytes(Path.Combine(destination, "keep.txt")));
        Assert.Single(Directory.GetFiles(destination));
    }

    [Fact]
    public void Extracting_a_zip_that_changed_since_opening_removes_what_it_wrote()
    {
        var zip = scratch.Zip("a.zip", FlatEntries());
        var package = MmuPackage.Open(zip);
        File.Delete(zip);
        scratch.Zip("a.zip", [("description.json", Json(Description()))]);
        var destination = Path.Combine(scratch.Folder, "out");

        var e = Assert.Throws<MmuPackageException>(() => package.ExtractTo(destination));

        Assert.Contains("ReachMMU.dll", e.Message);
        Assert.False(Directory.Exists(destination));
    }

    [Fact]
    public void A_folder_package_can_be_copied_with_ExtractTo()
    {
        var source = scratch.Tree("src", [("ReachMMU/description.json", Json(Description())), ("ReachMMU/ReachMMU.dll", Dll("ReachMMU"))]);

        var copy = MmuPackage.Open(source).ExtractTo(Path.Combine(scratch.Folder, "copy"));

        Assert.Equal(MmuPackageLayout.Flat, copy.Layout);
        Assert.Equal(Dll("ReachMMU"), File.ReadAllBytes(copy.AssemblyFile.Location));
        Assert.True(File.Exists(Path.Combine(source, "ReachMMU", "ReachMMU.dll")));
    }

    [Fact]
    public void A_folder_package_cannot_be_copied_into_itself()
    {
        var source = scratch.Tree("self", [("description.json", Json(Description())), ("ReachMMU.dll", Dll("ReachMMU"))]);

        var e = Assert.Throws<MmuPackageException>(() => MmuPackage.Open(source).ExtractTo(Path.Combine(source, "copy")));

        Assert.Contains("inside the package folder", e.Message);
        Assert.False(Directory.Exists(Path.Combine(source, "copy")));
    }

    [Fact]
    public void Extracting_where_a_file_blocks_the_folder_is_a_package_error()
    {
        var zip = scratch.Zip("a.zip", FlatEntries());
        var blocker = Path.Combine(scratch.Folder, "blocker");
        File.WriteAllText(blocker, "x");

        var e = Assert.Throws<MmuPackageException>(() => MmuPackage.Open(zip).ExtractTo(Path.Combine(blocker, "out")));

        Assert.Contains("failed", e.Message);
        Assert.Equal("x", File.ReadAllText(blocker));
    }

    [Fact]
    public void The_ID_is_trimmed_and_the_warning_kept()
    {
        var description = Description();
        description.ID = "  " + description.ID + " ";
        var zip = scratch.Zip("a.zip", [("description.json", Json(description)), ("ReachMMU.dll", Dll("ReachMMU"))]);

        var package = MmuPackage.Open(zip);

        Assert.Equal("mueller-robotik.example:ReachMMU/1.2.0", package.Description.ID);
        Assert.Contains(package.Validation.Warnings, w => string.Equals(w.Field, "ID", StringComparison.Ordinal));
    }

    [Fact]
    public void AssemblyName_matches_case_insensitively_and_by_relative_path()
    {
        var caseZip = scratch.Zip("case.zip", [("description.json", Json(Description("reachmmu.DLL"))), ("ReachMMU.dll", Dll("x"))]);
        var pathZip = scratch.Zip("path.zip",
        [
            ("M/description.json", Json(Description("net10/ReachMMU.dll"))),
            ("M/net10/ReachMMU.dll", Dll("new")),
            ("M/net45/ReachMMU.dll", Dll("old")),
        ]);

        Assert.Equal("ReachMMU.dll", MmuPackage.Open(caseZip).AssemblyFile.Location);
        Assert.Equal("M/net10/ReachMMU.dll", MmuPackage.Open(pathZip).AssemblyFile.Location);
    }
}
