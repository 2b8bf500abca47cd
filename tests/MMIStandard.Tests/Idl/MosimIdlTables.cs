using System.Text.Json;

namespace MMI.Tests.Wire.Idl;

/// <summary>
/// Reads testdata/mosim-idl/mosim-idl.json, MOSIM's IDL recorded as tables (see the README beside it): per file the
/// struct fields, enum members, service methods and constants. Anything that does not have the documented shape is an
/// error, so a damaged table cannot silently compare as "nothing to check".
/// </summary>
internal static class MosimIdlTables
{
    private static readonly string[] Requiredness = ["required", "optional", "default"];

    public static string DefaultPath => Path.Combine(RepositoryPaths.TestData, "mosim-idl", "mosim-idl.json");

    public static IReadOnlyList<IdlFile> Load(string path) => Parse(File.ReadAllText(path), Path.GetFileName(path));

    public static IReadOnlyList<IdlFile> Parse(string json, string source)
    {
        using var document = JsonDocument.Parse(json);
        var files = new List<IdlFile>();
        foreach (var fileElement in Array(Property(document.RootElement, "files", source), source + ": files"))
        {
            var fileName = Text(Property(fileElement, "file", source), source + ": file");
            if (!fileName.EndsWith(".thrift", StringComparison.Ordinal))
            {
                throw new InvalidDataException($"{source}: file '{fileName}' does not end in .thrift.");
            }

            var where = $"{source}: {fileName}";
            var file = new IdlFile(fileName[..^".thrift".Length]);
            foreach (var s in Array(Property(fileElement, "structs", where), where + " structs"))
            {
                var name = Text(Property(s, "name", where), where + " struct name");
                file.Structs.Add(new IdlStruct(name, Array(Property(s, "fields", $"{where} {name}"), $"{where} {name}")
                    .Select(f => Field(f, withRequiredness: true, $"{where} struct {name}")).ToList()));
            }

            foreach (var e in Array(Property(fileElement, "enums", where), where + " enums"))
            {
                var name = Text(Property(e, "name", where), where + " enum name");
                file.Enums.Add(new IdlEnum(name, Array(Property(e, "members", $"{where} {name}"), $"{where} {name}")
                    .Select(m => Tuple(m, 2, $"{where} enum {name} member"))
                    .Select(m => new IdlEnumMember(Text(m[0], $"{where} enum {name} member"), Integer(m[1], $"{where} enum {name} member")))
                    .ToList()));
            }

            foreach (var s in Array(Property(fileElement, "services", where), where + " services"))
            {
                var name = Text(Property(s, "name", where), where + " service name");
                var extends = Property(s, "extends", $"{where} {name}");
                var methods = Array(Property(s, "methods", $"{where} {name}"), $"{where} {name}").Select(m =>
                {
                    var method = Text(Property(m, "name", $"{where} {name}"), $"{where} {name} method name");
                    var owner = $"{where} {name}.{method}";
                    return new IdlMethod(method, Text(Property(m, "returns", owner), owner + " returns"),
                        Array(Property(m, "arguments", owner), owner).Select(a => Field(a, withRequiredness: false, owner)).ToList());
                }).ToList();
                file.Services.Add(new IdlService(name, extends.ValueKind == JsonValueKind.Null ? null : Text(extends, $"{where} {name} extends"), methods));
            }

            foreach (var c in Array(Property(fileElement, "constants", where), where + " constants"))
            {
                var name = Text(Property(c, "name", where), where + " constant name");
                file.Constants.Add(new IdlConstant(name, Text(Property(c, "type", $"{where} {name}"), $"{where} {name} type"), Text(Property(c, "value", $"{where} {name}"), $"{where} {name} value")));
            }

            files.Add(file);
        }

        return files;
    }

    /// <summary>A struct field is [id, requiredness, type, name]; a method argument [id, type, name] (arguments have no
    /// requiredness keyword in MOSIM's IDL, so they are "default").</summary>
    private static IdlField Field(JsonElement element, bool withRequiredness, string where)
    {
        var parts = Tuple(element, withRequiredness ? 4 : 3, where);
        var id = Integer(parts[0], where);
        var requiredness = withRequiredness ? Text(parts[1], where) : "default";
        if (!Requiredness.Contains(requiredness, StringComparer.Ordinal))
        {
            throw new InvalidDataException($"{where}: field {id} has requiredness '{requiredness}', expected one of {string.Join(", ", Requiredness)}.");
        }

        var offset = withRequiredness ? 1 : 0;
        return new IdlField(id, requiredness, Text(parts[1 + offset], where), Text(parts[2 + offset], where));
    }

    private static JsonElement Property(JsonElement element, string name, string where) =>
        element.ValueKind == JsonValueKind.Object && element.TryGetProperty(name, out var value)
            ? value
            : throw new InvalidDataException($"{where}: '{name}' is missing.");

    private static IEnumerable<JsonElement> Array(JsonElement element, string where) =>
        element.ValueKind == JsonValueKind.Array ? element.EnumerateArray() : throw new InvalidDataException($"{where}: expected an array.");

    private static JsonElement[] Tuple(JsonElement element, int length, string where)
    {
        var parts = Array(element, where).ToArray();
        return parts.Length == length ? parts : throw new InvalidDataException($"{where}: expected {length} entries, found {parts.Length} in {element.GetRawText()}.");
    }

    private static string Text(JsonElement element, string where) =>
        element.ValueKind == JsonValueKind.String && element.GetString() is { Length: > 0 } text
            ? text
            : throw new InvalidDataException($"{where}: expected a non-empty string, found {element.GetRawText()}.");

    private static int Integer(JsonElement element, string where) =>
        element.ValueKind == JsonValueKind.Number && element.TryGetInt32(out var value)
            ? value
            : throw new InvalidDataException($"{where}: expected an integer, found {element.GetRawText()}.");
}
