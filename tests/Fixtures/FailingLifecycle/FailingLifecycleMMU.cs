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

/// <summary>Never returns from DoStep in time: the load test's time limit must stop waiting for it.</summary>
[MMUDescription("MMI.NET tests", "1.0", "HangingStep", "Test/Failing", "", "Sleeps in DoStep.", "Test fixture.")]
public sealed class HangingStepMMU : MMUBase
{
    public override MSimulationResult DoStep(double time, MSimulationState simulationState)
    {
        Thread.Sleep(TimeSpan.FromSeconds(30));
        return new MSimulationResult { Posture = simulationState.Current };
    }
}
