using MMICSharp.Common;
using MmiFixture.SharedLib;

namespace MmiFixture.UsesLibV1;

/// Depends on version 1 of MmiFixture.SharedLib; the other fixture depends on the other version.
public sealed class UsesLibV1MMU : MMUBase
{
    public override Dictionary<string, string> ExecuteFunction(string name, Dictionary<string, string> parameters) => name switch
    {
        "libVersion" => new(StringComparer.Ordinal)
        {
            ["text"] = LibraryVersion.Text,
            ["assemblyVersion"] = typeof(LibraryVersion).Assembly.GetName().Version!.ToString(),
        },
        _ => base.ExecuteFunction(name, parameters),
    };
}
