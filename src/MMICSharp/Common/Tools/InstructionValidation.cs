using MMICSharp.Instructions;
using MMIStandard;

namespace MMICSharp.Common.Tools;

/// <summary>
/// Checks an <see cref="MInstruction"/> against the MMUs that could execute it before it is assigned:
/// motion type, required parameters, constraint references and condition/action syntax.
/// </summary>
/// <remarks>
/// Each check is one entry of <see cref="ValidationFunctions"/>; callers may remove, reorder or add checks.
/// The MMUs a check considers are the ones <see cref="SelectCandidates"/> returns: the MMU named by the
/// <c>MMUID</c> property when present (the co-simulation then ignores the motion type), otherwise every MMU
/// whose <see cref="MMUDescription.MotionType"/> equals the instruction's.
/// </remarks>
public class InstructionValidation
{
    /// <summary>Parameter types that denote a reference to an entry of <see cref="MInstruction.Constraints"/>.</summary>
    private static readonly Dictionary<string, Func<MConstraint, bool>> ConstraintKinds = new(StringComparer.OrdinalIgnoreCase)
    {
        ["MConstraint"] = _ => true,
        ["MGeometryConstraint"] = c => c.GeometryConstraint is not null,
        ["MVelocityConstraint"] = c => c.VelocityConstraint is not null,
        ["MAccelerationConstraint"] = c => c.AccelerationConstraint is not null,
        ["MPathConstraint"] = c => c.PathConstraint is not null,
        ["MJointPathConstraint"] = c => c.JointPathConstraint is not null,
        ["MPostureConstraint"] = c => c.PostureConstraint is not null,
        ["MJointConstraint"] = c => c.JointConstraint is not null,
    };

    /// <summary>Creates a validator with the default checks.</summary>
    public InstructionValidation()
    {
        ValidationFunctions = new List<Func<MInstruction, List<MMUDescription>, MBoolResponse>>
        {
            ValidateMotionType,
            ValidateRequiredParameters,
            ValidateConstraintReferences,
            ValidateConditionSyntax,
        };
    }

    /// <summary>The checks <see cref="Validate"/> runs, in order. Each returns success or failure with log lines.</summary>
    public List<Func<MInstruction, List<MMUDescription>, MBoolResponse>> ValidationFunctions { get; }

    /// <summary>Runs every check of <see cref="ValidationFunctions"/>.</summary>
    /// <param name="instruction">The instruction to check.</param>
    /// <param name="availableMMUs">Descriptions of the MMUs that could execute it.</param>
    /// <returns>Successful when every check passed; <c>LogData</c> holds the messages of all failed checks.</returns>
    public virtual MBoolResponse Validate(MInstruction instruction, List<MMUDescription> availableMMUs)
    {
        ArgumentNullException.ThrowIfNull(instruction);
        ArgumentNullException.ThrowIfNull(availableMMUs);
        var log = new List<string>();
        var successful = true;
        // All checks run, so a caller sees every problem at once instead of fixing them one by one.
        foreach (var check in ValidationFunctions)
        {
            var response = check(instruction, availableMMUs);
            if (!response.Successful)
            {
                successful = false;
                log.AddRange(response.LogData ?? []);
            }
        }

        return new MBoolResponse(successful) { LogData = log };
    }

    /// <summary>The MMUs that could execute <paramref name="instruction"/> (see the class remarks).</summary>
    /// <param name="instruction">The instruction.</param>
    /// <param name="availableMMUs">All known MMUs.</param>
    /// <returns>The candidates, possibly none.</returns>
    protected virtual List<MMUDescription> SelectCandidates(MInstruction instruction, List<MMUDescription> availableMMUs)
    {
        if (instruction.Properties is { } properties && properties.TryGetValue(InstructionProperties.MmuId, out var mmuId))
        {
            return availableMMUs.Where(d => string.Equals(d.ID, mmuId, StringComparison.Ordinal)).ToList();
        }

        return availableMMUs.Where(d => string.Equals(d.MotionType, instruction.MotionType, StringComparison.Ordinal)).ToList();
    }

    /// <summary>Fails when no MMU matches the motion type (or the <c>MMUID</c> property).</summary>
    /// <param name="instruction">The instruction.</param>
    /// <param name="availableMMUs">All known MMUs.</param>
    /// <returns>The check result.</returns>
    protected MBoolResponse ValidateMotionType(MInstruction instruction, List<MMUDescription> availableMMUs)
    {
        if (SelectCandidates(instruction, availableMMUs).Count > 0)
        {
            return Success();
        }

        if (instruction.Properties is { } properties && properties.TryGetValue(InstructionProperties.MmuId, out var mmuId))
        {
            return Failure($"No MMU has the ID '{mmuId}' given in the {InstructionProperties.MmuId} property.");
        }

        return Failure($"No MMU supports the motion type '{instruction.MotionType}'.");
    }

    /// <summary>
    /// Passes when at least one candidate MMU has all its required parameters in <see cref="MInstruction.Properties"/>
    /// (the co-simulation picks one MMU, so one satisfied candidate is enough). Passes trivially without candidates,
    /// since <see cref="ValidateMotionType"/> reports that case.
    /// </summary>
    /// <param name="instruction">The instruction.</param>
    /// <param name="availableMMUs">All known MMUs.</param>
    /// <returns>The check result, listing the missing parameters per candidate on failure.</returns>
    protected MBoolResponse ValidateRequiredParameters(MInstruction instruction, List<MMUDescription> availableMMUs)
    {
        var candidates = SelectCandidates(instruction, availableMMUs);
        var messages = new List<string>();
        foreach (var mmu in candidates)
        {
            var missing = (mmu.Parameters ?? [])
                .Where(p => p.Required && !(instruction.Properties?.ContainsKey(p.Name) ?? false))
                .Select(p => p.Name)
                .ToList();
            if (missing.Count == 0)
            {
                return Success();
            }

            messages.Add($"MMU '{mmu.Name}' ({mmu.ID}) requires the parameter(s) {string.Join(", ", missing.Select(m => "'" + m + "'"))}.");
        }

        return messages.Count == 0 ? Success() : Failure(messages);
    }

    /// <summary>
    /// Fails when a property that a candidate MMU declares as constraint-typed (e.g. type <c>MPathConstraint</c>) does not
    /// name an entry of <see cref="MInstruction.Constraints"/> of that kind.
    /// </summary>
    /// <param name="instruction">The instruction.</param>
    /// <param name="availableMMUs">All known MMUs.</param>
    /// <returns>The check result.</returns>
    protected MBoolResponse ValidateConstraintReferences(MInstruction instruction, List<MMUDescription> availableMMUs)
    {
        var messages = new List<string>();
        if (instruction.Properties is not { } properties)
        {
            return Success();
        }

        var constraints = instruction.Constraints ?? [];
        var checkedNames = new HashSet<string>(StringComparer.Ordinal);
        foreach (var parameter in SelectCandidates(instruction, availableMMUs).SelectMany(d => d.Parameters ?? []))
        {
            if (!ConstraintKinds.TryGetValue(parameter.Type, out var hasKind)
                || !properties.TryGetValue(parameter.Name, out var constraintId)
                || !checkedNames.Add(parameter.Name))
            {
                continue;
            }

            var target = constraints.Find(c => string.Equals(c.ID, constraintId, StringComparison.Ordinal));
            if (target is null)
            {
                messages.Add($"Parameter '{parameter.Name}' refers to constraint '{constraintId}', which is not in the instruction's constraints.");
            }
            else if (!hasKind(target))
            {
                messages.Add($"Parameter '{parameter.Name}' needs a {parameter.Type}, but constraint '{constraintId}' is not one.");
            }
        }

        return messages.Count == 0 ? Success() : Failure(messages);
    }

    /// <summary>Fails when <c>StartCondition</c>, <c>EndCondition</c> or <c>Action</c> is not valid MOSIM syntax.</summary>
    /// <param name="instruction">The instruction.</param>
    /// <param name="availableMMUs">Unused; present to match the check signature.</param>
    /// <returns>The check result with the syntax errors.</returns>
    protected MBoolResponse ValidateConditionSyntax(MInstruction instruction, List<MMUDescription> availableMMUs)
    {
        var messages = new List<string>();
        Check(nameof(MInstruction.StartCondition), () => instruction.GetStartCondition());
        Check(nameof(MInstruction.EndCondition), () => instruction.GetEndCondition());
        Check(nameof(MInstruction.Action), () => instruction.GetActions());
        return messages.Count == 0 ? Success() : Failure(messages);

        void Check(string field, Func<object?> parse)
        {
            try
            {
                parse();
            }
            catch (InstructionSyntaxException e)
            {
                messages.Add($"{field}: {e.Message}.");
            }
        }
    }

    private static MBoolResponse Success() => new(true) { LogData = [] };

    private static MBoolResponse Failure(params IEnumerable<string> messages) => new(false) { LogData = messages.ToList() };
}
