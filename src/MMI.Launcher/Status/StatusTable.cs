using System.Text;
using System.Text.Json;

namespace MMILauncher.Status;

/// <summary>Renders a <see cref="StatusSnapshot"/> as the text table people read, or as JSON for tools.</summary>
internal static class StatusTable
{
    private static readonly JsonSerializerOptions Json = new() { WriteIndented = true, PropertyNamingPolicy = JsonNamingPolicy.CamelCase };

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

    public static string RenderJson(StatusSnapshot snapshot) => JsonSerializer.Serialize(snapshot, Json) + "\n";

    private static void AppendTable(StringBuilder text, string[] headers, string[][] rows, string empty)
    {
        if (rows.Length == 0)
        {
            text.Append("  (").Append(empty).Append(")\n");
            return;
        }

        var widths = headers.Select((h, i) => Math.Max(h.Length, rows.Max(r => r[i].Length))).ToArray();
        AppendRow(text, headers, widths);
        foreach (var row in rows)
        {
            AppendRow(text, row, widths);
        }
    }

    private static void AppendRow(StringBuilder text, string[] cells, int[] widths)
    {
        text.Append("  ");
        for (var i = 0; i < cells.Length; i++)
        {
            text.Append(i == cells.Length - 1 ? cells[i] : cells[i].PadRight(widths[i] + 2));
        }

        text.Append('\n');
    }
}
