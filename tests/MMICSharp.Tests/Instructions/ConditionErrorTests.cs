using MMICSharp.Instructions;

namespace MMICSharp.Tests.Instructions;

public class ConditionErrorTests
{
    [Theory]
    // input, position, expected, found
    [InlineData("WalkMMU", 7, "':' after instruction id", "end of input")]
    [InlineData("WalkMMU end", 8, "':' after instruction id", "'end'")]
    [InlineData("a:", 2, "an event type after ':'", "end of input")]
    [InlineData("a::end", 2, "an event type after ':'", "':'")]
    [InlineData("a: && b:end", 3, "an event type after ':'", "'&&'")]
    [InlineData("", 0, "an instruction id or '('", "end of input")]
    [InlineData("   ", 3, "an instruction id or '('", "end of input")]
    [InlineData(":end", 0, "an instruction id or '('", "':'")]
    [InlineData("a:end &&", 8, "an instruction id or '('", "end of input")]
    [InlineData("a:end || || b:end", 9, "an instruction id or '('", "'||'")]
    [InlineData("()", 1, "an instruction id or '('", "')'")]
    [InlineData("a:end +", 7, "a number of seconds after '+'", "end of input")]
    [InlineData("a:end + -1", 8, "a number of seconds after '+'", "'-1'")]
    [InlineData("a:end + x", 8, "a number of seconds after '+'", "'x'")]
    [InlineData("a:end + 2,5", 9, "'&&', '||' or end of input", "',5'")]
    [InlineData("a:end + 1.2.3", 8, "a number of seconds after '+'", "'1.2.3'")]
    [InlineData("a:end + 1e999", 8, "a finite number of seconds after '+'", "'1e999'")]
    [InlineData("a:end + 2 + 3", 10, "'&&', '||' or end of input", "'+'")]
    [InlineData("(a:end", 6, "'&&', '||' or ')'", "end of input")]
    [InlineData("(a:end b:end)", 7, "'&&', '||' or ')'", "'b'")]
    [InlineData("a:end)", 5, "'&&', '||' or end of input", "')'")]
    [InlineData("a:end b:end", 6, "'&&', '||' or end of input", "'b'")]
    [InlineData("a:end & b:end", 7, "'&' after '&' (operators are '&&' and '||')", "' '")]
    [InlineData("a:end |", 7, "'|' after '|' (operators are '&&' and '||')", "end of input")]
    public void Reports_position_and_what_was_expected(string input, int position, string expected, string found)
    {
        var error = Assert.Throws<InstructionSyntaxException>(() => Condition.Parse(input));

        Assert.Equal(position, error.Position);
        Assert.Equal(expected, error.Expected);
        Assert.Equal(found, error.Found);
        Assert.Equal(input, error.Input);
        Assert.Equal($"expected {expected} at position {position} (found {found})", error.Message);
    }

    [Fact]
    public void Message_reads_like_the_brief_example()
    {
        var error = Assert.Throws<InstructionSyntaxException>(() => Condition.Parse("WalkMMU"));
        Assert.StartsWith("expected ':' after instruction id at position 7", error.Message);
        Assert.IsAssignableFrom<FormatException>(error);
    }

    [Fact]
    public void Null_input_is_an_argument_error()
    {
        Assert.Throws<ArgumentNullException>(() => Condition.Parse(null!));
    }
}
