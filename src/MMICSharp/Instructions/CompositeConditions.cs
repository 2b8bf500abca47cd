using System.Text;

namespace MMICSharp.Instructions;

/// <summary>Shared part of <see cref="AndCondition"/> and <see cref="OrCondition"/>: an ordered list of at least two operands.</summary>
public abstract class CompositeCondition : Condition
{
    private readonly Condition[] _operands;

    // Nested nodes of the same kind are flattened so that "a && (b && c)" and "a && b && c" are one tree;
    // otherwise printing (which omits redundant parentheses) could not round-trip.
    private protected CompositeCondition(IEnumerable<Condition> operands)
    {
        ArgumentNullException.ThrowIfNull(operands);
        var list = new List<Condition>();
        foreach (var operand in operands)
        {
            ArgumentNullException.ThrowIfNull(operand, nameof(operands));
            if (operand.GetType() == GetType())
            {
                list.AddRange(((CompositeCondition)operand)._operands);
            }
            else
            {
                list.Add(operand);
            }
        }

        if (list.Count < 2)
        {
            throw new ArgumentException("A combined condition needs at least two operands.", nameof(operands));
        }

        _operands = list.ToArray();
    }

    /// <summary>The operands from left to right; never nested nodes of the same kind.</summary>
    public IReadOnlyList<Condition> Operands => _operands;

    /// <summary>The operator as written in the grammar.</summary>
    private protected abstract string Operator { get; }

    /// <inheritdoc/>
    public override IEnumerable<EventCondition> GetTerms() => _operands.SelectMany(o => o.GetTerms());

    /// <inheritdoc/>
    public override bool Equals(Condition? other) =>
        other is CompositeCondition composite
        && composite.GetType() == GetType()
        && _operands.SequenceEqual(composite._operands);

    /// <inheritdoc/>
    public override int GetHashCode()
    {
        var hash = new HashCode();
        hash.Add(GetType());
        foreach (var operand in _operands)
        {
            hash.Add(operand);
        }

        return hash.ToHashCode();
    }

    /// <inheritdoc/>
    private protected override void Write(StringBuilder builder)
    {
        for (var i = 0; i < _operands.Length; i++)
        {
            if (i > 0)
            {
                builder.Append(' ').Append(Operator).Append(' ');
            }

            WriteChild(builder, _operands[i]);
        }
    }
}

/// <summary><c>a &amp;&amp; b &amp;&amp; ...</c>: true once every operand is true. Binds tighter than <c>||</c>.</summary>
public sealed class AndCondition : CompositeCondition
{
    /// <summary>Creates a conjunction; nested conjunctions are flattened.</summary>
    /// <param name="operands">At least two operands.</param>
    public AndCondition(params Condition[] operands)
        : base(operands)
    {
    }

    /// <summary>Creates a conjunction; nested conjunctions are flattened.</summary>
    /// <param name="operands">At least two operands.</param>
    public AndCondition(IEnumerable<Condition> operands)
        : base(operands)
    {
    }

    /// <inheritdoc/>
    private protected override int Precedence => 2;

    /// <inheritdoc/>
    private protected override string Operator => "&&";

    /// <inheritdoc/>
    public override double? GetSatisfactionTime(IEventTimeline timeline)
    {
        // All operands must hold, so the conjunction holds from the latest of their times.
        double latest = double.NegativeInfinity;
        foreach (var operand in Operands)
        {
            var at = operand.GetSatisfactionTime(timeline);
            if (!at.HasValue)
            {
                return null;
            }

            latest = Math.Max(latest, at.Value);
        }

        return latest;
    }
}

/// <summary><c>a || b || ...</c>: true once any operand is true.</summary>
public sealed class OrCondition : CompositeCondition
{
    /// <summary>Creates a disjunction; nested disjunctions are flattened.</summary>
    /// <param name="operands">At least two operands.</param>
    public OrCondition(params Condition[] operands)
        : base(operands)
    {
    }

    /// <summary>Creates a disjunction; nested disjunctions are flattened.</summary>
    /// <param name="operands">At least two operands.</param>
    public OrCondition(IEnumerable<Condition> operands)
        : base(operands)
    {
    }

    /// <inheritdoc/>
    private protected override int Precedence => 1;

    /// <inheritdoc/>
    private protected override string Operator => "||";

    /// <inheritdoc/>
    public override double? GetSatisfactionTime(IEventTimeline timeline)
    {
        // Any operand suffices, so the disjunction holds from the earliest known time.
        double? earliest = null;
        foreach (var operand in Operands)
        {
            var at = operand.GetSatisfactionTime(timeline);
            if (at.HasValue && (!earliest.HasValue || at.Value < earliest.Value))
            {
                earliest = at;
            }
        }

        return earliest;
    }
}
