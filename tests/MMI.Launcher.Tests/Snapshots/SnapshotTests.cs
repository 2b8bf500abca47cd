using System.CommandLine;
using MMILauncher.Hosting;
using MMILauncher.Status;

namespace MMI.Launcher.Tests.Snapshots;

/// <summary>What people read is reviewed like code: the help of every verb and the status table against approved files.</summary>
public sealed class SnapshotTests
{
    [Theory]
    [InlineData("root", new[] { "--help" })]
    [InlineData("run", new[] { "run", "--help" })]
    [InlineData("status", new[] { "status", "--help" })]
    [InlineData("env", new[] { "env", "--help" })]
    [InlineData("env-init", new[] { "env", "init", "--help" })]
    public void Help(string name, string[] args)
    {
        var output = new StringWriter();
        var exit = LauncherCommandLine.Build().Parse(args).Invoke(new InvocationConfiguration { Output = output, Error = output });
        Assert.Equal(0, exit);
        // The root command is named after the running executable: mmi-launcher for users, the test host here.
        Verify("help-" + name, output.ToString().Replace("testhost", "mmi-launcher"));
    }

    [Fact]
    public void Status_table()
    {
        var snapshot = new StatusSnapshot("127.0.0.1:9009",
        [
            new ExecutableStatus("adapter", "CSharpAdapter", "127.0.0.1:8900", "registered", "0"),
            new ExecutableStatus("adapter", "PythonAdapter", "127.0.0.1:8901", "restarting", "2"),
            new ExecutableStatus("service", "IKService", "10.0.0.7:8950", "registered", "-"),
        ],
        [
            new MmuStatus("NodAndShake", "mmi.net:NodAndShake/1.0", "Pose/NodAndShake", ["127.0.0.1:8900"]),
            new MmuStatus("BlendReach", "mmi.net:BlendReach/1.0", "Pose/Reach", ["127.0.0.1:8900", "127.0.0.1:8902"]),
        ],
        ["Adapters/Broken/description.json: line 1, column 3: invalid JSON"]);
        Verify("status-table", StatusTable.Render(snapshot));
        Verify("status-json", StatusTable.RenderJson(snapshot));
        Verify("status-empty", StatusTable.Render(new StatusSnapshot("127.0.0.1:9009", [], [], [])));
    }

    [Fact]
    public void Redirected_output_prints_the_table_only_when_it_changes()
    {
        var output = new StringWriter();
        var printer = new LiveStatusPrinter(output, inPlace: false);
        var one = new StatusSnapshot("r", [new ExecutableStatus("adapter", "A", "h:1", "starting", "0")], [], []);
        printer.Show(one);
        printer.Show(one);
        printer.Show(one with { Executables = [new ExecutableStatus("adapter", "A", "h:1", "registered", "0")] });
        var text = output.ToString();
        Assert.Equal(2, text.Split("--- status").Length - 1);
        Assert.False(text.Contains('\u001b'), "escape codes in redirected output");
    }

    [Fact]
    public void A_terminal_redraws_the_table_in_place()
    {
        var output = new StringWriter();
        var printer = new LiveStatusPrinter(output, inPlace: true);
        var one = new StatusSnapshot("r", [], [], []);
        printer.Show(one);
        printer.Show(one);
        var lines = StatusTable.Render(one).Count(c => c == '\n');
        Assert.True(output.ToString().Contains($"\u001b[{lines}F\u001b[J", StringComparison.Ordinal), "no cursor-up and clear sequence");
    }

    private static void Verify(string name, string actual) => MMI.Tests.ApprovedFiles.Verify("tests/MMI.Launcher.Tests/Snapshots", name, actual);
}
