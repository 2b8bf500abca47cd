using System.Globalization;
using System.Text.RegularExpressions;

namespace MMI.Tests.Wire.Idl;

/// <summary>
/// Reads Part A of shared/spec/mmi-wire.md: per file ("## math (`math.thrift`)") the struct field tables,
/// enum member lines, service method tables and the constants table.
/// </summary>
internal static partial class SpecTablesParser
{
    public static IReadOnlyList<IdlFile> Parse(string markdown)
    {
        var lines = markdown.Split('\n').Select(l => l.TrimEnd('\r')).ToList();
        var start = lines.FindIndex(l => l.StartsWith("# Part A", StringComparison.Ordinal));
        var end = lines.FindIndex(start + 1, l => l.StartsWith("# Part B", StringComparison.Ordinal));
        if (start < 0 || end < 0)
        {
            throw new InvalidDataException("mmi-wire.md: no '# Part A' … '# Part B' section.");
        }

        var files = new List<IdlFile>();
        IdlFile? file = null;
        List<IdlField>? fields = null;
        List<IdlMethod>? methods = null;
        List<IdlEnumMember>? members = null;
        var inConstants = false;

        for (var i = start + 1; i < end; i++)
        {
            var line = lines[i];
            Match m;
            if ((m = FileHeading().Match(line)).Success)
            {
                file = new IdlFile(m.Groups[1].Value);
                files.Add(file);
                fields = null;
                methods = null;
                members = null;
                inConstants = false;
                continue;
            }

            if (line.StartsWith("### ", StringComparison.Ordinal))
            {
                fields = null;
                methods = null;
                members = null;
                inConstants = false;
                var current = file ?? throw new InvalidDataException($"mmi-wire.md line {i + 1}: item before any file heading.");
                if ((m = StructHeading().Match(line)).Success)
                {
                    fields = [];
                    current.Structs.Add(new IdlStruct(m.Groups[1].Value, fields));
                }
                else if ((m = EnumHeading().Match(line)).Success)
                {
                    members = [];
                    current.Enums.Add(new IdlEnum(m.Groups[1].Value, members));
                }
                else if ((m = ServiceHeading().Match(line)).Success)
                {
                    methods = [];
                    current.Services.Add(new IdlService(m.Groups[1].Value, m.Groups[2].Success ? m.Groups[2].Value : null, methods));
                }
                else if (line.Trim() == "### constants")
                {
                    inConstants = true;
                }

                // Other ### headings (behaviour notes) carry no IDL facts.
                continue;
            }

            if (fields != null && (m = FieldRow().Match(line)).Success)
            {
                fields.Add(new IdlField(int.Parse(m.Groups[1].Value, CultureInfo.InvariantCulture), m.Groups[2].Value, m.Groups[3].Value, m.Groups[4].Value));
            }
            else if (methods != null && (m = MethodRow().Match(line)).Success && m.Groups[1].Value != "method")
            {
                var arguments = m.Groups[3].Value.Trim() == "(none)"
                    ? []
                    : Argument().Matches(m.Groups[3].Value)
                        .Select(a => new IdlField(int.Parse(a.Groups[1].Value, CultureInfo.InvariantCulture), "default", a.Groups[2].Value, a.Groups[3].Value))
                        .ToList();
                methods.Add(new IdlMethod(m.Groups[1].Value, m.Groups[2].Value, arguments));
            }
            else if (members != null && EnumLine().IsMatch(line))
            {
                members.AddRange(line.Split(',').Select(part => part.Trim().Split('='))
                    .Select(kv => new IdlEnumMember(kv[0], int.Parse(kv[1], CultureInfo.InvariantCulture))));
            }
            else if (inConstants && file != null && (m = ConstantRow().Match(line)).Success && m.Groups[1].Value != "name")
            {
                file.Constants.Add(new IdlConstant(m.Groups[1].Value, m.Groups[2].Value, m.Groups[3].Value));
            }
        }

        return files;
    }

    [GeneratedRegex(@"^## (\w+) \(`\1\.thrift`\)")]
    private static partial Regex FileHeading();

    [GeneratedRegex(@"^### struct (\w+)\s*$")]
    private static partial Regex StructHeading();

    [GeneratedRegex(@"^### enum (\w+)\s*$")]
    private static partial Regex EnumHeading();

    [GeneratedRegex(@"^### service (\w+)(?: extends ([\w.]+))?\s*$")]
    private static partial Regex ServiceHeading();

    [GeneratedRegex(@"^\| (\d+) \| (required|optional|default) \| `([^`]+)` \| (\w+) \|$")]
    private static partial Regex FieldRow();

    [GeneratedRegex(@"^\| (\w+) \| `([^`]+)` \| (.*) \|$")]
    private static partial Regex MethodRow();

    [GeneratedRegex(@"(\d+): `([^`]+)` (\w+)")]
    private static partial Regex Argument();

    [GeneratedRegex(@"^\w+=\d+(, \w+=\d+)*$")]
    private static partial Regex EnumLine();

    [GeneratedRegex(@"^\| (\w+) \| (\w+) \| `([^`]*)` \|$")]
    private static partial Regex ConstantRow();
}
