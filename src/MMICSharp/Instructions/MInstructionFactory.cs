namespace MMIStandard;

/// <summary>
/// Creates motion instructions and their identifiers. Lives in the <c>MMIStandard</c> namespace because
/// MOSIM MMUs call it there (<c>MInstructionFactory.GenerateID()</c>) next to the generated types.
/// </summary>
/// <remarks>
/// The class is deliberately non-static: MOSIM declares it that way, and changing a class to static
/// breaks code that names it as a type argument or derives from it.
/// </remarks>
public class MInstructionFactory
{
    /// <summary>
    /// Returns a new instruction id that is unique within the running process (and, practically, across processes).
    /// </summary>
    /// <remarks>
    /// A random (version 4) GUID needs no shared state, so concurrent callers never contend or repeat;
    /// the chance of a collision is negligible for any realistic number of instructions.
    /// </remarks>
    /// <returns>The id in the GUID "D" format, e.g. <c>3f2504e0-4f89-41d3-9a0c-0305e82c3301</c>.</returns>
    public static string GenerateID() => Guid.NewGuid().ToString("D");

    /// <summary>Creates an instruction that carries only a freshly generated <see cref="MInstruction.ID"/>.</summary>
    /// <returns>A new instruction; Name and MotionType are empty and must be set before it is sent.</returns>
    public static MInstruction Create() => new() { ID = GenerateID() };
}
