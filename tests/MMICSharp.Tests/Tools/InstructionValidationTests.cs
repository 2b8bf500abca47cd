using MMICSharp.Common.Tools;
using MMICSharp.Instructions;
using MMIStandard;

namespace MMICSharp.Tests.Tools;

public class InstructionValidationTests
{
    private static MMUDescription Reach(string id = "reach-mmu") => new("ReachMMU", id, "ReachMMU.dll", "Pose/Reach", "C#", "test", "1.0")
    {
        Parameters =
        [
            new MParameter("TargetID", "MGeometryConstraint", "target", true),
            new MParameter("Hand", "string", "hand", true),
            new MParameter("Trajectory", "MPathConstraint", "path", false),
        ],
    };

    private static MMUDescription Walk() => new("WalkMMU", "walk-mmu", "WalkMMU.dll", "Locomotion/Walk", "C#", "test", "1.0");

    private static MInstruction ValidReach() => InstructionBuilder.Create("Reach", "Pose/Reach")
        .WithConstraintParameter("TargetID", new MConstraint("target") { GeometryConstraint = new MGeometryConstraint("") })
        .WithProperty("Hand", "Right")
        .Build();

    private static readonly InstructionValidation Validation = new();

    [Fact]
    public void Valid_instruction_passes()
    {
        var result = Validation.Validate(ValidReach(), [Walk(), Reach()]);

        Assert.True(result.Successful, string.Join("; ", result.LogData ?? []));
        Assert.Empty(result.LogData!);
    }

    [Fact]
    public void Unknown_motion_type_fails()
    {
        var result = Validation.Validate(ValidReach(), [Walk()]);

        Assert.False(result.Successful);
        Assert.Contains(result.LogData!, m => m.Contains("Pose/Reach"));
    }

    [Fact]
    public void MMUID_property_selects_the_mmu_by_id()
    {
        var routed = InstructionBuilder.Create("Reach", "Other/Type").WithMmu("walk-mmu").Build();
        Assert.True(Validation.Validate(routed, [Walk(), Reach()]).Successful);

        var missing = InstructionBuilder.Create("Reach", "Pose/Reach").WithMmu("nope").Build();
        var result = Validation.Validate(missing, [Walk(), Reach()]);
        Assert.False(result.Successful);
        Assert.Contains(result.LogData!, m => m.Contains("'nope'"));
    }

    [Fact]
    public void Missing_required_parameter_fails_and_is_named()
    {
        var instruction = ValidReach();
        instruction.Properties!.Remove("Hand");

        var result = Validation.Validate(instruction, [Reach()]);

        Assert.False(result.Successful);
        Assert.Contains(result.LogData!, m => m.Contains("'Hand'") && m.Contains("ReachMMU"));
    }

    [Fact]
    public void One_satisfied_candidate_is_enough()
    {
        var strict = Reach("strict");
        strict.Parameters!.Add(new MParameter("Extra", "string", "", true));

        Assert.True(Validation.Validate(ValidReach(), [strict, Reach()]).Successful);
        Assert.False(Validation.Validate(ValidReach(), [strict]).Successful);
    }

    [Fact]
    public void Constraint_parameter_must_name_an_existing_constraint()
    {
        var instruction = ValidReach();
        instruction.Properties!["TargetID"] = "no-such-constraint";

        var result = Validation.Validate(instruction, [Reach()]);

        Assert.False(result.Successful);
        Assert.Contains(result.LogData!, m => m.Contains("no-such-constraint"));
    }

    [Fact]
    public void Constraint_parameter_must_name_a_constraint_of_the_declared_kind()
    {
        var instruction = ValidReach();
        instruction.Constraints!.Add(new MConstraint("path-as-geometry") { GeometryConstraint = new MGeometryConstraint("") });
        instruction.Properties!["Trajectory"] = "path-as-geometry";

        var result = Validation.Validate(instruction, [Reach()]);

        Assert.False(result.Successful);
        Assert.Contains(result.LogData!, m => m.Contains("MPathConstraint"));

        instruction.Constraints.Add(new MConstraint("path") { PathConstraint = new MPathConstraint([]) });
        instruction.Properties["Trajectory"] = "path";
        Assert.True(Validation.Validate(instruction, [Reach()]).Successful);
    }

    [Fact]
    public void Optional_constraint_parameter_may_be_absent()
    {
        Assert.DoesNotContain("Trajectory", ValidReach().Properties!.Keys, StringComparer.Ordinal);
        Assert.True(Validation.Validate(ValidReach(), [Reach()]).Successful);
    }

    [Fact]
    public void Malformed_conditions_and_actions_fail_with_positions()
    {
        var instruction = ValidReach();
        instruction.StartCondition = "walk:end &&";
        instruction.Action = "OnStart->x";

        var result = Validation.Validate(instruction, [Reach()]);

        Assert.False(result.Successful);
        Assert.Contains(result.LogData!, m => m.StartsWith("StartCondition: expected an instruction id or '(' at position 11", StringComparison.Ordinal));
        Assert.Contains(result.LogData!, m => m.StartsWith("Action: expected ':' after instruction id at position 10", StringComparison.Ordinal));
    }

    [Fact]
    public void All_failures_are_reported_together()
    {
        var instruction = InstructionBuilder.Create("Reach", "Pose/Reach").WithProperty("TargetID", "missing").Build();
        instruction.EndCondition = "(a:end";

        var result = Validation.Validate(instruction, [Reach()]);

        Assert.False(result.Successful);
        Assert.Equal(3, result.LogData!.Count);
    }

    [Fact]
    public void Validation_functions_can_be_replaced()
    {
        var validation = new InstructionValidation();
        validation.ValidationFunctions.Clear();
        validation.ValidationFunctions.Add((instruction, _) => new MBoolResponse(string.Equals(instruction.Name, "ok", StringComparison.Ordinal)) { LogData = ["name"] });

        Assert.True(validation.Validate(new MInstruction("1", "ok", "x"), []).Successful);
        var result = validation.Validate(new MInstruction("1", "bad", "x"), []);
        Assert.False(result.Successful);
        Assert.Equal(["name"], result.LogData!);
    }
}
