using MMICSharp.Common.Numerics;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Table;

namespace BlendReach.Tests;

public class TableTests
{
    private static readonly Lazy<ReachTable> Right = new(() => ReachTable.Build(TestAvatars.Library, ReachSide.Right));

    [Fact]
    public void Table_samples_the_3d_blend_space_and_generation_is_deterministic()
    {
        var a = Right.Value;
        var b = ReachTable.Build(TestAvatars.Library, ReachSide.Right);
        Assert.Equal((32, 32, 16), a.Divisions);
        Assert.Equal(33 * 33 * 17, a.Count);
        Assert.Equal(Csv(a), Csv(b));
    }

    [Fact]
    public void The_packaged_table_is_the_table_of_the_shipped_clips()
    {
        // The build samples the table into obj/ and copies it next to the MMU (here: into this test's output); it must
        // be exactly what sampling the clips gives now.
        var built = Csv(Right.Value);
        Assert.Equal(built, File.ReadAllText(TestAvatars.ShippedTable));
        Assert.Equal(built, Csv(ReachTable.ReadCsv(TestAvatars.ShippedTable)));
    }

    [Fact]
    public void The_first_five_columns_keep_their_meaning_and_the_reach_parameter_is_last()
    {
        var lines = File.ReadLines(TestAvatars.ShippedTable).Take(3).ToList();
        Assert.Equal("u,v,right,up,forward,w", lines[0]);
        Assert.StartsWith("0.00000,0.00000,", lines[1], StringComparison.Ordinal);
        Assert.EndsWith(",0.06250", lines[2], StringComparison.Ordinal);
    }

    [Fact]
    public void A_malformed_table_is_refused_with_a_reason()
    {
        var path = Path.Combine(Path.GetTempPath(), "reach-table-" + Guid.NewGuid().ToString("N") + ".csv");
        try
        {
            File.WriteAllText(path, "u,v,right,up,forward,w\n0,0,0.1,0.2,0.3,0\n1,0,0.1,0.2,0.3,0\n");
            Assert.Contains("not a full grid", Assert.Throws<InvalidDataException>(() => ReachTable.ReadCsv(path)).Message, StringComparison.Ordinal);
            File.WriteAllText(path, "u,v,right,up,forward,w\nx,0,0.1,0.2,0.3,0\n");
            Assert.Contains("'x' is not a number", Assert.Throws<InvalidDataException>(() => ReachTable.ReadCsv(path)).Message, StringComparison.Ordinal);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Fact]
    public void Spatial_index_finds_the_same_entry_as_a_linear_scan()
    {
        var table = Right.Value;
        var random = new Random(3);
        for (var k = 0; k < 2000; k++)
        {
            var q = k % 2 == 0
                ? table.Positions[random.Next(table.Count)] + (new Vector3D(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5) * 0.1)
                : new Vector3D((random.NextDouble() * 2) - 1, (random.NextDouble() * 2) - 0.5, (random.NextDouble() * 2) - 1);
            var fast = table.Nearest(q);
            var scan = table.NearestByScan(q);
            Assert.Equal(scan.Distance, fast.Distance, 15);
            Assert.Equal(scan.Index, fast.Index);
        }
    }

    [Fact]
    public void The_table_has_no_folds()
    {
        // Every tetrahedron of the table keeps its orientation (or is degenerate straight down, where all azimuths
        // meet): no target lies in two places of the table, so the lookup has one answer.
        var (positive, negative, degenerate) = Right.Value.Orientations();
        Assert.Equal(0, negative);
        Assert.True(positive > 10 * degenerate, $"{positive} positive, {degenerate} degenerate");
    }

    [Fact]
    public void Interpolation_inside_a_cell_is_exact_and_lands_between_its_entries()
    {
        // Points of the table's own linear interpolation: the midpoint of a cell's diagonal (inside a tetrahedron)
        // must be found exactly, with parameters half-way between the cell's corners.
        var table = Right.Value;
        var random = new Random(9);
        for (var n = 0; n < 500; n++)
        {
            var i = random.Next(table.Divisions.U);
            var j = 1 + random.Next(table.Divisions.V - 1);
            var k = random.Next(table.Divisions.W);
            var target = (table.At(i, j, k) + table.At(i + 1, j + 1, k + 1)) / 2;
            var (index, _) = table.Nearest(target);
            var (u, v, w, residual) = table.Interpolate(target, index);
            Assert.True(residual < 1e-9, $"cell ({i}, {j}, {k}): residual {residual}");
            Assert.Equal((i + 0.5) / table.Divisions.U, u, 9);
            Assert.Equal((j + 0.5) / table.Divisions.V, v, 9);
            Assert.Equal((k + 0.5) / table.Divisions.W, w, 9);
        }
    }

    [Fact]
    public void Mirrored_table_is_the_left_arm_table()
    {
        var left = ReachTable.Build(TestAvatars.Library, ReachSide.Left);
        var mirrored = Right.Value.Mirrored();
        for (var k = 0; k < left.Count; k += 7)
        {
            Assert.True(Vector3D.Distance(left.Positions[k], mirrored.Positions[k]) < 1e-6, $"entry {k}: {left.Positions[k]} vs {mirrored.Positions[k]}");
        }
    }

    private static string Csv(ReachTable table)
    {
        using var writer = new StringWriter { NewLine = "\n" };
        table.WriteCsv(writer);
        return writer.ToString();
    }
}
