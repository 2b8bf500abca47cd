using MMILauncher.Environment;

namespace MMI.Launcher.Tests.Environment;

public sealed class ExecutableEntryTests : IDisposable
{
    private readonly string _root = Path.Combine(Path.GetTempPath(), "mmi-launcher-tests", Guid.NewGuid().ToString("N"));

    public ExecutableEntryTests() => Directory.CreateDirectory(_root);

    public void Dispose() => Directory.Delete(_root, recursive: true);

    private string Executable(string name, string executableName, string? properties = null, bool createFile = true)
    {
        var folder = Path.Combine(_root, name);
        Directory.CreateDirectory(folder);
        var extra = properties == null ? "" : $", \"Properties\": {properties}";
        File.WriteAllText(Path.Combine(folder, "description.json"),
            $$"""{ "Name": "{{name}}", "ID": "test:{{name}}/1", "Language": "C#", "ExecutableName": "{{executableName}}", "Author": "t", "Version": "1"{{extra}} }""");
        if (createFile)
        {
            File.WriteAllText(Path.Combine(folder, executableName), "");
        }

        return folder;
    }

    [Fact]
    public void A_dotnet_dll_runs_with_dotnet()
    {
        var entry = ExecutableEntry.Read(Executable("Adapter", "MyAdapter.dll"), ExecutableKind.Adapter);
        Assert.Equal("dotnet", entry.FileName);
        Assert.Equal([Path.Combine(_root, "Adapter", "MyAdapter.dll")], entry.LeadingArguments);
    }

    [Fact]
    public void A_mosim_exe_with_a_dll_beside_it_runs_the_dll_on_unix()
    {
        var folder = Executable("Mosim", "MMIAdapterCSharp.exe");
        File.WriteAllText(Path.Combine(folder, "MMIAdapterCSharp.dll"), "");
        var entry = ExecutableEntry.Read(folder, ExecutableKind.Adapter);
        Assert.Equal(OperatingSystem.IsWindows() ? Path.Combine(folder, "MMIAdapterCSharp.exe") : "dotnet", entry.FileName);
    }

    [Fact]
    public void A_script_runs_with_the_interpreter_its_properties_name_or_its_extension_implies()
    {
        var named = ExecutableEntry.Read(Executable("PyAdapter", "adapter.py", """{ "Interpreter": "/usr/bin/python3", "InterpreterArguments": "-u -B" }"""), ExecutableKind.Adapter);
        Assert.Equal("/usr/bin/python3", named.FileName);
        Assert.Equal(["-u", "-B", Path.Combine(_root, "PyAdapter", "adapter.py")], named.LeadingArguments);

        Assert.Equal("python3", ExecutableEntry.Read(Executable("Py2", "main.py"), ExecutableKind.Service).FileName);
        Assert.Equal("bash", ExecutableEntry.Read(Executable("Sh", "run.sh"), ExecutableKind.Service).FileName);
        var native = ExecutableEntry.Read(Executable("Native", "service-bin"), ExecutableKind.Service);
        Assert.Equal(Path.Combine(_root, "Native", "service-bin"), native.FileName);
        Assert.Empty(native.LeadingArguments);
    }

    [Fact]
    public void Broken_descriptions_are_reported_and_the_rest_are_found()
    {
        Executable("Good", "good.dll");
        Executable("MissingExe", "missing.dll", createFile: false);
        Executable("Escapes", "../outside.dll", createFile: false);
        Directory.CreateDirectory(Path.Combine(_root, "BadJson"));
        File.WriteAllText(Path.Combine(_root, "BadJson", "description.json"), "{ \"Name\": ");
        Directory.CreateDirectory(Path.Combine(_root, "NoManifest"));

        var (entries, problems) = ExecutableEntry.Discover(_root, ExecutableKind.Adapter);
        Assert.Equal(["Good"], entries.Select(e => e.Name), StringComparer.Ordinal);
        Assert.Equal(3, problems.Count);
        Assert.Contains(problems, p => p.Contains("BadJson") && p.Contains("description.json"));
        Assert.Contains(problems, p => p.Contains("missing.dll") && p.Contains("does not exist"));
        Assert.Contains(problems, p => p.Contains("outside"));
    }
}
