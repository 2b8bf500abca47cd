using System.Globalization;
using MMICSharp.Instructions;
using MMIStandard;

namespace MMICSharp.Tests.Instructions;

public class ConditionParserTests
{
    [Fact]
    public void Parses_single_term_from_the_paper()
    {
        var condition = Condition.Parse("WalkMMU-1:" + mmiConstants.MSimulationEvent_End);

        var term = Assert.IsType<EventCondition>(condition);
        Assert.Equal("WalkMMU-1", term.InstructionId);
        Assert.Equal("end", term.EventType);
        Assert.Equal(0, term.DelaySeconds);
    }

    [Theory]
    [InlineData("a:end + 2.5", 2.5)]
    [InlineData("a:end+2.5", 2.5)]
    [InlineData("a:end +   0.125", 0.125)]
    [InlineData("a:end + 3", 3.0)]
    [InlineData("a:end + .5", 0.5)]
    [InlineData("a:end + 1E+2", 100.0)]
    [InlineData("a:end + 2e-3", 0.002)]
    public void Parses_delays_culture_invariantly(string text, double expected)
    {
        var previous = CultureInfo.CurrentCulture;
        try
        {
            // German uses ',' as decimal separator; the grammar must still read '.'.
            CultureInfo.CurrentCulture = new CultureInfo("de-DE");
            var term = Assert.IsType<EventCondition>(Condition.Parse(text));
            Assert.Equal(expected, term.DelaySeconds);
            Assert.Contains(expected.ToString("R", CultureInfo.InvariantCulture), term.ToString());
        }
        finally
        {
            CultureInfo.CurrentCulture = previous;
        }
    }

    [Theory]
    [InlineData("3f2504e0-4f89-41d3-9a0c-0305e82c3301")]
    [InlineData("WalkMMU-1")]
    [InlineData("scene.avatar.walk")]
    [InlineData("Reach_2")]
    [InlineData("123")]
    public void Accepts_instruction_ids_with_punctuation_and_guids(string id)
    {
        var term = Assert.IsType<EventCondition>(Condition.Parse($"  {id} :\tPositioningFinished  "));
        Assert.Equal(id, term.InstructionId);
        Assert.Equal("PositioningFinished", term.EventType);
    }

    [Fact]
    public void And_binds_tighter_than_or()
    {
        var condition = Condition.Parse("a:end || b:end && c:end");

        var or = Assert.IsType<OrCondition>(condition);
        Assert.Equal(2, or.Operands.Count);
        Assert.Equal(Condition.On("a", "end"), or.Operands[0]);
        var and = Assert.IsType<AndCondition>(or.Operands[1]);
        Assert.Equal([Condition.On("b", "end"), Condition.On("c", "end")], and.Operands);
    }

    [Fact]
    public void And_first_then_or_also_groups_the_and()
    {
        var condition = Condition.Parse("a:end && b:end || c:end");

        var or = Assert.IsType<OrCondition>(condition);
        Assert.IsType<AndCondition>(or.Operands[0]);
        Assert.Equal(Condition.On("c", "end"), or.Operands[1]);
    }

    [Fact]
    public void Parentheses_override_precedence()
    {
        var condition = Condition.Parse("(a:end || b:end) && c:end");

        var and = Assert.IsType<AndCondition>(condition);
        Assert.IsType<OrCondition>(and.Operands[0]);
        Assert.Equal("(a:end || b:end) && c:end", condition.ToString());
    }

    [Fact]
    public void Redundant_parentheses_are_dropped_and_same_operators_flattened()
    {
        var condition = Condition.Parse("((a:end)) && (b:end && (c:start + 1))");

        var and = Assert.IsType<AndCondition>(condition);
        Assert.Equal(3, and.Operands.Count);
        Assert.Equal("a:end && b:end && c:start + 1", condition.ToString());
    }

    [Theory]
    [InlineData("a:end")]
    [InlineData("a:end + 2.5")]
    [InlineData("a:end && b:start")]
    [InlineData("a:end || b:start || c:abort + 0.75")]
    [InlineData("(a:end || b:end) && (c:end || d:end + 1E-05)")]
    [InlineData("a:end && (b:end || c:end && d:end) && e:cycleEnd + 1E+20")]
    [InlineData("3f2504e0-4f89-41d3-9a0c-0305e82c3301:end + 0.1")]
    public void Canonical_text_round_trips(string canonical)
    {
        var parsed = Condition.Parse(canonical);

        Assert.Equal(canonical, parsed.ToString());
        Assert.Equal(parsed, Condition.Parse(parsed.ToString()));
        Assert.Equal(parsed.GetHashCode(), Condition.Parse(parsed.ToString()).GetHashCode());
    }

    [Theory]
    [InlineData("a:end&&b:end||(c:x+1)", "a:end && b:end || c:x + 1")]
    [InlineData("  a : end  +  2.50 ", "a:end + 2.5")]
    [InlineData("a:end + 0", "a:end")]
    [InlineData("(a:end||b:end)&&c:end", "(a:end || b:end) && c:end")]
    public void Sloppy_text_prints_canonically(string text, string canonical)
    {
        Assert.Equal(canonical, Condition.Parse(text).ToString());
    }

    [Fact]
    public void Random_trees_round_trip_through_text()
    {
        var random = new Random(4711);
        for (var i = 0; i < 500; i++)
        {
            var tree = RandomTree(random, depth: 4);
            var text = tree.ToString();
            var reparsed = Condition.Parse(text);
            Assert.Equal(tree, reparsed);
            Assert.Equal(text, reparsed.ToString());
        }
    }

    [Fact]
    public void Different_trees_are_not_equal()
    {
        Assert.NotEqual(Condition.Parse("a:end && b:end"), Condition.Parse("a:end || b:end"));
        Assert.NotEqual(Condition.Parse("a:end && b:end"), Condition.Parse("b:end && a:end"));
        Assert.NotEqual(Condition.Parse("a:end + 1"), Condition.Parse("a:end + 2"));
        Assert.NotEqual(Condition.Parse("a:end"), Condition.Parse("a:End"));
    }

    [Fact]
    public void Builders_produce_the_same_tree_as_text()
    {
        var built = Condition.On("walk-1", mmiConstants.MSimulationEvent_End)
            .And(Condition.On("reach-2", mmiConstants.MSimulationEvent_Start).After(0.5))
            .Or(Condition.On("gaze", mmiConstants.MSimulationEvent_Abort));

        Assert.Equal(Condition.Parse("walk-1:end && reach-2:start + 0.5 || gaze:abort"), built);
        Assert.Equal("walk-1:end && reach-2:start + 0.5 || gaze:abort", built.ToString());
    }

    [Fact]
    public void AllOf_and_AnyOf_flatten_and_return_single_operands()
    {
        var a = Condition.On("a", "end");
        var b = Condition.On("b", "end");
        var c = Condition.On("c", "end");

        Assert.Same(a, Condition.AllOf(a));
        Assert.Equal("a:end && b:end && c:end", Condition.AllOf(a, Condition.AllOf(b, c)).ToString());
        Assert.Equal("a:end || b:end && c:end", Condition.AnyOf(a, Condition.AllOf(b, c)).ToString());
        Assert.Equal("(a:end || b:end) && c:end", Condition.AllOf(Condition.AnyOf(a, b), c).ToString());
        Assert.Throws<ArgumentException>(() => Condition.AllOf());
    }

    [Fact]
    public void After_replaces_the_delay()
    {
        var term = Condition.On("a", "end").After(1).After(2.5);
        Assert.Equal(2.5, term.DelaySeconds);
    }

    [Theory]
    [InlineData("a b", "end")]
    [InlineData("a:b", "end")]
    [InlineData("", "end")]
    [InlineData("a", "x&&y")]
    [InlineData("a", "(x)")]
    public void Terms_that_could_not_be_printed_are_rejected(string id, string eventType)
    {
        Assert.Throws<ArgumentException>(() => Condition.On(id, eventType));
    }

    [Theory]
    [InlineData(-1.0)]
    [InlineData(double.NaN)]
    [InlineData(double.PositiveInfinity)]
    public void Invalid_delays_are_rejected(double delay)
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => Condition.On("a", "end").After(delay));
    }

    [Fact]
    public void Negative_zero_delay_prints_as_no_delay()
    {
        Assert.Equal("a:end", Condition.On("a", "end").After(-0.0).ToString());
    }

    [Fact]
    public void Lists_referenced_events_distinct_in_order()
    {
        var condition = Condition.Parse("b:end && (a:start || b:end + 2) && a:end");

        Assert.Equal(
            [new EventReference("b", "end"), new EventReference("a", "start"), new EventReference("a", "end")],
            condition.GetReferencedEvents());
        Assert.Equal(4, condition.GetTerms().Count());
        Assert.Equal("a:start", new EventReference("a", "start").ToString());
    }

    [Fact]
    public void ParseOptional_treats_blank_as_no_condition()
    {
        Assert.Null(Condition.ParseOptional(null));
        Assert.Null(Condition.ParseOptional("   "));
        Assert.Equal(Condition.On("a", "end"), Condition.ParseOptional("a:end"));
        Assert.Throws<InstructionSyntaxException>(() => Condition.ParseOptional("a"));
    }

    [Fact]
    public void TryParse_reports_errors_without_throwing()
    {
        Assert.True(Condition.TryParse("a:end", out var ok, out var none));
        Assert.Equal(Condition.On("a", "end"), ok);
        Assert.Null(none);

        Assert.False(Condition.TryParse("a:end &&", out var bad, out var error));
        Assert.Null(bad);
        Assert.NotNull(error);
        Assert.Equal(8, error.Position);

        Assert.False(Condition.TryParse(null, out _, out var nullError));
        Assert.Null(nullError);
    }

    private static Condition RandomTree(Random random, int depth)
    {
        if (depth == 0 || random.Next(3) == 0)
        {
            var ids = new[] { "a", "WalkMMU-1", "x.y.z", Guid.NewGuid().ToString() };
            var types = new[] { "end", "start", "PositioningFinished", "cycleEnd" };
            var term = Condition.On(ids[random.Next(ids.Length)], types[random.Next(types.Length)]);
            return random.Next(2) == 0 ? term : term.After(System.Math.Round(random.NextDouble() * 10, random.Next(0, 6)));
        }

        var count = random.Next(2, 4);
        var operands = Enumerable.Range(0, count).Select(_ => RandomTree(random, depth - 1)).ToArray();
        return random.Next(2) == 0 ? new AndCondition(operands) : new OrCondition(operands);
    }
}
