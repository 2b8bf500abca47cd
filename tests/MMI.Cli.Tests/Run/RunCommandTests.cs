using MMICli.Commands;
using MMICoSimulation.Output;
using MMICoSimulation.Recording;
using MMICoSimulation.Running;
using MMICSharp.Common;

namespace MMI.Cli.Tests.Run;

/// <summary><c>mmi run</c>: the demo end to end with the launcher hosted in-process, and the parts around the engine.</summary>
public sealed class RunCommandTests
{
    [Fact]
    public void Redirected_progress_prints_a_line_per_simulated_second_and_per_change_of_instructions()
    {
        var output = new StringWriter();
        var printer = new PlainProgressPrinter(output);
        for (var frame = 0; frame <= 90; frame++)
        {
            printer.Show(new RunProgress(frame, 300, frame / 30.0, frame < 45 ? ["nod"] : ["nod", "reach"]));
        }

        var lines = output.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries);
        // Seconds 0, 1 (frame 30), the change at frame 45, second 3 (frame 90).
        Assert.Equal(["frame 0/300", "frame 30/300", "frame 45/300", "frame 60/300", "frame 90/300"], lines.Select(l => l[..l.IndexOf("  ", StringComparison.Ordinal)]), StringComparer.Ordinal);
        Assert.Contains("running: nod, reach", lines[2]);
        Assert.DoesNotContain('\u001b', output.ToString());
    }

    [Fact]
    public void The_summary_counts_instructions_events_and_frames_and_lists_the_files()
    {
        var recording = new MotionRecording(DefaultAvatar.Create("a"), 1.0 / 30);
        recording.Events.Add(new RecordedEvent(1, 1 / 30.0, "a", "nod", "m", "start", "start"));
        recording.Events.Add(new RecordedEvent(20, 20 / 30.0, "a", "nod", "m", "end", "end"));
        recording.Events.Add(new RecordedEvent(21, 21 / 30.0, "a", "reach", "m", "start", "start"));
        var result = new RunResult("demo", [recording], false, "reach: target unreachable", 40, TimeSpan.FromMilliseconds(1234));
        var files = new RunOutputFiles("/o/demo.bvh", "/o/demo.csv", "/o/demo.events.jsonl", "/o/demo.html", ["/o/demo.bvh", "/o/demo.csv", "/o/demo.events.jsonl", "/o/demo.html"]);
        var summary = RunCommand.Summary(result, files);
        Assert.Contains("Scenario demo: FAILED", summary);
        Assert.Contains("Instructions: 2", summary);
        Assert.Contains("Events:       3", summary);
        Assert.Contains("Frames:       40", summary);
        Assert.Contains("Wall time:    1.23 s", summary);
        Assert.Contains("demo.events.jsonl", summary);
    }

    [Fact]
    public void The_readme_demo_runs_end_to_end_and_writes_every_output()
    {
        using var temp = new TempFolder();
        var environment = temp.Combine("Environment");
        MMILauncher.Environment.EnvironmentLayout.InitializeFrom(Path.Combine(MMI.Tests.RepositoryPaths.Artifacts, "Environment"), environment, overwrite: false);
        var scenario = Path.Combine(MMI.Tests.RepositoryPaths.Root, "samples", "scenarios", "demo.json");
        var (exit, output) = Snapshots.SnapshotTests.Invoke(["run", scenario, "--env", environment, "--out", temp.Combine("out")]);
        Assert.True(exit == 0, output);
        Assert.Contains("Scenario demo: succeeded", output);
        foreach (var file in new[] { "demo.bvh", "demo.csv", "demo.events.jsonl", "demo.html" })
        {
            Assert.True(new FileInfo(temp.Combine(Path.Combine("out", file))).Length > 0, file);
        }

        var events = File.ReadAllLines(temp.Combine(Path.Combine("out", "demo.events.jsonl")))
            .Select(l => System.Text.Json.JsonDocument.Parse(l).RootElement)
            .Select(e => $"{e.GetProperty("instruction").GetString()}:{e.GetProperty("event").GetString()}")
            .ToArray();
        Assert.Equal(["reach-1:start", "reach-1:stroke_end", "reach-1:end", "nod-1:start", "nod-1:ready", "nod-1:end"], events);
    }

    [Fact]
    public void A_missing_scenario_exits_1_with_the_reason()
    {
        var (exit, output) = Snapshots.SnapshotTests.Invoke(["run", Path.Combine(Path.GetTempPath(), "no-such-scenario.json")]);
        Assert.Equal(1, exit);
        Assert.Contains("cannot be read", output);
    }

    [Fact]
    public void A_missing_environment_exits_1()
    {
        using var temp = new TempFolder();
        File.WriteAllText(temp.Combine("s.json"), "{}");
        var (exit, output) = Snapshots.SnapshotTests.Invoke(["run", temp.Combine("s.json"), "--env", temp.Combine("nothing")]);
        Assert.Equal(1, exit);
        Assert.Contains("does not exist", output);
    }
}
