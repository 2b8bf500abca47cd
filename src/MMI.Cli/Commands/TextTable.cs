using System.Text;

namespace MMICli.Commands;

/// <summary>
/// A plain, column-aligned text table. Written here rather than with Spectre.Console because its output must not
/// depend on the terminal's width: the snapshot tests compare it byte for byte, and people pipe it into files.
/// </summary>
internal static class TextTable
{
    public static string Render(IReadOnlyList<string> headers, IEnumerable<IReadOnlyList<string>> rows, string indent = "  ")
    {
        var all = new List<IReadOnlyList<string>> { headers };
        all.AddRange(rows);
        var widths = Enumerable.Range(0, headers.Count).Select(c => all.Max(r => r[c].Length)).ToArray();
        var text = new StringBuilder();
        for (var r = 0; r < all.Count; r++)
        {
            var line = string.Join("  ", all[r].Select((cell, c) => c == headers.Count - 1 ? cell : cell.PadRight(widths[c])));
            text.Append(indent).Append(line.TrimEnd()).Append('\n');
            if (r == 0)
            {
                // The last column is left ragged, so its rule only spans the header.
                text.Append(indent).Append(string.Join("  ", widths.Select((w, c) => new string('-', c == headers.Count - 1 ? headers[c].Length : w)))).Append('\n');
            }
        }

        return text.ToString();
    }
}
