using MMIStandard;

namespace NodAndShake.Tests;

public class EventTests
{
    [Theory]
    [InlineData("1")]
    [InlineData("0")]
    public void Start_ready_and_end_are_raised_exactly_once_with_the_instruction_as_reference(string response)
    {
        var kit = new Kit();
        var instruction = kit.Assign(kit.ZeroPosture, ("Response", response));
        var frames = kit.Run(kit.ZeroPosture, 1.0 / 30);
        for (var i = 0; i < 30; i++)
        {
            frames.Add(new Kit.Frame(frames.Count + 1, 0, kit.Mmu.DoStep(1.0 / 30, Kit.State(kit.ZeroPosture))));
        }

        var events = frames.SelectMany(f => f.Result.Events.Select(e => (f.Number, Event: e))).ToList();
        Assert.Equal(
            [mmiConstants.MSimulationEvent_Start, mmiConstants.MSimulationEvent_Ready, mmiConstants.MSimulationEvent_End],
            events.Select(e => e.Event.Type), StringComparer.Ordinal);
        Assert.All(events, e => Assert.Equal(instruction.ID, e.Event.Reference));
        Assert.All(events, e => Assert.Equal(instruction.Name, e.Event.Name));
        Assert.Equal(1, events[0].Number);
        Assert.Equal(1, events[1].Number);
        Assert.True(events[2].Number > 10);
    }

    [Fact]
    public void After_end_the_posture_passes_through_unchanged()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        kit.Run(kit.ZeroPosture, 0.05);
        var bent = kit.WithNeck(MQuaternionExtensions.AngleAxis(30, new MVector3(1, 0, 0)));
        var after = kit.Mmu.DoStep(0.05, Kit.State(bent));
        Assert.Empty(after.Events);
        Assert.Equal(bent.PostureData, after.Posture.PostureData);
    }

    [Fact]
    public void Events_already_in_the_state_are_kept_and_the_input_list_is_not_changed()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        var earlier = new MSimulationEvent("Other", "stroke", "other-id");
        var state = Kit.State(kit.ZeroPosture);
        state.Events = [earlier];
        var result = kit.Mmu.DoStep(0.01, state);
        Assert.Same(earlier, result.Events[0]);
        Assert.Equal(3, result.Events.Count);
        Assert.Single(state.Events);
    }

    [Fact]
    public void Abort_raises_abort_once_in_the_next_step_and_stops_the_motion()
    {
        var kit = new Kit();
        var instruction = kit.Assign(kit.ZeroPosture, ("Response", "0"));
        for (var i = 0; i < 5; i++)
        {
            kit.Mmu.DoStep(0.02, Kit.State(kit.ZeroPosture));
        }

        var aborted = kit.Mmu.Abort(instruction.ID);
        Assert.True(aborted.Successful);

        var input = kit.WithNeck(MQuaternionExtensions.AngleAxis(-12, new MVector3(0, 1, 0)));
        var next = kit.Mmu.DoStep(0.02, Kit.State(input));
        var abortEvent = Assert.Single(next.Events);
        Assert.Equal(mmiConstants.MSimulationEvent_Abort, abortEvent.Type);
        Assert.Equal(instruction.ID, abortEvent.Reference);
        Assert.Equal(input.PostureData, next.Posture.PostureData);

        for (var i = 0; i < 300; i++)
        {
            var later = kit.Mmu.DoStep(0.02, Kit.State(input));
            Assert.Empty(later.Events);
            Assert.Equal(input.PostureData, later.Posture.PostureData);
        }
    }

    [Fact]
    public void Abort_without_an_id_aborts_what_runs()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        Assert.True(kit.Mmu.Abort(null).Successful);
        Assert.Equal([mmiConstants.MSimulationEvent_Abort], kit.Mmu.DoStep(0.01, Kit.State(kit.ZeroPosture)).Events.Select(e => e.Type), StringComparer.Ordinal);
    }

    [Fact]
    public void Abort_of_another_instruction_is_refused_and_the_motion_goes_on()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        kit.Mmu.DoStep(0.01, Kit.State(kit.ZeroPosture));

        var refused = kit.Mmu.Abort("someone-else");
        Assert.False(refused.Successful);
        Assert.Contains("someone-else", string.Join(" ", refused.LogData));

        var frames = kit.Run(kit.ZeroPosture, 0.01);
        Assert.DoesNotContain(frames, f => f.EventTypes.Contains(mmiConstants.MSimulationEvent_Abort, StringComparer.Ordinal));
        Assert.Contains(mmiConstants.MSimulationEvent_End, frames[^1].EventTypes, StringComparer.Ordinal);
    }

    [Fact]
    public void Abort_when_nothing_runs_succeeds_and_raises_nothing()
    {
        var kit = new Kit();
        var response = kit.Mmu.Abort("x");
        Assert.True(response.Successful);
        Assert.NotEmpty(response.LogData);
        Assert.Empty(kit.Mmu.DoStep(0.01, Kit.State(kit.ZeroPosture)).Events);
    }

    [Fact]
    public void A_new_instruction_replaces_the_running_one_and_raises_its_own_events()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "0"));
        var halfway = kit.Mmu.DoStep(0.2, Kit.State(kit.ZeroPosture)).Posture;

        var second = kit.Assign(halfway, ("Response", "1"));
        var frames = kit.Run(halfway, 0.01);
        var events = frames.SelectMany(f => f.Result.Events).ToList();
        Assert.All(events, e => Assert.Equal(second.ID, e.Reference));
        Assert.Equal(3, events.Count);

        // The head was turned 24 degrees when the nod was assigned: the transition takes 0.2 s at 120 deg/s.
        Assert.Equal(Kit.EndFrame(0.2 + (80.0 / 120), 0.01), frames.Count);
    }
}
