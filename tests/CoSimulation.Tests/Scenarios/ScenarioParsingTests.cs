using MMICoSimulation.Scenarios;

namespace CoSimulation.Tests.Scenarios;

/// <summary>Reading scenario files: defaults, every field, and errors that name file, line, column and field.</summary>
public sealed class ScenarioParsingTests
{
    private static ScenarioException Fails(string json, string source = "bad.json") =>
        Assert.Throws<ScenarioException>(() => Scenario.Parse(json, source));

    [Fact]
    public void Defaults_one_default_avatar_30_fps_60_s_and_the_file_name()
    {
        var scenario = Scenario.Parse("""{ "instructions": [ { "id": "nod-1", "motionType": "Pose/NodAndShake" } ] }""", "some/dir/my-run.json");
        Assert.Equal("my-run", scenario.Name);
        Assert.Equal(30, scenario.FrameRate);
        Assert.Equal(60, scenario.MaxDuration);
        var avatar = Assert.Single(scenario.Avatars);
        Assert.Equal("avatar", avatar.Id);
        Assert.Equal("avatar", avatar.Description.AvatarID);
        Assert.Equal(64, avatar.Description.ZeroPosture.Joints.Count);
        var instruction = Assert.Single(scenario.Instructions);
        Assert.Equal(("nod-1", "nod-1", "avatar"), (instruction.Id, instruction.Name, instruction.AvatarId));
        Assert.Null(instruction.StartCondition);
        Assert.Null(instruction.EndCondition);
    }

    [Fact]
    public void Every_field_is_read()
    {
        var scenario = Scenario.Parse("""
            {
              "name": "full", "frameRate": 60, "maxDuration": 12.5,
              "avatars": [ { "id": "w1", "position": [1, 0, 2], "eulerDegrees": [0, 90, 0] }, { "id": "w2", "rotation": [0, 0, 0, 2] } ],
              "sceneObjects": [ { "id": "box-1", "name": "Box", "position": [0.3, 1.1, 0.4], "rotation": [0, 0, 0, 1], "properties": { "mass": 2.5, "fragile": true, "colour": "red" } } ],
              "instructions": [
                { "id": "reach-1", "avatar": "w1", "motionType": "Pose/Reach",
                  "constraints": [ { "parentObject": "box-1", "position": [0, 0.1, 0] } ], "priority": 5 },
                { "id": "nod-1", "avatar": "w2", "mmu": "mmi.net:NodAndShake/1.0", "properties": { "Response": 1 },
                  "startCondition": "reach-1:end + 0.5", "endCondition": "reach-1:abort || nod-1:start + 3" }
              ],
              "priorities": { "Pose/Reach": 0, "Pose/NodAndShake": 1 }
            }
            """, "full.json");
        Assert.Equal(("full", 60.0, 12.5), (scenario.Name, scenario.FrameRate, scenario.MaxDuration));
        Assert.Equal(1, scenario.Avatars[0].Position.X);
        Assert.Equal(0.7071, scenario.Avatars[0].Rotation.Y, 4);
        Assert.Equal(1, scenario.Avatars[1].Rotation.W);
        var box = Assert.Single(scenario.SceneObjects);
        Assert.Equal(new Dictionary<string, string>(StringComparer.Ordinal) { ["mass"] = "2.5", ["fragile"] = "true", ["colour"] = "red" }, box.Properties);
        var reach = scenario.Instructions[0];
        var constraint = Assert.Single(reach.Constraints);
        Assert.Equal("reach-1:constraint-1", constraint.ID);
        Assert.Equal("box-1", constraint.GeometryConstraint.ParentObjectID);
        Assert.Equal(0.1, constraint.GeometryConstraint.ParentToConstraint.Position.Y);
        Assert.Equal(5, scenario.PriorityOf(reach, "Pose/Reach"));
        var nod = scenario.Instructions[1];
        Assert.Equal("mmi.net:NodAndShake/1.0", nod.MmuId);
        Assert.Equal("1", nod.Properties["Response"]);
        Assert.Equal("reach-1:end + 0.5", nod.StartCondition!.ToString());
        Assert.Equal("reach-1:abort || nod-1:start + 3", nod.EndCondition!.ToString());
        Assert.Equal(1, scenario.PriorityOf(nod, "Pose/NodAndShake"));
        Assert.Equal(0, scenario.PriorityOf(nod, "Other/Type"));
    }

    [Fact]
    public void An_mmuid_property_routes_like_the_mmu_field()
    {
        var scenario = Scenario.Parse("""{ "instructions": [ { "id": "x", "properties": { "MMUID": "mmi.net:NodAndShake/1.0" } } ] }""", "x.json");
        Assert.Equal("mmi.net:NodAndShake/1.0", scenario.Instructions[0].MmuId);
    }

    [Fact]
    public void An_avatar_description_file_is_read_relative_to_the_scenario()
    {
        var folder = Directory.CreateTempSubdirectory("mmi-scenario-");
        try
        {
            var description = MMICSharp.Common.DefaultAvatar.Create("tall", 1.95);
            MMICSharp.Manifests.Manifest.WriteFile(description, Path.Combine(folder.FullName, "tall.avatar.json"));
            var path = Path.Combine(folder.FullName, "s.json");
            File.WriteAllText(path, """{ "avatars": [ { "id": "w", "description": "tall.avatar.json" } ], "instructions": [ { "id": "n", "motionType": "Pose/NodAndShake" } ] }""");
            var avatar = Scenario.Load(path).Avatars[0];
            Assert.Equal("w", avatar.Description.AvatarID);
            Assert.Equal("1.95", avatar.Description.Properties[MMICSharp.Common.DefaultAvatar.BodyHeightProperty]);
            Assert.Equal(Path.Combine(folder.FullName, "tall.avatar.json"), avatar.DescriptionPath);

            File.WriteAllText(path, """{ "avatars": [ { "id": "w", "description": "missing.json" } ], "instructions": [ { "id": "n", "motionType": "Pose/NodAndShake" } ] }""");
            var e = Assert.Throws<ScenarioException>(() => Scenario.Load(path));
            Assert.Equal("avatars[0].description", e.Field);
            Assert.Contains("missing.json", e.Message);
        }
        finally
        {
            folder.Delete(recursive: true);
        }
    }

    [Fact]
    public void Invalid_json_names_the_file_line_and_column()
    {
        var e = Fails("{\n  \"name\": \"x\",\n  \"instructions\": [ { \"id\": \"a\" \"motionType\": \"b\" } ]\n}", "broken.json");
        Assert.Equal(("broken.json", 3), (e.Source, e.Line));
        Assert.True(e.Column > 20, e.Message);
        Assert.StartsWith("broken.json(3,", e.Message);
        Assert.Contains("invalid JSON", e.Message);
    }

    [Theory]
    [InlineData("{ \"instructions\": [ { \"id\": \"a\", \"motionType\": \"m\", \"startCondtion\": \"x:end\" } ] }", "instructions[0].startCondtion", "unknown field 'startCondtion'")]
    [InlineData("{ \"instructions\": [ { \"id\": \"a\", \"motionType\": \"m\", \"startCondition\": \"x:end &&\" } ] }", "instructions[0].startCondition", "is not a condition")]
    [InlineData("{ \"instructions\": [ { \"id\": \"a\" } ] }", "instructions[0]", "needs a 'motionType' or an 'mmu'")]
    [InlineData("{ \"frameRate\": 0, \"instructions\": [ { \"id\": \"a\", \"motionType\": \"m\" } ] }", "frameRate", "greater than 0")]
    [InlineData("{ \"instructions\": [] }", "instructions", "at least 1 item")]
    [InlineData("{ \"name\": \"x\" }", "instructions", "is required")]
    [InlineData("{ \"sceneObjects\": [ { \"id\": \"b\", \"position\": [1, 2] } ], \"instructions\": [ { \"id\": \"a\", \"motionType\": \"m\" } ] }", "sceneObjects[0].position", "3 numbers")]
    [InlineData("{ \"avatars\": [ { \"id\": \"p\" }, { \"id\": \"q\" } ], \"instructions\": [ { \"id\": \"a\", \"motionType\": \"m\" } ] }", "instructions[0]", "needs an 'avatar'")]
    [InlineData("{ \"instructions\": [ { \"id\": \"a\", \"avatar\": \"nobody\", \"motionType\": \"m\" } ] }", "instructions[0].avatar", "no avatar 'nobody'")]
    [InlineData("{ \"instructions\": [ { \"id\": \"a\", \"motionType\": \"m\" }, { \"id\": \"a\", \"motionType\": \"m\" } ] }", "instructions[1]", "duplicate instruction id 'a'")]
    [InlineData("{ \"instructions\": [ { \"id\": \"a:b\", \"motionType\": \"m\" } ] }", "instructions[0].id", "must not contain ':'")]
    [InlineData("{ \"priorities\": { \"Pose/Reach\": 1.5 }, \"instructions\": [ { \"id\": \"a\", \"motionType\": \"m\" } ] }", "priorities['Pose/Reach']", "must be an integer")]
    [InlineData("{ \"instructions\": [ { \"id\": \"a\", \"motionType\": \"m\", \"constraints\": [ { \"parentObject\": \"b\" } ] } ] }", "instructions[0].constraints[0].position", "is required")]
    [InlineData("{ \"sceneObjects\": [ { \"id\": \"b\", \"rotation\": [0,0,0,1], \"eulerDegrees\": [0,0,0] } ], \"instructions\": [ { \"id\": \"a\", \"motionType\": \"m\" } ] }", "sceneObjects[0].eulerDegrees", "not both")]
    public void Errors_name_the_field_and_line(string json, string field, string problem)
    {
        var e = Fails(json);
        Assert.Equal(field, e.Field);
        Assert.Contains(problem, e.Problem);
        Assert.Equal(1, e.Line);
        Assert.True(e.Column > 0);
        Assert.StartsWith($"bad.json(1,{e.Column}): {field}: ", e.Message);
    }

    [Fact]
    public void A_field_on_a_later_line_is_reported_there()
    {
        var e = Fails("{\n  \"instructions\": [\n    { \"id\": \"a\", \"motionType\": \"m\",\n      \"priority\": \"high\" }\n  ]\n}");
        Assert.Equal((4, "instructions[0].priority"), (e.Line, e.Field));
    }

    [Fact]
    public void A_missing_file_is_a_scenario_error()
    {
        var e = Assert.Throws<ScenarioException>(() => Scenario.Load(Path.Combine(Path.GetTempPath(), "no-such-scenario.json")));
        Assert.Contains("cannot read the file", e.Message);
    }
}
