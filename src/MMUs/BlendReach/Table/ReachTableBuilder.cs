using MMICSharp.Common;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Table;

namespace MMUs.BlendReach;

/// <summary>Builds the lookup table that ships with the MMU from its source clips (the build runs this when the clips
/// change; see <c>tools/BlendReach.TableBuilder</c>).</summary>
public static class ReachTableBuilder
{
    /// <summary>File name of the table in the package's <c>Data</c> folder.</summary>
    public const string DefaultFileName = "reach-table.csv";

    /// <summary>Samples the right arm's blend space of the clips in <paramref name="clipsFolder"/>, played on the default
    /// avatar (<see cref="DefaultAvatar.Create"/>), in steps of 0.01, and writes the table as CSV.</summary>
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
