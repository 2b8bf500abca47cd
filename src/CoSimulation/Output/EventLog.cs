using MMICoSimulation.Recording;
using Newtonsoft.Json;

namespace MMICoSimulation.Output;

/// <summary>Writes the events of a run as JSON lines.</summary>
/// <remarks>
/// One UTF-8 JSON object per line, lines ending with <c>\n</c>, in frame order (events of one frame keep the order
/// the avatars are given in, and within an avatar the order they were raised):
/// <code>{"frame":12,"time":0.4,"avatar":"a","instruction":"nod","mmu":"NodMMU","event":"end","name":"nod done"}</code>
/// <c>frame</c> is an integer (1 = the first step), <c>time</c> simulated seconds at the end of that frame; the
/// other keys are strings (<c>event</c> is the event type, <c>name</c> the name the MMU gave it).
/// </remarks>
public static class EventLog
{
    /// <summary>The events of all <paramref name="recordings"/>, in the order the log writes them.</summary>
    /// <param name="recordings">The recordings.</param>
    /// <returns>A new list.</returns>
    public static List<RecordedEvent> Merge(IEnumerable<MotionRecording> recordings)
    {
        ArgumentNullException.ThrowIfNull(recordings);

        // OrderBy is stable, so the concatenation order (avatar, then raise order) survives within a frame.
        return [.. recordings.SelectMany(r => r.Events).OrderBy(e => e.Frame)];
    }

    /// <summary>Writes the merged events of <paramref name="recordings"/> to <paramref name="path"/> (overwriting it).</summary>
    /// <param name="recordings">The recordings.</param>
    /// <param name="path">The .jsonl file.</param>
    public static void Write(IEnumerable<MotionRecording> recordings, string path)
    {
        ArgumentException.ThrowIfNullOrEmpty(path);
        using var stream = new FileStream(path, FileMode.Create, FileAccess.Write);
        Write(Merge(recordings), stream);
    }

    /// <summary>Writes <paramref name="events"/> as JSON lines to <paramref name="stream"/>.</summary>
    /// <param name="events">The events in the order to write.</param>
    /// <param name="stream">Where the UTF-8 bytes go; left open.</param>
    public static void Write(IEnumerable<RecordedEvent> events, Stream stream)
    {
        ArgumentNullException.ThrowIfNull(events);
        ArgumentNullException.ThrowIfNull(stream);
        var text = new StreamWriter(stream, new System.Text.UTF8Encoding(encoderShouldEmitUTF8Identifier: false), bufferSize: 4096, leaveOpen: true) { NewLine = "\n" };
        foreach (var e in events)
        {
            using (var json = new JsonTextWriter(text) { CloseOutput = false, Formatting = Formatting.None })
            {
                json.WriteStartObject();
                json.WritePropertyName("frame");
                json.WriteValue(e.Frame);
                json.WritePropertyName("time");
                json.WriteValue(e.Time);
                json.WritePropertyName("avatar");
                json.WriteValue(e.AvatarId);
                json.WritePropertyName("instruction");
                json.WriteValue(e.InstructionId);
                json.WritePropertyName("mmu");
                json.WriteValue(e.MmuId);
                json.WritePropertyName("event");
                json.WriteValue(e.Type);
                json.WritePropertyName("name");
                json.WriteValue(e.Name);
                json.WriteEndObject();
            }

            text.WriteLine();
        }

        text.Flush();
        stream.Flush();
    }
}
