using Microsoft.Extensions.Logging;
using MMICoSimulation.Recording;
using MMICSharp.Common;
using MMIHosting.Inspection;
using MMIHosting.Instances;
using MMIHosting.Loading;
using MMIStandard;

namespace MMICli.Commands;

/// <summary>What <c>mmi simulate</c> runs.</summary>
/// <param name="Package">An MMU package (folder or zip) or a folder of packages.</param>
/// <param name="Properties">The instruction's properties (<c>--set</c>).</param>
/// <param name="Duration">Simulated seconds at most.</param>
/// <param name="Dt">Seconds per step.</param>
/// <param name="MotionType">Picks the MMU when the folder holds several.</param>
/// <param name="InitializeProperties">The properties passed to <c>Initialize</c> (<c>--init</c>); none when null.</param>
internal sealed record SimulateOptions(string Package, IReadOnlyDictionary<string, string> Properties, double Duration, double Dt, string? MotionType = null, IReadOnlyDictionary<string, string>? InitializeProperties = null);

/// <summary>The result of <see cref="InProcessSimulator.RunAsync"/>: the recording always, the error when it failed part-way.</summary>
internal sealed record SimulationOutcome(MotionRecording Recording, MMUDescription Mmu, bool Ended, string? Error);

/// <summary>Thrown when <c>mmi simulate</c> cannot start: no such package, no MMU that fits, a broken package.</summary>
internal sealed class SimulationSetupException(string message) : Exception(message);

/// <summary>
/// Steps one MMU in this process, with no adapter or network (like <c>fmpy simulate</c>). The MMU is loaded by the
/// adapter's own catalog, into its own collectible load context, and set up exactly as the adapter sets it up, so its
/// postures are the ones a co-simulation through the adapter would get, bit for bit (a test compares them).
/// </summary>
internal static class InProcessSimulator
{
    public const string AvatarId = "avatar";

    public const string InstructionId = "simulate";

    public static async Task<SimulationOutcome> RunAsync(SimulateOptions options, ILogger logger)
    {
        if (!(options.Dt > 0) || !(options.Duration > 0))
        {
            throw new SimulationSetupException("--dt and --duration must be positive.");
        }

        var work = Path.Combine(Path.GetTempPath(), "mmi-simulate", Guid.NewGuid().ToString("N"));
        try
        {
            var root = InProcessMmu.CatalogRoot(options.Package, work)
                ?? throw new SimulationSetupException($"{options.Package} is neither an MMU package (folder or .zip) nor a folder of packages.");
            var catalog = InProcessMmu.LoadCatalog(root, work, logger);
            LoadedMmu mmu;
            try
            {
                mmu = Select(catalog, options);
            }
            catch
            {
                catalog.Dispose();
                throw;
            }

            return await StepAsync(catalog, mmu, work, options).ConfigureAwait(false);
        }
        finally
        {
            InProcessMmu.Cleanup(work);
        }
    }

    private static LoadedMmu Select(MmuCatalog catalog, SimulateOptions options)
    {
        var candidates = catalog.Loaded
            .Where(m => options.MotionType is null || string.Equals(m.Description.MotionType, options.MotionType, StringComparison.Ordinal))
            .ToArray();
        var problems = string.Concat(catalog.Problems.Select(p => $"\n  {p.PackagePath}: {p.Reason}"));
        return candidates.Length switch
        {
            1 => candidates[0],
            0 when catalog.Loaded.Count > 0 => throw new SimulationSetupException(
                $"No MMU in {options.Package} has the motion type '{options.MotionType}'; there are: {string.Join(", ", catalog.Loaded.Select(m => m.Description.MotionType))}."),
            0 => throw new SimulationSetupException($"No MMU could be loaded from {options.Package}.{problems}"),
            _ => throw new SimulationSetupException(
                $"{options.Package} holds several MMUs ({string.Join(", ", candidates.Select(m => $"{m.Description.Name}: {m.Description.MotionType}"))}); pick one with --motion-type."),
        };
    }

    private static async Task<SimulationOutcome> StepAsync(MmuCatalog catalog, LoadedMmu mmu, string work, SimulateOptions options)
    {
        var description = mmu.Description;
        var avatar = DefaultAvatar.Create(AvatarId);
        var recording = new MotionRecording(avatar, options.Dt);

        // The co-simulator's side: the avatar's zero posture from its own skeleton; recorded first so that even a
        // failed Initialize leaves a recording the exporters can write.
        var posture = InProcessMmu.ZeroPosture(avatar);
        recording.Frames.Add(InProcessMmu.Copy(posture));

        // No budgets: simulate waits for the MMU as long as it takes, on this thread.
        var unlimited = new MmuInstanceOptions { StepBudget = Timeout.InfiniteTimeSpan, CallBudget = Timeout.InfiniteTimeSpan };
        var (running, creation) = await InProcessMmu.CreateAsync(catalog, mmu, work, unlimited, AvatarId).ConfigureAwait(false);
        if (running is null)
        {
            mmu.Retire();
            catalog.Dispose();
            throw new SimulationSetupException($"Creating {description.ID} failed: {creation.Error}");
        }

        await using (running.ConfigureAwait(false))
        {
            var instance = running.Instance;
            var initialize = (options.InitializeProperties ?? new Dictionary<string, string>(StringComparer.Ordinal)).ToDictionary(p => p.Key, p => p.Value, StringComparer.Ordinal);
            if (Refused(await instance.InitializeAsync(avatar, initialize).ConfigureAwait(false), description, "Initialize") is { } initError)
            {
                return new SimulationOutcome(recording, description, false, initError);
            }

            var instruction = new MInstruction(InstructionId, description.Name, description.MotionType)
            {
                Properties = options.Properties.ToDictionary(p => p.Key, p => p.Value, StringComparer.Ordinal),
            };
            var assignState = InProcessMmu.State(posture);
            if (Refused(await instance.InvokeAsync("AssignInstruction", unit => unit.AssignInstruction(instruction, assignState)).ConfigureAwait(false), description, "AssignInstruction") is { } assignError)
            {
                return new SimulationOutcome(recording, description, false, assignError);
            }

            // Rounded so that 2 s at 1/30 s is 60 steps, not 61 because of the representation of 1/30.
            var steps = (int)Math.Ceiling(Math.Round(options.Duration / options.Dt, 9));
            for (var frame = 1; frame <= steps; frame++)
            {
                var state = InProcessMmu.State(posture);
                var stepped = await instance.InvokeAsync("DoStep", unit => unit.DoStep(options.Dt, state)).ConfigureAwait(false);
                if (stepped.Status == CallStatus.Threw)
                {
                    return new SimulationOutcome(recording, description, false, $"DoStep {frame} threw {stepped.Error!.GetType().Name}: {stepped.Error.Message}");
                }

                if (stepped.Value?.Posture is null)
                {
                    return new SimulationOutcome(recording, description, false, $"DoStep {frame} returned no posture.");
                }

                // Copied because over Thrift the co-simulator gets its own objects; an MMU that reuses its result object must not change the recording.
                posture = InProcessMmu.Copy(stepped.Value.Posture);
                recording.Frames.Add(posture);
                var ended = false;
                foreach (var simulationEvent in stepped.Value.Events ?? [])
                {
                    recording.Events.Add(new RecordedEvent(frame, frame * options.Dt, AvatarId, simulationEvent.Reference ?? InstructionId, description.ID, simulationEvent.Type ?? "", simulationEvent.Name ?? ""));
                    ended |= string.Equals(simulationEvent.Type, mmiConstants.MSimulationEvent_End, StringComparison.Ordinal) && string.Equals(simulationEvent.Reference ?? InstructionId, InstructionId, StringComparison.Ordinal);
                }

                if (ended)
                {
                    return new SimulationOutcome(recording, description, true, null);
                }
            }

            return new SimulationOutcome(recording, description, false, null);
        }
    }

    private static string? Refused(CallOutcome<MBoolResponse> outcome, MMUDescription description, string call) => outcome.Status switch
    {
        CallStatus.Completed when outcome.Value is { Successful: true } => null,
        CallStatus.Completed => $"{call} failed: {string.Join(" ", outcome.Value?.LogData ?? [])}",
        CallStatus.Threw => $"{description.ID} threw {outcome.Error!.GetType().Name} in {call}: {outcome.Error.Message}",
        _ => $"{call} of {description.ID} did not complete ({outcome.Status}).",
    };
}
