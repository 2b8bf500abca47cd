using System.Globalization;
using CsvHelper;
using CsvHelper.Configuration;
using MMICoSimulation.Recording;
using MMIStandard;

namespace MMICoSimulation.Output;

/// <summary>Writes the joint channels of a recording as CSV, one row per frame.</summary>
/// <remarks>
/// Layout: a header row, then one row per element of <see cref="MotionRecording.Frames"/> (row 0 is the posture before
/// the first step). Columns:
/// <list type="bullet">
/// <item><c>frame</c>: the frame number, 0 for the posture before the first step.</item>
/// <item><c>time</c>: simulated seconds, <c>frame × FrameTime</c>.</item>
/// <item>then one column per PostureData value, in the avatar description's layout (zero-posture joint order, each
/// joint's channels in order), named <c>&lt;joint ID&gt;.&lt;channel&gt;</c> with the channel written as
/// <c>Tx</c>, <c>Ty</c>, <c>Tz</c> (translation, metres, in the joint's parent frame as the intermediate skeleton
/// defines it) and <c>Qw</c>, <c>Qx</c>, <c>Qy</c>, <c>Qz</c> (local rotation quaternion), for example
/// <c>PelvisCentre.Tx</c> … <c>C4C5Joint.Qw</c>, <c>C4C5Joint.Qx</c>. Joints without channels (tips) have no
/// columns.</item>
/// </list>
/// Numbers use the invariant culture and the shortest round-trip form ("R"), so parsing a cell with
/// <see cref="double.Parse(string, IFormatProvider)"/> gives back the exact double. The separator is a comma and
/// lines end with <c>\n</c>.
/// </remarks>
public static class JointChannelCsv
{
    /// <summary>The column names for <paramref name="avatar"/>: <c>frame</c>, <c>time</c>, then one per channel.</summary>
    /// <param name="avatar">The avatar description; its zero posture defines the channels.</param>
    /// <returns>A new list.</returns>
    public static List<string> ColumnNames(MAvatarDescription avatar)
    {
        ArgumentNullException.ThrowIfNull(avatar);
        var names = new List<string> { "frame", "time" };
        names.AddRange(ChannelNames(avatar));
        return names;
    }

    /// <summary>The channel column names for <paramref name="avatar"/> in PostureData order.</summary>
    /// <param name="avatar">The avatar description.</param>
    /// <returns>A new list with one name per PostureData value.</returns>
    public static List<string> ChannelNames(MAvatarDescription avatar)
    {
        ArgumentNullException.ThrowIfNull(avatar);
        var joints = avatar.ZeroPosture?.Joints ?? throw new ArgumentException($"The description of avatar {avatar.AvatarID} has no zero posture.", nameof(avatar));
        var names = new List<string>();
        foreach (var joint in joints)
        {
            foreach (var channel in joint.Channels ?? [])
            {
                names.Add(joint.ID + "." + Suffix(channel));
            }
        }

        return names;
    }

    /// <summary>Writes <paramref name="recording"/> to <paramref name="path"/> (overwriting it).</summary>
    /// <param name="recording">The recording.</param>
    /// <param name="path">The CSV file.</param>
    /// <exception cref="ArgumentException">A frame has fewer values than the avatar's channels.</exception>
    public static void Write(MotionRecording recording, string path)
    {
        ArgumentNullException.ThrowIfNull(recording);
        ArgumentException.ThrowIfNullOrEmpty(path);
        using var writer = new StreamWriter(path, append: false, new System.Text.UTF8Encoding(encoderShouldEmitUTF8Identifier: false));
        Write(recording, writer);
    }

    /// <summary>Writes <paramref name="recording"/> as CSV to <paramref name="writer"/>.</summary>
    /// <param name="recording">The recording.</param>
    /// <param name="writer">Where the text goes; left open.</param>
    /// <exception cref="ArgumentException">A frame has fewer values than the avatar's channels.</exception>
    public static void Write(MotionRecording recording, TextWriter writer)
    {
        ArgumentNullException.ThrowIfNull(recording);
        ArgumentNullException.ThrowIfNull(writer);
        var columns = ColumnNames(recording.Avatar);
        var channelCount = columns.Count - 2;
        var configuration = new CsvConfiguration(CultureInfo.InvariantCulture) { NewLine = "\n" };
        using var csv = new CsvWriter(writer, configuration, leaveOpen: true);
        foreach (var name in columns)
        {
            csv.WriteField(name);
        }

        csv.NextRecord();
        for (var f = 0; f < recording.Frames.Count; f++)
        {
            var values = recording.Frames[f].PostureData ?? [];
            if (values.Count < channelCount)
            {
                throw new ArgumentException($"Frame {f} of avatar {recording.AvatarId} has {values.Count} values; its skeleton has {channelCount} channels.", nameof(recording));
            }

            csv.WriteField(f.ToString(CultureInfo.InvariantCulture));
            csv.WriteField(Number(f * recording.FrameTime));
            for (var k = 0; k < channelCount; k++)
            {
                csv.WriteField(Number(values[k]));
            }

            csv.NextRecord();
        }

        csv.Flush();
    }

    // Strings rather than CsvHelper's own double conversion, so the round-trip format is explicit and cannot depend
    // on its type-converter defaults.
    private static string Number(double value) => value.ToString("R", CultureInfo.InvariantCulture);

    private static string Suffix(MChannel channel) => channel switch
    {
        MChannel.XOffset => "Tx",
        MChannel.YOffset => "Ty",
        MChannel.ZOffset => "Tz",
        MChannel.WRotation => "Qw",
        MChannel.XRotation => "Qx",
        MChannel.YRotation => "Qy",
        MChannel.ZRotation => "Qz",
        _ => channel.ToString(),
    };
}
