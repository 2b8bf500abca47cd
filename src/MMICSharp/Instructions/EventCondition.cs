using System.Globalization;
using System.Text;

namespace MMICSharp.Instructions;

/// <summary>
/// The term <c>instructionId:eventType</c> or <c>instructionId:eventType + seconds</c>: true from the moment the
/// instruction raised the event, or that many seconds later.
/// </summary>
public sealed class EventCondition : Condition
{
    /// <summary>Creates a term.</summary>
    /// <param name="instructionId">The referenced instruction id; any text without whitespace or <c>: + ( ) &amp; |</c>.</param>
    /// <param name="eventType">The event type; the same character rules apply.</param>
    /// <param name="delaySeconds">Seconds to wait after the event; finite and not negative. 0 means no delay.</param>
    /// <exception cref="ArgumentException">An id or type is empty or contains characters the grammar reserves, or the delay is invalid.</exception>
    public EventCondition(string instructionId, string eventType, double delaySeconds = 0)
    {
        // Rejecting reserved characters here keeps every tree printable, so ToString always parses back.
        ConditionLexer.EnsureWord(instructionId, nameof(instructionId));
        ConditionLexer.EnsureWord(eventType, nameof(eventType));
        if (!double.IsFinite(delaySeconds) || delaySeconds < 0)
        {
            throw new ArgumentOutOfRangeException(nameof(delaySeconds), delaySeconds, "The delay must be a finite number of seconds that is not negative.");
        }

        InstructionId = instructionId;
        EventType = eventType;
        // -0.0 would print as "-0", which the grammar cannot read back.
        DelaySeconds = delaySeconds == 0 ? 0 : delaySeconds;
    }

    /// <summary>The id of the instruction that raises the event.</summary>
    public string InstructionId { get; }

    /// <summary>The event type, e.g. <c>end</c>.</summary>
    public string EventType { get; }

    /// <summary>Seconds after the event at which the term becomes true (0 = immediately).</summary>
    public double DelaySeconds { get; }

    /// <inheritdoc/>
    private protected override int Precedence => 3;

    /// <summary>The same event with a delay, replacing any existing delay.</summary>
    /// <param name="seconds">Seconds after the event; finite and not negative.</param>
    /// <returns>A new term.</returns>
    public EventCondition After(double seconds) => new(InstructionId, EventType, seconds);

    /// <inheritdoc/>
    public override double? GetSatisfactionTime(IEventTimeline timeline)
    {
        ArgumentNullException.ThrowIfNull(timeline);
        return timeline.TryGetFirstRaised(InstructionId, EventType, out var raised) ? raised + DelaySeconds : null;
    }

    /// <inheritdoc/>
    public override IEnumerable<EventCondition> GetTerms()
    {
        yield return this;
    }

    /// <inheritdoc/>
    public override bool Equals(Condition? other) =>
        other is EventCondition term
        && string.Equals(InstructionId, term.InstructionId, StringComparison.Ordinal)
        && string.Equals(EventType, term.EventType, StringComparison.Ordinal)
        && DelaySeconds.Equals(term.DelaySeconds);

    /// <inheritdoc/>
    public override int GetHashCode() =>
        HashCode.Combine(StringComparer.Ordinal.GetHashCode(InstructionId), StringComparer.Ordinal.GetHashCode(EventType), DelaySeconds);

    /// <inheritdoc/>
    private protected override void Write(StringBuilder builder)
    {
        builder.Append(InstructionId).Append(':').Append(EventType);
        if (DelaySeconds != 0)
        {
            // "R" is the shortest text that parses back to the same double, whatever the thread culture is.
            builder.Append(" + ").Append(DelaySeconds.ToString("R", CultureInfo.InvariantCulture));
        }
    }
}
