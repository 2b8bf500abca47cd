using MMICoSimulation.Scenarios;
using MMIStandard;

namespace MMICoSimulation.Running;

/// <summary>
/// Runs a <see cref="Scenario"/> against the MMUs an MMI register knows, over Thrift, at the scenario's fixed frame
/// rate, and records every avatar's motion and the events its MMUs raise.
/// </summary>
public static class ScenarioRunner
{
    /// <summary>Runs a scenario to its end.</summary>
    /// <param name="scenario">The scenario.</param>
    /// <param name="register">Address of the MMI register (e.g. the launcher's).</param>
    /// <param name="options">Cross-fade, timeouts and overrides; null for the defaults.</param>
    /// <param name="progress">Receives one report per frame.</param>
    /// <param name="cancellationToken">Stops the run after the current call; the result then says it was cancelled.</param>
    /// <exception cref="ArgumentNullException"><paramref name="scenario"/> or <paramref name="register"/> is null.</exception>
    /// <exception cref="ArgumentOutOfRangeException">An option is out of range (a programming error, not a run failure).</exception>
    /// <returns>
    /// The recordings and whether every instruction ended. The run never throws for register, adapter or MMU
    /// failures, nor for cancellation: it stops cleanly and returns <c>Succeeded = false</c> with an
    /// <see cref="RunResult.Error"/> naming the instruction, the MMU and its adapter, and the recordings up to the
    /// failure, so they can still be written.
    /// </returns>
    public static async Task<RunResult> RunAsync(
        Scenario scenario,
        MIPAddress register,
        RunOptions? options = null,
        IProgress<RunProgress>? progress = null,
        CancellationToken cancellationToken = default)
    {
        ArgumentNullException.ThrowIfNull(scenario);
        ArgumentNullException.ThrowIfNull(register);
        options ??= new RunOptions();
        if (!(options.CrossFade >= 0) || double.IsInfinity(options.CrossFade))
        {
            throw new ArgumentOutOfRangeException(nameof(options), options.CrossFade, "CrossFade must be a finite number of seconds ≥ 0.");
        }

        if (options.FrameRate is { } rate && !(rate > 0 && double.IsFinite(rate)))
        {
            throw new ArgumentOutOfRangeException(nameof(options), rate, "FrameRate must be a positive number of frames per second.");
        }

        if (options.MaxDuration is { } duration && !(duration > 0 && double.IsFinite(duration)))
        {
            throw new ArgumentOutOfRangeException(nameof(options), duration, "MaxDuration must be a positive number of seconds.");
        }

        var run = new ScenarioRun(scenario, register, options, progress, cancellationToken);
        await using var runScope = run.ConfigureAwait(false);
        return await run.ExecuteAsync().ConfigureAwait(false);
    }
}
