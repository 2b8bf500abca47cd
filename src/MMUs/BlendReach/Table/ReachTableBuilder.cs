using MMICSharp.Common;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Table;

namespace MMUs.BlendReach;

/// <summary>Samples the lookup table that ships with the MMU from its source clips. The build runs this on the
/// just-compiled assembly (see <c>tools/BlendReach.TableBuilder</c>) and writes the table into <c>obj/</c>, from where
/// it is copied into the output and the package; <c>tools/BlendReach.Tools table</c> writes one anywhere.</summary>
public static class ReachTableBuilder
{
    /// <summary>File name of the table in the package's <c>Data</c> folder.</summary>
    public const string DefaultFileName = "reach-table.csv";

    /// <summary>Samples the right arm's blend space of the clips in <paramref name="clipsFolder"/>, played on the default
    /// avatar (<see cref="DefaultAvatar.Create"/>), at 8 samples per blend-space cell along each axis (33 × 33 × 17
    /// entries for the shipped 5 × 5 × 3 clips), and writes the table as CSV (columns u, v, right, up, forward, w;
    /// metres relative to the pelvis).</summary>
    /// <param name="clipsFolder">Folder with <c>blend-space.json</c> and the BVH clips.</param>
    /// <param name="csvPath">The CSV to write; its folder is created.</param>
    public static void BuildFromClips(string clipsFolder, string csvPath)
    {
        ArgumentNullException.ThrowIfNull(clipsFolder);
        ArgumentNullException.ThrowIfNull(csvPath);
        var library = ClipLibrary.Load(clipsFolder, DefaultAvatar.Create());
        var table = ReachTable.Build(library, ReachSide.Right);
        var folder = Path.GetDirectoryName(Path.GetFullPath(csvPath));
        if (folder != null)
        {
            Directory.CreateDirectory(folder);
        }

        table.WriteCsv(csvPath);
    }
}
