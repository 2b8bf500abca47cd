using MMI.Tests;
using MMICoSimulation.Scenarios;

namespace CoSimulation.Tests.Running;

internal static class Samples
{
    public static string Folder => Path.Combine(RepositoryPaths.Root, "samples", "scenarios");

    public static Scenario Load(string name) => Scenario.Load(Path.Combine(Folder, name + ".json"));
}
