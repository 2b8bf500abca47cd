using MMICSharp.Instructions;

namespace MMICSharp.Tests.Instructions;

public class InstructionActionTests
{
    [Fact]
    public void Parses_the_documented_example()
    {
        var actions = InstructionAction.ParseList("OnStart->walk-1:StartInstruction, OnEnd->3f2504e0-4f89-41d3-9a0c-0305e82c3301:EndInstruction");

        Assert.Equal(2, actions.Count);
        Assert.Equal(new InstructionAction(InstructionTrigger.OnStart, "walk-1", InstructionActionNames.StartInstruction), actions[0]);
        Assert.Equal(InstructionTrigger.OnEnd, actions[1].Trigger);
        Assert.Equal("3f2504e0-4f89-41d3-9a0c-0305e82c3301", actions[1].InstructionId);
        Assert.Equal("EndInstruction", actions[1].Action);
    }

    [Theory]
    [InlineData("OnStart->a:StartInstruction")]
    [InlineData("OnStart->a:StartInstruction, OnEnd->b.c:EndInstruction")]
    [InlineData("OnEnd->x-1:EndInstruction, OnEnd->x-2:EndInstruction, OnStart->y:Custom")]
    public void Canonical_text_round_trips(string text)
    {
        var actions = InstructionAction.ParseList(text);

        Assert.Equal(text, InstructionAction.FormatList(actions));
        Assert.Equal(actions, InstructionAction.ParseList(InstructionAction.FormatList(actions)));
    }

    [Fact]
    public void Tolerates_whitespace_and_trigger_case()
    {
        var actions = InstructionAction.ParseList("  onstart -> a : StartInstruction ,ONEND->b:EndInstruction  ");

        Assert.Equal("OnStart->a:StartInstruction, OnEnd->b:EndInstruction", InstructionAction.FormatList(actions));
    }

    [Fact]
    public void Blank_means_no_actions()
    {
        Assert.Empty(InstructionAction.ParseList(null));
        Assert.Empty(InstructionAction.ParseList(" "));
        Assert.Empty(InstructionAction.ParsePropertyValue(InstructionTrigger.OnEnd, ""));
    }

    [Fact]
    public void Property_values_have_no_trigger_prefix()
    {
        var actions = InstructionAction.ParsePropertyValue(InstructionTrigger.OnEnd, "reach-2:EndInstruction, gaze:StartInstruction");

        Assert.All(actions, a => Assert.Equal(InstructionTrigger.OnEnd, a.Trigger));
        Assert.Equal(["reach-2", "gaze"], actions.Select(a => a.InstructionId), StringComparer.Ordinal);
        Assert.Equal("reach-2:EndInstruction, gaze:StartInstruction", InstructionAction.FormatPropertyValue(actions));
    }

    [Theory]
    [InlineData("Start->a:StartInstruction", 0, "'OnStart' or 'OnEnd'", "'Start->a:StartInstru'")]
    [InlineData("OnStart a:StartInstruction", 8, "'->' after trigger", "'a:StartInstruction'")]
    [InlineData("OnStart->", 9, "an instruction id after '->'", "end of input")]
    [InlineData("OnStart->:StartInstruction", 9, "an instruction id after '->'", "':StartInstruction'")]
    [InlineData("OnStart->a", 10, "':' after instruction id", "end of input")]
    [InlineData("OnStart->a StartInstruction", 11, "':' after instruction id", "'StartInstruction'")]
    [InlineData("OnStart->a:", 11, "an action name after ':'", "end of input")]
    [InlineData("OnStart->a:StartInstruction,", 28, "'OnStart' or 'OnEnd'", "end of input")]
    [InlineData("OnStart->a:StartInstruction OnEnd->b:EndInstruction", 28, "',' or end of input", "'OnEnd->b:EndInstruct'")]
    [InlineData(",OnStart->a:StartInstruction", 0, "'OnStart' or 'OnEnd'", "',OnStart->a:StartIns'")]
    public void Reports_position_and_what_was_expected(string input, int position, string expected, string found)
    {
        var error = Assert.Throws<InstructionSyntaxException>(() => InstructionAction.ParseList(input));

        Assert.Equal(position, error.Position);
        Assert.Equal(expected, error.Expected);
        Assert.Equal(found, error.Found);
        Assert.Equal($"expected {expected} at position {position} (found {found})", error.Message);
    }

    [Fact]
    public void Property_value_errors_name_the_missing_part()
    {
        var error = Assert.Throws<InstructionSyntaxException>(() => InstructionAction.ParsePropertyValue(InstructionTrigger.OnStart, "a:StartInstruction, :x"));

        Assert.Equal(20, error.Position);
        Assert.Equal("an instruction id", error.Expected);
    }

    [Theory]
    [InlineData("a b", "StartInstruction")]
    [InlineData("a:b", "StartInstruction")]
    [InlineData("a,b", "StartInstruction")]
    [InlineData("a", "")]
    public void Rejects_parts_that_cannot_be_written(string id, string action)
    {
        Assert.Throws<ArgumentException>(() => new InstructionAction(InstructionTrigger.OnStart, id, action));
    }

    [Fact]
    public void Rejects_undefined_triggers()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => new InstructionAction((InstructionTrigger)7, "a", "StartInstruction"));
    }
}
