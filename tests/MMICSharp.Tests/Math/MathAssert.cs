using MMIStandard;

namespace MMICSharp.Tests.Math;

/// <summary>Tolerant comparisons for vectors and quaternions (q and −q are the same rotation).</summary>
internal static class MathAssert
{
    public static void Near(double expected, double actual, double tolerance, string what = "")
    {
        Assert.True(System.Math.Abs(expected - actual) <= tolerance, $"{what} expected {expected:R}, got {actual:R} (tolerance {tolerance})");
    }

    public static void Near(MVector3 expected, MVector3 actual, double tolerance, string what = "")
    {
        Assert.NotNull(actual);
        var ok = System.Math.Abs(expected.X - actual.X) <= tolerance
                 && System.Math.Abs(expected.Y - actual.Y) <= tolerance
                 && System.Math.Abs(expected.Z - actual.Z) <= tolerance;
        Assert.True(ok, $"{what} expected ({expected.X:R}, {expected.Y:R}, {expected.Z:R}), got ({actual.X:R}, {actual.Y:R}, {actual.Z:R})");
    }

    public static void Near(MQuaternion expected, MQuaternion actual, double tolerance, string what = "")
    {
        Assert.NotNull(actual);
        Assert.True(Within(expected, actual, tolerance),
            $"{what} expected ({expected.X:R}, {expected.Y:R}, {expected.Z:R}, {expected.W:R}), got ({actual.X:R}, {actual.Y:R}, {actual.Z:R}, {actual.W:R})");
    }

    /// <summary>Equal as rotations: component-wise within tolerance for q or for −q.</summary>
    public static void SameRotation(MQuaternion expected, MQuaternion actual, double tolerance, string what = "")
    {
        Assert.NotNull(actual);
        var negated = new MQuaternion(-expected.X, -expected.Y, -expected.Z, -expected.W);
        Assert.True(Within(expected, actual, tolerance) || Within(negated, actual, tolerance),
            $"{what} expected ±({expected.X:R}, {expected.Y:R}, {expected.Z:R}, {expected.W:R}), got ({actual.X:R}, {actual.Y:R}, {actual.Z:R}, {actual.W:R})");
    }

    public static void Finite(MQuaternion q)
    {
        Assert.True(double.IsFinite(q.X) && double.IsFinite(q.Y) && double.IsFinite(q.Z) && double.IsFinite(q.W), "quaternion has a non-finite component");
    }

    private static bool Within(MQuaternion a, MQuaternion b, double tolerance) =>
        System.Math.Abs(a.X - b.X) <= tolerance && System.Math.Abs(a.Y - b.Y) <= tolerance
        && System.Math.Abs(a.Z - b.Z) <= tolerance && System.Math.Abs(a.W - b.W) <= tolerance;
}
