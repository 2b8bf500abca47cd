using MMIStandard;

namespace MMICSharp.Tests.Math;

public class MVector3ExtensionsTests
{
    private const double Tol = 1e-12;

    [Fact]
    public void Magnitude_is_the_euclidean_length_as_float()
    {
        float length = new MVector3(3, 4, 12).Magnitude();
        Assert.Equal(13f, length);
    }

    [Fact]
    public void Add_subtract_multiply_divide_return_new_vectors()
    {
        var a = new MVector3(1, 2, 3);
        var b = new MVector3(-4, 0.5, 10);
        MathAssert.Near(new MVector3(-3, 2.5, 13), a.Add(b), Tol);
        MathAssert.Near(new MVector3(5, 1.5, -7), a.Subtract(b), Tol);
        MathAssert.Near(new MVector3(2.5, 5, 7.5), a.Multiply(2.5), Tol);
        MathAssert.Near(new MVector3(0.5, 1, 1.5), a.Divide(2f), Tol);
        MathAssert.Near(new MVector3(1, 2, 3), a, 0, "a unchanged");
        MathAssert.Near(new MVector3(-4, 0.5, 10), b, 0, "b unchanged");
    }

    [Fact]
    public void Divide_by_zero_gives_zero_vector()
    {
        MathAssert.Near(new MVector3(0, 0, 0), new MVector3(1, 2, 3).Divide(0f), 0);
    }

    [Fact]
    public void Normalize_gives_unit_vector_and_leaves_input_unchanged()
    {
        var v = new MVector3(0, 3, -4);
        var n = v.Normalize();
        MathAssert.Near(new MVector3(0, 0.6, -0.8), n, Tol);
        MathAssert.Near(new MVector3(0, 3, -4), v, 0);
    }

    [Theory]
    [InlineData(0, 0, 0)]
    [InlineData(double.NaN, 1, 0)]
    [InlineData(1e-300, 0, 0)]
    public void Normalize_of_degenerate_vector_is_zero_not_nan(double x, double y, double z)
    {
        MathAssert.Near(new MVector3(0, 0, 0), new MVector3(x, y, z).Normalize(), 0);
    }

    [Fact]
    public void Cross_follows_component_formula_x_cross_y_is_z()
    {
        MathAssert.Near(new MVector3(0, 0, 1), MVector3Extensions.Cross(new MVector3(1, 0, 0), new MVector3(0, 1, 0)), Tol);
        MathAssert.Near(new MVector3(-3, 6, -3), MVector3Extensions.Cross(new MVector3(1, 2, 3), new MVector3(4, 5, 6)), Tol);
        Assert.Equal(32, MVector3Extensions.Dot(new MVector3(1, 2, 3), new MVector3(4, 5, 6)));
    }

    [Fact]
    public void Angle_is_in_degrees_and_defined_for_zero_vectors()
    {
        MathAssert.Near(90, MVector3Extensions.Angle(new MVector3(1, 0, 0), new MVector3(0, 0, 5)), 1e-12);
        MathAssert.Near(180, MVector3Extensions.Angle(new MVector3(1, 0, 0), new MVector3(-2, 0, 0)), 1e-12);
        MathAssert.Near(45, MVector3Extensions.Angle(new MVector3(1, 0, 0), new MVector3(1, 1, 0)), 1e-12);
        Assert.Equal(0, MVector3Extensions.Angle(new MVector3(0, 0, 0), new MVector3(1, 0, 0)));
        // Rounding can push the cosine of parallel vectors past 1; the clamp keeps acos defined.
        Assert.False(double.IsNaN(MVector3Extensions.Angle(new MVector3(0.1, 0.2, 0.3), new MVector3(0.3, 0.6, 0.9))));
    }

    [Fact]
    public void Distance_lerp_values_and_clone()
    {
        Assert.Equal(5, MVector3Extensions.Distance(new MVector3(1, 1, 1), new MVector3(4, 5, 1)), 12);
        MathAssert.Near(new MVector3(2.5, 0, -1), MVector3Extensions.Lerp(new MVector3(0, 0, 0), new MVector3(10, 0, -4), 0.25f), Tol);
        Assert.Equal([1.0, 2.0, 3.0], new MVector3(1, 2, 3).GetValues());
        MathAssert.Near(new MVector3(7, 8, 9), new List<double> { 7, 8, 9, 10 }.ToMVector3(), 0);
        Assert.Throws<ArgumentException>(() => new List<double> { 1, 2 }.ToMVector3());
        var v = new MVector3(1, 2, 3);
        var c = v.Clone();
        Assert.NotSame(v, c);
        MathAssert.Near(v, c, 0);
        MVector3? none = null;
        Assert.Null(none.Clone());
    }

    [Fact]
    public void ToMInterval3_spans_half_the_deviation_each_side()
    {
        var box = new MVector3(1, 2, 3).ToMInterval3(new MVector3(2, 4, 0));
        Assert.Equal(0, box.X!.Min);
        Assert.Equal(2, box.X.Max);
        Assert.Equal(0, box.Y!.Min);
        Assert.Equal(4, box.Y.Max);
        Assert.Equal(3, box.Z!.Min);
        Assert.Equal(3, box.Z.Max);
        var cube = new MVector3(0, 0, 0).ToMInterval3(1f);
        Assert.Equal(-0.5, cube.Y!.Min);
        Assert.Equal(0.5, cube.Y.Max);
    }
}
