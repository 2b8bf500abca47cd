using MMICSharp.Common;
using MMIStandard;

namespace MMICSharp.Tests.Common;

public class MMUBaseTests
{
    private static MSimulationState State()
    {
        var posture = new MAvatarPostureValues("avatar", Enumerable.Range(0, 258).Select(i => i * 0.5).ToList());
        return new MSimulationState(posture, posture)
        {
            Events = new List<MSimulationEvent> { new("reach", mmiConstants.MSimulationEvent_Start, "i1") },
            Constraints = new List<MConstraint> { new("c1") },
            SceneManipulations = new List<MSceneManipulation>(),
        };
    }

    [Fact]
    public void Default_DoStep_returns_the_input_posture_and_what_was_accumulated()
    {
        var mmu = new MMUBase();
        var state = State();

        var result = mmu.DoStep(1 / 30.0, state);

        Assert.Same(state.Current, result.Posture);
        Assert.Equal(state.Events, result.Events);
        Assert.Equal(state.Constraints, result.Constraints);
        Assert.Equal(state.SceneManipulations, result.SceneManipulations);

        // What a subclass adds to the result stays out of the caller's state, so stepping one state twice is clean.
        result.Events!.Add(new MSimulationEvent("x", "start", "i"));
        result.Constraints!.Add(new MConstraint("c"));
        result.SceneManipulations!.Add(new MSceneManipulation());
        Assert.Equal(state.Events!.Count + 1, result.Events.Count);
        Assert.DoesNotContain(state.Events!, e => string.Equals(e.Name, "x", StringComparison.Ordinal));
        Assert.DoesNotContain(state.Constraints!, c => string.Equals(c.ID, "c", StringComparison.Ordinal));
        Assert.Empty(state.SceneManipulations!);
    }

    [Fact]
    public void Default_DoStep_without_state_does_not_throw()
    {
        var result = new MMUBase().DoStep(0.1, null!);
        Assert.NotNull(result.Posture);
        Assert.Empty(result.Events!);
    }

    [Fact]
    public void Default_ExecuteFunction_returns_an_empty_map()
    {
        Assert.Empty(new MMUBase().ExecuteFunction("Setup", new Dictionary<string, string>(StringComparer.Ordinal)));
    }

    [Fact]
    public void Initialize_without_description_fails_with_a_reason()
    {
        var response = new MMUBase().Initialize(null!, new Dictionary<string, string>(StringComparer.Ordinal));
        Assert.False(response.Successful);
        Assert.Contains(response.LogData!, line => line.Contains("avatar description", StringComparison.Ordinal));
    }

    [Fact]
    public void Initialize_creates_a_skeleton_when_none_was_injected()
    {
        var mmu = new MMUBase();
        var description = IntermediateSkeleton.GenerateFromDescriptionFile("avatar");

        Assert.True(mmu.Initialize(description, new Dictionary<string, string>(StringComparer.Ordinal)).Successful);

        Assert.IsType<IntermediateSkeleton>(mmu.SkeletonAccess);
        Assert.Equal(258, mmu.SkeletonAccess.GetCurrentPostureValues("avatar").PostureData.Count);
    }

    [Fact]
    public void Initialize_keeps_an_injected_skeleton()
    {
        var injected = new IntermediateSkeleton();
        var mmu = new MMUBase { SkeletonAccess = injected };
        mmu.Initialize(IntermediateSkeleton.GenerateFromDescriptionFile("avatar"), new Dictionary<string, string>(StringComparer.Ordinal));
        Assert.Same(injected, mmu.SkeletonAccess);
    }

    [Fact]
    public void Other_defaults_succeed()
    {
        var mmu = new MMUBase();
        var instruction = new MInstruction("i1", "nod", "Pose/Nod");
        Assert.True(mmu.AssignInstruction(instruction, State()).Successful);
        Assert.True(mmu.CheckPrerequisites(instruction).Successful);
        Assert.True(mmu.Abort().Successful);
        Assert.True(mmu.Dispose(new Dictionary<string, string>(StringComparer.Ordinal)).Successful);
        Assert.Empty(mmu.CreateCheckpoint());
        Assert.True(mmu.RestoreCheckpoint(new byte[] { 1, 2 }).Successful);
        Assert.Empty(mmu.GetBoundaryConstraints(instruction));
        Assert.Empty(mmu.GetBoundaryConstraints(instruction, State()));
    }

    [Fact]
    public void Services_without_a_register_fail_with_a_clear_message()
    {
        var error = Assert.Throws<InvalidOperationException>(() => new MMUBase().ServiceAccess.IKService);
        Assert.Contains("No MMI register", error.Message, StringComparison.Ordinal);
        Assert.Contains("ikService", error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void The_default_scene_is_an_empty_in_process_scene()
    {
        Assert.Empty(new MMUBase().SceneAccess.GetSceneObjects());
    }
}
