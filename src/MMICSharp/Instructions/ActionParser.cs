namespace MMICSharp.Instructions;

/// <summary>
/// Scanner-parser for the action grammar:
/// <code>
/// list  := entry ( ',' entry )*
/// entry := ( 'OnStart' | 'OnEnd' ) '->' ID ':' ACTION      (without the trigger part for property values)
/// </code>
/// The grammar is flat, so one cursor over the text is enough; no separate token list is needed.
/// </summary>
internal sealed class ActionParser
{
    private readonly string _text;
    private int _pos;

    private ActionParser(string text) => _text = text;

    /// <summary>Whether <paramref name="c"/> may appear in an instruction id or action name.</summary>
    public static bool IsWordChar(char c) => !char.IsWhiteSpace(c) && c != ':' && c != ',';

    /// <summary>Throws unless <paramref name="value"/> can be written as one id or action name.</summary>
    public static void EnsureWord(string value, string parameterName)
    {
        ArgumentNullException.ThrowIfNull(value, parameterName);
        if (value.Length == 0 || !value.All(IsWordChar))
        {
            throw new ArgumentException($"'{value}' cannot be used in an action: it must be non-empty and contain no whitespace, ':' or ','.", parameterName);
        }
    }

    public static List<InstructionAction> ParseList(string text, InstructionTrigger? fixedTrigger)
    {
        var parser = new ActionParser(text);
        var result = new List<InstructionAction>();
        while (true)
        {
            result.Add(parser.ParseEntry(fixedTrigger));
            parser.SkipWhiteSpace();
            if (parser._pos >= text.Length)
            {
                return result;
            }

            if (text[parser._pos] != ',')
            {
                throw parser.Error("',' or end of input");
            }

            parser._pos++;
        }
    }

    private InstructionAction ParseEntry(InstructionTrigger? fixedTrigger)
    {
        SkipWhiteSpace();
        var trigger = fixedTrigger ?? ParseTrigger();
        SkipWhiteSpace();
        var instructionId = ReadWord();
        if (instructionId.Length == 0)
        {
            throw Error(fixedTrigger is null ? "an instruction id after '->'" : "an instruction id");
        }

        SkipWhiteSpace();
        if (_pos >= _text.Length || _text[_pos] != ':')
        {
            throw Error("':' after instruction id");
        }

        _pos++;
        SkipWhiteSpace();
        var action = ReadWord();
        if (action.Length == 0)
        {
            throw Error("an action name after ':'");
        }

        return new InstructionAction(trigger, instructionId, action);
    }

    private InstructionTrigger ParseTrigger()
    {
        var start = _pos;
        while (_pos < _text.Length && char.IsAsciiLetter(_text[_pos]))
        {
            _pos++;
        }

        var word = _text[start.._pos];
        InstructionTrigger trigger;
        // Case is ignored because hand-written scenario files vary; output is always canonical.
        if (word.Equals(nameof(InstructionTrigger.OnStart), StringComparison.OrdinalIgnoreCase))
        {
            trigger = InstructionTrigger.OnStart;
        }
        else if (word.Equals(nameof(InstructionTrigger.OnEnd), StringComparison.OrdinalIgnoreCase))
        {
            trigger = InstructionTrigger.OnEnd;
        }
        else
        {
            _pos = start;
            throw Error("'OnStart' or 'OnEnd'");
        }

        SkipWhiteSpace();
        if (_pos + 1 >= _text.Length || _text[_pos] != '-' || _text[_pos + 1] != '>')
        {
            throw Error("'->' after trigger");
        }

        _pos += 2;
        return trigger;
    }

    private string ReadWord()
    {
        var start = _pos;
        while (_pos < _text.Length && IsWordChar(_text[_pos]))
        {
            _pos++;
        }

        return _text[start.._pos];
    }

    private void SkipWhiteSpace()
    {
        while (_pos < _text.Length && char.IsWhiteSpace(_text[_pos]))
        {
            _pos++;
        }
    }

    private InstructionSyntaxException Error(string expected)
    {
        string found;
        if (_pos >= _text.Length)
        {
            found = "end of input";
        }
        else
        {
            var end = _pos;
            while (end < _text.Length && !char.IsWhiteSpace(_text[end]) && end - _pos < 20)
            {
                end++;
            }

            found = "'" + _text[_pos..Math.Max(end, _pos + 1)] + "'";
        }

        return new InstructionSyntaxException(_text, _pos, expected, found);
    }
}
