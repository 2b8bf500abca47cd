using MMICSharp.Manifests;
using MMIPackaging.Manifests;
using MMIStandard;
using Newtonsoft.Json.Linq;

namespace MMILauncher.Environment;

/// <summary>Whether an executable is an adapter (gets the MMU folder) or a service.</summary>
internal enum ExecutableKind
{
    Adapter,
    Service,
}

/// <summary>
/// One adapter or service of the environment: its <c>description.json</c> (<see cref="MExecutableDescription"/>) and
/// how to start it.
/// </summary>
/// <remarks>
/// <see cref="MExecutableDescription"/> has no properties field, so the interpreter of a script is named by an extra
/// JSON member the IDL struct ignores — <c>"Properties": { "Interpreter": "python3", "InterpreterArguments": "-u" }</c>
/// — or, without one, inferred from the extension (<c>.py</c> → python3, <c>.sh</c> → bash, <c>.js</c> → node).
/// A <c>.dll</c> runs with <c>dotnet</c>; a MOSIM <c>.exe</c> with a <c>.dll</c> beside it runs that dll with
/// <c>dotnet</c>; anything else is executed directly.
/// </remarks>
internal sealed record ExecutableEntry(ExecutableKind Kind, string Folder, MExecutableDescription Description, string FileName, IReadOnlyList<string> LeadingArguments)
{
    public string Name => Description.Name;

    /// <summary>Reads every <c>*/description.json</c> of <paramref name="folder"/>; broken ones are returned as problems, the rest as entries.</summary>
    public static (IReadOnlyList<ExecutableEntry> Entries, IReadOnlyList<string> Problems) Discover(string folder, ExecutableKind kind)
    {
        var entries = new List<ExecutableEntry>();
        var problems = new List<string>();
        if (!Directory.Exists(folder))
        {
            return (entries, problems);
        }

        foreach (var sub in Directory.EnumerateDirectories(folder).Order(StringComparer.Ordinal))
        {
            var manifest = Path.Combine(sub, Manifest.FileName);
            if (!File.Exists(manifest))
            {
                continue;
            }

            try
            {
                entries.Add(Read(sub, kind));
            }
            catch (Exception e) when (e is ManifestException or InvalidDataException or IOException or Newtonsoft.Json.JsonException)
            {
                problems.Add($"{manifest}: {e.Message}");
            }
        }

        return (entries, problems);
    }

    /// <summary>Reads one executable's folder.</summary>
    /// <exception cref="ManifestException">description.json is not valid.</exception>
    /// <exception cref="InvalidDataException">It is valid JSON but names no runnable file.</exception>
    public static ExecutableEntry Read(string folder, ExecutableKind kind)
    {
        var manifest = Path.Combine(folder, Manifest.FileName);
        var description = Manifest.ReadExecutableDescription(manifest);
        // The paper asks for a file extension, but a native Linux executable has none; the launcher runs it all the same.
        var errors = ManifestValidator.Validate(description).Errors
            .Where(e => e.Rule != ManifestRule.FileNameWithoutExtension)
            .ToArray();
        if (errors.Length > 0)
        {
            throw new InvalidDataException(string.Join("; ", errors.Select(e => e.ToString())));
        }

        var properties = ReadExtraProperties(manifest);
        var executable = Path.GetFullPath(Path.Combine(folder, description.ExecutableName));
        if (!executable.StartsWith(Path.GetFullPath(folder), StringComparison.Ordinal))
        {
            throw new InvalidDataException($"ExecutableName '{description.ExecutableName}' points outside {folder}.");
        }

        var (file, leading) = ResolveCommand(executable, properties);
        return new ExecutableEntry(kind, Path.GetFullPath(folder), description, file, leading);
    }

    private static Dictionary<string, string> ReadExtraProperties(string manifest)
    {
        var json = JObject.Parse(File.ReadAllText(manifest));
        return json["Properties"] is JObject properties
            ? properties.Properties().ToDictionary(p => p.Name, p => p.Value.ToString(), StringComparer.OrdinalIgnoreCase)
            : new Dictionary<string, string>(StringComparer.OrdinalIgnoreCase);
    }

    private static (string File, IReadOnlyList<string> Leading) ResolveCommand(string executable, Dictionary<string, string> properties)
    {
        var extraArguments = properties.TryGetValue("InterpreterArguments", out var args) ? args.Split(' ', StringSplitOptions.RemoveEmptyEntries) : [];
        if (properties.TryGetValue("Interpreter", out var interpreter) && interpreter.Length > 0)
        {
            return Require(executable, interpreter, [.. extraArguments, executable]);
        }

        var extension = Path.GetExtension(executable).ToLowerInvariant();
        var siblingDll = Path.ChangeExtension(executable, ".dll");
        return extension switch
        {
            ".dll" => Require(executable, "dotnet", [executable]),
            ".exe" when !OperatingSystem.IsWindows() && File.Exists(siblingDll) => Require(siblingDll, "dotnet", [siblingDll]),
            ".py" => Require(executable, "python3", [.. extraArguments, executable]),
            ".sh" => Require(executable, "bash", [executable]),
            ".js" => Require(executable, "node", [executable]),
            _ => Require(executable, executable, []),
        };
    }

    private static (string, IReadOnlyList<string>) Require(string executable, string file, IReadOnlyList<string> leading)
    {
        if (!File.Exists(executable))
        {
            throw new InvalidDataException($"the executable '{executable}' does not exist.");
        }

        return (file, leading);
    }
}
