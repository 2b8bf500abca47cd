namespace MMICSharp.Instructions;

/// <summary>Keys of <c>MInstruction.Properties</c> that the MOSIM co-simulation itself interprets.</summary>
public static class InstructionProperties
{
    /// <summary>Routes the instruction to the MMU with this <c>MMUDescription.ID</c> instead of by motion type.</summary>
    public const string MmuId = "MMUID";

    /// <summary><c>id:action</c> entries executed when the instruction starts.</summary>
    public const string OnStart = "OnStart";

    /// <summary><c>id:action</c> entries executed when the instruction ends.</summary>
    public const string OnEnd = "OnEnd";
}
