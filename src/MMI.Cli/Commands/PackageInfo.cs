using System.Globalization;
using System.Text;
using MMIHosting.CommandLine;
using MMIPackaging;

namespace MMICli.Commands;

/// <summary><c>mmi info</c>: what an MMU package declares and holds, for a person deciding whether to use it.</summary>
internal static class PackageInfo
{
    public static string Render(MmuPackage package)
    {
        var d = package.Description;
        var text = new StringBuilder();
        text.Append(CultureInfo.InvariantCulture, $"{d.Name} ({d.ID})\n");
        Field(text, "Version", d.Version);
        Field(text, "Motion type", d.MotionType);
        Field(text, "Language", d.Language);
        Field(text, "Author", d.Author);
        Field(text, "Vendor", d.VendorDomain);
        Field(text, "Assembly", d.AssemblyName);
        Field(text, "Package", $"{(package.IsZip ? "zip" : "folder")}, {(package.Layout == MmuPackageLayout.Flat ? "flat" : $"root folder '{package.RootFolderName}'")}");
        Field(text, "Summary", d.ShortDescription);
        Field(text, "Description", d.LongDescription);
        if (d.Properties is { Count: > 0 } properties)
        {
            Field(text, "Properties", string.Join(", ", properties.OrderBy(p => p.Key, StringComparer.Ordinal).Select(p => $"{p.Key}={p.Value}")));
        }

        text.Append('\n');
        var parameters = d.Parameters ?? [];
        text.Append(CultureInfo.InvariantCulture, $"Parameters ({parameters.Count})\n");
        if (parameters.Count > 0)
        {
            text.Append(TextTable.Render(["Name", "Type", "Required", "Description"], parameters.Select(p => (IReadOnlyList<string>)[p.Name ?? "", p.Type ?? "", p.Required ? "yes" : "no", p.Description ?? ""])));
        }

        if (d.SceneParameters is { Count: > 0 } sceneParameters)
        {
            text.Append('\n').Append(CultureInfo.InvariantCulture, $"Scene parameters ({sceneParameters.Count})\n");
            text.Append(TextTable.Render(["Name", "Type", "Required", "Description"], sceneParameters.Select(p => (IReadOnlyList<string>)[p.Name ?? "", p.Type ?? "", p.Required ? "yes" : "no", p.Description ?? ""])));
        }

        text.Append('\n');
        var events = d.Events ?? [];
        text.Append(CultureInfo.InvariantCulture, $"Events ({events.Count})\n");
        if (events.Count > 0)
        {
            text.Append("  ").Append(string.Join(", ", events)).Append('\n');
        }

        text.Append('\n').Append(CultureInfo.InvariantCulture, $"Files ({package.Files.Count})\n");
        var media = package.MediaFiles.ToDictionary(f => f.RelativePath, f => f.MediaKind, StringComparer.Ordinal);
        text.Append(TextTable.Render(["Path", "Bytes", "Kind"], package.Files.Select(f => (IReadOnlyList<string>)
            [f.RelativePath, f.Length.ToString(CultureInfo.InvariantCulture), Kind(package, f, media)])));
        foreach (var warning in package.Validation.Warnings)
        {
            text.Append('\n').Append(warning.ToString()).Append('\n');
        }

        return text.ToString();
    }

    private static string Kind(MmuPackage package, MmuPackageFile file, Dictionary<string, MmuMediaKind?> media) =>
        file == package.DescriptionFile ? "manifest"
        : file == package.AssemblyFile ? "MMU assembly"
        : media.TryGetValue(file.RelativePath, out var kind) && kind is { } k ? k.ToString().ToLowerInvariant()
        : "";

    private static void Field(StringBuilder text, string name, string? value)
    {
        if (!string.IsNullOrWhiteSpace(value))
        {
            text.Append("  ").Append((name + ":").PadRight(14)).Append(value).Append('\n');
        }
    }
}
