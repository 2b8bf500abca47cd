using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMIStandard;

namespace MmiFixture.FailingLifecycle;

/// <summary>Loads and constructs fine, then throws in Initialize: what the load test must report as the Initialize step.</summary>
[MMUDescription("MMI.NET tests", "1.0", "ThrowingInitialize", "Test/Failing", "", "Throws in Initialize.", "Test fixture.")]
public sealed class ThrowingInitializeMMU : MMUBase
{
    public override MBoolResponse Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties) =>
        throw new InvalidOperationException("fixture Initialize always throws");
}

/// <summary>Initializes fine, then throws in DoStep (with or without an instruction).</summary>
[MMUDescription("MMI.NET tests", "1.0", "ThrowingStep", "Test/Failing", "", "Throws in DoStep.", "Test fixture.")]
public sealed class ThrowingStepMMU : MMUBase
{
    public override MSimulationResult DoStep(double time, MSimulationState simulationState) =>
        throw new InvalidOperationException("fixture DoStep always throws");
}

/// <summary>
/// Never returns from DoStep in time: the load test's time limit must stop waiting for it. DoStep waits until the file
/// named by the environment variable <c>MMI_FIXTURE_STEP_GATE</c> exists, at most a minute (the whole minute without the
/// variable), then writes <c>&lt;gate&gt;.returned</c>: a test can tell that the MMU was still in DoStep, and let it go.
/// </summary>
[MMUDescription("MMI.NET tests", "1.0", "HangingStep", "Test/Failing", "", "Hangs in DoStep.", "Test fixture.")]
public sealed class HangingStepMMU : MMUBase
{
    public override MSimulationResult DoStep(double time, MSimulationState simulationState)
    {
        var gate = Environment.GetEnvironmentVariable("MMI_FIXTURE_STEP_GATE");
        var deadline = DateTime.UtcNow.AddMinutes(1);
        while (!(gate is { Length: > 0 } && File.Exists(gate)) && DateTime.UtcNow < deadline)
        {
            Thread.Sleep(10);
        }

        if (gate is { Length: > 0 })
        {
            File.WriteAllText(gate + ".returned", "");
        }

        return new MSimulationResult { Posture = simulationState.Current };
    }
}
