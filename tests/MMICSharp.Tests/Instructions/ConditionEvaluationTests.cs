using MMICSharp.Instructions;
using MMIStandard;

namespace MMICSharp.Tests.Instructions;

public class ConditionEvaluationTests
{
    [Fact]
    public void Term_holds_from_the_time_the_event_was_raised()
    {
        var log = new SimulationEventLog();
        var condition = Condition.Parse("walk:end");

        Assert.False(condition.IsSatisfied(log, 100));
        Assert.Null(condition.GetSatisfactionTime(log));

        log.Record("walk", "end", 3.0);
        Assert.False(condition.IsSatisfied(log, 2.99));
        Assert.True(condition.IsSatisfied(log, 3.0));
        Assert.True(condition.IsSatisfied(log, 50));
    }

    [Fact]
    public void Delayed_term_holds_that_many_seconds_later()
    {
        var log = new SimulationEventLog();
        log.Record("walk", "end", 1.0);
        var condition = Condition.Parse("walk:end + 2.5");

        Assert.Equal(3.5, condition.GetSatisfactionTime(log));
        Assert.False(condition.IsSatisfied(log, 1.0));
        Assert.False(condition.IsSatisfied(log, 3.4));
        Assert.True(condition.IsSatisfied(log, 3.5));
    }

    [Fact]
    public void Events_of_other_instructions_or_types_do_not_count()
    {
        var log = new SimulationEventLog();
        log.Record("walk", "start", 0);
        log.Record("reach", "end", 0);
        log.Record("Walk", "end", 0);

        Assert.False(Condition.Parse("walk:end").IsSatisfied(log, 10));
    }

    [Fact]
    public void And_waits_for_the_latest_operand()
    {
        var log = new SimulationEventLog();
        var condition = Condition.Parse("a:end && b:end + 1");

        log.Record("a", "end", 2);
        Assert.False(condition.IsSatisfied(log, 10));

        log.Record("b", "end", 4);
        Assert.Equal(5, condition.GetSatisfactionTime(log));
        Assert.False(condition.IsSatisfied(log, 4.5));
        Assert.True(condition.IsSatisfied(log, 5));
    }

    [Fact]
    public void Or_takes_the_earliest_operand()
    {
        var log = new SimulationEventLog();
        var condition = Condition.Parse("a:end + 10 || b:abort");

        log.Record("a", "end", 1);
        Assert.Equal(11, condition.GetSatisfactionTime(log));

        log.Record("b", "abort", 3);
        Assert.Equal(3, condition.GetSatisfactionTime(log));
        Assert.True(condition.IsSatisfied(log, 3));
        Assert.False(condition.IsSatisfied(log, 2));
    }

    [Fact]
    public void Precedence_matters_for_evaluation()
    {
        var log = new SimulationEventLog();
        log.Record("a", "end", 1);

        // a || (b && c): a alone suffices.
        Assert.True(Condition.Parse("a:end || b:end && c:end").IsSatisfied(log, 1));
        // (a || b) && c: c is still missing.
        Assert.False(Condition.Parse("(a:end || b:end) && c:end").IsSatisfied(log, 1));
    }

    [Fact]
    public void Evaluates_a_scenario_step_by_step_from_simulation_results()
    {
        // walk, then reach 0.5 s after walk ended, then release when reach ended or gaze aborted.
        var reachStart = Condition.On("walk-1", mmiConstants.MSimulationEvent_End).After(0.5);
        var releaseStart = Condition.Parse("reach-2:end || gaze-3:abort");
        var log = new SimulationEventLog();
        var raised = new Dictionary<double, MSimulationEvent[]>
        {
            [0.2] = [new MSimulationEvent("Walk started", mmiConstants.MSimulationEvent_Start, "walk-1")],
            [1.0] = [new MSimulationEvent("Walk finished", mmiConstants.MSimulationEvent_End, "walk-1")],
            [2.0] = [new MSimulationEvent("Gaze aborted", mmiConstants.MSimulationEvent_Abort, "gaze-3"), new MSimulationEvent("x", "end", "other")],
        };

        double? reachAt = null;
        double? releaseAt = null;
        for (var step = 0; step <= 30; step++)
        {
            var time = step * 0.1;
            var key = raised.Keys.FirstOrDefault(k => System.Math.Abs(k - time) < 1e-9, double.NaN);
            if (!double.IsNaN(key))
            {
                log.RecordAll(raised[key], time);
            }

            log.RecordAll(null, time);
            reachAt ??= reachStart.IsSatisfied(log, time) ? time : null;
            releaseAt ??= releaseStart.IsSatisfied(log, time) ? time : null;
        }

        Assert.NotNull(reachAt);
        Assert.InRange(reachAt.Value, 1.5 - 1e-9, 1.5 + 1e-9);
        Assert.NotNull(releaseAt);
        Assert.InRange(releaseAt.Value, 2.0 - 1e-9, 2.0 + 1e-9);
    }

    [Fact]
    public void Log_keeps_the_first_raise_time_even_when_recorded_out_of_order()
    {
        var log = new SimulationEventLog();
        log.Record("a", "end", 5);
        log.Record("a", "end", 2);
        log.Record("a", "end", 7);

        Assert.True(log.TryGetFirstRaised("a", "end", out var time));
        Assert.Equal(2, time);
        Assert.Equal(1, log.Count);

        log.Clear();
        Assert.False(log.TryGetFirstRaised("a", "end", out _));
        Assert.Throws<ArgumentOutOfRangeException>(() => log.Record("a", "end", double.NaN));
    }

    [Fact]
    public void Custom_timelines_can_be_used()
    {
        var timeline = new FixedTimeline(("a", "end", 1.0), ("b", "PositioningFinished", 4.0));

        Assert.Equal(4.0, Condition.Parse("a:end && b:PositioningFinished").GetSatisfactionTime(timeline));
    }

    private sealed class FixedTimeline(params (string Id, string Type, double Time)[] entries) : IEventTimeline
    {
        public bool TryGetFirstRaised(string instructionId, string eventType, out double time)
        {
            foreach (var entry in entries)
            {
                if (string.Equals(entry.Id, instructionId, StringComparison.Ordinal) && string.Equals(entry.Type, eventType, StringComparison.Ordinal))
                {
                    time = entry.Time;
                    return true;
                }
            }

            time = 0;
            return false;
        }
    }
}
