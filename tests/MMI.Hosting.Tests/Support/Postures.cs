using MMICSharp.Common;
using MMIStandard;

namespace MMI.Hosting.Tests.Support;

/// <summary>The default avatar and its zero posture, for sessions in tests.</summary>
internal static class Postures
{
    public static MAvatarDescription Avatar(string id = "avatar-1") => DefaultAvatar.Create(id);

    public static MAvatarPostureValues Zero(string id = "avatar-1")
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(Avatar(id));
        return skeleton.GetCurrentPostureValues(id);
    }

    public static MSimulationState State(string id = "avatar-1")
    {
        var posture = Zero(id);
        return new MSimulationState(posture, posture);
    }

    public static MInstruction Instruction(string id, params (string Key, string Value)[] properties) =>
        new(id, "scripted", "Test/Scripted") { Properties = properties.ToDictionary(p => p.Key, p => p.Value, StringComparer.Ordinal) };
}
