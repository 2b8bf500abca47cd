using MMIStandard;

namespace MMICSharp.Instructions;

/// <summary>Answers when an instruction first raised an event; what <see cref="Condition"/> evaluates against.</summary>
public interface IEventTimeline
{
    /// <summary>Looks up the first time <paramref name="instructionId"/> raised <paramref name="eventType"/>.</summary>
    /// <param name="instructionId">The instruction id (<c>MSimulationEvent.Reference</c>).</param>
    /// <param name="eventType">The event type (<c>MSimulationEvent.Type</c>).</param>
    /// <param name="time">The simulation time in seconds when it was raised.</param>
    /// <returns>Whether the event has been raised.</returns>
    bool TryGetFirstRaised(string instructionId, string eventType, out double time);
}

/// <summary>
/// Records raised <see cref="MSimulationEvent"/>s with their simulation times so conditions can be evaluated.
/// Only the earliest time per (instruction, event type) is kept: a condition that once became true stays true,
/// even if an MMU raises the same event again. Not thread-safe; a co-simulation records from its step loop.
/// </summary>
public sealed class SimulationEventLog : IEventTimeline
{
    private readonly Dictionary<EventReference, double> _firstRaised = new();

    /// <summary>Number of distinct (instruction id, event type) pairs recorded.</summary>
    public int Count => _firstRaised.Count;

    /// <summary>Records that <paramref name="instructionId"/> raised <paramref name="eventType"/> at <paramref name="time"/>.</summary>
    /// <param name="instructionId">The instruction id.</param>
    /// <param name="eventType">The event type.</param>
    /// <param name="time">Simulation time in seconds; events may be recorded out of order.</param>
    public void Record(string instructionId, string eventType, double time)
    {
        ArgumentNullException.ThrowIfNull(instructionId);
        ArgumentNullException.ThrowIfNull(eventType);
        if (double.IsNaN(time))
        {
            throw new ArgumentOutOfRangeException(nameof(time), time, "The event time must be a number.");
        }

        var key = new EventReference(instructionId, eventType);
        if (!_firstRaised.TryGetValue(key, out var existing) || time < existing)
        {
            _firstRaised[key] = time;
        }
    }

    /// <summary>Records an event raised by an MMU; its <c>Reference</c> is the instruction id and <c>Type</c> the event type.</summary>
    /// <param name="simulationEvent">The event.</param>
    /// <param name="time">Simulation time in seconds.</param>
    public void Record(MSimulationEvent simulationEvent, double time)
    {
        ArgumentNullException.ThrowIfNull(simulationEvent);
        Record(simulationEvent.Reference, simulationEvent.Type, time);
    }

    /// <summary>Records all events of one simulation step (e.g. <c>MSimulationResult.Events</c>).</summary>
    /// <param name="simulationEvents">The events; null is treated as none, since results often omit the list.</param>
    /// <param name="time">Simulation time in seconds.</param>
    public void RecordAll(IEnumerable<MSimulationEvent>? simulationEvents, double time)
    {
        if (simulationEvents is null)
        {
            return;
        }

        foreach (var simulationEvent in simulationEvents)
        {
            Record(simulationEvent, time);
        }
    }

    /// <summary>Forgets every recorded event.</summary>
    public void Clear() => _firstRaised.Clear();

    /// <inheritdoc/>
    public bool TryGetFirstRaised(string instructionId, string eventType, out double time) =>
        _firstRaised.TryGetValue(new EventReference(instructionId, eventType), out time);
}
