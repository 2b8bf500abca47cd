// TEMPORARY STAND-INS — DELETE THIS FILE when the real co-simulation engine and outputs are merged.
//
// The engine (MMICoSimulation.Scenarios.Scenario, MMICoSimulation.Running.ScenarioRunner/RunOptions) and the
// exporters (MMICoSimulation.Output.RunOutputs) are written in parallel in src/CoSimulation/. These thin stand-ins
// carry exactly the signatures the `mmi` command calls, so this branch builds and `simulate` writes files. They are
// internal and live in the mmi assembly only; the real public types replace them without any change to the callers.
using System.Globalization;
using System.Text;
using System.Text.Json;
using MMICoSimulation.Recording;
using MMIStandard;

namespace MMICoSimulation.Scenarios
{
    /// <summary>Stand-in: a scenario file, of which only the name is known here.</summary>
    internal sealed class Scenario
    {
        private Scenario(string name) => Name = name;

        /// <summary>The scenario's name, used as the base name of the output files.</summary>
        public string Name { get; }

        /// <summary>Stand-in: reads only the file name; the real loader parses and validates the scenario.</summary>
        public static Scenario Load(string path)
        {
            if (!File.Exists(path))
            {
                throw new FileNotFoundException($"The scenario file {path} does not exist.", path);
            }

            return new Scenario(Path.GetFileNameWithoutExtension(path));
        }
    }
}

namespace MMICoSimulation.Running
{
    using MMICoSimulation.Scenarios;

    /// <summary>Stand-in for the engine's run settings.</summary>
    internal sealed record RunOptions;

    /// <summary>Stand-in: the real runner drives the scenario over Thrift.</summary>
    internal static class ScenarioRunner
    {
        /// <summary>Stand-in: fails at once, saying the engine is not merged yet.</summary>
        public static Task<RunResult> RunAsync(Scenario scenario, MIPAddress register, RunOptions? options = null, IProgress<RunProgress>? progress = null, CancellationToken cancellationToken = default)
        {
            _ = (register, options, progress, cancellationToken);
            return Task.FromResult(new RunResult(scenario.Name, [], false, "the co-simulation engine is not part of this build yet (stand-in).", 0, TimeSpan.Zero));
        }
    }
}

namespace MMICoSimulation.Output
{
    /// <summary>Stand-in for the exporters: writes the four files in a simple form (raw posture values, events as JSON lines).</summary>
    internal static class RunOutputs
    {
        /// <summary>Stand-in for the real BVH, CSV, events and HTML writers.</summary>
        public static RunOutputFiles Write(IReadOnlyList<MotionRecording> recordings, string folder, string baseName)
        {
            Directory.CreateDirectory(folder);
            var stem = Path.Combine(folder, baseName);
            var files = new RunOutputFiles(stem + ".bvh", stem + ".csv", stem + ".events.jsonl", stem + ".html", [stem + ".bvh", stem + ".csv", stem + ".events.jsonl", stem + ".html"]);
            var csv = new StringBuilder("avatar,frame,values\n");
            var events = new StringBuilder();
            foreach (var recording in recordings)
            {
                for (var i = 0; i < recording.Frames.Count; i++)
                {
                    csv.Append(CultureInfo.InvariantCulture, $"{recording.AvatarId},{i},{string.Join(' ', recording.Frames[i].PostureData.Select(v => v.ToString("R", CultureInfo.InvariantCulture)))}\n");
                }

                foreach (var e in recording.Events)
                {
                    events.Append(JsonSerializer.Serialize(new { frame = e.Frame, time = e.Time, avatar = e.AvatarId, instruction = e.InstructionId, mmu = e.MmuId, @event = e.Type })).Append('\n');
                }
            }

            File.WriteAllText(files.Csv, csv.ToString());
            File.WriteAllText(files.Events, events.ToString());
            File.WriteAllText(files.Bvh, "stand-in: the BVH exporter is not merged yet\n");
            File.WriteAllText(files.Html, "<!doctype html><title>stand-in</title><p>The viewer is not merged yet.</p>\n");
            return files;
        }
    }
}
