using System.Globalization;
using MMICSharp.Common;
using MMICSharp.Instructions;
using MMICSharp.Manifests;
using MMIStandard;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

namespace MMICoSimulation.Scenarios;

/// <summary>
/// Reads scenario JSON by hand over a line-annotated <see cref="JToken"/> tree rather than by deserialising, so every
/// error can name the line, column and field. Unknown fields are errors, as in the schema (additionalProperties false),
/// because a misspelt "startCondtion" silently ignored would start an instruction at once.
/// </summary>
internal sealed class ScenarioParser
{
    private static readonly string[] TopFields = ["$schema", "name", "description", "frameRate", "maxDuration", "avatars", "sceneObjects", "instructions", "priorities"];
    private static readonly string[] AvatarFields = ["id", "description", "position", "rotation", "eulerDegrees"];
    private static readonly string[] ObjectFields = ["id", "name", "position", "rotation", "eulerDegrees", "properties"];
    private static readonly string[] InstructionFields = ["id", "name", "avatar", "motionType", "mmu", "properties", "constraints", "startCondition", "endCondition", "priority"];
    private static readonly string[] ConstraintFields = ["id", "parentObject", "position", "rotation", "eulerDegrees", "properties"];

    private readonly string _source;
    private readonly string? _baseDirectory;

    private ScenarioParser(string source, string? baseDirectory)
    {
        _source = source;
        _baseDirectory = baseDirectory;
    }

    public static Scenario Parse(string json, string source, string? fullPath)
    {
        var baseDirectory = Path.GetDirectoryName(fullPath ?? Path.GetFullPath(source));
        return new ScenarioParser(source, baseDirectory).ParseRoot(json, fullPath);
    }

    private Scenario ParseRoot(string json, string? fullPath)
    {
        JToken root;
        try
        {
            using var reader = new JsonTextReader(new StringReader(json)) { DateParseHandling = DateParseHandling.None };
            root = JToken.ReadFrom(reader, new JsonLoadSettings { LineInfoHandling = LineInfoHandling.Load, DuplicatePropertyNameHandling = DuplicatePropertyNameHandling.Error });
            if (reader.Read() && reader.TokenType != JsonToken.Comment)
            {
                throw new ScenarioException(_source, reader.LineNumber, reader.LinePosition, null, "unexpected text after the scenario object");
            }
        }
        catch (JsonReaderException e)
        {
            throw new ScenarioException(_source, e.LineNumber, e.LinePosition, string.IsNullOrEmpty(e.Path) ? null : e.Path, "invalid JSON: " + FirstSentence(e.Message), e);
        }

        var top = Object(root, "the scenario");
        CheckFields(top, TopFields);
        var name = OptionalString(top, "name") ?? Path.GetFileNameWithoutExtension(_source);
        if (string.IsNullOrWhiteSpace(name))
        {
            name = "scenario";
        }

        var frameRate = OptionalNumber(top, "frameRate", positive: true) ?? Scenario.DefaultFrameRate;
        var maxDuration = OptionalNumber(top, "maxDuration", positive: true) ?? Scenario.DefaultMaxDuration;

        var avatars = new List<ScenarioAvatar>();
        if (top["avatars"] is { } avatarList)
        {
            foreach (var item in Array(avatarList, minItems: 1))
            {
                avatars.Add(ParseAvatar(Object(item, "an avatar")));
            }
        }
        else
        {
            avatars.Add(new ScenarioAvatar(Scenario.DefaultAvatarId, DefaultAvatar.Create(Scenario.DefaultAvatarId), null, new MVector3(0, 0, 0), MQuaternionExtensions.Identity()));
        }

        Unique(avatarList: top["avatars"], avatars.Select(a => a.Id).ToList(), "avatar");

        var sceneObjects = new List<ScenarioSceneObject>();
        if (top["sceneObjects"] is { } objectList)
        {
            foreach (var item in Array(objectList, minItems: 0))
            {
                sceneObjects.Add(ParseSceneObject(Object(item, "a scene object")));
            }

            Unique(objectList, sceneObjects.Select(o => o.Id).ToList(), "scene object");
        }

        var instructionList = top["instructions"] ?? throw Error(top, "instructions", "is required (a list of at least one instruction)");
        var instructions = new List<ScenarioInstruction>();
        foreach (var item in Array(instructionList, minItems: 1))
        {
            instructions.Add(ParseInstruction(Object(item, "an instruction"), avatars));
        }

        Unique(instructionList, instructions.Select(i => i.Id).ToList(), "instruction");

        var priorities = new Dictionary<string, int>(StringComparer.Ordinal);
        if (top["priorities"] is { } priorityObject)
        {
            foreach (var property in Object(priorityObject, "an object of motion type → integer").Properties())
            {
                priorities[property.Name] = Integer(property.Value);
            }
        }

        return new Scenario(name, fullPath, frameRate, maxDuration, avatars, sceneObjects, instructions, priorities);
    }

    private ScenarioAvatar ParseAvatar(JObject item)
    {
        CheckFields(item, AvatarFields);
        var id = RequiredString(item, "id");
        MAvatarDescription description;
        string? path = null;
        if (OptionalString(item, "description") is { } file)
        {
            path = Path.GetFullPath(Path.Combine(_baseDirectory ?? Directory.GetCurrentDirectory(), file));
            try
            {
                using var stream = File.OpenRead(path);
                description = Manifest.Read<MAvatarDescription>(stream, path);
            }
            catch (Exception e) when (e is IOException or UnauthorizedAccessException or ManifestException)
            {
                throw new ScenarioException(_source, Line(item["description"]!), Column(item["description"]!), item["description"]!.Path,
                    $"cannot read the avatar description {path}: {e.Message}", e);
            }

            if (description.ZeroPosture?.Joints is not { Count: > 0 })
            {
                throw Error(item, "description", $"the avatar description {path} has no zero posture joints");
            }

            // The session and postures carry the scenario's avatar ID, whatever the file says.
            description.AvatarID = id;
            description.ZeroPosture.AvatarID = id;
        }
        else
        {
            description = DefaultAvatar.Create(id);
        }

        var position = OptionalVector(item, "position") ?? new MVector3(0, 0, 0);
        var rotation = Rotation(item) ?? MQuaternionExtensions.Identity();
        return new ScenarioAvatar(id, description, path, position, rotation);
    }

    private ScenarioSceneObject ParseSceneObject(JObject item)
    {
        CheckFields(item, ObjectFields);
        var id = RequiredString(item, "id");
        var name = OptionalString(item, "name") ?? id;
        var position = OptionalVector(item, "position") ?? new MVector3(0, 0, 0);
        var rotation = Rotation(item) ?? MQuaternionExtensions.Identity();
        return new ScenarioSceneObject(id, name, position, rotation, Properties(item));
    }

    private ScenarioInstruction ParseInstruction(JObject item, List<ScenarioAvatar> avatars)
    {
        CheckFields(item, InstructionFields);
        var id = RequiredString(item, "id");
        if (id.Contains(':', StringComparison.Ordinal) || id.Any(char.IsWhiteSpace))
        {
            throw Error(item, "id", $"'{id}' cannot be referenced by a condition: an instruction ID must not contain ':' or spaces");
        }

        var name = OptionalString(item, "name") ?? id;
        string avatar;
        if (OptionalString(item, "avatar") is { } given)
        {
            if (!avatars.Any(a => string.Equals(a.Id, given, StringComparison.Ordinal)))
            {
                throw Error(item, "avatar", $"no avatar '{given}' (avatars: {string.Join(", ", avatars.Select(a => a.Id))})");
            }

            avatar = given;
        }
        else if (avatars.Count == 1)
        {
            avatar = avatars[0].Id;
        }
        else
        {
            throw Error(item, null, $"instruction '{id}' needs an 'avatar': the scenario has {avatars.Count} avatars");
        }

        var properties = Properties(item);
        var motionType = OptionalString(item, "motionType");
        var mmu = OptionalString(item, "mmu") ?? (properties.TryGetValue("MMUID", out var byProperty) && byProperty.Length > 0 ? byProperty : null);
        if (motionType is null && mmu is null)
        {
            throw Error(item, null, $"instruction '{id}' needs a 'motionType' or an 'mmu' to be routed to an MMU");
        }

        var constraints = new List<MConstraint>();
        if (item["constraints"] is { } constraintList)
        {
            foreach (var c in Array(constraintList, minItems: 0))
            {
                constraints.Add(ParseConstraint(Object(c, "a constraint"), id, constraints.Count));
            }
        }

        var start = ConditionField(item, "startCondition");
        var end = ConditionField(item, "endCondition");
        int? priority = item["priority"] is { } p ? Integer(p) : null;
        return new ScenarioInstruction(id, name, avatar, motionType, mmu, properties, constraints, start, end, priority);
    }

    private MConstraint ParseConstraint(JObject item, string instructionId, int index)
    {
        CheckFields(item, ConstraintFields);
        var id = OptionalString(item, "id") ?? $"{instructionId}:constraint-{index + 1}";
        var position = OptionalVector(item, "position") ?? throw Error(item, "position", "is required: a geometry constraint needs a position [x, y, z]");
        var rotation = Rotation(item) ?? MQuaternionExtensions.Identity();
        var parent = OptionalString(item, "parentObject") ?? string.Empty;
        return new MConstraint(id)
        {
            GeometryConstraint = new MGeometryConstraint(parent)
            {
                ParentToConstraint = new MTransform(id, position, rotation),
                WeightingFactor = 1,
            },
            Properties = new Dictionary<string, string>(Properties(item), StringComparer.Ordinal),
        };
    }

    private Condition? ConditionField(JObject item, string field)
    {
        if (OptionalString(item, field) is not { } text)
        {
            return null;
        }

        try
        {
            return Condition.ParseOptional(text);
        }
        catch (InstructionSyntaxException e)
        {
            throw Error(item, field, $"'{text}' is not a condition ({e.Message}); write e.g. \"reach-1:end\", \"a:end && b:start\", \"a:end + 0.5\"");
        }
    }

    private Dictionary<string, string> Properties(JObject item)
    {
        var result = new Dictionary<string, string>(StringComparer.Ordinal);
        if (item["properties"] is not { } token)
        {
            return result;
        }

        foreach (var property in Object(token, "an object of name → value").Properties())
        {
            result[property.Name] = property.Value.Type switch
            {
                JTokenType.String => (string)property.Value!,
                JTokenType.Integer or JTokenType.Float => ((IFormattable)((JValue)property.Value).Value!).ToString(null, CultureInfo.InvariantCulture),
                JTokenType.Boolean => (bool)property.Value ? "true" : "false",
                _ => throw Error(property.Value, "must be a string, number or boolean"),
            };
        }

        return result;
    }

    private MQuaternion? Rotation(JObject item)
    {
        if (item["rotation"] is { } quaternion)
        {
            if (item["eulerDegrees"] != null)
            {
                throw Error(item, "eulerDegrees", "give either 'rotation' or 'eulerDegrees', not both");
            }

            var v = Numbers(quaternion, 4, "[x, y, z, w]");
            var q = new MQuaternion(v[0], v[1], v[2], v[3]);
            var length = Math.Sqrt((v[0] * v[0]) + (v[1] * v[1]) + (v[2] * v[2]) + (v[3] * v[3]));
            if (length < 1e-9)
            {
                throw Error(quaternion, "a rotation quaternion must not be zero");
            }

            return q.Normalized();
        }

        if (item["eulerDegrees"] is { } euler)
        {
            var v = Numbers(euler, 3, "[x, y, z] in degrees");
            return MQuaternionExtensions.FromEuler(new MVector3(v[0], v[1], v[2]));
        }

        return null;
    }

    private MVector3? OptionalVector(JObject item, string field)
    {
        if (item[field] is not { } token)
        {
            return null;
        }

        var v = Numbers(token, 3, "[x, y, z] in metres");
        return new MVector3(v[0], v[1], v[2]);
    }

    private double[] Numbers(JToken token, int count, string shape)
    {
        if (token is not JArray array || array.Count != count || array.Any(t => t.Type is not (JTokenType.Integer or JTokenType.Float)))
        {
            throw Error(token, $"must be {count} numbers {shape}");
        }

        var values = array.Select(t => (double)t).ToArray();
        if (values.Any(v => !double.IsFinite(v)))
        {
            throw Error(token, "must be finite numbers");
        }

        return values;
    }

    private double? OptionalNumber(JObject item, string field, bool positive)
    {
        if (item[field] is not { } token)
        {
            return null;
        }

        if (token.Type is not (JTokenType.Integer or JTokenType.Float) || !double.IsFinite((double)token) || (positive && (double)token <= 0))
        {
            throw Error(token, positive ? "must be a number greater than 0" : "must be a number");
        }

        return (double)token;
    }

    private int Integer(JToken token)
    {
        if (token.Type != JTokenType.Integer)
        {
            throw Error(token, "must be an integer");
        }

        try
        {
            return (int)token;
        }
        catch (OverflowException)
        {
            throw Error(token, "is out of range");
        }
    }

    private string RequiredString(JObject item, string field) =>
        OptionalString(item, field) is { Length: > 0 } s ? s : throw Error(item, field, "is required (a non-empty string)");

    private string? OptionalString(JObject item, string field)
    {
        if (item[field] is not { } token)
        {
            return null;
        }

        if (token.Type != JTokenType.String)
        {
            throw Error(token, "must be a string");
        }

        return (string)token!;
    }

    private JObject Object(JToken token, string what) =>
        token as JObject ?? throw Error(token, $"must be {(what.StartsWith("an object", StringComparison.Ordinal) ? what : "an object (" + what + ")")}");

    private JArray Array(JToken token, int minItems)
    {
        if (token is not JArray array)
        {
            throw Error(token, "must be a list");
        }

        if (array.Count < minItems)
        {
            throw Error(token, $"must have at least {minItems} item{(minItems == 1 ? string.Empty : "s")}");
        }

        return array;
    }

    private void CheckFields(JObject item, string[] allowed)
    {
        foreach (var property in item.Properties())
        {
            if (!allowed.Contains(property.Name, StringComparer.Ordinal))
            {
                throw new ScenarioException(_source, Line(property), Column(property), property.Path,
                    $"unknown field '{property.Name}' (allowed: {string.Join(", ", allowed.Where(a => !string.Equals(a, "$schema", StringComparison.Ordinal)))})");
            }
        }
    }

    private void Unique(JToken? avatarList, List<string> ids, string what)
    {
        var duplicate = ids.GroupBy(i => i, StringComparer.Ordinal).FirstOrDefault(g => g.Count() > 1);
        if (duplicate != null)
        {
            var index = ids.LastIndexOf(duplicate.Key);
            var at = avatarList is JArray array ? array[index] : null;
            throw at is null
                ? new ScenarioException(_source, 0, 0, null, $"duplicate {what} id '{duplicate.Key}'")
                : Error(at, $"duplicate {what} id '{duplicate.Key}'");
        }
    }

    private ScenarioException Error(JObject item, string? field, string problem)
    {
        var token = field is null ? item : (JToken?)item.Property(field) ?? item;
        var path = field is null ? item.Path : (item.Path.Length == 0 ? field : item.Path + "." + field);
        return new ScenarioException(_source, Line(token), Column(token), path.Length == 0 ? null : path, problem);
    }

    private ScenarioException Error(JToken token, string problem) =>
        new(_source, Line(token), Column(token), token.Path.Length == 0 ? null : token.Path, problem);

    private static int Line(JToken token) => ((IJsonLineInfo)token).HasLineInfo() ? ((IJsonLineInfo)token).LineNumber : 0;

    private static int Column(JToken token) => ((IJsonLineInfo)token).HasLineInfo() ? ((IJsonLineInfo)token).LinePosition : 0;

    // Newtonsoft appends "Path 'x', line 3, position 4." which the location prefix already says.
    private static string FirstSentence(string message)
    {
        var at = message.IndexOf(" Path '", StringComparison.Ordinal);
        if (at < 0)
        {
            at = message.IndexOf(" Line ", StringComparison.Ordinal);
        }

        return at > 0 ? message[..at].TrimEnd() : message;
    }
}
