using MMIStandard;

namespace MMICSharp.Instructions;

/// <summary>
/// Fluent construction of an <see cref="MInstruction"/>, so scenario code reads as
/// <c>InstructionBuilder.Create("Reach", "Pose/Reach").StartAfter(walk).WithProperty("TargetID", id).Build()</c>.
/// </summary>
/// <remarks>
/// <see cref="Build"/> always sets <c>Properties</c> and <c>Constraints</c>, even when empty, because MOSIM MMUs call
/// <c>instruction.Properties.ContainsKey</c> and <c>instruction.Constraints.Find</c> without null checks.
/// </remarks>
public sealed class InstructionBuilder
{
    private readonly Dictionary<string, string> _properties = new(StringComparer.Ordinal);
    private readonly List<MConstraint> _constraints = new();
    private readonly List<InstructionAction> _actions = new();
    private readonly List<MInstruction> _subInstructions = new();
    private readonly string _name;
    private readonly string _motionType;
    private string _id;
    private Condition? _start;
    private Condition? _end;

    /// <summary>Starts an instruction with a fresh id from <see cref="MInstructionFactory.GenerateID"/>.</summary>
    /// <param name="name">The instruction name (usually the MMU name).</param>
    /// <param name="motionType">The motion type used to select the MMU, e.g. <c>Locomotion/Walk</c>.</param>
    public InstructionBuilder(string name, string motionType)
    {
        ArgumentNullException.ThrowIfNull(name);
        ArgumentNullException.ThrowIfNull(motionType);
        _name = name;
        _motionType = motionType;
        _id = MInstructionFactory.GenerateID();
    }

    /// <summary>The id the built instruction will carry; known before <see cref="Build"/> so other instructions can refer to it.</summary>
    public string Id => _id;

    /// <summary>Starts an instruction with a fresh id.</summary>
    /// <param name="name">The instruction name.</param>
    /// <param name="motionType">The motion type.</param>
    /// <returns>The builder.</returns>
    public static InstructionBuilder Create(string name, string motionType) => new(name, motionType);

    /// <summary>Uses <paramref name="id"/> instead of the generated id (e.g. to reproduce a recorded scenario).</summary>
    /// <param name="id">The instruction id; not empty.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder WithId(string id)
    {
        ArgumentException.ThrowIfNullOrEmpty(id);
        _id = id;
        return this;
    }

    /// <summary>Sets one property; a later value for the same key wins.</summary>
    /// <param name="key">The property name.</param>
    /// <param name="value">The value (MMU parameters are strings).</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder WithProperty(string key, string value)
    {
        ArgumentNullException.ThrowIfNull(key);
        ArgumentNullException.ThrowIfNull(value);
        _properties[key] = value;
        return this;
    }

    /// <summary>Sets several properties.</summary>
    /// <param name="properties">The properties; later values for the same key win.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder WithProperties(IEnumerable<KeyValuePair<string, string>> properties)
    {
        ArgumentNullException.ThrowIfNull(properties);
        foreach (var pair in properties)
        {
            WithProperty(pair.Key, pair.Value);
        }

        return this;
    }

    /// <summary>Routes the instruction to one MMU by its description id (the <c>MMUID</c> property).</summary>
    /// <param name="mmuId">The <c>MMUDescription.ID</c>.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder WithMmu(string mmuId) => WithProperty(InstructionProperties.MmuId, mmuId);

    /// <summary>Adds a constraint; MMU parameters refer to it by <see cref="MConstraint.ID"/>.</summary>
    /// <param name="constraint">The constraint.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder WithConstraint(MConstraint constraint)
    {
        ArgumentNullException.ThrowIfNull(constraint);
        _constraints.Add(constraint);
        return this;
    }

    /// <summary>Adds a constraint and a property that names it, the usual way MMUs receive targets and trajectories.</summary>
    /// <param name="parameterName">The MMU parameter, e.g. <c>Trajectory</c>.</param>
    /// <param name="constraint">The constraint whose id becomes the parameter value.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder WithConstraintParameter(string parameterName, MConstraint constraint)
    {
        ArgumentNullException.ThrowIfNull(constraint);
        WithConstraint(constraint);
        return WithProperty(parameterName, constraint.ID);
    }

    /// <summary>Sets the start condition, replacing any earlier one.</summary>
    /// <param name="condition">The condition.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder StartWhen(Condition condition)
    {
        ArgumentNullException.ThrowIfNull(condition);
        _start = condition;
        return this;
    }

    /// <summary>Starts when <paramref name="previous"/> has ended (and <paramref name="delaySeconds"/> more have passed).</summary>
    /// <param name="previous">The instruction to follow.</param>
    /// <param name="delaySeconds">Extra wait after its end event.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder StartAfter(MInstruction previous, double delaySeconds = 0) =>
        StartWhen(Condition.On(previous, mmiConstants.MSimulationEvent_End).After(delaySeconds));

    /// <summary>Starts together with <paramref name="other"/> (on its start event).</summary>
    /// <param name="other">The instruction to run alongside.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder StartWith(MInstruction other) =>
        StartWhen(Condition.On(other, mmiConstants.MSimulationEvent_Start));

    /// <summary>Sets the end condition, replacing any earlier one.</summary>
    /// <param name="condition">The condition.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder EndWhen(Condition condition)
    {
        ArgumentNullException.ThrowIfNull(condition);
        _end = condition;
        return this;
    }

    /// <summary>Ends when <paramref name="other"/> has ended (and <paramref name="delaySeconds"/> more have passed).</summary>
    /// <param name="other">The instruction whose end also ends this one.</param>
    /// <param name="delaySeconds">Extra wait after its end event.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder EndAfter(MInstruction other, double delaySeconds = 0) =>
        EndWhen(Condition.On(other, mmiConstants.MSimulationEvent_End).After(delaySeconds));

    /// <summary>Appends an entry to the instruction's <c>Action</c> string.</summary>
    /// <param name="trigger">When it fires.</param>
    /// <param name="targetInstructionId">The instruction to act on.</param>
    /// <param name="action">The action, e.g. <see cref="InstructionActionNames.EndInstruction"/>.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder WithAction(InstructionTrigger trigger, string targetInstructionId, string action)
    {
        _actions.Add(new InstructionAction(trigger, targetInstructionId, action));
        return this;
    }

    /// <summary>Adds a nested instruction (the <c>Instructions</c> list MMUs process in order).</summary>
    /// <param name="instruction">The sub-instruction.</param>
    /// <returns>This builder.</returns>
    public InstructionBuilder WithSubInstruction(MInstruction instruction)
    {
        ArgumentNullException.ThrowIfNull(instruction);
        _subInstructions.Add(instruction);
        return this;
    }

    /// <summary>Creates the instruction. Each call returns a new object with its own collections.</summary>
    /// <returns>The instruction.</returns>
    public MInstruction Build()
    {
        var instruction = new MInstruction(_id, _name, _motionType)
        {
            Properties = new Dictionary<string, string>(_properties, StringComparer.Ordinal),
            Constraints = new List<MConstraint>(_constraints),
        };

        // Optional string fields stay unset when unused, so the wire form matches an instruction built by hand.
        if (_start is not null)
        {
            instruction.StartCondition = _start.ToString();
        }

        if (_end is not null)
        {
            instruction.EndCondition = _end.ToString();
        }

        if (_actions.Count > 0)
        {
            instruction.Action = InstructionAction.FormatList(_actions);
        }

        if (_subInstructions.Count > 0)
        {
            instruction.Instructions = new List<MInstruction>(_subInstructions);
        }

        return instruction;
    }
}
