using System.Diagnostics.CodeAnalysis;
using System.Text;
using MMIStandard;

namespace MMICSharp.Instructions;

/// <summary>
/// A parsed <c>MInstruction.StartCondition</c> or <c>EndCondition</c>: event terms
/// (<c>id:event</c>, <c>id:event + seconds</c>) combined with <c>&amp;&amp;</c> and <c>||</c>.
/// Conditions are immutable and compare structurally; <see cref="ToString"/> writes the canonical MOSIM text.
/// </summary>
public abstract class Condition : IEquatable<Condition>
{
    // Only the three node kinds of this assembly exist, so evaluation and printing can be exhaustive.
    private protected Condition()
    {
    }

    /// <summary>Binding strength used when printing: a child binding weaker than its parent needs parentheses.</summary>
    private protected abstract int Precedence { get; }

    /// <summary>Parses a condition written in the MOSIM grammar.</summary>
    /// <param name="text">For example <c>WalkMMU-1:end &amp;&amp; (Reach-2:end + 0.5 || Gaze:abort)</c>.</param>
    /// <returns>The syntax tree.</returns>
    /// <exception cref="ArgumentNullException"><paramref name="text"/> is null.</exception>
    /// <exception cref="InstructionSyntaxException">The text is not a valid condition.</exception>
    public static Condition Parse(string text)
    {
        ArgumentNullException.ThrowIfNull(text);
        return ConditionParser.Parse(text);
    }

    /// <summary>Parses a condition without throwing on syntax errors.</summary>
    /// <param name="text">The condition text; null fails.</param>
    /// <param name="condition">The syntax tree when parsing succeeded.</param>
    /// <param name="error">The syntax error when parsing failed (null for a null input).</param>
    /// <returns>Whether <paramref name="text"/> is a valid condition.</returns>
    public static bool TryParse(string? text, [NotNullWhen(true)] out Condition? condition, out InstructionSyntaxException? error)
    {
        condition = null;
        error = null;
        if (text is null)
        {
            return false;
        }

        try
        {
            condition = ConditionParser.Parse(text);
            return true;
        }
        catch (InstructionSyntaxException e)
        {
            error = e;
            return false;
        }
    }

    /// <summary>
    /// Parses an optional instruction field: MOSIM treats a missing or blank condition as "no condition",
    /// so those give <see langword="null"/> instead of an error.
    /// </summary>
    /// <param name="text">The field value.</param>
    /// <returns>The syntax tree, or null for null/blank text.</returns>
    /// <exception cref="InstructionSyntaxException">The text is neither blank nor a valid condition.</exception>
    public static Condition? ParseOptional(string? text) =>
        string.IsNullOrWhiteSpace(text) ? null : ConditionParser.Parse(text);

    /// <summary>A term that holds once <paramref name="instructionId"/> has raised <paramref name="eventType"/>.</summary>
    /// <param name="instructionId">The id of the instruction whose MMU raises the event (<c>MSimulationEvent.Reference</c>).</param>
    /// <param name="eventType">The event type, usually an <see cref="mmiConstants"/> value such as <see cref="mmiConstants.MSimulationEvent_End"/>.</param>
    /// <returns>The term, without delay; chain <see cref="EventCondition.After"/> to add one.</returns>
    public static EventCondition On(string instructionId, string eventType) => new(instructionId, eventType);

    /// <summary>A term that holds once <paramref name="instruction"/> has raised <paramref name="eventType"/>.</summary>
    /// <param name="instruction">The instruction whose <see cref="MInstruction.ID"/> is referenced.</param>
    /// <param name="eventType">The event type, e.g. <see cref="mmiConstants.MSimulationEvent_End"/>.</param>
    /// <returns>The term, without delay.</returns>
    public static EventCondition On(MInstruction instruction, string eventType)
    {
        ArgumentNullException.ThrowIfNull(instruction);
        return new EventCondition(instruction.ID, eventType);
    }

    /// <summary>A conjunction of all <paramref name="conditions"/> (at least one).</summary>
    /// <param name="conditions">The operands.</param>
    /// <returns>The single operand itself when only one is given, otherwise an <see cref="AndCondition"/>.</returns>
    public static Condition AllOf(params Condition[] conditions) => Combine(conditions, and: true);

    /// <summary>A disjunction of all <paramref name="conditions"/> (at least one).</summary>
    /// <param name="conditions">The operands.</param>
    /// <returns>The single operand itself when only one is given, otherwise an <see cref="OrCondition"/>.</returns>
    public static Condition AnyOf(params Condition[] conditions) => Combine(conditions, and: false);

    /// <summary>This condition and <paramref name="other"/> (<c>&amp;&amp;</c>).</summary>
    /// <param name="other">The right operand.</param>
    /// <returns>A flattened <see cref="AndCondition"/>.</returns>
    public AndCondition And(Condition other) => new(this, other);

    /// <summary>This condition or <paramref name="other"/> (<c>||</c>).</summary>
    /// <param name="other">The right operand.</param>
    /// <returns>A flattened <see cref="OrCondition"/>.</returns>
    public OrCondition Or(Condition other) => new(this, other);

    /// <summary>
    /// The simulation time at which the condition became (or will become) true given the events raised so far,
    /// or <see langword="null"/> when the events recorded so far cannot make it true.
    /// </summary>
    /// <param name="timeline">When each (instruction id, event type) pair was first raised.</param>
    /// <returns>The earliest time the condition holds, in seconds of simulation time.</returns>
    public abstract double? GetSatisfactionTime(IEventTimeline timeline);

    /// <summary>Whether the condition holds at <paramref name="currentTime"/>.</summary>
    /// <param name="timeline">When each (instruction id, event type) pair was first raised.</param>
    /// <param name="currentTime">Current simulation time in seconds.</param>
    /// <returns>True when <see cref="GetSatisfactionTime"/> is known and not later than <paramref name="currentTime"/>.</returns>
    public bool IsSatisfied(IEventTimeline timeline, double currentTime)
    {
        ArgumentNullException.ThrowIfNull(timeline);
        var at = GetSatisfactionTime(timeline);
        return at.HasValue && at.Value <= currentTime;
    }

    /// <summary>
    /// The distinct (instruction id, event type) pairs the condition refers to, in order of first appearance;
    /// a scheduler uses them to know which instructions it must wait for.
    /// </summary>
    /// <returns>The referenced events.</returns>
    public IReadOnlyList<EventReference> GetReferencedEvents()
    {
        var seen = new HashSet<EventReference>();
        var result = new List<EventReference>();
        foreach (var term in GetTerms())
        {
            var reference = new EventReference(term.InstructionId, term.EventType);
            if (seen.Add(reference))
            {
                result.Add(reference);
            }
        }

        return result;
    }

    /// <summary>Every event term of the condition from left to right, including repeated ones.</summary>
    /// <returns>The terms.</returns>
    public abstract IEnumerable<EventCondition> GetTerms();

    /// <summary>The canonical MOSIM text, which <see cref="Parse"/> reads back to an equal condition.</summary>
    /// <returns>For example <c>a:end &amp;&amp; (b:start || c:end + 2.5)</c>.</returns>
    public sealed override string ToString()
    {
        var builder = new StringBuilder();
        Write(builder);
        return builder.ToString();
    }

    /// <inheritdoc/>
    public abstract bool Equals(Condition? other);

    /// <inheritdoc/>
    public sealed override bool Equals(object? obj) => obj is Condition other && Equals(other);

    /// <inheritdoc/>
    public abstract override int GetHashCode();

    /// <summary>Appends the canonical text of this node.</summary>
    private protected abstract void Write(StringBuilder builder);

    /// <summary>Appends <paramref name="child"/>, parenthesised when it binds weaker than this node.</summary>
    private protected void WriteChild(StringBuilder builder, Condition child)
    {
        if (child.Precedence < Precedence)
        {
            builder.Append('(');
            child.Write(builder);
            builder.Append(')');
        }
        else
        {
            child.Write(builder);
        }
    }

    private static Condition Combine(Condition[] conditions, bool and)
    {
        ArgumentNullException.ThrowIfNull(conditions);
        if (conditions.Length == 0)
        {
            throw new ArgumentException("At least one condition is required.", nameof(conditions));
        }

        if (conditions.Length == 1)
        {
            return conditions[0] ?? throw new ArgumentException("Conditions must not be null.", nameof(conditions));
        }

        return and ? new AndCondition(conditions) : new OrCondition(conditions);
    }
}

/// <summary>A referenced event: which instruction raises it and its type.</summary>
/// <param name="InstructionId">The instruction id (<c>MSimulationEvent.Reference</c>).</param>
/// <param name="EventType">The event type (<c>MSimulationEvent.Type</c>).</param>
public readonly record struct EventReference(string InstructionId, string EventType)
{
    /// <summary>The pair as written in a condition term: <c>id:event</c>.</summary>
    /// <returns>The term text.</returns>
    public override string ToString() => InstructionId + ":" + EventType;
}
