using System.Text;

namespace MMIHosting.CommandLine;

/// <summary>
/// The plain, column-aligned text tables of every MMI.NET command (<c>mmi info</c>, the launcher's status). Written
/// here rather than with Spectre.Console because the output must not depend on the terminal's width: snapshot tests
/// compare it byte for byte, and people pipe it into files.
/// </summary>
public static class TextTable
{
    /// <summary>Renders a table: columns padded to their widest cell and two spaces apart, the last one left ragged.</summary>
    /// <param name="headers">The column headers.</param>
    /// <param name="rows">The rows, one cell per header.</param>
    /// <param name="indent">What every line starts with. Defaults to two spaces.</param>
    /// <param name="headerRule">Whether a line of dashes follows the headers. Defaults to true.</param>
    /// <returns>The lines, each ending in <c>\n</c>.</returns>
    public static string Render(IReadOnlyList<string> headers, IEnumerable<IReadOnlyList<string>> rows, string indent = "  ", bool headerRule = true)
    {
        ArgumentNullException.ThrowIfNull(headers);
        ArgumentNullException.ThrowIfNull(rows);
        var all = new List<IReadOnlyList<string>> { headers };
        all.AddRange(rows);
        var widths = Enumerable.Range(0, headers.Count).Select(c => all.Max(r => r[c].Length)).ToArray();
        var text = new StringBuilder();
        for (var r = 0; r < all.Count; r++)
        {
            var line = string.Join("  ", all[r].Select((cell, c) => c == headers.Count - 1 ? cell : cell.PadRight(widths[c])));
            text.Append(indent).Append(line.TrimEnd()).Append('\n');
            if (r == 0 && headerRule)
            {
                // The last column is left ragged, so its rule only spans the header.
                text.Append(indent).Append(string.Join("  ", widths.Select((w, c) => new string('-', c == headers.Count - 1 ? headers[c].Length : w)))).Append('\n');
            }
        }

        return text.ToString();
    }
}
