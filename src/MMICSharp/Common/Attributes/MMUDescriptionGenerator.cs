using System.Globalization;
using System.Reflection;
using MMIStandard;

namespace MMICSharp.Common.Attributes;

/// <summary>Turns an MMU class and its attributes into its <see cref="MMUDescription"/> (the content of <c>description.json</c>).</summary>
public static class MMUDescriptionGenerator
{
    /// <summary>The language every C# MMU declares.</summary>
    public const string CSharpLanguage = "C#";

    /// <summary>
    /// Builds the description of <paramref name="mmuType"/> from its <see cref="MMUDescriptionAttribute"/>, the
    /// <see cref="MParameterAttribute"/>s and <see cref="MSimulationEventAttribute"/>s on the class and its public
    /// methods (including inherited ones), and its <see cref="MDependencyAttribute"/>s.
    /// </summary>
    /// <param name="mmuType">A class implementing <see cref="IMotionModelUnitDev"/>.</param>
    /// <param name="assemblyFileName">The file to load the MMU from; defaults to the type's assembly name plus <c>.dll</c>.</param>
    /// <returns>A description with a stable ID (<see cref="CreateID"/>); the same class always gives the same description.</returns>
    /// <exception cref="ArgumentException">The type is not an MMU class or lacks <see cref="MMUDescriptionAttribute"/>.</exception>
    public static MMUDescription FromType(Type mmuType, string? assemblyFileName = null)
    {
        ArgumentNullException.ThrowIfNull(mmuType);
        if (!typeof(IMotionModelUnitDev).IsAssignableFrom(mmuType) || mmuType.IsAbstract || mmuType.IsInterface)
        {
            throw new ArgumentException($"{mmuType.FullName} is not an MMU class: it must be a concrete class implementing {nameof(IMotionModelUnitDev)} (usually by deriving from {nameof(MMUBase)}).", nameof(mmuType));
        }

        var attribute = mmuType.GetCustomAttribute<MMUDescriptionAttribute>(inherit: false)
            ?? throw new ArgumentException($"{mmuType.FullName} has no [{nameof(MMUDescriptionAttribute)}]; add one to describe the MMU.", nameof(mmuType));

        var members = new List<MemberInfo> { mmuType };
        members.AddRange(mmuType.GetMethods(BindingFlags.Public | BindingFlags.Instance | BindingFlags.Static)
            .OrderBy(m => m.Name, StringComparer.Ordinal)
            .ThenBy(m => m.ToString(), StringComparer.Ordinal));

        var parameters = new List<MParameter>();
        var parameterNames = new HashSet<string>(StringComparer.Ordinal);
        var events = new List<string>();
        foreach (var member in members)
        {
            foreach (var parameter in member.GetCustomAttributes<MParameterAttribute>(inherit: true))
            {
                // Overrides and overloads may repeat a declaration; the first one wins.
                if (parameterNames.Add(parameter.Name))
                {
                    parameters.Add(new MParameter(parameter.Name, parameter.Type, parameter.Description ?? string.Empty, parameter.Required));
                }
            }

            foreach (var simulationEvent in member.GetCustomAttributes<MSimulationEventAttribute>(inherit: true))
            {
                if (!events.Contains(simulationEvent.Type))
                {
                    events.Add(simulationEvent.Type);
                }
            }
        }

        var description = new MMUDescription(
            Name: attribute.Name,
            ID: CreateID(attribute, mmuType),
            AssemblyName: assemblyFileName ?? mmuType.Assembly.GetName().Name + ".dll",
            MotionType: attribute.MotionType,
            Language: CSharpLanguage,
            Author: attribute.Author,
            Version: attribute.Version);

        if (!string.IsNullOrEmpty(attribute.ShortDescription))
        {
            description.ShortDescription = attribute.ShortDescription;
        }

        if (!string.IsNullOrEmpty(attribute.LongDescription))
        {
            description.LongDescription = attribute.LongDescription;
        }

        if (!string.IsNullOrEmpty(attribute.Vendor))
        {
            description.Vendor = attribute.Vendor;
        }

        if (!string.IsNullOrEmpty(attribute.VendorDomain))
        {
            description.VendorDomain = attribute.VendorDomain;
        }

        if (!string.IsNullOrEmpty(attribute.SubMotionType))
        {
            description.Properties = new Dictionary<string, string>(StringComparer.Ordinal) { ["SubMotionType"] = attribute.SubMotionType };
        }

        if (parameters.Count > 0)
        {
            description.Parameters = parameters;
        }

        if (events.Count > 0)
        {
            description.Events = events;
        }

        var dependencies = mmuType.GetCustomAttributes<MDependencyAttribute>(inherit: false)
            .Select(d => new MDependency(d.ID, d.Type, ToVersion(d.MinVersion), ToVersion(d.MaxVersion)) { Name = d.Name })
            .ToList();
        if (dependencies.Count > 0)
        {
            description.Dependencies = dependencies;
        }

        return description;
    }

    /// <summary>
    /// The MMU's ID in the paper's form <c>vendor-domain-or-email:Name/Version</c>: the attribute's explicit
    /// <see cref="MMUDescriptionAttribute.ID"/> if set; else its <see cref="MMUDescriptionAttribute.VendorDomain"/>;
    /// else the author's e-mail address if the author contains one; else the MMU's assembly name.
    /// Never a fresh GUID, so rebuilding the MMU keeps its identity.
    /// </summary>
    public static string CreateID(MMUDescriptionAttribute attribute, Type mmuType)
    {
        ArgumentNullException.ThrowIfNull(attribute);
        ArgumentNullException.ThrowIfNull(mmuType);
        if (!string.IsNullOrWhiteSpace(attribute.ID))
        {
            return attribute.ID.Trim();
        }

        var prefix = attribute.VendorDomain?.Trim();
        if (string.IsNullOrEmpty(prefix))
        {
            prefix = (attribute.Author ?? string.Empty)
                .Split(new[] { ' ', '<', '>', '(', ')', ',', ';' }, StringSplitOptions.RemoveEmptyEntries)
                .FirstOrDefault(part => part.Contains('@', StringComparison.Ordinal));
        }

        if (string.IsNullOrEmpty(prefix))
        {
            prefix = mmuType.Assembly.GetName().Name;
        }

        return $"{prefix}:{attribute.Name?.Trim()}/{attribute.Version?.Trim()}";
    }

    private static MVersion ToVersion(float value)
    {
        // "1.2" means major 1, minor 2: read the decimal digits as written, not as a binary fraction.
        var text = value.ToString("0.###", CultureInfo.InvariantCulture);
        var parts = text.Split('.');
        var version = new MVersion(short.Parse(parts[0], CultureInfo.InvariantCulture));
        if (parts.Length > 1)
        {
            version.Minor = short.Parse(parts[1], CultureInfo.InvariantCulture);
        }

        return version;
    }
}
