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
