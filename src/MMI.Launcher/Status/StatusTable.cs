using System.Text;
using MMIHosting.CommandLine;
using Newtonsoft.Json;
using Newtonsoft.Json.Serialization;

namespace MMILauncher.Status;

/// <summary>Renders a <see cref="StatusSnapshot"/> as the text table people read, or as JSON for tools.</summary>
internal static class StatusTable
{
    private static readonly JsonSerializerSettings Json = new()
    {
        Formatting = Formatting.Indented,
        ContractResolver = new DefaultContractResolver { NamingStrategy = new CamelCaseNamingStrategy() },
    };

    public static string Render(StatusSnapshot snapshot)
    {
        var text = new StringBuilder();
        text.Append("MMI register ").Append(snapshot.Register).Append('\n');
        text.Append('\n');
        AppendTable(text, ["KIND", "NAME", "ADDRESS", "STATE", "RESTARTS"],
            snapshot.Executables.Select(e => new[] { e.Kind, e.Name, e.Address, e.State, e.Restarts }).ToArray(),
            "no adapters or services");
        text.Append('\n');
        AppendTable(text, ["MMU", "ID", "MOTION TYPE", "ADAPTERS"],
            snapshot.Mmus.Select(m => new[] { m.Name, m.Id, m.MotionType, m.Adapters.Count == 0 ? "-" : string.Join(", ", m.Adapters) }).ToArray(),
            "no MMUs available");
        if (snapshot.Problems.Count > 0)
        {
            text.Append('\n').Append("Problems:\n");
            foreach (var problem in snapshot.Problems)
            {
                text.Append("  ! ").Append(problem).Append('\n');
            }
        }

        return text.ToString();
    }

    public static string RenderJson(StatusSnapshot snapshot) => JsonConvert.SerializeObject(snapshot, Json).Replace("\r\n", "\n", StringComparison.Ordinal) + "\n";

    private static void AppendTable(StringBuilder text, string[] headers, string[][] rows, string empty)
    {
        if (rows.Length == 0)
        {
            text.Append("  (").Append(empty).Append(")\n");
            return;
        }

        text.Append(TextTable.Render(headers, rows, headerRule: false));
    }
}
