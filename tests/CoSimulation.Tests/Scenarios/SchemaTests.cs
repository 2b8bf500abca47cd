using System.Text.Json;
using Json.Schema;
using MMI.Tests;
using MMICoSimulation.Scenarios;

namespace CoSimulation.Tests.Scenarios;

/// <summary>docs/scenario.schema.json: every sample validates, and the schema and the parser agree.</summary>
public sealed class SchemaTests
{
    private static readonly Lazy<JsonSchema> Schema = new(() =>
        JsonSchema.FromText(File.ReadAllText(Path.Combine(RepositoryPaths.Root, "docs", "scenario.schema.json"))));

    private static bool SchemaAccepts(string json) =>
        Schema.Value.Evaluate(JsonDocument.Parse(json).RootElement, new EvaluationOptions { OutputFormat = OutputFormat.List }).IsValid;

    private static bool ParserAccepts(string json)
    {
        try
        {
            Scenario.Parse(json, "doc.json");
            return true;
        }
        catch (ScenarioException)
        {
            return false;
        }
    }

    public static TheoryData<string> SampleFiles()
    {
        var data = new TheoryData<string>();
        foreach (var file in Directory.GetFiles(Path.Combine(RepositoryPaths.Root, "samples", "scenarios"), "*.json").Order(StringComparer.Ordinal))
        {
            data.Add(Path.GetFileName(file));
        }

        return data;
    }

    [Fact]
    public void The_samples_are_the_ones_the_issue_asks_for()
    {
        Assert.Equal(["demo.json", "nod-while-reaching.json", "nod.json", "reach-then-nod.json", "reach.json", "shake.json", "unreachable.json"],
            Directory.GetFiles(Path.Combine(RepositoryPaths.Root, "samples", "scenarios"), "*.json").Select(Path.GetFileName).Order(StringComparer.Ordinal), StringComparer.Ordinal);
    }

    [Theory]
    [MemberData(nameof(SampleFiles))]
    public void Every_sample_validates_against_the_schema_and_parses(string file)
    {
        var path = Path.Combine(RepositoryPaths.Root, "samples", "scenarios", file);
        var results = Schema.Value.Evaluate(JsonDocument.Parse(File.ReadAllText(path)).RootElement, new EvaluationOptions { OutputFormat = OutputFormat.List });
        Assert.True(results.IsValid, string.Join("; ", (results.Details ?? []).Where(d => d.Errors != null).SelectMany(d => d.Errors!.Select(e => $"{d.InstanceLocation}: {e.Value}"))));
        var scenario = Scenario.Load(path);
        Assert.Equal(Path.GetFileNameWithoutExtension(file), scenario.Name);
    }

    // Documents on both sides of every rule the schema can express.
    [Theory]
    [InlineData(true, """{ "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(true, """{ "instructions": [ { "id": "a", "mmu": "x" } ] }""")]
    [InlineData(true, """{ "instructions": [ { "id": "a", "properties": { "MMUID": "x" } } ] }""")]
    [InlineData(true, """{ "$schema": "s.json", "name": "n", "description": "d", "frameRate": 60, "maxDuration": 2, "priorities": { "m": -1 }, "instructions": [ { "id": "a", "motionType": "m", "priority": 2, "startCondition": "b:end", "endCondition": "b:end + 1" } ] }""")]
    [InlineData(true, """{ "avatars": [ { "id": "w", "position": [0, 0, 1], "eulerDegrees": [0, 90, 0] } ], "sceneObjects": [ { "id": "b", "name": "B", "position": [1, 2, 3], "rotation": [0, 0, 0, 1], "properties": { "k": "v", "n": 1, "t": false } } ], "instructions": [ { "id": "a", "motionType": "m", "constraints": [ { "id": "c", "parentObject": "b", "position": [0, 0, 0], "eulerDegrees": [0, 0, 0], "properties": {} } ] } ] }""")]
    [InlineData(false, """{ }""")]
    [InlineData(false, """{ "instructions": [] }""")]
    [InlineData(false, """{ "instructions": [ { "motionType": "m" } ] }""")]
    [InlineData(false, """{ "instructions": [ { "id": "a" } ] }""")]
    [InlineData(false, """{ "instructions": [ { "id": "a:b", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "instructions": [ { "id": "a", "motionType": "m", "extra": 1 } ] }""")]
    [InlineData(false, """{ "extra": 1, "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "frameRate": 0, "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "maxDuration": -1, "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "frameRate": "30", "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "avatars": [], "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "avatars": [ { "position": [0, 0, 0] } ], "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "sceneObjects": [ { "id": "b", "position": [1, 2] } ], "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "sceneObjects": [ { "id": "b", "rotation": [0, 0, 1] } ], "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "sceneObjects": [ { "id": "b", "rotation": [0, 0, 0, 1], "eulerDegrees": [0, 0, 0] } ], "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "sceneObjects": [ { "id": "b", "properties": { "k": [1] } } ], "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "instructions": [ { "id": "a", "motionType": "m", "constraints": [ { "parentObject": "b" } ] } ] }""")]
    [InlineData(false, """{ "instructions": [ { "id": "a", "motionType": "m", "priority": 1.5 } ] }""")]
    [InlineData(false, """{ "priorities": { "m": "high" }, "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    [InlineData(false, """{ "instructions": [ { "id": "a", "motionType": 3 } ] }""")]
    public void The_schema_and_the_parser_agree(bool valid, string json)
    {
        Assert.Equal(valid, SchemaAccepts(json));
        Assert.Equal(valid, ParserAccepts(json));
    }

    // What only the parser can check (references across the document and the condition grammar) is documented as such.
    [Theory]
    [InlineData("""{ "instructions": [ { "id": "a", "motionType": "m", "startCondition": "not a condition" } ] }""")]
    [InlineData("""{ "instructions": [ { "id": "a", "motionType": "m" }, { "id": "a", "motionType": "m" } ] }""")]
    [InlineData("""{ "instructions": [ { "id": "a", "avatar": "ghost", "motionType": "m" } ] }""")]
    [InlineData("""{ "avatars": [ { "id": "p" }, { "id": "q" } ], "instructions": [ { "id": "a", "motionType": "m" } ] }""")]
    public void Cross_references_and_conditions_are_checked_by_the_parser_only(string json)
    {
        Assert.True(SchemaAccepts(json));
        Assert.False(ParserAccepts(json));
    }
}
