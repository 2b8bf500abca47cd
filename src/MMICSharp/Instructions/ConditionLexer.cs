namespace MMICSharp.Instructions;

/// <summary>Token kinds of the condition grammar.</summary>
internal enum ConditionTokenKind
{
    Word,
    Colon,
    Plus,
    Number,
    And,
    Or,
    LeftParen,
    RightParen,
    End,
}

/// <summary>One token with its zero-based start position in the input.</summary>
internal readonly record struct ConditionToken(ConditionTokenKind Kind, string Text, int Position)
{
    /// <summary>How the token is named in error messages.</summary>
    public string Describe() => Kind == ConditionTokenKind.End ? "end of input" : "'" + Text + "'";
}

/// <summary>
/// Splits a condition into tokens. Instruction ids are GUIDs or names such as <c>WalkMMU-1</c> or
/// <c>a.b</c>, so a word is any run of characters other than whitespace and the few the grammar reserves.
/// </summary>
internal static class ConditionLexer
{
    private const string Reserved = ":+()&|";

    /// <summary>Whether <paramref name="c"/> may appear in an instruction id or event type.</summary>
    public static bool IsWordChar(char c) => !char.IsWhiteSpace(c) && Reserved.IndexOf(c) < 0;

    /// <summary>Throws unless <paramref name="value"/> is a non-empty word, so terms built in code stay printable.</summary>
    public static void EnsureWord(string value, string parameterName)
    {
        ArgumentNullException.ThrowIfNull(value, parameterName);
        if (value.Length == 0 || !value.All(IsWordChar))
        {
            throw new ArgumentException(
                $"'{value}' cannot be used in a condition: it must be non-empty and contain no whitespace or any of {Reserved}.",
                parameterName);
        }
    }

    public static List<ConditionToken> Tokenize(string text)
    {
        var tokens = new List<ConditionToken>();
        var i = 0;
        while (true)
        {
            while (i < text.Length && char.IsWhiteSpace(text[i]))
            {
                i++;
            }

            if (i >= text.Length)
            {
                tokens.Add(new ConditionToken(ConditionTokenKind.End, string.Empty, text.Length));
                return tokens;
            }

            var start = i;
            var c = text[i];
            switch (c)
            {
                case ':':
                    tokens.Add(new ConditionToken(ConditionTokenKind.Colon, ":", i++));
                    break;
                case '(':
                    tokens.Add(new ConditionToken(ConditionTokenKind.LeftParen, "(", i++));
                    break;
                case ')':
                    tokens.Add(new ConditionToken(ConditionTokenKind.RightParen, ")", i++));
                    break;
                case '&':
                case '|':
                    if (i + 1 >= text.Length || text[i + 1] != c)
                    {
                        var found = i + 1 >= text.Length ? "end of input" : "'" + text[i + 1] + "'";
                        throw new InstructionSyntaxException(text, i + 1, $"'{c}' after '{c}' (operators are '&&' and '||')", found);
                    }

                    tokens.Add(new ConditionToken(c == '&' ? ConditionTokenKind.And : ConditionTokenKind.Or, new string(c, 2), i));
                    i += 2;
                    break;
                case '+':
                    tokens.Add(new ConditionToken(ConditionTokenKind.Plus, "+", i++));
                    i = ScanNumber(text, i, tokens);
                    break;
                default:
                    while (i < text.Length && IsWordChar(text[i]))
                    {
                        i++;
                    }

                    tokens.Add(new ConditionToken(ConditionTokenKind.Word, text[start..i], start));
                    break;
            }
        }
    }

    // The delay after '+' is lexed in its own mode: a number such as "1E+20" contains '+', and a word
    // starting with digits would otherwise be indistinguishable from a GUID instruction id.
    private static int ScanNumber(string text, int i, List<ConditionToken> tokens)
    {
        while (i < text.Length && char.IsWhiteSpace(text[i]))
        {
            i++;
        }

        var start = i;
        while (i < text.Length)
        {
            var c = text[i];
            var signAfterExponent = (c == '+' || c == '-') && i > start && (text[i - 1] == 'e' || text[i - 1] == 'E');
            if (char.IsAsciiLetterOrDigit(c) || c == '.' || signAfterExponent)
            {
                i++;
            }
            else
            {
                break;
            }
        }

        // An empty run emits nothing; the parser then reports the token that stands where the number belongs.
        if (i > start)
        {
            tokens.Add(new ConditionToken(ConditionTokenKind.Number, text[start..i], start));
        }

        return i;
    }
}
