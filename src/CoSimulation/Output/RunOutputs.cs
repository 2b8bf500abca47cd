using MMICoSimulation.Recording;
using MMICoSimulation.Viewer;
using MMICSharp.Skeleton.Bvh;

namespace MMICoSimulation.Output;

/// <summary>Writes the files of a run: BVH and CSV per avatar, one events log and one viewer page.</summary>
/// <remarks>
/// Files in <c>folder</c> for base name <c>b</c>:
/// <list type="bullet">
/// <item><c>b.bvh</c>: the first avatar's motion (<see cref="BvhSkeletonConverter"/> defaults: centimetres,
/// right-handed Y-up axes; hierarchy = the avatar's intermediate skeleton; frame time = the recording's).</item>
/// <item><c>b.csv</c>: the first avatar's joint channels per frame (<see cref="JointChannelCsv"/>).</item>
/// <item><c>b.events.jsonl</c>: the events of all avatars (<see cref="EventLog"/>).</item>
/// <item><c>b.html</c>: the offline viewer of all avatars (<see cref="ViewerPage"/>).</item>
/// <item><c>b.&lt;avatar ID&gt;.bvh</c> and <c>b.&lt;avatar ID&gt;.csv</c> for every further avatar (characters not
/// allowed in file names become <c>_</c>).</item>
/// </list>
/// </remarks>
public static class RunOutputs
{
    /// <summary>Writes the files of a run, creating <paramref name="folder"/> if needed and overwriting older files.</summary>
    /// <param name="recordings">One recording per avatar; at least one.</param>
    /// <param name="folder">The output folder.</param>
    /// <param name="baseName">The file name without extension, e.g. the scenario name.</param>
    /// <returns>The paths written.</returns>
    /// <exception cref="ArgumentException">No recording, an empty name, or a frame with fewer values than the avatar's channels.</exception>
    public static RunOutputFiles Write(IReadOnlyList<MotionRecording> recordings, string folder, string baseName)
    {
        ArgumentNullException.ThrowIfNull(recordings);
        ArgumentException.ThrowIfNullOrWhiteSpace(folder);
        ArgumentException.ThrowIfNullOrWhiteSpace(baseName);
        if (recordings.Count == 0)
        {
            throw new ArgumentException("A run needs at least one recording.", nameof(recordings));
        }

        // Checked before anything is written, so a bad recording does not leave half a set of files behind.
        for (var i = 0; i < recordings.Count; i++)
        {
            Validate(recordings[i] ?? throw new ArgumentException($"Recording {i} is null.", nameof(recordings)));
        }

        Directory.CreateDirectory(folder);
        var all = new List<string>();
        var used = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
        string? firstBvh = null;
        string? firstCsv = null;
        for (var i = 0; i < recordings.Count; i++)
        {
            var recording = recordings[i];
            var stem = i == 0 ? baseName : baseName + "." + FileSafe(recording.AvatarId);

            // Two avatars whose IDs only differ in characters that are not allowed in file names must not overwrite each other.
            var unique = stem;
            for (var n = 2; !used.Add(unique); n++)
            {
                unique = stem + "." + n.ToString(System.Globalization.CultureInfo.InvariantCulture);
            }

            var bvh = Path.Combine(folder, unique + ".bvh");
            var csv = Path.Combine(folder, unique + ".csv");
            WriteBvh(recording, bvh);
            JointChannelCsv.Write(recording, csv);
            all.Add(bvh);
            all.Add(csv);
            firstBvh ??= bvh;
            firstCsv ??= csv;
        }

        var events = Path.Combine(folder, baseName + ".events.jsonl");
        EventLog.Write(recordings, events);
        all.Add(events);

        var html = Path.Combine(folder, baseName + ".html");
        File.WriteAllText(html, ViewerPage.Render(recordings, baseName), new System.Text.UTF8Encoding(encoderShouldEmitUTF8Identifier: false));
        all.Add(html);
        return new RunOutputFiles(firstBvh!, firstCsv!, events, html, all);
    }

    /// <summary>Writes the BVH of one recording: the intermediate skeleton as hierarchy, the recording's frame time.</summary>
    /// <param name="recording">The recording.</param>
    /// <param name="path">The .bvh file.</param>
    public static void WriteBvh(MotionRecording recording, string path)
    {
        ArgumentNullException.ThrowIfNull(recording);
        ArgumentException.ThrowIfNullOrEmpty(path);
        var document = BvhSkeletonConverter.FromPostures(recording.Avatar, recording.Frames, recording.FrameTime);
        BvhWriter.WriteFile(document, path);
    }

    private static void Validate(MotionRecording recording)
    {
        var channels = JointChannelCsv.ChannelNames(recording.Avatar).Count;
        for (var f = 0; f < recording.Frames.Count; f++)
        {
            var count = recording.Frames[f]?.PostureData?.Count ?? 0;
            if (count < channels)
            {
                throw new ArgumentException($"Frame {f} of avatar {recording.AvatarId} has {count} values; its skeleton has {channels} channels.", nameof(recording));
            }
        }
    }

    private static string FileSafe(string id)
    {
        var invalid = Path.GetInvalidFileNameChars();

        // ':' and '\\' are legal on Linux but not on Windows, and outputs are copied between both.
        var chars = (id ?? string.Empty).Select(c => invalid.Contains(c) || c is ':' or '\\' or '/' or '*' or '?' or '"' or '<' or '>' or '|' ? '_' : c).ToArray();
        var safe = new string(chars).Trim();
        return safe.Length == 0 ? "avatar" : safe;
    }
}
