using System.Globalization;
using MMICoSimulation.Output;
using MMICSharp.Skeleton.Bvh;
using MMIStandard;

namespace CoSimulation.Tests.Output;

public class BvhExportTests
{
    [Fact]
    public void Export_then_import_round_trips_every_channel_of_every_frame()
    {
        var recording = TestRecordings.ArmSwing();
        var folder = TempFolder.Create();
        var path = Path.Combine(folder, "run.bvh");
        RunOutputs.WriteBvh(recording, path);

        var document = BvhReader.ReadFile(path);
        Assert.Equal(recording.FrameTime, document.FrameTime, 1e-9);
        Assert.Equal(recording.Frames.Count, document.Frames.Count);
        var back = BvhSkeletonConverter.ToPostures(document, recording.Avatar);
        Assert.Equal(recording.Frames.Count, back.Count);

        var joints = recording.Avatar.ZeroPosture.Joints;
        var maxError = 0.0;
        for (var f = 0; f < back.Count; f++)
        {
            var expected = recording.Frames[f].PostureData;
            var actual = back[f].PostureData;
            Assert.Equal(expected.Count, actual.Count);
            var k = 0;
            foreach (var joint in joints)
            {
                var channels = joint.Channels ?? [];
                var rotation = channels.IndexOf(MChannel.WRotation);

                // q and −q are the same rotation; compare against the representative on the same side.
                var sign = 1.0;
                if (rotation >= 0)
                {
                    var d = 0.0;
                    for (var c = 0; c < 4; c++)
                    {
                        d += expected[k + rotation + c] * actual[k + rotation + c];
                    }

                    sign = d < 0 ? -1 : 1;
                }

                for (var c = 0; c < channels.Count; c++)
                {
                    var isRotation = rotation >= 0 && c >= rotation && c < rotation + 4;
                    var error = Math.Abs(expected[k + c] - ((isRotation ? sign : 1) * actual[k + c]));
                    maxError = Math.Max(maxError, error);
                    Assert.True(error < 1e-6, $"frame {f}, {joint.ID}.{channels[c]}: {expected[k + c]} became {actual[k + c]}");
                }

                k += channels.Count;
            }
        }

        // The recording really moves, or the round trip proves nothing.
        Assert.NotEqual(recording.Frames[0].PostureData, recording.Frames[^1].PostureData);
        Assert.True(maxError < 1e-6);
    }

    [Fact]
    public void The_file_is_standard_bvh_with_the_intermediate_skeleton_and_the_run_frame_time()
    {
        var recording = TestRecordings.ArmSwing();
        var folder = TempFolder.Create();
        var files = RunOutputs.Write([recording], folder, "run");
        var text = File.ReadAllText(files.Bvh);
        var lines = text.Split('\n').Select(l => l.Trim()).ToList();

        // What Blender's importer parses: HIERARCHY, ROOT, JOINT, End Site, OFFSET, CHANNELS, MOTION, Frames, Frame Time.
        Assert.Equal("HIERARCHY", lines[0]);
        Assert.Equal("ROOT Root", lines[1]);
        Assert.Contains("MOTION", lines, StringComparer.Ordinal);
        Assert.Contains("Frames: 30", lines, StringComparer.Ordinal);
        var frameTimeLine = lines.Single(l => l.StartsWith("Frame Time:", StringComparison.Ordinal));
        Assert.Equal(1 / 30.0, double.Parse(frameTimeLine["Frame Time:".Length..], CultureInfo.InvariantCulture), 1e-9);
        Assert.Contains(lines, l => string.Equals(l, "End Site", StringComparison.Ordinal));
        Assert.Contains("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation", lines, StringComparer.Ordinal);

        // Every joint of the skeleton that moves is a BVH joint of the same name; tips are End Sites.
        var document = BvhReader.Parse(text);
        var names = document.Joints.Select(j => j.Name).ToHashSet(StringComparer.Ordinal);
        foreach (var joint in recording.Avatar.ZeroPosture.Joints.Where(j => j.Channels is { Count: > 0 }))
        {
            Assert.Contains(joint.ID, names);
        }

        // Centimetres: the head tip of a 1.75 m avatar stands about 175 units up.
        Assert.Equal(175, HeightOfHighestEndSite(document), 1.0);
    }

    private static double HeightOfHighestEndSite(BvhDocument document)
    {
        var best = double.MinValue;
        void Walk(BvhJoint joint, double y)
        {
            var here = y + joint.Offset.Y;
            if (joint.EndSite is { } end)
            {
                best = Math.Max(best, here + end.Y);
            }

            foreach (var child in joint.Children)
            {
                Walk(child, here);
            }
        }

        Walk(document.Root, 0);
        return best;
    }
}
