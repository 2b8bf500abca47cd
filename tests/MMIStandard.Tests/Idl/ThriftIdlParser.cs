using System.Globalization;
using System.Text.RegularExpressions;

namespace MMI.Tests.Wire.Idl;

/// <summary>
/// A parser for the subset of the Thrift IDL grammar the MMI files use (namespace, include, const,
/// enum, struct, service with extends), enough to read back every wire-relevant fact.
/// </summary>
internal sealed partial class ThriftIdlParser
{
    private readonly List<string> _tokens;
    private readonly string _file;
    private int _at;

    private ThriftIdlParser(string file, string text)
    {
        _file = file;
        _tokens = Tokenize(text);
    }

    public static IdlFile ParseFile(string path) =>
        new ThriftIdlParser(Path.GetFileName(path), File.ReadAllText(path)).Parse(Path.GetFileNameWithoutExtension(path));

    public static IdlFile Parse(string name, string text) => new ThriftIdlParser(name + ".thrift", text).Parse(name);

    private IdlFile Parse(string name)
    {
        var file = new IdlFile(name);
        while (_at < _tokens.Count)
        {
            var keyword = Next();
            switch (keyword)
            {
                case "namespace":
                    Next();
                    Next();
                    break;
                case "include":
                    Next();
                    break;
                case "const":
                {
                    var type = ParseType();
                    var constName = Next();
                    Expect("=");
                    var value = Next();
                    file.Constants.Add(new IdlConstant(constName, type, Unquote(value)));
                    SkipSeparator();
                    break;
                }
                case "enum":
                    file.Enums.Add(ParseEnum());
                    break;
                case "struct":
                    file.Structs.Add(new IdlStruct(Next(), ParseFieldList("{", "}")));
                    break;
                case "service":
                    file.Services.Add(ParseService());
                    break;
                default:
                    throw Error($"unexpected '{keyword}' at top level");
            }
        }

        return file;
    }

    private IdlEnum ParseEnum()
    {
        var name = Next();
        Expect("{");
        var members = new List<IdlEnumMember>();
        var next = 0;
        while (!string.Equals(Peek(), "}", StringComparison.Ordinal))
        {
            var member = Next();
            if (string.Equals(Peek(), "=", StringComparison.Ordinal))
            {
                Next();
                next = int.Parse(Next(), NumberStyles.Integer, CultureInfo.InvariantCulture);
            }

            members.Add(new IdlEnumMember(member, next++));
            SkipSeparator();
        }

        Expect("}");
        return new IdlEnum(name, members);
    }

    private IdlService ParseService()
    {
        var name = Next();
        string? extends = null;
        if (string.Equals(Peek(), "extends", StringComparison.Ordinal))
        {
            Next();
            extends = Next();
        }

        Expect("{");
        var methods = new List<IdlMethod>();
        while (!string.Equals(Peek(), "}", StringComparison.Ordinal))
        {
            if (string.Equals(Peek(), "oneway", StringComparison.Ordinal))
            {
                throw Error("oneway methods are not expected in the MMI IDL");
            }

            var returnType = ParseType();
            var methodName = Next();
            var arguments = ParseFieldList("(", ")");
            if (string.Equals(Peek(), "throws", StringComparison.Ordinal))
            {
                throw Error($"{methodName} declares throws, which the MMI IDL never does");
            }

            methods.Add(new IdlMethod(methodName, returnType, arguments));
            SkipSeparator();
        }

        Expect("}");
        return new IdlService(name, extends, methods);
    }

    private List<IdlField> ParseFieldList(string open, string close)
    {
        Expect(open);
        var fields = new List<IdlField>();
        while (!string.Equals(Peek(), close, StringComparison.Ordinal))
        {
            var id = int.Parse(Next(), NumberStyles.Integer, CultureInfo.InvariantCulture);
            Expect(":");
            var requiredness = "default";
            if (Peek() is "required" or "optional")
            {
                requiredness = Next();
            }

            var type = ParseType();
            var name = Next();
            if (string.Equals(Peek(), "=", StringComparison.Ordinal))
            {
                throw Error($"field {name} has a default value, which the MMI IDL never does");
            }

            fields.Add(new IdlField(id, requiredness, type, name));
            SkipSeparator();
        }

        Expect(close);
        return fields;
    }

    /// <summary>Renders a type the way the spec tables write it: <c>map&lt;string, string&gt;</c>, <c>list&lt;core.MIPAddress&gt;</c>.</summary>
    private string ParseType()
    {
        var name = Next();
        if (name is "list" or "set")
        {
            Expect("<");
            var element = ParseType();
            Expect(">");
            return $"{name}<{element}>";
        }

        if (string.Equals(name, "map", StringComparison.Ordinal))
        {
            Expect("<");
            var key = ParseType();
            Expect(",");
            var value = ParseType();
            Expect(">");
            return $"map<{key}, {value}>";
        }

        return name;
    }

    private void SkipSeparator()
    {
        if (Peek() is "," or ";")
        {
            Next();
        }
    }

    private string? Peek() => _at < _tokens.Count ? _tokens[_at] : null;

    private string Next() => _at < _tokens.Count ? _tokens[_at++] : throw Error("unexpected end of file");

    private void Expect(string token)
    {
        var actual = Next();
        if (!string.Equals(actual, token, StringComparison.Ordinal))
        {
            throw Error($"expected '{token}', found '{actual}'");
        }
    }

    private InvalidDataException Error(string message) => new($"{_file}: {message} (token {_at}).");

    private static string Unquote(string token) => token.Length >= 2 && token[0] == '"' ? token[1..^1] : token;

    private static List<string> Tokenize(string text)
    {
        var withoutComments = Comments().Replace(text, " ");
        return Token().Matches(withoutComments).Select(m => m.Value).ToList();
    }

    // Line comments (// and #) and block comments; string literals in the MMI IDL hold neither.
    [GeneratedRegex(@"//[^\n]*|#[^\n]*|/\*.*?\*/", RegexOptions.Singleline)]
    private static partial Regex Comments();

    [GeneratedRegex(@"""[^""]*""|[A-Za-z_][A-Za-z0-9_.]*|-?\d+|[{}()<>,;:=]")]
    private static partial Regex Token();
}
