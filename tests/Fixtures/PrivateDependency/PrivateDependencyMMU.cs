using MMICSharp.Common;
using MmiFixture.PrivateLib;

namespace MmiFixture.PrivateDependency;

/// Uses a library only its own package carries, and a NuGet package the adapter does not have.
public sealed class PrivateDependencyMMU : MMUBase
{
    public override Dictionary<string, string> ExecuteFunction(string name, Dictionary<string, string> parameters) => name switch
    {
        "greet" => new(StringComparer.Ordinal)
        {
            ["greeting"] = Greeter.Greet(parameters.GetValueOrDefault("name", "world")),
            ["csvHelper"] = typeof(CsvHelper.CsvReader).Assembly.GetName().Version!.ToString(),
            ["csvHelperLocation"] = typeof(CsvHelper.CsvReader).Assembly.Location,
        },
        _ => base.ExecuteFunction(name, parameters),
    };
}
