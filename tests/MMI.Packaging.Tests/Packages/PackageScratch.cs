using System.IO.Compression;
using System.Text;
using MMICSharp.Manifests;
using MMIStandard;

namespace MMI.Packaging.Tests.Packages;

/// <summary>A temporary folder in which a test builds package folders and zips; removed afterwards.</summary>
internal sealed class PackageScratch : IDisposable
{
    public PackageScratch() => Folder = Directory.CreateTempSubdirectory("mmi-package-").FullName;

    public string Folder { get; }

    public static MMUDescription Description(string assemblyName = "ReachMMU.dll") =>
        new("ReachMMU", "mueller-robotik.example:ReachMMU/1.2.0", assemblyName, "Pose/Reach", "C#", "Jan", "1.2.0");

    public static byte[] Json(MMUDescription description) => Encoding.UTF8.GetBytes(Manifest.Write(description));

    /// <summary>A fake dll: the package code never loads it, so any bytes will do; its size makes length checks meaningful.</summary>
    public static byte[] Dll(string name) => Encoding.UTF8.GetBytes("MZ fake assembly " + name);

    public string Zip(string name, IEnumerable<(string Entry, byte[]? Content)> entries)
    {
        var path = Path.Combine(Folder, name);
        using var archive = ZipFile.Open(path, ZipArchiveMode.Create);
        foreach (var (entry, content) in entries)
        {
            var zipEntry = archive.CreateEntry(entry);
            if (content is not null)
            {
                using var stream = zipEntry.Open();
                stream.Write(content);
            }
        }

        return path;
    }

    public string Tree(string name, IEnumerable<(string RelativePath, byte[] Content)> files)
    {
        var root = Path.Combine(Folder, name);
        Directory.CreateDirectory(root);
        foreach (var (relative, content) in files)
        {
            var path = Path.Combine(root, relative.Replace('/', Path.DirectorySeparatorChar));
            Directory.CreateDirectory(Path.GetDirectoryName(path)!);
            File.WriteAllBytes(path, content);
        }

        return root;
    }

    public void Dispose()
    {
        try
        {
            Directory.Delete(Folder, recursive: true);
        }
        catch (IOException)
        {
            // A leftover temp folder must not fail the test that already ran.
        }
    }
}
