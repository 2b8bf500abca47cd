namespace MMI.Tests.Wire.Idl;

/// <summary>
/// thrift/*.thrift against MOSIM's IDL, recorded as tables in testdata/mosim-idl/mosim-idl.json: any difference in
/// ids, requiredness, types or names is a potential wire incompatibility.
/// </summary>
public sealed class IdlConformanceTests
{
    private static readonly Lazy<IReadOnlyList<IdlFile>> Spec = new(() =>
        MosimIdlTables.Load(MosimIdlTables.DefaultPath));

    private static readonly Lazy<IReadOnlyList<IdlFile>> Thrift = new(() =>
        Directory.EnumerateFiles(Path.Combine(RepositoryPaths.Root, "thrift"), "*.thrift")
            .OrderBy(p => p, StringComparer.Ordinal)
            .Select(ThriftIdlParser.ParseFile)
            .ToList());

    public static TheoryData<string> ThriftFiles() => new(Thrift.Value.Select(f => f.Name));

    [Fact]
    public void The_spec_and_the_idl_cover_the_same_files()
    {
        Assert.Equal(Spec.Value.Select(f => f.Name).Order(StringComparer.Ordinal), Thrift.Value.Select(f => f.Name).Order(StringComparer.Ordinal));
    }

    [Theory]
    [MemberData(nameof(ThriftFiles))]
    public void Each_idl_file_matches_the_spec(string file)
    {
        var spec = Spec.Value.SingleOrDefault(f => string.Equals(f.Name, file, StringComparison.Ordinal));
        Assert.True(spec != null, $"{file}.thrift has no entry in testdata/mosim-idl/mosim-idl.json.");
        var differences = IdlComparer.Compare(spec!, Thrift.Value.Single(f => string.Equals(f.Name, file, StringComparison.Ordinal)));
        Assert.True(differences.Count == 0, string.Join("\n", differences));
    }

    [Theory]
    [InlineData("spec")]
    [InlineData("idl")]
    public void Totals_are_those_of_the_standard(string source)
    {
        // MOSIM's IDL has 64 structs, 11 enums, 19 services with 136 methods and 11 constants; the totals catch a table
        // lost from the data file or skipped by a parser.
        var files = string.Equals(source, "spec", StringComparison.Ordinal) ? Spec.Value : Thrift.Value;
        Assert.Equal(64, files.Sum(f => f.Structs.Count));
        Assert.Equal(11, files.Sum(f => f.Enums.Count));
        Assert.Equal(19, files.Sum(f => f.Services.Count));
        Assert.Equal(136, files.Sum(f => f.Services.Sum(s => s.Methods.Count)));
        Assert.Equal(11, files.Sum(f => f.Constants.Count));
    }

    [Fact]
    public void The_generated_csharp_has_a_struct_for_every_idl_struct()
    {
        var idlStructs = Thrift.Value.SelectMany(f => f.Structs).Select(s => s.Name).Order(StringComparer.Ordinal);
        var generated = ThriftFields.StandardStructs().Select(t => t.Name).Order(StringComparer.Ordinal);
        Assert.Equal(idlStructs, generated);
    }

    [Fact]
    public void A_difference_is_reported_with_file_item_and_what_differs()
    {
        // The comparison must be able to fail: a changed requiredness, a changed argument type and an extra enum member.
        var mathPath = Path.Combine(RepositoryPaths.Root, "thrift", "math.thrift");
        var text = File.ReadAllText(mathPath).Replace("4: optional string Parent;", "4: required string Parent;", StringComparison.Ordinal);
        Assert.Contains("required string Parent", text, StringComparison.Ordinal);
        var differences = IdlComparer.Compare(Spec.Value.Single(f => string.Equals(f.Name, "math", StringComparison.Ordinal)), ThriftIdlParser.Parse("math", text));
        var difference = Assert.Single(differences);
        Assert.Contains("math.thrift", difference, StringComparison.Ordinal);
        Assert.Contains("struct MTransform", difference, StringComparison.Ordinal);
        Assert.Contains("'4: optional string Parent' in the spec but '4: required string Parent' in the IDL", difference, StringComparison.Ordinal);

        var ajan = File.ReadAllText(Path.Combine(RepositoryPaths.Root, "thrift", "AJAN.thrift"))
            .Replace("2: i32 answer", "2: i64 answer", StringComparison.Ordinal);
        difference = Assert.Single(IdlComparer.Compare(Spec.Value.Single(f => string.Equals(f.Name, "AJAN", StringComparison.Ordinal)), ThriftIdlParser.Parse("AJAN", ajan)));
        Assert.Contains("AJAN.thrift: service MAJANService.ReceiveAsync: argument #2", difference, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("""{"files": [{"file": "math.thrift", "structs": [{"name": "MVector3", "fields": [[1, "double", "X"]]}], "enums": [], "services": [], "constants": []}]}""", "expected 4 entries")]
    [InlineData("""{"files": [{"file": "math.thrift", "structs": [{"name": "MVector3", "fields": [[1, "mandatory", "double", "X"]]}], "enums": [], "services": [], "constants": []}]}""", "requiredness 'mandatory'")]
    [InlineData("""{"files": [{"file": "math.thrift", "structs": [], "services": [], "constants": []}]}""", "'enums' is missing")]
    [InlineData("""{"files": [{"file": "math", "structs": [], "enums": [], "services": [], "constants": []}]}""", "does not end in .thrift")]
    public void A_malformed_table_is_refused_not_read_as_empty(string json, string message)
    {
        // A table that lost a column or a section must not compare as "nothing to check".
        var error = Assert.Throws<InvalidDataException>(() => MosimIdlTables.Parse(json, "test.json"));
        Assert.Contains(message, error.Message, StringComparison.Ordinal);
    }
}
