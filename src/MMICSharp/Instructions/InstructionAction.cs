using System.Text;

namespace MMICSharp.Instructions;

/// <summary>When an <see cref="InstructionAction"/> fires, relative to the instruction that carries it.</summary>
public enum InstructionTrigger
{
    /// <summary>When the carrying instruction starts (<c>OnStart</c>).</summary>
    OnStart,

    /// <summary>When the carrying instruction ends (<c>OnEnd</c>).</summary>
    OnEnd,
}

/// <summary>Action names the MOSIM co-simulation understands.</summary>
public static class InstructionActionNames
{
    /// <summary>Start the target instruction.</summary>
    public const string StartInstruction = "StartInstruction";

    /// <summary>End (stop) the target instruction.</summary>
    public const string EndInstruction = "EndInstruction";
}

/// <summary>
/// One entry of an <c>MInstruction.Action</c> string, <c>OnStart-&gt;id:StartInstruction</c> or
/// <c>OnEnd-&gt;id:EndInstruction</c>; a list is written comma-separated.
/// </summary>
public sealed class InstructionAction : IEquatable<InstructionAction>
{
    /// <summary>Creates an action.</summary>
    /// <param name="trigger">When it fires.</param>
    /// <param name="instructionId">The instruction it acts on; no whitespace, ':' or ','.</param>
    /// <param name="action">The action, usually an <see cref="InstructionActionNames"/> value; same character rules.</param>
    /// <exception cref="ArgumentException">The trigger is undefined or a text part cannot be written in the grammar.</exception>
    public InstructionAction(InstructionTrigger trigger, string instructionId, string action)
    {
        if (!Enum.IsDefined(trigger))
        {
            throw new ArgumentOutOfRangeException(nameof(trigger), trigger, "Unknown trigger.");
        }

        ActionParser.EnsureWord(instructionId, nameof(instructionId));
        ActionParser.EnsureWord(action, nameof(action));
        Trigger = trigger;
        InstructionId = instructionId;
        Action = action;
    }

    /// <summary>When the action fires.</summary>
    public InstructionTrigger Trigger { get; }

    /// <summary>The id of the instruction the action applies to.</summary>
    public string InstructionId { get; }

    /// <summary>The action name, e.g. <see cref="InstructionActionNames.StartInstruction"/>.</summary>
    public string Action { get; }

    /// <summary>Parses an <c>MInstruction.Action</c> string.</summary>
    /// <param name="text">Comma-separated entries; null or blank gives an empty list (the field is optional).</param>
    /// <returns>The actions in order.</returns>
    /// <exception cref="InstructionSyntaxException">The text does not follow the grammar.</exception>
    public static IReadOnlyList<InstructionAction> ParseList(string? text) =>
        string.IsNullOrWhiteSpace(text) ? [] : ActionParser.ParseList(text, fixedTrigger: null);

    /// <summary>
    /// Parses the value of the <c>OnStart</c> or <c>OnEnd</c> key of <c>MInstruction.Properties</c>, which holds
    /// <c>id:action</c> entries without the trigger prefix (comma-separated when there are several).
    /// </summary>
    /// <param name="trigger">The trigger named by the property key.</param>
    /// <param name="text">The property value; null or blank gives an empty list.</param>
    /// <returns>The actions, all with <paramref name="trigger"/>.</returns>
    /// <exception cref="InstructionSyntaxException">The text does not follow the grammar.</exception>
    public static IReadOnlyList<InstructionAction> ParsePropertyValue(InstructionTrigger trigger, string? text) =>
        string.IsNullOrWhiteSpace(text) ? [] : ActionParser.ParseList(text, trigger);

    /// <summary>Writes actions as an <c>MInstruction.Action</c> string: entries joined by <c>", "</c>.</summary>
    /// <param name="actions">The actions.</param>
    /// <returns>The canonical text, which <see cref="ParseList"/> reads back to equal actions.</returns>
    public static string FormatList(IEnumerable<InstructionAction> actions)
    {
        ArgumentNullException.ThrowIfNull(actions);
        return string.Join(", ", actions.Select(a => a.ToString()));
    }

    /// <summary>Writes actions as the value of the <c>OnStart</c>/<c>OnEnd</c> property (without the trigger).</summary>
    /// <param name="actions">The actions; their triggers are not written.</param>
    /// <returns>Entries <c>id:action</c> joined by <c>", "</c>.</returns>
    public static string FormatPropertyValue(IEnumerable<InstructionAction> actions)
    {
        ArgumentNullException.ThrowIfNull(actions);
        return string.Join(", ", actions.Select(a => a.InstructionId + ":" + a.Action));
    }

    /// <summary>The canonical entry text, <c>OnStart-&gt;id:action</c>.</summary>
    /// <returns>The entry.</returns>
    public override string ToString() =>
        new StringBuilder().Append(Trigger.ToString()).Append("->").Append(InstructionId).Append(':').Append(Action).ToString();

    /// <inheritdoc/>
    public bool Equals(InstructionAction? other) =>
        other is not null
        && Trigger == other.Trigger
        && string.Equals(InstructionId, other.InstructionId, StringComparison.Ordinal)
        && string.Equals(Action, other.Action, StringComparison.Ordinal);

    /// <inheritdoc/>
    public override bool Equals(object? obj) => Equals(obj as InstructionAction);

    /// <inheritdoc/>
    public override int GetHashCode() =>
        HashCode.Combine(Trigger, StringComparer.Ordinal.GetHashCode(InstructionId), StringComparer.Ordinal.GetHashCode(Action));
}
