using System.Reflection;

namespace MMI.Templates.Tests.Support;

/// <summary>
/// Runs the <c>mmi</c> command line in this process through its entry point, as a user's shell would run it, with
/// its console output captured.
/// </summary>
/// <remarks>
/// The command-line builder is internal to the Cli project; the entry point is the public way in. Console output is
/// process-wide, so callers must not run two of these at once (the tests of this assembly run one at a time).
/// </remarks>
internal static class MmiCli
{
    private static readonly SemaphoreSlim Gate = new(1, 1);

    public static async Task<(int Exit, string Output)> InvokeAsync(params string[] args)
    {
        var entry = Assembly.Load(new AssemblyName("mmi")).EntryPoint
            ?? throw new InvalidOperationException("The mmi assembly has no entry point.");
        await Gate.WaitAsync();
        var output = new StringWriter();
        var (stdout, stderr) = (Console.Out, Console.Error);
        try
        {
            Console.SetOut(output);
            Console.SetError(output);
            var returned = entry.Invoke(null, [args]);
            var exit = returned switch
            {
                Task<int> task => await task,
                int code => code,
                _ => throw new InvalidOperationException($"mmi's entry point returned {returned?.GetType().Name ?? "nothing"}."),
            };
            return (exit, output.ToString().Replace("\r\n", "\n"));
        }
        finally
        {
            Console.SetOut(stdout);
            Console.SetError(stderr);
            Gate.Release();
        }
    }
}
