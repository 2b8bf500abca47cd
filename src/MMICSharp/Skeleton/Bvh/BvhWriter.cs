using System.Globalization;
using System.Text;

namespace MMICSharp.Skeleton.Bvh;

/// <summary>Writes the BVH text format. Numbers are written in the invariant culture with the shortest form that reads
/// back to the same double, so <see cref="BvhReader"/> restores every value exactly.</summary>
public static class BvhWriter
{
    /// <summary>Writes <paramref name="document"/> to a file (UTF-8, LF line ends).</summary>
    /// <param name="document">The document.</param>
    /// <param name="path">The file path.</param>
    public static void WriteFile(BvhDocument document, string path)
    {
        ArgumentNullException.ThrowIfNull(path);
        File.WriteAllText(path, Write(document), new UTF8Encoding(false));
    }

    /// <summary>Formats <paramref name="document"/> as BVH text.</summary>
    /// <param name="document">The document.</param>
    /// <returns>The text.</returns>
    /// <exception cref="ArgumentException">A frame has the wrong number of values.</exception>
    public static string Write(BvhDocument document)
    {
        ArgumentNullException.ThrowIfNull(document);
        var sb = new StringBuilder();
        sb.Append("HIERARCHY\n");
        WriteJoint(sb, document.Root, 0, isRoot: true);
        sb.Append("MOTION\n");
        sb.Append("Frames: ").Append(document.Frames.Count.ToString(CultureInfo.InvariantCulture)).Append('\n');
        sb.Append("Frame Time: ").Append(Format(document.FrameTime)).Append('\n');
        var channels = document.ChannelCount;
        foreach (var (frame, index) in document.Frames.Select((f, i) => (f, i)))
        {
            if (frame.Length != channels)
            {
                throw new ArgumentException($"Frame {index} has {frame.Length} values; the hierarchy has {channels} channels.", nameof(document));
            }

            sb.AppendJoin(' ', frame.Select(Format)).Append('\n');
        }

        return sb.ToString();
    }

    private static void WriteJoint(StringBuilder sb, BvhJoint joint, int depth, bool isRoot)
    {
        var indent = new string('\t', depth);
        sb.Append(indent).Append(isRoot ? "ROOT " : "JOINT ").Append(joint.Name).Append('\n');
        sb.Append(indent).Append("{\n");
        sb.Append(indent).Append("\tOFFSET ").Append(Format(joint.Offset)).Append('\n');
        sb.Append(indent).Append("\tCHANNELS ").Append(joint.Channels.Count.ToString(CultureInfo.InvariantCulture));
        foreach (var channel in joint.Channels)
        {
            sb.Append(' ').Append(channel.ToString());
        }

        sb.Append('\n');
        foreach (var child in joint.Children)
        {
            WriteJoint(sb, child, depth + 1, isRoot: false);
        }

        if (joint.EndSite is { } end)
        {
            sb.Append(indent).Append("\tEnd Site\n");
            sb.Append(indent).Append("\t{\n");
            sb.Append(indent).Append("\t\tOFFSET ").Append(Format(end)).Append('\n');
            sb.Append(indent).Append("\t}\n");
        }

        sb.Append(indent).Append("}\n");
    }

    private static string Format(BvhVector v) => $"{Format(v.X)} {Format(v.Y)} {Format(v.Z)}";

    // Normalise −0 so files do not differ by the sign of zero.
    private static string Format(double value) => (value == 0 ? 0.0 : value).ToString("R", CultureInfo.InvariantCulture);
}
