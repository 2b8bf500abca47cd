using MMIStandard;

namespace MMICSharp.Tests.Math;

public class MQuaternionExtensionsTests
{
    private const double Tol = 1e-12;
    private static readonly double S = System.Math.Sqrt(0.5);

    private static MQuaternion Y90 => new(0, S, 0, S);

    [Fact]
    public void FromEuler_single_axes_match_half_angle_formula()
    {
        MathAssert.Near(new MQuaternion(0, S, 0, S), MQuaternionExtensions.FromEuler(new MVector3(0, 90, 0)), Tol);
        MathAssert.Near(new MQuaternion(S, 0, 0, S), MQuaternionExtensions.FromEuler(new MVector3(90, 0, 0)), Tol);
        MathAssert.Near(new MQuaternion(0, 0, S, S), MQuaternionExtensions.FromEuler(new MVector3(0, 0, 90)), Tol);
        var half = 30 * System.Math.PI / 180;
        MathAssert.Near(new MQuaternion(0, 0, System.Math.Sin(-half), System.Math.Cos(-half)), MQuaternionExtensions.FromEuler(new MVector3(0, 0, -60)), Tol);
    }

    [Fact]
    public void FromEuler_applies_z_then_x_then_y()
    {
        // Unity: Quaternion.Euler(90, 90, 0) = qY·qX = (0.5, 0.5, -0.5, 0.5).
        var q = MQuaternionExtensions.FromEuler(new MVector3(90, 90, 0));
        MathAssert.Near(new MQuaternion(0.5, 0.5, -0.5, 0.5), q, Tol);
        // X 90° turns forward (+Z) down; Y 90° then keeps it down. Right (+X) is unchanged by X and turned to −Z by Y.
        MathAssert.Near(new MVector3(0, -1, 0), q.Multiply(new MVector3(0, 0, 1)), Tol);
        MathAssert.Near(new MVector3(0, 0, -1), q.Multiply(new MVector3(1, 0, 0)), Tol);
    }

    [Fact]
    public void Rotating_forward_by_90_degrees_about_y_gives_right()
    {
        MathAssert.Near(new MVector3(1, 0, 0), Y90.Multiply(new MVector3(0, 0, 1)), Tol);
        MathAssert.Near(new MVector3(0, 0, -1), Y90.Multiply(new MVector3(1, 0, 0)), Tol);
        MathAssert.Near(new MVector3(0, 2, 0), Y90.Multiply(new MVector3(0, 2, 0)), Tol);
    }

    [Fact]
    public void Hamilton_product_of_basis_units()
    {
        var i = new MQuaternion(1, 0, 0, 0);
        var j = new MQuaternion(0, 1, 0, 0);
        var k = new MQuaternion(0, 0, 1, 0);
        MathAssert.Near(k, i.Multiply(j), 0);
        MathAssert.Near(new MQuaternion(0, 0, -1, 0), j.Multiply(i), 0);
        MathAssert.Near(i, j.Multiply(k), 0);
        MathAssert.Near(new MQuaternion(0, 0, 0, -1), i.Multiply(i), 0);
    }

    [Fact]
    public void Product_composes_rotations_right_first()
    {
        var a = MQuaternionExtensions.FromEuler(new MVector3(10, 20, 30));
        var b = MQuaternionExtensions.FromEuler(new MVector3(-40, 5, 70));
        var v = new MVector3(0.3, -1.2, 2.0);
        MathAssert.Near(a.Multiply(b.Multiply(v)), a.Multiply(b).Multiply(v), 1e-12);
    }

    [Fact]
    public void Inverse_is_conjugate_over_norm_squared()
    {
        var q = MQuaternionExtensions.FromEuler(new MVector3(33, -71, 12));
        MathAssert.Near(MQuaternionExtensions.Identity(), q.Multiply(MQuaternionExtensions.Inverse(q)), 1e-12);
        MathAssert.Near(new MQuaternion(-0.25, 0, 0, 0.25), MQuaternionExtensions.Inverse(new MQuaternion(2, 0, 0, 2)), 1e-15);
        MathAssert.Near(MQuaternionExtensions.Identity(), MQuaternionExtensions.Inverse(new MQuaternion(0, 0, 0, 0)), 0);
    }

    [Fact]
    public void Angle_is_in_degrees_and_sign_independent()
    {
        MathAssert.Near(90, MQuaternionExtensions.Angle(MQuaternionExtensions.Identity(), Y90), 1e-9);
        MathAssert.Near(0, MQuaternionExtensions.Angle(Y90, new MQuaternion(0, -S, 0, -S)), 1e-6);
        MathAssert.Near(60, MQuaternionExtensions.Angle(MQuaternionExtensions.FromEuler(new MVector3(0, 0, 20)), MQuaternionExtensions.FromEuler(new MVector3(0, 0, 80))), 1e-9);
        MathAssert.Near(90, MQuaternionExtensions.Angle(new MQuaternion(0, 0, 0, 3), new MQuaternion(0, 5, 0, 5)), 1e-9);
        Assert.Equal(0, MQuaternionExtensions.Angle(new MQuaternion(0, 0, 0, 0), new MQuaternion(0, 0, 0, 1)));
    }

    [Fact]
    public void Slerp_halfway_between_identity_and_y90_is_y45()
    {
        var half = 22.5 * System.Math.PI / 180;
        var expected = new MQuaternion(0, System.Math.Sin(half), 0, System.Math.Cos(half));
        MathAssert.Near(expected, MQuaternionExtensions.Slerp(MQuaternionExtensions.Identity(), Y90, 0.5f), 1e-12);
        MathAssert.Near(MQuaternionExtensions.Identity(), MQuaternionExtensions.Slerp(MQuaternionExtensions.Identity(), Y90, 0f), 1e-12);
        MathAssert.Near(Y90, MQuaternionExtensions.Slerp(MQuaternionExtensions.Identity(), Y90, 1f), 1e-12);
        var quarter = 90.0 * 0.3 * System.Math.PI / 360;
        MathAssert.Near(new MQuaternion(0, System.Math.Sin(quarter), 0, System.Math.Cos(quarter)), MQuaternionExtensions.Slerp(MQuaternionExtensions.Identity(), Y90, 0.3f), 1e-7);
    }

    [Fact]
    public void Slerp_does_not_change_its_arguments()
    {
        var from = new MQuaternion(0, 0, 0, 2);
        var to = new MQuaternion(0, 3, 0, 3);
        var result = MQuaternionExtensions.Slerp(from, to, 0.5f);
        MathAssert.Near(new MQuaternion(0, 0, 0, 2), from, 0);
        MathAssert.Near(new MQuaternion(0, 3, 0, 3), to, 0);
        MathAssert.Near(1, result.Length(), 1e-6);
    }

    [Fact]
    public void Slerp_shortest_path_flag_decides_the_arc()
    {
        var negatedY90 = new MQuaternion(0, -S, 0, -S);
        var shortWay = MQuaternionExtensions.Slerp(MQuaternionExtensions.Identity(), negatedY90, 0.5f);
        MathAssert.Near(45, MQuaternionExtensions.Angle(MQuaternionExtensions.Identity(), shortWay), 1e-6);
        var longWay = MQuaternionExtensions.Slerp(MQuaternionExtensions.Identity(), negatedY90, 0.5f, useShortestPath: false);
        MathAssert.Near(135, MQuaternionExtensions.Angle(MQuaternionExtensions.Identity(), longWay), 1e-6);
    }

    [Fact]
    public void Slerp_and_lerp_with_degenerate_inputs_stay_finite()
    {
        var zero = new MQuaternion(0, 0, 0, 0);
        var nan = new MQuaternion(double.NaN, 0, 0, 1);
        foreach (var (a, b) in new[] { (zero, zero), (zero, Y90), (nan, Y90), (Y90, Y90) })
        {
            MathAssert.Finite(MQuaternionExtensions.Slerp(a, b, 0.5f));
            MathAssert.Finite(MQuaternionExtensions.Lerp(a, b, 0.5f));
        }

        MathAssert.Near(Y90, MQuaternionExtensions.Slerp(zero, Y90, 1f), 1e-12);
    }

    [Fact]
    public void Lerp_ends_at_its_inputs_and_takes_shorter_arc()
    {
        var q = MQuaternionExtensions.FromEuler(new MVector3(0, 0, 80));
        MathAssert.Near(MQuaternionExtensions.Identity(), MQuaternionExtensions.Lerp(MQuaternionExtensions.Identity(), q, 0f), 1e-12);
        MathAssert.SameRotation(q, MQuaternionExtensions.Lerp(MQuaternionExtensions.Identity(), q, 1f), 1e-12);
        var negated = new MQuaternion(-q.X, -q.Y, -q.Z, -q.W);
        var mid = MQuaternionExtensions.Lerp(MQuaternionExtensions.Identity(), negated, 0.5f);
        MathAssert.Near(40, MQuaternionExtensions.Angle(MQuaternionExtensions.Identity(), mid), 1e-6);
    }

    [Theory]
    [InlineData(30, 45, 60)]
    [InlineData(10, 200, 350)]
    [InlineData(80, 10, 5)]
    [InlineData(300, 0, 0)]
    [InlineData(0, 0, 0)]
    public void ToEuler_inverts_FromEuler_in_0_to_360(double x, double y, double z)
    {
        var euler = MQuaternionExtensions.ToEuler(MQuaternionExtensions.FromEuler(new MVector3(x, y, z)));
        MathAssert.Near(new MVector3(x, y, z), euler, 1e-9);
    }

    [Fact]
    public void ToEuler_wraps_negative_angles_like_unity()
    {
        var euler = MQuaternionExtensions.ToEuler(MQuaternionExtensions.FromEuler(new MVector3(-30, -45, -10)));
        MathAssert.Near(new MVector3(330, 315, 350), euler, 1e-9);
    }

    [Fact]
    public void ToEuler_at_gimbal_lock_reports_the_same_rotation()
    {
        var q = MQuaternionExtensions.FromEuler(new MVector3(90, 30, 20));
        var euler = MQuaternionExtensions.ToEuler(q);
        MathAssert.Near(90, euler.X, 1e-6);
        Assert.Equal(0, euler.Z, 9);
        MathAssert.Near(10, euler.Y, 1e-5);
        MathAssert.SameRotation(q, MQuaternionExtensions.FromEuler(euler), 1e-6);
    }

    [Theory]
    [InlineData(89.99, 40, 25)]
    [InlineData(-89.999, 10, 70)]
    [InlineData(270.001, 200, 5)]
    public void ToEuler_stays_exact_close_to_gimbal_lock(double x, double y, double z)
    {
        var q = MQuaternionExtensions.FromEuler(new MVector3(x, y, z));
        MathAssert.SameRotation(q, MQuaternionExtensions.FromEuler(MQuaternionExtensions.ToEuler(q)), 1e-9);
    }

    [Fact]
    public void ToEuler_round_trips_random_rotations()
    {
        var random = new Random(1234);
        for (var n = 0; n < 200; n++)
        {
            var q = new MQuaternion(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5).Normalized();
            var back = MQuaternionExtensions.FromEuler(MQuaternionExtensions.ToEuler(q));
            MathAssert.SameRotation(q, back, 1e-9, $"sample {n}");
        }
    }

    [Fact]
    public void FromToRotation_turns_from_into_to()
    {
        MathAssert.SameRotation(Y90, MQuaternionExtensions.FromToRotation(new MVector3(0, 0, 1), new MVector3(2, 0, 0)), 1e-12);
        var random = new Random(99);
        for (var n = 0; n < 100; n++)
        {
            var from = new MVector3(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5);
            var to = new MVector3(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5);
            var q = MQuaternionExtensions.FromToRotation(from, to);
            MathAssert.Near(to.Normalize(), q.Multiply(from.Normalize()), 1e-12, $"sample {n}");
            MathAssert.Near(from.Angle(to), MQuaternionExtensions.Angle(MQuaternionExtensions.Identity(), q), 1e-6);
        }
    }

    [Fact]
    public void FromToRotation_degenerate_cases_are_defined()
    {
        MathAssert.Near(MQuaternionExtensions.Identity(), MQuaternionExtensions.FromToRotation(new MVector3(0, 0, 0), new MVector3(1, 0, 0)), 0);
        MathAssert.Near(MQuaternionExtensions.Identity(), MQuaternionExtensions.FromToRotation(new MVector3(1, 2, 3), new MVector3(0, 0, 0)), 0);
        MathAssert.Near(MQuaternionExtensions.Identity(), MQuaternionExtensions.FromToRotation(new MVector3(1, 2, 3), new MVector3(2, 4, 6)), 1e-12);
        foreach (var from in new[] { new MVector3(0, 0, 1), new MVector3(1, 0, 0), new MVector3(0.2, -3, 0.1) })
        {
            var opposite = from.Multiply(-2);
            var q = MQuaternionExtensions.FromToRotation(from, opposite);
            MathAssert.Near(1, q.Length(), 1e-6);
            MathAssert.Near(180, MQuaternionExtensions.Angle(MQuaternionExtensions.Identity(), q), 1e-6);
            MathAssert.Near(opposite.Normalize(), q.Multiply(from.Normalize()), 1e-12);
        }

        // The MVector3 entry point (MOSIM's location) gives the same result.
        MathAssert.Near(MQuaternionExtensions.FromToRotation(new MVector3(1, 0, 0), new MVector3(0, 1, 0)), MVector3Extensions.FromToRotation(new MVector3(1, 0, 0), new MVector3(0, 1, 0)), 0);
    }

    [Fact]
    public void AngleAxis_uses_degrees_and_any_axis_length()
    {
        MathAssert.Near(Y90, MQuaternionExtensions.AngleAxis(90, new MVector3(0, 5, 0)), 1e-12);
        MathAssert.Near(MQuaternionExtensions.FromEuler(new MVector3(-35, 0, 0)), MVector3Extensions.AngleAxis(-35, new MVector3(1, 0, 0)), 1e-12);
        MathAssert.Near(MQuaternionExtensions.Identity(), MQuaternionExtensions.AngleAxis(90, new MVector3(0, 0, 0)), 0);
    }

    [Fact]
    public void Length_normalize_scale_dot_values()
    {
        var q = new MQuaternion(0, 0, 3, 4);
        Assert.Equal(5f, q.Length());
        Assert.Equal(25, MQuaternionExtensions.Dot(q, q));
        var n = q.Normalized();
        MathAssert.Near(new MQuaternion(0, 0, 3, 4), q, 0, "Normalized leaves input");
        MathAssert.Near(new MQuaternion(0, 0, 0.6, 0.8), n, 1e-15);
        q.Normalize();
        MathAssert.Near(new MQuaternion(0, 0, 0.6, 0.8), q, 1e-15, "Normalize works in place");
        q.Scale(2f);
        MathAssert.Near(new MQuaternion(0, 0, 1.2, 1.6), q, 1e-15);
        var zero = new MQuaternion(0, 0, 0, 0);
        zero.Normalize();
        MathAssert.Near(MQuaternionExtensions.Identity(), zero, 0);
        Assert.Equal([1.0, 2.0, 3.0, 4.0], new MQuaternion(1, 2, 3, 4).GetValues());
        MathAssert.Near(new MQuaternion(1, 2, 3, 4), new List<double> { 1, 2, 3, 4 }.ToMQuaternion(), 0);
        Assert.Throws<ArgumentException>(() => new List<double> { 1, 2, 3 }.ToMQuaternion());
        var clone = n.Clone();
        Assert.NotSame(n, clone);
        MathAssert.Near(n, clone, 0);
    }
}
