namespace MMICSharp.Instructions;

/// <summary>
/// Thrown when a start/end condition or an action string of an <c>MInstruction</c> does not follow the MOSIM grammar.
/// Carries the zero-based character position and what the parser expected there, so tools can point at the error.
/// </summary>
public sealed class InstructionSyntaxException : FormatException
{
    /// <summary>Creates the exception.</summary>
    /// <param name="input">The text that was parsed.</param>
    /// <param name="position">Zero-based index into <paramref name="input"/> where the problem was found.</param>
    /// <param name="expected">What the parser expected, e.g. <c>':' after instruction id</c>.</param>
    /// <param name="found">What it found instead (e.g. <c>'&amp;&amp;'</c> or <c>end of input</c>), or <see langword="null"/>.</param>
    public InstructionSyntaxException(string input, int position, string expected, string? found)
        : base(BuildMessage(position, expected, found))
    {
        Input = input;
        Position = position;
        Expected = expected;
        Found = found;
    }

    /// <summary>The text that was parsed.</summary>
    public string Input { get; }

    /// <summary>Zero-based character index of the problem; equals the input length when the input ended too early.</summary>
    public int Position { get; }

    /// <summary>What the parser expected at <see cref="Position"/>.</summary>
    public string Expected { get; }

    /// <summary>What the parser found at <see cref="Position"/>, or <see langword="null"/> when not applicable.</summary>
    public string? Found { get; }

    private static string BuildMessage(int position, string expected, string? found) =>
        found is null
            ? $"expected {expected} at position {position}"
            : $"expected {expected} at position {position} (found {found})";
}
