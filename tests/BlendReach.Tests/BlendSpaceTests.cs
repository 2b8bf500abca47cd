using MMUs.BlendReach.Blending;

namespace BlendReach.Tests;

public class BlendSpaceTests
{
    public static TheoryData<BlendSpaceMode> Modes => new() { BlendSpaceMode.FreeformDirectional, BlendSpaceMode.FreeformCartesian };

    private static BlendSpace Space(BlendSpaceMode mode) =>
        new(TestAvatars.Library.Right.Select(c => (c.BlendX, c.BlendY)).ToList(), mode);

    [Theory]
    [MemberData(nameof(Modes))]
    public void Weights_are_non_negative_and_sum_to_one(BlendSpaceMode mode)
    {
        var space = Space(mode);
        for (var i = 0; i <= 200; i++)
        {
            for (var j = 0; j <= 200; j++)
            {
                var w = space.Weights(i / 200.0, j / 200.0);
                Assert.All(w, x => Assert.True(x >= 0));
                Assert.Equal(1.0, w.Sum(), 12);
            }
        }
    }

    [Theory]
    [MemberData(nameof(Modes))]
    public void Each_clip_has_weight_one_at_its_own_position(BlendSpaceMode mode)
    {
        var space = Space(mode);
        for (var c = 0; c < space.Count; c++)
        {
            var (x, y) = space.Position(c);
            var w = space.Weights(x, y);
            Assert.Equal(1.0, w[c], 12);
        }
    }

    [Theory]
    [MemberData(nameof(Modes))]
    public void Weights_are_continuous(BlendSpaceMode mode)
    {
        // A small step never changes a weight much: no jumps anywhere in (and a little beyond) the unit square,
        // including next to the origin where the directions of the polar variant are undefined.
        var space = Space(mode);
        const double step = 1e-5;
        var random = new Random(5);
        var worst = 0.0;
        for (var k = 0; k < 20_000; k++)
        {
            var x = (random.NextDouble() * 1.1) - 0.05;
            var y = (random.NextDouble() * 1.1) - 0.05;
            if (k < 200)
            {
                x = random.NextDouble() * 1e-3;
                y = random.NextDouble() * 1e-3;
            }

            var a = space.Weights(x, y);
            var angle = random.NextDouble() * 2 * Math.PI;
            var b = space.Weights(x + (step * Math.Cos(angle)), y + (step * Math.Sin(angle)));
            worst = Math.Max(worst, a.Zip(b, (p, q) => Math.Abs(p - q)).Max());
        }

        Assert.True(worst < 2e-3, $"largest weight change over a step of {step}: {worst}");
    }

    [Fact]
    public void Directional_blend_interpolates_heights_along_a_ray()
    {
        // Half-way between the front-middle and front-up clips those two share the weight equally and carry almost all
        // of it (gradient bands are not strictly local: the outer neighbour ray keeps a few per cent).
        var space = Space(BlendSpaceMode.FreeformDirectional);
        var names = TestAvatars.Library.Right.Select(c => c.Name).ToList();
        var mid = names.IndexOf("front-middle");
        var up = names.IndexOf("front-up");
        var (x1, y1) = space.Position(mid);
        var (x2, y2) = space.Position(up);
        var w = space.Weights((x1 + x2) / 2, (y1 + y2) / 2);
        Assert.Equal(w[mid], w[up], 9);
        Assert.True(w[mid] + w[up] > 0.95, $"{w[mid] + w[up]}");
    }

    [Fact]
    public void Directional_space_needs_a_clip_at_the_origin()
    {
        Assert.Throws<ArgumentException>(() => new BlendSpace([(1, 0), (0, 1)], BlendSpaceMode.FreeformDirectional));
        _ = new BlendSpace([(1, 0), (0, 1)], BlendSpaceMode.FreeformCartesian);
    }
}
