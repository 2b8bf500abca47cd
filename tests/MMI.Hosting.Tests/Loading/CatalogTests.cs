using System.Runtime.CompilerServices;
using MMI.Hosting.Tests.Support;
using MMI.Tests;
using MMIHosting.Loading;
using MMIStandard;

namespace MMI.Hosting.Tests.Loading;

/// <summary>The loader against real MMU packages built by the test build (DotNetCorePlugins-style fixtures).</summary>
public sealed class CatalogTests
{
    private const string Session = "scene:avatar";

    [Fact]
    public async Task Two_mmus_use_two_versions_of_one_library_side_by_side()
    {
        await using var adapter = RunningAdapter.StartWith(FixturePackages.UsesLibV1, FixturePackages.UsesLibV2);
        var client = await adapter.ConnectAsync();
        var v1 = FixturePackages.IdOf(FixturePackages.UsesLibV1);
        var v2 = FixturePackages.IdOf(FixturePackages.UsesLibV2);
        await client.CreateSession(Session);
        Assert.Equal(2, (await client.LoadMMUs([v1, v2], Session)).Count);

        var one = await client.ExecuteFunction("libVersion", [], v1, Session);
        var two = await client.ExecuteFunction("libVersion", [], v2, Session);
        Assert.Equal(("one", "1.0.0.0"), (one["text"], one["assemblyVersion"]));
        Assert.Equal(("two", "2.0.0.0"), (two["text"], two["assemblyVersion"]));
    }

    [Fact]
    public async Task A_private_dependency_and_a_nuget_package_resolve_from_the_mmus_own_folder()
    {
        await using var adapter = RunningAdapter.StartWith(FixturePackages.PrivateDependency);
        var client = await adapter.ConnectAsync();
        var id = FixturePackages.IdOf(FixturePackages.PrivateDependency);
        await client.CreateSession(Session);
        await client.LoadMMUs([id], Session);
        var result = await client.ExecuteFunction("greet", new(StringComparer.Ordinal) { ["name"] = "adapter" }, id, Session);
        Assert.Equal("hello adapter from the private library", result["greeting"]);
        var shadow = adapter.Host.Catalog.FindById(id)!.LoadedFrom;
        Assert.StartsWith(shadow, result["csvHelperLocation"]);
    }

    [Fact]
    public void Broken_packages_are_reported_and_every_other_mmu_still_loads()
    {
        using var root = FixturePackages.CreateRoot(FixturePackages.Scripted, FixturePackages.ThrowingConstructor, FixturePackages.BundlesContract);
        root.AddFolder("BadJson", new Dictionary<string, string>(StringComparer.Ordinal) { ["description.json"] = "{ \"Name\": \"Bad\", " });
        var missingDll = root.AddPackage(FixturePackages.Scripted, "MissingDll");
        File.Delete(Path.Combine(missingDll, "MmiFixture.Scripted.dll"));
        var noClass = root.AddPackage(FixturePackages.PrivateDependency, "NoMmuClass");
        File.WriteAllText(Path.Combine(noClass, "description.json"), File.ReadAllText(Path.Combine(noClass, "description.json"))
            .Replace("MmiFixture.PrivateDependency.dll", "MmiFixture.PrivateLib.dll").Replace("PrivateDependency/1.0", "NoMmuClass/1.0"));
        root.AddFolder("PythonMmu", new Dictionary<string, string>(StringComparer.Ordinal)
        {
            ["description.json"] = """{"Name":"Py","ID":"fixtures.mmi.net:Py/1.0","AssemblyName":"py_mmu.py","MotionType":"Test/Py","Language":"Python","Author":"t","Version":"1.0"}""",
            ["py_mmu.py"] = "print('hello')",
        });
        root.AddFolder("NotAPackage", new Dictionary<string, string>(StringComparer.Ordinal) { ["readme.txt"] = "no manifest here" });

        using var catalog = new MmuCatalog([root.Path], Path.Combine(root.Path, "..", Guid.NewGuid().ToString("N")), Microsoft.Extensions.Logging.Abstractions.NullLogger.Instance);
        catalog.Rescan();

        Assert.Equal([FixturePackages.ScriptedId], catalog.Loaded.Select(m => m.ID), StringComparer.Ordinal);
        var problems = catalog.Problems.ToDictionary(p => Path.GetFileName(p.PackagePath), StringComparer.Ordinal);
        Assert.Equal(["BadJson", "BundlesContract", "MissingDll", "NoMmuClass", "PythonMmu", "ThrowingConstructor"], problems.Keys.Order(StringComparer.Ordinal), StringComparer.Ordinal);
        Assert.Contains("fixture constructor always throws", problems["ThrowingConstructor"].Reason);
        Assert.Contains("MMICSharp.dll", problems["BundlesContract"].Reason);
        Assert.Contains("MmiFixture.Scripted.dll", problems["MissingDll"].Reason);
        Assert.Contains("no MMU class", problems["NoMmuClass"].Reason);
        Assert.Contains("description.json", problems["BadJson"].Reason);
        Assert.Equal(PackageProblemKind.Skipped, problems["PythonMmu"].Kind);
        Assert.Contains("Python", problems["PythonMmu"].Reason);
        Assert.All(problems.Where(p => !string.Equals(p.Key, "PythonMmu", StringComparison.Ordinal)), p => Assert.Equal(PackageProblemKind.Broken, p.Value.Kind));
        Assert.Equal(
            new Dictionary<string, PackageProblemCode>(StringComparer.Ordinal)
            {
                ["BadJson"] = PackageProblemCode.InvalidPackage,
                ["BundlesContract"] = PackageProblemCode.InvalidPackage,
                ["MissingDll"] = PackageProblemCode.InvalidPackage,
                ["NoMmuClass"] = PackageProblemCode.NoMmuClass,
                ["PythonMmu"] = PackageProblemCode.LanguageNotServed,
                ["ThrowingConstructor"] = PackageProblemCode.ConstructorFailed,
            },
            problems.ToDictionary(p => p.Key, p => p.Value.Code, StringComparer.Ordinal));
    }

    [Fact]
    public async Task Broken_packages_show_in_GetStatus()
    {
        await using var adapter = RunningAdapter.StartWith(FixturePackages.Scripted, FixturePackages.ThrowingConstructor);
        var status = await (await adapter.ConnectAsync()).GetStatus();
        Assert.Equal("1", status["Broken packages"]);
        var entry = Assert.Single(status, s => s.Key.StartsWith("Broken ", StringComparison.Ordinal) && s.Key.EndsWith("ThrowingConstructor", StringComparison.Ordinal));
        Assert.Contains("constructor threw", entry.Value);
    }

    [Fact]
    public async Task A_zip_package_loads_like_a_folder()
    {
        var root = new TempRoot();
        root.AddZip(FixturePackages.Scripted, "scripted-package");
        await using var adapter = RunningAdapter.Start(root);
        var client = await adapter.ConnectAsync();
        Assert.Equal([FixturePackages.ScriptedId], (await client.GetLoadableMMUs()).Select(d => d.ID), StringComparer.Ordinal);
        await Sessions.OpenAsync(client, Session, FixturePackages.ScriptedId);
    }

    [Fact]
    public async Task Rescan_adds_and_removes_packages_without_a_restart()
    {
        await using var adapter = RunningAdapter.StartWith(FixturePackages.Scripted);
        var client = await adapter.ConnectAsync();
        var v1 = FixturePackages.IdOf(FixturePackages.UsesLibV1);
        adapter.Root!.AddPackage(FixturePackages.UsesLibV1);
        Assert.True(adapter.Host.Rescan());
        Assert.Contains(v1, (await client.GetLoadableMMUs()).Select(d => d.ID), StringComparer.Ordinal);

        Directory.Delete(Path.Combine(adapter.Root.Path, FixturePackages.UsesLibV1), recursive: true);
        Assert.True(adapter.Host.Rescan());
        Assert.DoesNotContain(v1, (await client.GetLoadableMMUs()).Select(d => d.ID), StringComparer.Ordinal);
        Assert.False(adapter.Host.Rescan());
    }

    [Fact]
    public async Task The_watcher_notices_a_new_package()
    {
        var root = new TempRoot();
        await using var adapter = RunningAdapter.Start(root);
        var client = await adapter.ConnectAsync();
        Assert.Empty(await client.GetLoadableMMUs());
        root.AddPackage(FixturePackages.Scripted);
        await Eventually.HoldsAsync(async () => (await client.GetLoadableMMUs()).Count > 0, TimeSpan.FromSeconds(20), "the adapter offers the new package");

        Assert.Equal([FixturePackages.ScriptedId], (await client.GetLoadableMMUs()).Select(d => d.ID), StringComparer.Ordinal);
    }

    [Fact]
    public async Task A_replaced_package_keeps_serving_old_sessions_and_unloads_when_they_close()
    {
        await using var adapter = RunningAdapter.StartWith(FixturePackages.Scripted);
        var client = await adapter.ConnectAsync();
        var id = FixturePackages.ScriptedId;
        await Sessions.OpenAsync(client, "old:avatar", id);
        var old = adapter.Host.Catalog.FindById(id)!;

        // Replace: same package, touched files (a rebuilt MMU).
        var package = Path.Combine(adapter.Root!.Path, FixturePackages.Scripted);
        File.SetLastWriteTimeUtc(Path.Combine(package, "MmiFixture.Scripted.dll"), DateTime.UtcNow.AddMinutes(1));
        Assert.True(adapter.Host.Rescan());
        var replacement = adapter.Host.Catalog.FindById(id)!;
        Assert.NotSame(old, replacement);
        Assert.True(old.IsRetired);
        Assert.False(old.IsUnloaded);

        await Sessions.OpenAsync(client, "new:avatar", id);
        Assert.Equal("0", (await client.ExecuteFunction("describe", [], id, "old:avatar"))["step"]);
        Assert.Equal(1, old.InstanceCount);
        Assert.Equal(1, replacement.InstanceCount);

        await client.CloseSession("old:avatar");
        Assert.True(old.IsUnloaded);
        var context = old.ContextReference;
        await Eventually.HoldsAsync(() => IsCollected(context), TimeSpan.FromSeconds(20), "the old load context is collected");
        Assert.True(replacement.ContextReference.IsAlive);
        Assert.Equal("0", (await client.ExecuteFunction("describe", [], id, "new:avatar"))["step"]);
    }

    /// <summary>Collects garbage, then tells whether the object is gone (unloading a context can take a few collections).</summary>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private static bool IsCollected(WeakReference reference)
    {
        GC.Collect();
        GC.WaitForPendingFinalizers();
        return !reference.IsAlive;
    }
}
