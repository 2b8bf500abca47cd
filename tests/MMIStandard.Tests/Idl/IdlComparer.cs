namespace MMI.Tests.Wire.Idl;

/// <summary>Lists every difference between the spec's view of a file and the IDL's, each naming file, item and what differs.</summary>
internal static class IdlComparer
{
    public static IReadOnlyList<string> Compare(IdlFile spec, IdlFile idl)
    {
        var differences = new List<string>();
        var where = $"{idl.Name}.thrift";

        CompareSets(where, "struct", spec.Structs, idl.Structs, s => s.Name, differences, (a, b) =>
            CompareFields($"{where}: struct {a.Name}", "field", a.Fields, b.Fields, compareRequiredness: true, differences));

        CompareSets(where, "enum", spec.Enums, idl.Enums, e => e.Name, differences, (a, b) =>
            CompareSequence($"{where}: enum {a.Name}", "member", a.Members, b.Members, m => m.ToString(), differences));

        CompareSets(where, "service", spec.Services, idl.Services, s => s.Name, differences, (a, b) =>
        {
            var service = $"{where}: service {a.Name}";
            if (!string.Equals(a.Extends, b.Extends, StringComparison.Ordinal))
            {
                differences.Add($"{service}: extends '{a.Extends ?? "(nothing)"}' in the spec, '{b.Extends ?? "(nothing)"}' in the IDL");
            }

            var count = Math.Max(a.Methods.Count, b.Methods.Count);
            for (var i = 0; i < count; i++)
            {
                var specMethod = i < a.Methods.Count ? a.Methods[i] : null;
                var idlMethod = i < b.Methods.Count ? b.Methods[i] : null;
                if (specMethod == null || idlMethod == null || !string.Equals(specMethod.Name, idlMethod.Name, StringComparison.Ordinal))
                {
                    differences.Add($"{service}: method #{i + 1} is '{specMethod?.Name ?? "(none)"}' in the spec, '{idlMethod?.Name ?? "(none)"}' in the IDL");
                    continue;
                }

                var method = $"{service}.{specMethod.Name}";
                if (!string.Equals(specMethod.ReturnType, idlMethod.ReturnType, StringComparison.Ordinal))
                {
                    differences.Add($"{method}: returns '{specMethod.ReturnType}' in the spec, '{idlMethod.ReturnType}' in the IDL");
                }

                CompareFields(method, "argument", specMethod.Arguments, idlMethod.Arguments, compareRequiredness: false, differences);
            }
        });

        CompareSets(where, "constant", spec.Constants, idl.Constants, c => c.Name, differences, (a, b) =>
        {
            if (!string.Equals(a.Type, b.Type, StringComparison.Ordinal) || !string.Equals(a.Value, b.Value, StringComparison.Ordinal))
            {
                differences.Add($"{where}: constant {a.Name} is {a.Type} '{a.Value}' in the spec, {b.Type} '{b.Value}' in the IDL");
            }
        });

        return differences;
    }

    private static void CompareSets<T>(string where, string kind, IReadOnlyList<T> spec, IReadOnlyList<T> idl, Func<T, string> name, List<string> differences, Action<T, T> compareItem)
    {
        foreach (var duplicate in spec.GroupBy(name, StringComparer.Ordinal).Where(g => g.Count() > 1))
        {
            differences.Add($"{where}: {kind} {duplicate.Key} appears {duplicate.Count()} times in the spec");
        }

        foreach (var duplicate in idl.GroupBy(name, StringComparer.Ordinal).Where(g => g.Count() > 1))
        {
            differences.Add($"{where}: {kind} {duplicate.Key} appears {duplicate.Count()} times in the IDL");
        }

        var idlByName = idl.GroupBy(name, StringComparer.Ordinal).ToDictionary(g => g.Key, g => g.First(), StringComparer.Ordinal);
        var specNames = spec.Select(name).ToHashSet(StringComparer.Ordinal);
        foreach (var item in spec)
        {
            if (idlByName.TryGetValue(name(item), out var counterpart))
            {
                compareItem(item, counterpart);
            }
            else
            {
                differences.Add($"{where}: {kind} {name(item)} is in the spec but not in the IDL");
            }
        }

        differences.AddRange(idl.Where(i => !specNames.Contains(name(i))).Select(i => $"{where}: {kind} {name(i)} is in the IDL but not in the spec"));
    }

    private static void CompareFields(string owner, string kind, IReadOnlyList<IdlField> spec, IReadOnlyList<IdlField> idl, bool compareRequiredness, List<string> differences)
    {
        // Argument requiredness is not in the spec tables; arguments are always default-requiredness on the wire.
        string Show(IdlField f) => compareRequiredness ? f.ToString() : $"{f.Id}: {f.Type} {f.Name}";
        CompareSequence(owner, kind, spec, idl, Show, differences);
    }

    private static void CompareSequence<T>(string owner, string kind, IReadOnlyList<T> spec, IReadOnlyList<T> idl, Func<T, string> show, List<string> differences)
    {
        if (spec.Count != idl.Count)
        {
            differences.Add($"{owner}: {spec.Count} {kind}s in the spec, {idl.Count} in the IDL");
        }

        for (var i = 0; i < Math.Min(spec.Count, idl.Count); i++)
        {
            var a = show(spec[i]);
            var b = show(idl[i]);
            if (!string.Equals(a, b, StringComparison.Ordinal))
            {
                differences.Add($"{owner}: {kind} #{i + 1} is '{a}' in the spec but '{b}' in the IDL");
            }
        }

        for (var i = idl.Count; i < spec.Count; i++)
        {
            differences.Add($"{owner}: {kind} #{i + 1} '{show(spec[i])}' is missing from the IDL");
        }

        for (var i = spec.Count; i < idl.Count; i++)
        {
            differences.Add($"{owner}: {kind} #{i + 1} '{show(idl[i])}' is not in the spec");
        }
    }
}
