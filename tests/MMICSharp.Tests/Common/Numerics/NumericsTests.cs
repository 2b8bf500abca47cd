using MMICSharp.Common.Numerics;
using MMICSharp.Tests.Math;
using MMIStandard;

namespace MMICSharp.Tests.Common.Numerics;

public class NumericsTests
{
    // The value types arrange the formulas differently from MQuaternionExtensions, so they agree to rounding only.
    private const double Tol = 1e-12;

    private static IEnumerable<QuaternionD> RandomRotations(int count, int seed)
    {
        var random = new Random(seed);
        for (var i = 0; i < count; i++)
        {
            yield return new QuaternionD(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5).Normalized();
        }
    }

    private static IEnumerable<Vector3D> RandomVectors(int count, int seed)
    {
        var random = new Random(seed);
        for (var i = 0; i < count; i++)
        {
            yield return new Vector3D((random.NextDouble() - 0.5) * 4, (random.NextDouble() - 0.5) * 4, (random.NextDouble() - 0.5) * 4);
        }
    }

    private static void Near(Vector3D expected, Vector3D actual, double tolerance) => MathAssert.Near(expected.ToMVector3(), actual.ToMVector3(), tolerance);

    private static void Near(QuaternionD expected, QuaternionD actual, double tolerance) => MathAssert.Near(expected.ToMQuaternion(), actual.ToMQuaternion(), tolerance);

    private static void SameRotation(QuaternionD expected, QuaternionD actual, double tolerance) => MathAssert.SameRotation(expected.ToMQuaternion(), actual.ToMQuaternion(), tolerance);

    [Fact]
    public void Product_agrees_with_MQuaternionExtensions()
    {
        var a = RandomRotations(50, 1).ToArray();
        var b = RandomRotations(50, 2).ToArray();
        for (var i = 0; i < a.Length; i++)
        {
            var expected = a[i].ToMQuaternion().Multiply(b[i].ToMQuaternion());
            MathAssert.Near(expected, (a[i] * b[i]).ToMQuaternion(), Tol);
        }
    }

    [Fact]
    public void Rotating_a_vector_agrees_with_MQuaternionExtensions()
    {
        var q = RandomRotations(50, 3).ToArray();
        var v = RandomVectors(50, 4).ToArray();
        for (var i = 0; i < q.Length; i++)
        {
            var expected = q[i].ToMQuaternion().Multiply(v[i].ToMVector3());
            MathAssert.Near(expected, (q[i] * v[i]).ToMVector3(), Tol);
        }
    }

    [Fact]
    public void Rotation_follows_Unity_conventions()
    {
        // Unity: Quaternion.Euler(0, 90, 0) * forward = right; * right = back.
        var y90 = QuaternionD.FromCoordinateAxisDegrees(1, 90);
        Near(Vector3D.UnitX, y90 * Vector3D.UnitZ, Tol);
        Near(-Vector3D.UnitZ, y90 * Vector3D.UnitX, Tol);
        Near(Vector3D.UnitZ, Vector3D.Cross(Vector3D.UnitX, Vector3D.UnitY), 0);
    }

    [Fact]
    public void Slerp_agrees_with_MQuaternionExtensions_away_from_the_linear_range()
    {
        var a = RandomRotations(50, 5).ToArray();
        var b = RandomRotations(50, 6).ToArray();
        foreach (var t in new[] { 0f, 0.25f, 0.5f, 0.75f, 1f })
        {
            for (var i = 0; i < a.Length; i++)
            {
                if (System.Math.Abs(QuaternionD.Dot(a[i], b[i])) > 0.999)
                {
                    continue;
                }

                var expected = a[i].ToMQuaternion().Slerp(b[i].ToMQuaternion(), t);
                MathAssert.Near(expected, QuaternionD.Slerp(a[i], b[i], t).ToMQuaternion(), 1e-9);
            }
        }
    }

    [Fact]
    public void Slerp_takes_the_shorter_arc_and_stays_unit_for_close_inputs()
    {
        var a = QuaternionD.FromCoordinateAxisDegrees(1, 10);
        var b = QuaternionD.FromCoordinateAxisDegrees(1, 12);
        var negated = new QuaternionD(-b.X, -b.Y, -b.Z, -b.W);
        var mid = QuaternionD.Slerp(a, negated, 0.5);
        SameRotation(QuaternionD.FromCoordinateAxisDegrees(1, 11), mid, 1e-6);
        MathAssert.Near(1, System.Math.Sqrt(QuaternionD.Dot(mid, mid)), Tol);
        Near(a, QuaternionD.Slerp(a, b, 0), Tol);
    }

    [Fact]
    public void Coordinate_axis_rotations_compose_like_FromEuler()
    {
        // Unity's Euler order: Z first, then X, then Y, i.e. q = qY·qX·qZ.
        var (x, y, z) = (30.0, -75.0, 140.0);
        var q = QuaternionD.FromCoordinateAxisDegrees(1, y) * QuaternionD.FromCoordinateAxisDegrees(0, x) * QuaternionD.FromCoordinateAxisDegrees(2, z);
        MathAssert.SameRotation(MQuaternionExtensions.FromEuler(new MVector3(x, y, z)), q.ToMQuaternion(), Tol);
        Assert.Throws<ArgumentOutOfRangeException>(() => QuaternionD.FromCoordinateAxisDegrees(3, 10));
    }

    [Fact]
    public void Axis_angle_in_radians_matches_AngleAxis_in_degrees()
    {
        var axis = new Vector3D(1, -2, 0.5);
        var q = QuaternionD.FromAxisAngleRadians(axis, 1.2);
        MathAssert.Near(MQuaternionExtensions.AngleAxis(1.2 * 180 / System.Math.PI, axis.ToMVector3()), q.ToMQuaternion(), Tol);
        MathAssert.Near(1.2, QuaternionD.AngleRadians(QuaternionD.Identity, q), 1e-9);
    }

    [Fact]
    public void Angle_in_radians_matches_Angle_in_degrees()
    {
        var a = RandomRotations(20, 7).ToArray();
        var b = RandomRotations(20, 8).ToArray();
        for (var i = 0; i < a.Length; i++)
        {
            var degrees = MQuaternionExtensions.Angle(a[i].ToMQuaternion(), b[i].ToMQuaternion());
            MathAssert.Near(degrees * System.Math.PI / 180, QuaternionD.AngleRadians(a[i], b[i]), 1e-9);
        }
    }

    [Fact]
    public void Normalising_zero_gives_zero_and_identity()
    {
        Assert.Equal(Vector3D.Zero, Vector3D.Zero.Normalized());
        Assert.Equal(Vector3D.Zero, new Vector3D(1e-16, 0, 0).Normalized());
        Assert.Equal(QuaternionD.Identity, new QuaternionD(0, 0, 0, 0).Normalized());
        Assert.Equal(QuaternionD.Identity, new QuaternionD(0, 1e-16, 0, 0).Normalized());
        Near(new Vector3D(0.6, 0, -0.8), new Vector3D(3, 0, -4).Normalized(), Tol);
        MathAssert.Near(5, new Vector3D(3, 0, -4).Length, 0);
        MathAssert.Near(25, new Vector3D(3, 0, -4).LengthSquared, 0);
    }

    [Fact]
    public void FromTo_agrees_with_FromToRotation()
    {
        var from = RandomVectors(30, 9).ToArray();
        var to = RandomVectors(30, 10).ToArray();
        for (var i = 0; i < from.Length; i++)
        {
            var q = QuaternionD.FromTo(from[i], to[i]);
            MathAssert.SameRotation(MQuaternionExtensions.FromToRotation(from[i].ToMVector3(), to[i].ToMVector3()), q.ToMQuaternion(), 1e-9);
            Near(to[i].Normalized(), q * from[i].Normalized(), 1e-9);
        }
    }

    [Theory]
    [InlineData(1, 0, 0)]
    [InlineData(0, 1, 0)]
    [InlineData(0, 0, -2)]
    [InlineData(1, 2, 3)]
    public void FromTo_of_opposite_directions_is_a_half_turn(double x, double y, double z)
    {
        var from = new Vector3D(x, y, z);
        var q = QuaternionD.FromTo(from, -from);
        MathAssert.Near(1, System.Math.Sqrt(QuaternionD.Dot(q, q)), Tol);
        MathAssert.Near(0, q.W, Tol);
        Near(-from.Normalized(), q * from.Normalized(), Tol);
    }

    [Fact]
    public void Inverse_times_q_is_identity()
    {
        foreach (var q in RandomRotations(20, 11))
        {
            Near(QuaternionD.Identity, q.Inverse * q, Tol);
            Near(QuaternionD.Identity, q * q.Inverse, Tol);
            Near(q.Conjugate, q.Inverse, Tol);
            MathAssert.Near(MQuaternionExtensions.Inverse(q.ToMQuaternion()), q.Inverse.ToMQuaternion(), Tol);
        }

        // The inverse divides by the squared norm, so it inverts non-unit quaternions too.
        var scaled = new QuaternionD(0, 2, 0, 2);
        Near(QuaternionD.Identity, scaled.Inverse * scaled, Tol);
    }

    [Fact]
    public void Mirroring_a_rotation_matches_mirroring_its_results()
    {
        var q = RandomRotations(20, 12).ToArray();
        var v = RandomVectors(20, 13).ToArray();
        for (var i = 0; i < q.Length; i++)
        {
            Near((q[i] * v[i]).MirrorX(), q[i].MirrorX() * v[i].MirrorX(), Tol);
        }

        Assert.Equal(new Vector3D(-1, 2, 3), new Vector3D(1, 2, 3).MirrorX());
        Assert.Equal(new QuaternionD(1, -2, -3, 4), new QuaternionD(1, 2, 3, 4).MirrorX());
    }

    [Fact]
    public void Align_maps_both_axes()
    {
        var rotation = QuaternionD.FromAxisAngleRadians(new Vector3D(0.3, 1, -0.2), 2.0);
        var a0 = Vector3D.UnitY;
        var b0 = Vector3D.UnitZ;
        var q = QuaternionD.Align(a0, b0, rotation * a0, rotation * b0);
        SameRotation(rotation, q, 1e-9);
    }

    [Fact]
    public void Vector_operators_indexer_and_helpers()
    {
        var a = new Vector3D(1, 2, 3);
        var b = new Vector3D(-4, 0.5, 2);
        Assert.Equal(new Vector3D(-3, 2.5, 5), a + b);
        Assert.Equal(new Vector3D(5, 1.5, 1), a - b);
        Assert.Equal(new Vector3D(2, 4, 6), a * 2);
        Assert.Equal(a * 2, 2 * a);
        Assert.Equal(new Vector3D(0.5, 1, 1.5), a / 2);
        Assert.Equal(new Vector3D(-1, -2, -3), -a);
        MathAssert.Near(3, Vector3D.Dot(a, b), 0);
        MathAssert.Near(MVector3Extensions.Cross(a.ToMVector3(), b.ToMVector3()), Vector3D.Cross(a, b).ToMVector3(), 0);
        MathAssert.Near(Vector3D.Distance(a, b), (a - b).Length, 0);
        Assert.Equal(new Vector3D(-1.5, 1.25, 2.5), Vector3D.Lerp(a, b, 0.5));
        Assert.Equal((1.0, 2.0, 3.0), (a[0], a[1], a[2]));
        Assert.Throws<ArgumentOutOfRangeException>(() => a[3]);
    }

    [Fact]
    public void Conversions_round_trip()
    {
        var v = new Vector3D(1.5, -2, 3);
        var q = new QuaternionD(0.1, 0.2, 0.3, 0.9);
        Assert.Equal(v, Vector3D.From(v.ToMVector3()));
        Assert.Equal(q, QuaternionD.From(q.ToMQuaternion()));
        Assert.Throws<ArgumentNullException>(() => Vector3D.From(null!));
        Assert.Throws<ArgumentNullException>(() => QuaternionD.From(null!));
    }

    [Fact]
    public void A_quaternion_prints_its_components()
    {
        Assert.Equal("(X 0, Y 0.5, Z 0, W -1)", new QuaternionD(0, 0.5, 0, -1).ToString());
    }
}
