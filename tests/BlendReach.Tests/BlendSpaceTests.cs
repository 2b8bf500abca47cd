using MMUs.BlendReach.Blending;

namespace BlendReach.Tests;

public class BlendSpaceTests
{
    private static BlendSpace Space => TestAvatars.Library.Space;

    [Fact]
    public void The_shipped_clips_form_a_5_by_5_by_3_grid_over_direction_height_and_distance()
    {
        Assert.Equal(75, Space.Count);
        Assert.Equal([-45.0, 0, 45, 90, 125], Space.Azimuths);
        Assert.Equal([-90.0, -50, -10, 30, 70], Space.Elevations);
        Assert.Equal([0.40, 0.68, 0.96], Space.Reaches);
    }

    [Fact]
    public void Weights_are_non_negative_sum_to_one_and_mix_at_most_eight_clips()
    {
        var random = new Random(1);
        for (var n = 0; n < 20_000; n++)
        {
            var w = Space.Weights(random.NextDouble(), random.NextDouble(), random.NextDouble());
            Assert.All(w, x => Assert.True(x >= 0));
            Assert.Equal(1.0, w.Sum(), 12);
            Assert.True(w.Count(x => x > 0) <= 8);
        }
    }

    [Fact]
    public void Each_clip_has_weight_one_at_its_own_node()
    {
        for (var c = 0; c < Space.Count; c++)
        {
            var (u, v, w) = Space.Parameters(c);
            Assert.Equal(1.0, Space.Weights(u, v, w)[c], 12);
        }
    }

    [Fact]
    public void Weights_are_continuous_also_across_cells_and_beyond_the_cube()
    {
        const double step = 1e-6;
        var random = new Random(5);
        var worst = 0.0;
        for (var n = 0; n < 20_000; n++)
        {
            // Half of the points on a cell face or the cube's border, where the cell changes.
            var u = n % 2 == 0 ? Math.Round(random.NextDouble() * 4) / 4 : (random.NextDouble() * 1.1) - 0.05;
            var v = random.NextDouble();
            var w = n % 3 == 0 ? 0.5 : random.NextDouble();
            var a = Space.Weights(u, v, w);
            var b = Space.Weights(u + step, v - step, w + step);
            worst = Math.Max(worst, a.Zip(b, (p, q) => Math.Abs(p - q)).Max());
        }

        Assert.True(worst < 1e-4, $"largest weight change over a step of {step}: {worst}");
    }

    [Fact]
    public void Half_way_between_two_nodes_their_clips_share_the_weight()
    {
        var a = Space.ClipAt(1, 2, 0);
        var b = Space.ClipAt(2, 2, 0);
        var w = Space.Weights(1.5 / 4, 2 / 4.0, 0);
        Assert.Equal(0.5, w[a], 12);
        Assert.Equal(0.5, w[b], 12);
    }

    [Fact]
    public void Clips_that_do_not_form_a_grid_are_refused_with_a_reason()
    {
        var full = (from a in new[] { 0.0, 1 } from e in new[] { 0.0, 1 } from r in new[] { 0.0, 1 } select (a, e, r)).ToList();
        _ = new BlendSpace(full);
        var missing = Assert.Throws<ArgumentException>(() => new BlendSpace(full.Skip(1).ToList()));
        Assert.Contains("do not form a grid", missing.Message, StringComparison.Ordinal);
        var doubled = Assert.Throws<ArgumentException>(() => new BlendSpace([.. full.Skip(1), full[1]]));
        Assert.Contains("share the grid node", doubled.Message, StringComparison.Ordinal);
        Assert.Throws<ArgumentException>(() => new BlendSpace(full.Select(p => (p.a, 0.0, p.r)).ToList()));
    }
}
