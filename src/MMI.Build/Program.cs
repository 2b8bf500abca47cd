using System.CommandLine;
using MMIPackaging.Build;

// The build tool behind MMI.Build.targets: `package` lays out an MMU package from a build (description.json from the
// attributes or a checked hand-written one, the files, the zip). Exit code 0 on success, 1 when an error was reported.
var root = new RootCommand("MMI.Build: turns a built MMU project into an MMU package (run by MMI.Build.targets).");
var assembly = new Argument<string>("assembly") { Description = "The built MMU dll in the project's output folder." };
var packageDir = new Option<string>("--package-dir") { Description = "The package folder to lay out (emptied first).", Required = true };
var description = new Option<string?>("--description") { Description = "A hand-written description.json to check and use instead of the attributes." };
var className = new Option<string?>("--class") { Description = "Full name of the MMU class, when the assembly holds several." };
var zip = new Option<string?>("--zip") { Description = "Also write the package as this deterministic zip." };
var includeContract = new Option<bool>("--include-contract-assemblies") { Description = "Keep MMIStandard, MMICSharp, Thrift and their dependencies (only for a test fixture that must be refused)." };
var excludeList = new Option<string?>("--exclude-list") { Description = "A file naming output files (one relative path per line) to leave out: those of the NuGet packages the host provides." };
var package = new Command("package", "Lay out the MMU package folder (paper Fig. 1) from the build output, with description.json, and optionally zip it.")
{
    assembly, packageDir, description, className, zip, includeContract, excludeList,
};
package.SetAction(parse =>
{
    var list = parse.GetValue(excludeList);
    var excluded = list is { Length: > 0 } && File.Exists(list) ? File.ReadAllLines(list).Where(l => l.Trim().Length > 0).ToArray() : [];
    var request = new PackageRequest(parse.GetValue(assembly)!, parse.GetValue(packageDir)!, parse.GetValue(description), parse.GetValue(className), parse.GetValue(zip), parse.GetValue(includeContract), excluded);
    return MmuPackageBuilder.Build(request, new BuildDiagnostics(Console.Out)) ? 0 : 1;
});
root.Subcommands.Add(package);
return root.Parse(args).Invoke();
