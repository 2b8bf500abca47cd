using MMIStandard;

namespace MMICSharp.Instructions;

/// <summary>Typed access to the string-encoded condition and action fields of <see cref="MInstruction"/>.</summary>
public static class InstructionExtensions
{
    /// <summary>Parses <see cref="MInstruction.StartCondition"/>.</summary>
    /// <param name="instruction">The instruction.</param>
    /// <returns>The condition, or null when the field is unset or blank (start immediately).</returns>
    /// <exception cref="InstructionSyntaxException">The field is not a valid condition.</exception>
    public static Condition? GetStartCondition(this MInstruction instruction)
    {
        ArgumentNullException.ThrowIfNull(instruction);
        return Condition.ParseOptional(instruction.StartCondition);
    }

    /// <summary>Parses <see cref="MInstruction.EndCondition"/>.</summary>
    /// <param name="instruction">The instruction.</param>
    /// <returns>The condition, or null when the field is unset or blank (the MMU decides when to end).</returns>
    /// <exception cref="InstructionSyntaxException">The field is not a valid condition.</exception>
    public static Condition? GetEndCondition(this MInstruction instruction)
    {
        ArgumentNullException.ThrowIfNull(instruction);
        return Condition.ParseOptional(instruction.EndCondition);
    }

    /// <summary>Writes <paramref name="condition"/> canonically into <see cref="MInstruction.StartCondition"/>.</summary>
    /// <param name="instruction">The instruction.</param>
    /// <param name="condition">The condition.</param>
    public static void SetStartCondition(this MInstruction instruction, Condition condition)
    {
        ArgumentNullException.ThrowIfNull(instruction);
        ArgumentNullException.ThrowIfNull(condition);
        instruction.StartCondition = condition.ToString();
    }

    /// <summary>Writes <paramref name="condition"/> canonically into <see cref="MInstruction.EndCondition"/>.</summary>
    /// <param name="instruction">The instruction.</param>
    /// <param name="condition">The condition.</param>
    public static void SetEndCondition(this MInstruction instruction, Condition condition)
    {
        ArgumentNullException.ThrowIfNull(instruction);
        ArgumentNullException.ThrowIfNull(condition);
        instruction.EndCondition = condition.ToString();
    }

    /// <summary>
    /// All actions of the instruction: the entries of <see cref="MInstruction.Action"/> followed by those in the
    /// <c>OnStart</c> and <c>OnEnd</c> properties, since MOSIM scenarios use either form.
    /// </summary>
    /// <param name="instruction">The instruction.</param>
    /// <returns>The actions.</returns>
    /// <exception cref="InstructionSyntaxException">A field is not valid action text.</exception>
    public static IReadOnlyList<InstructionAction> GetActions(this MInstruction instruction)
    {
        ArgumentNullException.ThrowIfNull(instruction);
        var result = new List<InstructionAction>(InstructionAction.ParseList(instruction.Action));
        if (instruction.Properties is { } properties)
        {
            if (properties.TryGetValue(InstructionProperties.OnStart, out var onStart))
            {
                result.AddRange(InstructionAction.ParsePropertyValue(InstructionTrigger.OnStart, onStart));
            }

            if (properties.TryGetValue(InstructionProperties.OnEnd, out var onEnd))
            {
                result.AddRange(InstructionAction.ParsePropertyValue(InstructionTrigger.OnEnd, onEnd));
            }
        }

        return result;
    }
}
