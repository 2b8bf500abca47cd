namespace MMILauncher.Status;

/// <summary>
/// Shows the status table while the launcher runs: on a terminal it is redrawn in place every refresh; when output is
/// redirected (a log file, CI) the table is printed again only when it changed, so logs stay readable.
/// </summary>
internal sealed class LiveStatusPrinter
{
    private readonly TextWriter _output;
    private readonly bool _inPlace;
    private string? _last;
    private int _lastLineCount;

    public LiveStatusPrinter(TextWriter output, bool inPlace)
    {
        _output = output;
        _inPlace = inPlace;
    }

    /// <summary>A printer for the console: in place unless standard output is redirected.</summary>
    public static LiveStatusPrinter ForConsole() => new(Console.Out, !Console.IsOutputRedirected);

    public void Show(StatusSnapshot snapshot)
    {
        var text = StatusTable.Render(snapshot);
        if (_inPlace)
        {
            // Up to the first line of the previous table, clear to the end of the screen, draw again.
            var prefix = _lastLineCount > 0 ? $"\u001b[{_lastLineCount}F\u001b[J" : string.Empty;
            _output.Write(prefix + text);
            _lastLineCount = text.Count(c => c == '\n');
        }
        else if (!string.Equals(text, _last, StringComparison.Ordinal))
        {
            _output.Write($"--- status {DateTime.Now:HH:mm:ss}\n{text}");
        }

        _output.Flush();
        _last = text;
    }
}
