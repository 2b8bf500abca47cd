using System.Globalization;

namespace MMICSharp.Instructions;

/// <summary>
/// Recursive-descent parser for conditions:
/// <code>
/// or      := and ( '||' and )*
/// and     := primary ( '&amp;&amp;' primary )*
/// primary := '(' or ')' | WORD ':' WORD ( '+' NUMBER )?
/// </code>
/// </summary>
internal sealed class ConditionParser
{
    private readonly string _text;
    private readonly List<ConditionToken> _tokens;
    private int _index;

    private ConditionParser(string text)
    {
        _text = text;
        _tokens = ConditionLexer.Tokenize(text);
    }

    private ConditionToken Current => _tokens[_index];

    public static Condition Parse(string text)
    {
        var parser = new ConditionParser(text);
        var result = parser.ParseOr();
        if (parser.Current.Kind != ConditionTokenKind.End)
        {
            throw parser.Error("'&&', '||' or end of input");
        }

        return result;
    }

    private Condition ParseOr()
    {
        var operands = new List<Condition> { ParseAnd() };
        while (Current.Kind == ConditionTokenKind.Or)
        {
            _index++;
            operands.Add(ParseAnd());
        }

        return operands.Count == 1 ? operands[0] : new OrCondition(operands);
    }

    private Condition ParseAnd()
    {
        var operands = new List<Condition> { ParsePrimary() };
        while (Current.Kind == ConditionTokenKind.And)
        {
            _index++;
            operands.Add(ParsePrimary());
        }

        return operands.Count == 1 ? operands[0] : new AndCondition(operands);
    }

    private Condition ParsePrimary()
    {
        if (Current.Kind == ConditionTokenKind.LeftParen)
        {
            _index++;
            var inner = ParseOr();
            if (Current.Kind != ConditionTokenKind.RightParen)
            {
                throw Error("'&&', '||' or ')'");
            }

            _index++;
            return inner;
        }

        if (Current.Kind != ConditionTokenKind.Word)
        {
            throw Error("an instruction id or '('");
        }

        var instructionId = Current.Text;
        _index++;
        Expect(ConditionTokenKind.Colon, "':' after instruction id");
        if (Current.Kind != ConditionTokenKind.Word)
        {
            throw Error("an event type after ':'");
        }

        var eventType = Current.Text;
        _index++;
        var delay = 0.0;
        if (Current.Kind == ConditionTokenKind.Plus)
        {
            _index++;
            delay = ParseDelay();
        }

        return new EventCondition(instructionId, eventType, delay);
    }

    private double ParseDelay()
    {
        const string expected = "a number of seconds after '+'";
        if (Current.Kind != ConditionTokenKind.Number)
        {
            throw Error(expected);
        }

        // Invariant culture and no leading sign: "2,5" and "-1" are errors rather than silently different delays.
        if (!double.TryParse(Current.Text, NumberStyles.AllowDecimalPoint | NumberStyles.AllowExponent, CultureInfo.InvariantCulture, out var seconds))
        {
            throw Error(expected);
        }

        if (!double.IsFinite(seconds))
        {
            throw Error("a finite number of seconds after '+'");
        }

        _index++;
        return seconds;
    }

    private void Expect(ConditionTokenKind kind, string expected)
    {
        if (Current.Kind != kind)
        {
            throw Error(expected);
        }

        _index++;
    }

    private InstructionSyntaxException Error(string expected) =>
        new(_text, Current.Position, expected, Current.Describe());
}
