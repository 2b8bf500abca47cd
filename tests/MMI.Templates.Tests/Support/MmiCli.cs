using System.CommandLine;
using MMICli;

namespace MMI.Templates.Tests.Support;

/// <summary>
/// Runs the <c>mmi</c> command line in this process, as tests/MMI.Cli.Tests does, with its output captured through the
/// invocation's own writers (no process-wide console redirection).
/// </summary>
internal static class MmiCli
{
    public static async Task<(int Exit, string Output)> InvokeAsync(params string[] args)
    {
        var output = new StringWriter();
        var exit = await CliCommandLine.Build().Parse(args).InvokeAsync(new InvocationConfiguration { Output = output, Error = output });
        return (exit, output.ToString().Replace("\r\n", "\n"));
    }
}
