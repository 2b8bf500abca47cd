using System.Collections.Concurrent;
using MMICSharp.Instructions;
using MMIStandard;

namespace MMICSharp.Tests.Instructions;

public class InstructionFactoryTests
{
    [Fact]
    public void GenerateID_is_unique_across_threads()
    {
        const int threads = 8;
        const int perThread = 10_000;
        var ids = new ConcurrentDictionary<string, byte>(StringComparer.Ordinal);
        var duplicates = 0;
        using var start = new Barrier(threads);

        var workers = Enumerable.Range(0, threads).Select(_ => new Thread(() =>
        {
            // Release all threads at once so the calls really overlap.
            start.SignalAndWait();
            for (var i = 0; i < perThread; i++)
            {
                if (!ids.TryAdd(MInstructionFactory.GenerateID(), 0))
                {
                    Interlocked.Increment(ref duplicates);
                }
            }
        })).ToList();
        workers.ForEach(t => t.Start());
        workers.ForEach(t => t.Join());

        Assert.Equal(0, duplicates);
        Assert.Equal(threads * perThread, ids.Count);
        Assert.All(ids.Keys.Take(100), id => Assert.True(Guid.TryParseExact(id, "D", out _)));
    }

    [Fact]
    public void GenerateID_can_be_used_in_conditions()
    {
        var id = MInstructionFactory.GenerateID();
        var condition = Condition.Parse(id + ":" + mmiConstants.MSimulationEvent_End);
        Assert.Equal(id, Assert.IsType<EventCondition>(condition).InstructionId);
    }

    [Fact]
    public void Create_sets_only_a_fresh_id()
    {
        var first = MInstructionFactory.Create();
        var second = MInstructionFactory.Create();

        Assert.NotEqual(first.ID, second.ID, StringComparer.Ordinal);
        Assert.True(Guid.TryParse(first.ID, out _));
        Assert.False(first.__isset.Properties);
        Assert.Null(first.StartCondition);
    }

    [Fact]
    public void Builder_creates_a_walk_then_reach_scenario()
    {
        var walk = InstructionBuilder.Create("Walk", "Locomotion/Walk")
            .WithProperty("TargetName", "Table")
            .Build();
        var target = new MConstraint("target-1") { GeometryConstraint = new MGeometryConstraint("table") };
        var reach = InstructionBuilder.Create("Reach", "Pose/Reach")
            .StartAfter(walk, 0.5)
            .EndWhen(Condition.On("gaze", mmiConstants.MSimulationEvent_Abort))
            .WithConstraintParameter("TargetID", target)
            .WithMmu("ReachMMU-ID")
            .WithAction(InstructionTrigger.OnEnd, walk.ID, InstructionActionNames.EndInstruction)
            .Build();

        Assert.Equal(walk.ID + ":end + 0.5", reach.StartCondition);
        Assert.Equal("gaze:abort", reach.EndCondition);
        Assert.Equal("OnEnd->" + walk.ID + ":EndInstruction", reach.Action);
        Assert.Equal("target-1", reach.Properties!["TargetID"]);
        Assert.Equal("ReachMMU-ID", reach.Properties[InstructionProperties.MmuId]);
        Assert.Same(target, Assert.Single(reach.Constraints!));
        Assert.Equal("Reach", reach.Name);
        Assert.Equal("Pose/Reach", reach.MotionType);
        Assert.Equal(Condition.On(walk, "end").After(0.5), reach.GetStartCondition());
    }

    [Fact]
    public void Builder_always_sets_properties_and_constraints_but_not_unused_optionals()
    {
        var instruction = new InstructionBuilder("Idle", "Pose/Idle").Build();

        Assert.NotNull(instruction.Properties);
        Assert.NotNull(instruction.Constraints);
        Assert.False(instruction.__isset.StartCondition);
        Assert.False(instruction.__isset.EndCondition);
        Assert.False(instruction.__isset.Action);
        Assert.False(instruction.__isset.Instructions);
    }

    [Fact]
    public void Builder_id_is_known_before_build_and_can_be_overridden()
    {
        var builder = InstructionBuilder.Create("Walk", "Locomotion/Walk");
        var generated = builder.Id;

        Assert.Equal(generated, builder.Build().ID);
        Assert.Equal("walk-1", builder.WithId("walk-1").Build().ID);
        Assert.Throws<ArgumentException>(() => builder.WithId(""));
    }

    [Fact]
    public void Builder_returns_independent_instructions()
    {
        var builder = InstructionBuilder.Create("Walk", "Locomotion/Walk").WithProperty("a", "1");
        var first = builder.Build();
        first.Properties!["a"] = "changed";
        builder.WithProperty("a", "2");

        Assert.Equal("2", builder.Build().Properties!["a"]);
        Assert.Equal("changed", first.Properties["a"]);
    }

    [Fact]
    public void Builder_start_with_and_end_after_and_sub_instructions()
    {
        var carry = InstructionBuilder.Create("Carry", "Object/Carry").Build();
        var gaze = InstructionBuilder.Create("Gaze", "Pose/Gaze")
            .StartWith(carry)
            .EndAfter(carry)
            .WithProperties(new Dictionary<string, string>(StringComparer.Ordinal) { ["x"] = "1", ["y"] = "2" })
            .WithSubInstruction(MInstructionFactory.Create())
            .Build();

        Assert.Equal(carry.ID + ":start", gaze.StartCondition);
        Assert.Equal(carry.ID + ":end", gaze.EndCondition);
        Assert.Single(gaze.Instructions!);
        Assert.Equal(2, gaze.Properties!.Count);
    }

    [Fact]
    public void Extensions_read_and_write_condition_fields()
    {
        var instruction = MInstructionFactory.Create();
        Assert.Null(instruction.GetStartCondition());
        Assert.Null(instruction.GetEndCondition());

        instruction.SetStartCondition(Condition.Parse("a:end  &&b:end"));
        instruction.SetEndCondition(Condition.On("c", "abort").After(1));

        Assert.Equal("a:end && b:end", instruction.StartCondition);
        Assert.Equal("c:abort + 1", instruction.EndCondition);
        Assert.Equal(Condition.Parse("c:abort + 1"), instruction.GetEndCondition());

        instruction.StartCondition = "a:";
        Assert.Throws<InstructionSyntaxException>(() => instruction.GetStartCondition());
    }

    [Fact]
    public void GetActions_combines_the_action_field_and_the_trigger_properties()
    {
        var instruction = MInstructionFactory.Create();
        instruction.Action = "OnStart->a:StartInstruction";
        instruction.Properties = new Dictionary<string, string>(StringComparer.Ordinal)
        {
            [InstructionProperties.OnEnd] = "b:EndInstruction",
            [InstructionProperties.OnStart] = "c:EndInstruction",
        };

        Assert.Equal(
            "OnStart->a:StartInstruction, OnStart->c:EndInstruction, OnEnd->b:EndInstruction",
            InstructionAction.FormatList(instruction.GetActions()));
    }
}
