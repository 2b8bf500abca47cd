using System.Text.RegularExpressions;
using MMIStandard;

namespace MMIPackaging.Manifests;

/// <summary>
/// Checks manifests against the rules of the MMI paper (§3.5) and the IDL. Nothing is changed; the caller decides
/// what to do with the findings (the package loader refuses errors and keeps warnings).
/// </summary>
/// <remarks>
/// Errors (the MMU cannot be used): a blank Name, ID, AssemblyName, Language or MotionType; in an MMU manifest, a
/// Language no adapter knows (see <see cref="MmuLanguages"/>: no adapter would load the MMU; for adapters and
/// services only a warning); an AssemblyName without extension, with an
/// absolute path or with <c>..</c>; a dependency without ID, MinVersion or MaxVersion (the Thrift writer refuses
/// those); a parameter without Name, with leading or trailing white space in its Name, declared twice (names compared
/// exactly, in Parameters and in SceneParameters separately), or without Type; an enumeration Type
/// (<c>{Left,Right}</c>) with unbalanced or misplaced braces, no options, a blank option or an option given twice; a
/// <c>null</c> list entry.
/// <para>Warnings (works, but not as recommended): leading or trailing white space in the ID (the trimmed ID is used,
/// see <see cref="ManifestValidationResult.Id"/>); an ID that is a GUID (what MOSIM's generator writes) or that does not
/// follow the recommended form <c>vendor-domain-or-email:Name/Version</c>, or whose Name/Version parts differ from the
/// Name and Version fields; a blank Author or Version; a parameter Type that is neither an enumeration nor one of
/// <see cref="KnownParameterTypes"/>; blank events or property keys; a MinVersion above MaxVersion; URLs that are not
/// absolute http(s) addresses.</para>
/// </remarks>
public static partial class ManifestValidator
{
    /// <summary>
    /// The parameter types MOSIM's MMUs and tools declare (compared ignoring case): the scalars <c>ID</c>, <c>string</c>,
    /// <c>bool</c>, <c>int</c>, <c>float</c>, <c>double</c>, <c>long</c>; the MMI types passed by ID or value
    /// (<c>MVector3</c>, <c>MVector2</c>, <c>MQuaternion</c>, <c>MTransform</c>, <c>MGeometryConstraint</c>,
    /// <c>MConstraint</c>, <c>MSceneObject</c>, <c>MAvatarPostureValues</c>, <c>MPathConstraint</c>,
    /// <c>MJointConstraint</c>, <c>MJointPathConstraint</c>, <c>MTranslationConstraint</c>, <c>MRotationConstraint</c>, <c>MVelocityConstraint</c>,
    /// <c>MAccelerationConstraint</c>, <c>MPostureConstraint</c>, <c>MInstruction</c>) and the short forms
    /// <c>Vector3</c>, <c>Vector2</c>, <c>Quaternion</c>, <c>Transform</c>. Any other Type except an enumeration
    /// <c>{A,B,C}</c> is a warning: tools that build instructions from the manifest cannot offer a value for it.
    /// </summary>
    public static IReadOnlyCollection<string> KnownParameterTypes => ParameterTypes;

    private static readonly HashSet<string> ParameterTypes = new(StringComparer.OrdinalIgnoreCase)
    {
        "ID", "string", "bool", "int", "float", "double", "long",
        "MVector3", "MVector2", "MQuaternion", "MTransform", "MGeometryConstraint", "MConstraint", "MSceneObject",
        "MAvatarPostureValues", "MPathConstraint", "MJointConstraint", "MJointPathConstraint", "MTranslationConstraint", "MRotationConstraint",
        "MVelocityConstraint", "MAccelerationConstraint", "MPostureConstraint", "MInstruction",
        "Vector3", "Vector2", "Quaternion", "Transform",
    };

    /// <summary>Checks an MMU manifest.</summary>
    /// <param name="description">The manifest (not changed).</param>
    /// <returns>The findings and the ID to use.</returns>
    public static ManifestValidationResult Validate(MMUDescription description)
    {
        ArgumentNullException.ThrowIfNull(description);
        var found = new List<ManifestDiagnostic>();
        Required(found, description.Name, nameof(MMUDescription.Name), "the human-readable name of the MMU");
        var id = CheckId(found, description.ID, description.Name, description.Version, recommendForm: true);
        CheckAssemblyName(found, description.AssemblyName, description.Language);
        CheckLanguage(found, description.Language, unknownIsError: true);
        Required(found, description.MotionType, nameof(MMUDescription.MotionType), "the motion type used to route instructions, for example \"Pose/Reach\"");
        Recommended(found, description.Author, nameof(MMUDescription.Author));
        Recommended(found, description.Version, nameof(MMUDescription.Version));

        CheckEntries(found, description.Prerequisites, nameof(MMUDescription.Prerequisites), (constraint, path) =>
        {
            if (string.IsNullOrWhiteSpace(constraint.ID))
            {
                Warn(found, ManifestRule.PrerequisiteWithoutId, path + ".ID", "a prerequisite constraint should have an ID so instructions can refer to it.");
            }
        });
        CheckDependencies(found, description.Dependencies);
        CheckEntries(found, description.Events, nameof(MMUDescription.Events), (ev, path) =>
        {
            if (string.IsNullOrWhiteSpace(ev))
            {
                Warn(found, ManifestRule.BlankEntry, path, "an event type should not be blank.");
            }
        });
        CheckParameters(found, description.Parameters, nameof(MMUDescription.Parameters));
        CheckParameters(found, description.SceneParameters, nameof(MMUDescription.SceneParameters));
        CheckProperties(found, description.Properties, nameof(MMUDescription.Properties));
        CheckUrl(found, description.MmuUrl, nameof(MMUDescription.MmuUrl));
        CheckUrl(found, description.UpdateUrl, nameof(MMUDescription.UpdateUrl));
        return new ManifestValidationResult(found, id);
    }

    /// <summary>Checks an adapter or service manifest.</summary>
    /// <param name="description">The manifest (not changed).</param>
    /// <returns>The findings and the ID to use.</returns>
    /// <remarks>The paper's ID recommendation is about MMUs; executables keep GUID IDs without a warning.</remarks>
    public static ManifestValidationResult Validate(MExecutableDescription description)
    {
        ArgumentNullException.ThrowIfNull(description);
        var found = new List<ManifestDiagnostic>();
        Required(found, description.Name, nameof(MExecutableDescription.Name), "the human-readable name");
        var id = CheckId(found, description.ID, description.Name, description.Version, recommendForm: false);
        CheckLanguage(found, description.Language, unknownIsError: false);
        Required(found, description.ExecutableName, nameof(MExecutableDescription.ExecutableName), "the file the launcher starts, with its extension");
        if (!string.IsNullOrWhiteSpace(description.ExecutableName))
        {
            CheckRelativeFile(found, description.ExecutableName, nameof(MExecutableDescription.ExecutableName));
        }

        Recommended(found, description.Author, nameof(MExecutableDescription.Author));
        Recommended(found, description.Version, nameof(MExecutableDescription.Version));
        CheckEntries(found, description.Dependencies, nameof(MExecutableDescription.Dependencies), (dep, path) =>
        {
            if (string.IsNullOrWhiteSpace(dep))
            {
                Warn(found, ManifestRule.BlankEntry, path, "a dependency should not be blank.");
            }
        });
        CheckUrl(found, description.ServiceUrl, nameof(MExecutableDescription.ServiceUrl));
        CheckUrl(found, description.UpdateUrl, nameof(MExecutableDescription.UpdateUrl));
        return new ManifestValidationResult(found, id);
    }

    /// <summary>Whether the ID follows the form the paper recommends: <c>vendor-domain-or-email:Name/Version</c>.</summary>
    /// <param name="id">The ID (already trimmed).</param>
    /// <returns><see langword="true"/> for IDs like <c>mueller-robotik.example:ReachMMU/1.2.0</c> or <c>jan@example.org:Reach MMU/1</c>.</returns>
    public static bool HasRecommendedIdForm(string id) => RecommendedId().IsMatch(id ?? string.Empty);

    private static string CheckId(List<ManifestDiagnostic> found, string? raw, string? name, string? version, bool recommendForm)
    {
        const string field = "ID";
        if (string.IsNullOrWhiteSpace(raw))
        {
            Error(found, ManifestRule.RequiredFieldMissing, field, "ID is required and must not be blank; it identifies the MMU in the library and in the register.");
            return string.Empty;
        }

        var id = raw.Trim();
        if (id.Length != raw.Length)
        {
            Warn(found, ManifestRule.IdWhiteSpace, field, $"the ID \"{raw}\" has leading or trailing white space, which MOSIM strips; \"{id}\" is used. Remove the white space.");
        }

        if (id.Any(char.IsControl))
        {
            Warn(found, ManifestRule.IdControlCharacters, field, "the ID contains control characters (tabs, line breaks); only plain spaces are expected inside an ID.");
        }

        if (!recommendForm)
        {
            return id;
        }

        var match = RecommendedId().Match(id);
        if (Guid.TryParse(id, out _))
        {
            Warn(found, ManifestRule.IdIsGuid, field, $"the ID \"{id}\" is a GUID (as MOSIM's generator writes); the recommended form is vendor-domain-or-email:Name/Version, for example \"example.com:{NameOr(name)}/{VersionOr(version)}\".");
        }
        else if (!match.Success)
        {
            Warn(found, ManifestRule.IdNotInRecommendedForm, field, $"the ID \"{id}\" does not follow the recommended form vendor-domain-or-email:Name/Version, for example \"example.com:{NameOr(name)}/{VersionOr(version)}\".");
        }
        else
        {
            if (!string.IsNullOrWhiteSpace(name) && !string.Equals(match.Groups["name"].Value, name.Trim(), StringComparison.Ordinal))
            {
                Warn(found, ManifestRule.IdNameMismatch, field, $"the name part \"{match.Groups["name"].Value}\" of the ID differs from Name \"{name}\".");
            }

            if (!string.IsNullOrWhiteSpace(version) && !string.Equals(match.Groups["version"].Value, version.Trim(), StringComparison.Ordinal))
            {
                Warn(found, ManifestRule.IdVersionMismatch, field, $"the version part \"{match.Groups["version"].Value}\" of the ID differs from Version \"{version}\"; a new version needs a new ID.");
            }
        }

        return id;
    }

    private static string NameOr(string? name) => string.IsNullOrWhiteSpace(name) ? "MyMMU" : name.Trim();

    private static string VersionOr(string? version) => string.IsNullOrWhiteSpace(version) ? "1.0" : version.Trim();

    private static void CheckAssemblyName(List<ManifestDiagnostic> found, string? assemblyName, string? language)
    {
        const string field = "AssemblyName";
        if (!Required(found, assemblyName, field, "the file name of the MMU's dll (or executable) including the extension"))
        {
            return;
        }

        if (!CheckRelativeFile(found, assemblyName!, field))
        {
            return;
        }

        var extension = Path.GetExtension(assemblyName!.Trim());
        if (MmuLanguages.IsCSharp(language) && !extension.Equals(".dll", StringComparison.OrdinalIgnoreCase)
            && !extension.Equals(".exe", StringComparison.OrdinalIgnoreCase))
        {
            Warn(found, ManifestRule.UnusualAssemblyExtension, field, $"a C# MMU is normally a .dll; \"{assemblyName}\" has the extension {extension}.");
        }
    }

    private static bool CheckRelativeFile(List<ManifestDiagnostic> found, string fileName, string field)
    {
        if (RelativeFilePath.Problem(fileName) is { } problem)
        {
            Error(found, ManifestRule.InvalidFilePath, field, $"\"{fileName}\" {problem}; give the file name inside the package.");
            return false;
        }

        var name = RelativeFilePath.Normalize(fileName);
        name = name[(name.LastIndexOf('/') + 1)..];
        if (string.IsNullOrEmpty(Path.GetExtension(name)))
        {
            Error(found, ManifestRule.FileNameWithoutExtension, field, $"\"{fileName}\" has no extension; the paper requires the full file name, for example \"{name}.dll\".");
            return false;
        }

        return true;
    }

    private static void CheckLanguage(List<ManifestDiagnostic> found, string? language, bool unknownIsError)
    {
        if (!Required(found, language, "Language", "the language that selects the adapter, for example \"C#\"") || MmuLanguages.Canonicalize(language) is not null)
        {
            return;
        }

        // An MMU in an unknown language is never loaded; an adapter or service in a new language is how new languages arrive.
        if (unknownIsError)
        {
            Error(found, ManifestRule.UnknownLanguage, "Language", $"\"{language}\" is not a known language, so no adapter loads the MMU. Known: {string.Join(", ", MmuLanguages.KnownSpellings)}.");
        }
        else
        {
            Warn(found, ManifestRule.UnknownLanguage, "Language", $"\"{language}\" is not a known language; no adapter may load it. Known: {string.Join(", ", MmuLanguages.KnownSpellings)}.");
        }
    }

    private static void CheckDependencies(List<ManifestDiagnostic> found, List<MDependency>? dependencies)
    {
        CheckEntries(found, dependencies, nameof(MMUDescription.Dependencies), (dependency, path) =>
        {
            if (string.IsNullOrWhiteSpace(dependency.ID))
            {
                Error(found, ManifestRule.DependencyWithoutId, path + ".ID", "a dependency needs an ID (for example the service name \"ikService\").");
            }

            if (dependency.MinVersion is null)
            {
                Error(found, ManifestRule.DependencyWithoutVersion, path + ".MinVersion", "MinVersion is required by the IDL; MOSIM cannot send a dependency without it.");
            }

            if (dependency.MaxVersion is null)
            {
                Error(found, ManifestRule.DependencyWithoutVersion, path + ".MaxVersion", "MaxVersion is required by the IDL; MOSIM cannot send a dependency without it.");
            }

            if (dependency.MinVersion is { } min && dependency.MaxVersion is { } max && Compare(min, max) > 0)
            {
                Warn(found, ManifestRule.DependencyVersionsCrossed, path, $"MinVersion {Format(min)} is above MaxVersion {Format(max)}, so no version satisfies the dependency.");
            }
        });
    }

    private static int Compare(MVersion a, MVersion b)
    {
        // Unset parts count as 0, which is how the Thrift reader leaves them.
        int[] left = [a.Major, a.Minor, a.Sub, a.Subsub];
        int[] right = [b.Major, b.Minor, b.Sub, b.Subsub];
        for (var i = 0; i < left.Length; i++)
        {
            if (left[i] != right[i])
            {
                return left[i].CompareTo(right[i]);
            }
        }

        return 0;
    }

    private static string Format(MVersion v) => $"{v.Major}.{v.Minor}.{v.Sub}.{v.Subsub}";

    private static void CheckParameters(List<ManifestDiagnostic> found, List<MParameter>? parameters, string field)
    {
        var seen = new HashSet<string>(StringComparer.Ordinal);
        CheckEntries(found, parameters, field, (parameter, path) =>
        {
            if (string.IsNullOrWhiteSpace(parameter.Name))
            {
                Error(found, ManifestRule.ParameterWithoutName, path + ".Name", "a parameter needs a Name; instructions pass values by this name.");
            }
            else if (parameter.Name.Trim().Length != parameter.Name.Length)
            {
                Error(found, ManifestRule.ParameterNamePadded, path + ".Name", $"the parameter name \"{parameter.Name}\" has leading or trailing white space; instructions would have to repeat it exactly. Remove it.");
            }
            else if (!seen.Add(parameter.Name))
            {
                // Instruction properties are a dictionary: two declarations of one name cannot both be given a value.
                Error(found, ManifestRule.DuplicateParameter, path + ".Name", $"the parameter \"{parameter.Name}\" is declared more than once; instructions can pass only one value per name.");
            }

            CheckParameterType(found, parameter.Type, path + ".Type");
        });
    }

    private static void CheckParameterType(List<ManifestDiagnostic> found, string? type, string field)
    {
        if (string.IsNullOrWhiteSpace(type))
        {
            Error(found, ManifestRule.ParameterWithoutType, field, "a parameter needs a Type (for example \"ID\", \"bool\", \"float\" or \"{Left,Right}\").");
            return;
        }

        var trimmed = type.Trim();
        if (trimmed.Contains('{') || trimmed.Contains('}'))
        {
            CheckEnumeration(found, type, trimmed, field);
            return;
        }

        if (!ParameterTypes.Contains(trimmed))
        {
            Warn(found, ManifestRule.UnknownParameterType, field, $"\"{type}\" is neither a known MOSIM parameter type ({string.Join(", ", ParameterTypes)}) nor an enumeration like \"{{Left,Right}}\".");
        }
    }

    private static void CheckEnumeration(List<ManifestDiagnostic> found, string type, string trimmed, string field)
    {
        var inner = trimmed.Length >= 2 && trimmed[0] == '{' && trimmed[^1] == '}' ? trimmed[1..^1] : null;
        if (inner is null || inner.Contains('{') || inner.Contains('}'))
        {
            Error(found, ManifestRule.MalformedEnumeration, field, $"\"{type}\" is not a well-formed enumeration; write the options inside one pair of braces, for example \"{{Left,Right}}\".");
            return;
        }

        var options = inner.Split(',').Select(o => o.Trim()).ToArray();
        if (options.Any(o => o.Length == 0))
        {
            Error(found, ManifestRule.MalformedEnumeration, field, $"the enumeration \"{type}\" has a blank option; give each option a name, for example \"{{Left,Right}}\".");
            return;
        }

        var duplicates = options.GroupBy(o => o, StringComparer.Ordinal).Where(g => g.Count() > 1).Select(g => g.Key).ToArray();
        if (duplicates.Length > 0)
        {
            Error(found, ManifestRule.MalformedEnumeration, field, $"the enumeration \"{type}\" lists {string.Join(", ", duplicates.Select(d => $"\"{d}\""))} more than once.");
        }
    }

    private static void CheckProperties(List<ManifestDiagnostic> found, Dictionary<string, string>? properties, string field)
    {
        if (properties is not null && properties.Keys.Any(string.IsNullOrWhiteSpace))
        {
            Warn(found, ManifestRule.BlankEntry, field, "a property key is blank.");
        }
    }

    private static void CheckUrl(List<ManifestDiagnostic> found, string? url, string field)
    {
        if (url is null || url.Length == 0)
        {
            return;
        }

        if (!Uri.TryCreate(url, UriKind.Absolute, out var uri) || (!string.Equals(uri.Scheme, Uri.UriSchemeHttp, StringComparison.Ordinal) && !string.Equals(uri.Scheme, Uri.UriSchemeHttps, StringComparison.Ordinal)))
        {
            Warn(found, ManifestRule.InvalidUrl, field, $"\"{url}\" is not an absolute http(s) address.");
        }
    }

    private static void CheckEntries<T>(List<ManifestDiagnostic> found, List<T>? entries, string field, Action<T, string> check)
    {
        if (entries is null)
        {
            return;
        }

        for (var i = 0; i < entries.Count; i++)
        {
            var path = $"{field}[{i}]";
            if (entries[i] is null)
            {
                Error(found, ManifestRule.NullEntry, path, "the entry is null; remove it or give a value.");
                continue;
            }

            check(entries[i], path);
        }
    }

    private static bool Required(List<ManifestDiagnostic> found, string? value, string field, string what)
    {
        if (string.IsNullOrWhiteSpace(value))
        {
            Error(found, ManifestRule.RequiredFieldMissing, field, $"{field} is required and must not be blank: {what}.");
            return false;
        }

        return true;
    }

    private static void Recommended(List<ManifestDiagnostic> found, string? value, string field)
    {
        if (string.IsNullOrWhiteSpace(value))
        {
            Warn(found, ManifestRule.RecommendedFieldBlank, field, $"{field} is blank; the IDL requires it, so MOSIM sends an empty string.");
        }
    }

    private static void Error(List<ManifestDiagnostic> found, ManifestRule rule, string field, string message) =>
        found.Add(new ManifestDiagnostic(ManifestSeverity.Error, rule, field, message));

    private static void Warn(List<ManifestDiagnostic> found, ManifestRule rule, string field, string message) =>
        found.Add(new ManifestDiagnostic(ManifestSeverity.Warning, rule, field, message));

    // prefix = internet domain (at least two labels) or e-mail address at such a domain; Name may hold inner spaces.
    [GeneratedRegex(@"^(?<prefix>(?:[^@\s:/]+@)?[A-Za-z0-9](?:[A-Za-z0-9-]*[A-Za-z0-9])?(?:\.[A-Za-z0-9](?:[A-Za-z0-9-]*[A-Za-z0-9])?)+):(?<name>[^/:\s](?:[^/:]*[^/:\s])?)/(?<version>[^/\s]+)$", RegexOptions.None, matchTimeoutMilliseconds: 1000)]
    private static partial Regex RecommendedId();
}
