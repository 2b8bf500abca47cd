using System.Reflection;
using MMICoSimulation.Output;
using MMICoSimulation.Recording;
using MMICSharp.Common;
using Newtonsoft.Json;

namespace MMICoSimulation.Viewer;

/// <summary>Renders the self-contained HTML viewer page of a run.</summary>
/// <remarks>
/// The page is the embedded template <c>viewer.html</c> with the run's data inlined as JSON: per avatar the joint IDs,
/// each joint's parent index and the global joint positions of every frame (metres, the avatar's own left-handed
/// Y-up axes), computed here with <see cref="IntermediateSkeleton"/> so the page only draws lines; plus the merged
/// events. It loads nothing from the network. The page reads <c>#frame=N</c>, <c>#t=SECONDS</c> (also as query
/// parameters, <c>?frame=N</c> / <c>?t=SECONDS</c>) and <c>play=1</c> to autoplay, and draws the selected frame
/// synchronously while it loads, so a headless screenshot shows it.
/// </remarks>
public static class ViewerPage
{
    private const string TemplateResource = "MMICoSimulation.Viewer.viewer.html";
    private const string DataPlaceholder = "/*__MMI_RUN_DATA__*/null";
    private const string TitlePlaceholder = "__MMI_TITLE__";

    /// <summary>Renders the page for <paramref name="recordings"/>.</summary>
    /// <param name="recordings">One recording per avatar; the first one's frame time is the timeline's step.</param>
    /// <param name="title">The page title, e.g. the scenario name.</param>
    /// <returns>The HTML text.</returns>
    public static string Render(IReadOnlyList<MotionRecording> recordings, string title)
    {
        ArgumentNullException.ThrowIfNull(recordings);
        ArgumentNullException.ThrowIfNull(title);
        if (recordings.Count == 0)
        {
            throw new ArgumentException("There is no recording to show.", nameof(recordings));
        }

        // HTML escaping turns <, > and & into \u escapes, so the JSON cannot close the script element it sits in.
        var json = JsonConvert.SerializeObject(BuildData(recordings, title), new JsonSerializerSettings { StringEscapeHandling = StringEscapeHandling.EscapeHtml });
        var template = LoadTemplate();
        return template
            .Replace(TitlePlaceholder, System.Net.WebUtility.HtmlEncode(title), StringComparison.Ordinal)
            .Replace(DataPlaceholder, json, StringComparison.Ordinal);
    }

    /// <summary>The page template as embedded in the assembly.</summary>
    /// <returns>The template text.</returns>
    internal static string LoadTemplate()
    {
        using var stream = Assembly.GetExecutingAssembly().GetManifestResourceStream(TemplateResource)
            ?? throw new InvalidOperationException($"The viewer template {TemplateResource} is not embedded in the assembly.");
        using var reader = new StreamReader(stream);
        return reader.ReadToEnd();
    }

    private static Dictionary<string, object> BuildData(IReadOnlyList<MotionRecording> recordings, string title)
    {
        var frameTime = recordings[0].FrameTime;
        var avatars = new List<Dictionary<string, object>>();
        foreach (var recording in recordings)
        {
            avatars.Add(BuildAvatar(recording));
        }

        var events = EventLog.Merge(recordings).Select(e => new Dictionary<string, object>(StringComparer.Ordinal)
        {
            ["frame"] = e.Frame,
            ["time"] = e.Time,
            ["avatar"] = e.AvatarId ?? string.Empty,
            ["instruction"] = e.InstructionId ?? string.Empty,
            ["mmu"] = e.MmuId ?? string.Empty,
            ["event"] = e.Type ?? string.Empty,
            ["name"] = e.Name ?? string.Empty,
        }).ToList();

        // The timeline runs long enough for the longest recording, in steps of the first one's frame time.
        var duration = recordings.Max(r => Math.Max(0, r.Frames.Count - 1) * r.FrameTime);
        return new Dictionary<string, object>(StringComparer.Ordinal)
        {
            ["title"] = title,
            ["frameTime"] = frameTime,
            ["frameCount"] = (int)Math.Round(duration / frameTime) + 1,
            ["avatars"] = avatars,
            ["events"] = events,
        };
    }

    private static Dictionary<string, object> BuildAvatar(MotionRecording recording)
    {
        var joints = recording.Avatar.ZeroPosture?.Joints
            ?? throw new ArgumentException($"The description of avatar {recording.AvatarId} has no zero posture.", nameof(recording));
        var ids = joints.Select(j => j.ID).ToList();
        var parents = joints.Select(j => j.Parent == null ? -1 : ids.IndexOf(j.Parent)).ToList();
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(recording.Avatar);
        var frames = new List<double[]>(recording.Frames.Count);
        foreach (var posture in recording.Frames)
        {
            // The skeleton looks avatars up by ID, so the recording's ID is used whatever the posture says.
            skeleton.SetChannelData(new MMIStandard.MAvatarPostureValues(recording.AvatarId, posture.PostureData));
            var global = skeleton.GetCurrentGlobalPosture(recording.AvatarId).Joints;
            var flat = new double[global.Count * 3];
            for (var j = 0; j < global.Count; j++)
            {
                // A tenth of a millimetre is far below a pixel and keeps long runs' pages small.
                flat[(3 * j) + 0] = Math.Round(global[j].Position.X, 4);
                flat[(3 * j) + 1] = Math.Round(global[j].Position.Y, 4);
                flat[(3 * j) + 2] = Math.Round(global[j].Position.Z, 4);
            }

            frames.Add(flat);
        }

        return new Dictionary<string, object>(StringComparer.Ordinal)
        {
            ["id"] = recording.AvatarId,
            ["frameTime"] = recording.FrameTime,
            ["joints"] = ids,
            ["parents"] = parents,
            ["frames"] = frames,
        };
    }
}
