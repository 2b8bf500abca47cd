using System.Globalization;
using System.Text.Json;
using CsvHelper;
using MMICoSimulation.Output;
using MMICoSimulation.Recording;

namespace CoSimulation.Tests.Output;

public class CsvAndEventsTests
{
    [Fact]
    public void Csv_has_frame_time_and_one_column_per_joint_channel_with_exact_values()
    {
        var recording = TestRecordings.ArmSwing();
        var previous = CultureInfo.CurrentCulture;

        // A culture with a decimal comma must not leak into the file.
        CultureInfo.CurrentCulture = CultureInfo.GetCultureInfo("de-DE");
        string path;
        try
        {
            path = RunOutputs.Write([recording], TempFolder.Create(), "run").Csv;
        }
        finally
        {
            CultureInfo.CurrentCulture = previous;
        }

        using var reader = new StreamReader(path);
        using var csv = new CsvReader(reader, CultureInfo.InvariantCulture);
        Assert.True(csv.Read());
        csv.ReadHeader();
        var header = csv.HeaderRecord!;
        Assert.Equal("frame", header[0]);
        Assert.Equal("time", header[1]);
        Assert.Equal(2 + recording.Frames[0].PostureData.Count, header.Length);
        Assert.Equal(JointChannelCsv.ColumnNames(recording.Avatar), header, StringComparer.Ordinal);
        Assert.Equal(["Root.Tx", "Root.Ty", "Root.Tz", "Root.Qw", "Root.Qx", "Root.Qy", "Root.Qz", "PelvisCenter.Tx"], header[2..10]);
        Assert.Contains("C4C5Joint.Qw", header, StringComparer.Ordinal);
        Assert.Contains("C4C5Joint.Qx", header, StringComparer.Ordinal);
        Assert.Contains("RightShoulder.Qz", header, StringComparer.Ordinal);
        Assert.DoesNotContain(header, h => h.StartsWith("HeadTip.", StringComparison.Ordinal));

        var rows = 0;
        while (csv.Read())
        {
            var f = int.Parse(csv.GetField(0)!, CultureInfo.InvariantCulture);
            Assert.Equal(rows, f);
            Assert.Equal(f * recording.FrameTime, double.Parse(csv.GetField(1)!, CultureInfo.InvariantCulture));
            var expected = recording.Frames[f].PostureData;
            for (var k = 0; k < expected.Count; k++)
            {
                // Round-trip formatting: the parsed cell is the very same double.
                Assert.Equal(expected[k], double.Parse(csv.GetField(k + 2)!, CultureInfo.InvariantCulture));
            }

            rows++;
        }

        Assert.Equal(recording.Frames.Count, rows);
    }

    [Fact]
    public void Events_are_json_lines_with_the_documented_keys_in_frame_order()
    {
        var a = TestRecordings.ArmSwing("a", 10);
        var b = TestRecordings.ArmSwing("b", 10);
        a.Events.Add(new RecordedEvent(1, 1 / 30.0, "a", "reach", "BlendReach", "start", "reach started"));
        a.Events.Add(new RecordedEvent(9, 0.3, "a", "reach", "BlendReach", "end", "reach \"done\""));
        b.Events.Add(new RecordedEvent(1, 1 / 30.0, "b", "nod", "NodMMU", "start", "nod"));
        b.Events.Add(new RecordedEvent(5, 5 / 30.0, "b", "nod", "NodMMU", "end", "nod"));

        var path = RunOutputs.Write([a, b], TempFolder.Create(), "run").Events;
        Assert.EndsWith("run.events.jsonl", path, StringComparison.Ordinal);
        var text = File.ReadAllText(path);
        Assert.EndsWith("\n", text, StringComparison.Ordinal);
        var lines = text.Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.Equal(4, lines.Length);
        Assert.Equal(
            "{\"frame\":1,\"time\":0.03333333333333333,\"avatar\":\"a\",\"instruction\":\"reach\",\"mmu\":\"BlendReach\",\"event\":\"start\",\"name\":\"reach started\"}",
            lines[0]);

        var parsed = lines.Select(l => JsonDocument.Parse(l).RootElement).ToList();
        foreach (var e in parsed)
        {
            Assert.Equal(["frame", "time", "avatar", "instruction", "mmu", "event", "name"], e.EnumerateObject().Select(p => p.Name), StringComparer.Ordinal);
        }

        Assert.Equal([1, 1, 5, 9], parsed.Select(e => e.GetProperty("frame").GetInt32()));
        Assert.Equal(["a", "b", "b", "a"], parsed.Select(e => e.GetProperty("avatar").GetString()), StringComparer.Ordinal);
        Assert.Equal("reach \"done\"", parsed[3].GetProperty("name").GetString());
        Assert.Equal(0.3, parsed[3].GetProperty("time").GetDouble());
    }

    [Fact]
    public void Several_avatars_get_their_own_bvh_and_csv_and_share_events_and_page()
    {
        var folder = Path.Combine(TempFolder.Create(), "not", "yet");
        var files = RunOutputs.Write([TestRecordings.ArmSwing("scene:a", 5), TestRecordings.ArmSwing("scene:b", 5, rootX: 1)], folder, "demo");

        Assert.Equal(Path.Combine(folder, "demo.bvh"), files.Bvh);
        Assert.Equal(Path.Combine(folder, "demo.csv"), files.Csv);
        Assert.Equal(Path.Combine(folder, "demo.events.jsonl"), files.Events);
        Assert.Equal(Path.Combine(folder, "demo.html"), files.Html);
        Assert.Equal(
            ["demo.bvh", "demo.csv", "demo.scene_b.bvh", "demo.scene_b.csv", "demo.events.jsonl", "demo.html"],
            files.All.Select(Path.GetFileName), StringComparer.Ordinal);
        Assert.All(files.All, f => Assert.True(File.Exists(f), f));
        Assert.Equal(6, Directory.GetFiles(folder).Length);
    }

    [Fact]
    public void A_frame_with_too_few_values_is_refused_with_the_avatar_and_frame()
    {
        var recording = TestRecordings.ArmSwing("a", 3);
        recording.Frames[2].PostureData.RemoveRange(10, 5);
        var error = Assert.Throws<ArgumentException>(() => RunOutputs.Write([recording], TempFolder.Create(), "run"));
        Assert.Contains("Frame 2 of avatar a", error.Message, StringComparison.Ordinal);
    }
}
