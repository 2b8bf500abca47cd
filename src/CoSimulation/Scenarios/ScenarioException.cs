namespace MMICoSimulation.Scenarios;

/// <summary>A scenario file that cannot be read or is not valid. The message reads
/// <c>file(line,column): field: problem</c> so editors and people find the spot.</summary>
public sealed class ScenarioException : Exception
{
    /// <summary>Creates the exception.</summary>
    /// <param name="source">File path or source name.</param>
    /// <param name="line">1-based line, 0 when unknown.</param>
    /// <param name="column">1-based column, 0 when unknown.</param>
    /// <param name="field">JSON path of the field, e.g. <c>instructions[1].startCondition</c>; null for the file as a whole.</param>
    /// <param name="problem">What is wrong.</param>
    /// <param name="inner">The underlying error, if any.</param>
    public ScenarioException(string source, int line, int column, string? field, string problem, Exception? inner = null)
        : base(Format(source, line, column, field, problem), inner)
    {
        Source = source;
        Line = line;
        Column = column;
        Field = field;
        Problem = problem;
    }

    /// <summary>File path or source name.</summary>
    public new string Source { get; }

    /// <summary>1-based line, 0 when unknown.</summary>
    public int Line { get; }

    /// <summary>1-based column, 0 when unknown.</summary>
    public int Column { get; }

    /// <summary>JSON path of the offending field, or null.</summary>
    public string? Field { get; }

    /// <summary>What is wrong, without the location.</summary>
    public string Problem { get; }

    private static string Format(string source, int line, int column, string? field, string problem)
    {
        var where = line > 0 ? $"{source}({line},{column})" : source;
        return field is null ? $"{where}: {problem}" : $"{where}: {field}: {problem}";
    }
}
