using MMICSharp.Common.Numerics;
using MMUs.BlendReach;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Table;

namespace BlendReach.Tests;

public class TableTests
{
    [Fact]
    public void Table_has_101_by_101_entries_and_generation_is_deterministic()
    {
        var a = ReachTable.Build(TestAvatars.Library, ReachSide.Right);
        var b = ReachTable.Build(TestAvatars.Library, ReachSide.Right);
        Assert.Equal(10_201, a.Count);
        Assert.Equal(Csv(a), Csv(b));
    }

    [Fact]
    public void Shipped_csv_is_the_table_of_the_shipped_clips()
    {
        // The build regenerates the CSV when the clips change; this catches a stale one.
        var built = Csv(ReachTable.Build(TestAvatars.Library, ReachSide.Right));
        Assert.Equal(built, File.ReadAllText(TestAvatars.ShippedTable));
        var read = ReachTable.ReadCsv(TestAvatars.ShippedTable);
        Assert.Equal(built, Csv(read));
    }

    [Fact]
    public void Spatial_index_finds_the_same_entry_as_a_linear_scan()
    {
        var table = ReachTable.Build(TestAvatars.Library, ReachSide.Right);
        var random = new Random(3);
        for (var k = 0; k < 3000; k++)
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
    public void Interpolation_lands_between_entries_closer_than_the_nearest_one()
    {
        var library = TestAvatars.Library;
        var table = ReachTable.Build(library, ReachSide.Right);
        var random = new Random(9);
        var pose = library.Skeleton.NewPose();
        for (var k = 0; k < 200; k++)
        {
            var u = random.NextDouble();
            var v = random.NextDouble();
            library.RightBlender.Evaluate(library.Space.Weights(u, v), 1, pose);
            var target = library.RightArm.WristInPelvisFrame(pose);
            var (index, distance) = table.Nearest(target);
            var (_, _, residual) = table.Interpolate(target, index);
            Assert.True(residual <= distance + 1e-12);
        }
    }

    [Fact]
    public void Mirrored_table_is_the_left_arm_table()
    {
        var library = TestAvatars.Library;
        var left = ReachTable.Build(library, ReachSide.Left);
        var mirrored = ReachTable.Build(library, ReachSide.Right).Mirrored();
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
