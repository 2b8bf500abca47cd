using System.Globalization;
using MMIStandard;

namespace MMIServices.Common;

/// <summary>
/// Checks of service arguments that refuse bad input with an <see cref="ArgumentException"/> naming the argument and
/// what is wrong with it (the first offending value), so that no NaN or null travels into the kinematics.
/// </summary>
public static class Require
{
    /// <summary>Smallest quaternion norm accepted as a rotation; shorter ones have no meaningful direction.</summary>
    public const double MinimumRotationNorm = 1e-9;

    /// <summary>A vector with three finite components.</summary>
    /// <param name="vector">The vector.</param>
    /// <param name="name">The argument's name for the message.</param>
    /// <returns><paramref name="vector"/>.</returns>
    /// <exception cref="ArgumentException">The vector is null or has a NaN or infinite component.</exception>
    public static MVector3 FiniteVector(MVector3? vector, string name)
    {
        if (vector == null)
        {
            throw new ArgumentException($"{name} is null.", name);
        }

        if (!double.IsFinite(vector.X) || !double.IsFinite(vector.Y) || !double.IsFinite(vector.Z))
        {
            throw new ArgumentException(Invariant($"{name} must have finite components; got ({vector.X}, {vector.Y}, {vector.Z})."), name);
        }

        return vector;
    }

    /// <summary>A quaternion with finite components and a norm of at least <see cref="MinimumRotationNorm"/>.</summary>
    /// <param name="rotation">The quaternion.</param>
    /// <param name="name">The argument's name for the message.</param>
    /// <returns><paramref name="rotation"/>.</returns>
    /// <exception cref="ArgumentException">The quaternion is null, has a NaN or infinite component, or is (nearly) zero.</exception>
    public static MQuaternion Rotation(MQuaternion? rotation, string name)
    {
        if (rotation == null)
        {
            throw new ArgumentException($"{name} is null.", name);
        }

        var (x, y, z, w) = (rotation.X, rotation.Y, rotation.Z, rotation.W);
        if (!double.IsFinite(x) || !double.IsFinite(y) || !double.IsFinite(z) || !double.IsFinite(w))
        {
            throw new ArgumentException(Invariant($"{name} must have finite components; got ({x}, {y}, {z}, {w})."), name);
        }

        if (Math.Sqrt((x * x) + (y * y) + (z * z) + (w * w)) < MinimumRotationNorm)
        {
            throw new ArgumentException(Invariant($"{name} is not a rotation: the quaternion ({x}, {y}, {z}, {w}) has (nearly) zero length."), name);
        }

        return rotation;
    }

    /// <summary>A transform with finite position and a valid rotation.</summary>
    /// <param name="transform">The transform.</param>
    /// <param name="name">The argument's name for the message.</param>
    /// <returns><paramref name="transform"/>.</returns>
    /// <exception cref="ArgumentException">The transform, its position or rotation is null or not finite, or the rotation is zero.</exception>
    public static MTransform Transform(MTransform? transform, string name)
    {
        if (transform == null)
        {
            throw new ArgumentException($"{name} is null.", name);
        }

        FiniteVector(transform.Position, name + ".Position");
        Rotation(transform.Rotation, name + ".Rotation");
        return transform;
    }

    /// <summary>Posture values with an avatar ID and finite PostureData.</summary>
    /// <param name="posture">The posture values.</param>
    /// <param name="name">The argument's name for the message.</param>
    /// <returns><paramref name="posture"/>.</returns>
    /// <exception cref="ArgumentException">The posture or its PostureData is null, the avatar ID is null or empty, or a
    /// value is NaN or infinite.</exception>
    public static MAvatarPostureValues PostureValues(MAvatarPostureValues? posture, string name)
    {
        if (posture == null)
        {
            throw new ArgumentException($"{name} is null.", name);
        }

        if (string.IsNullOrEmpty(posture.AvatarID))
        {
            throw new ArgumentException($"{name} has no AvatarID.", name);
        }

        var data = posture.PostureData ?? throw new ArgumentException($"{name} (avatar '{posture.AvatarID}') has no PostureData.", name);
        for (var i = 0; i < data.Count; i++)
        {
            if (!double.IsFinite(data[i]))
            {
                throw new ArgumentException(Invariant($"{name} (avatar '{posture.AvatarID}') has a non-finite PostureData value at index {i}: {data[i]}."), name);
            }
        }

        return posture;
    }

    /// <summary>A finite number.</summary>
    /// <param name="value">The number.</param>
    /// <param name="name">The argument's name for the message.</param>
    /// <returns><paramref name="value"/>.</returns>
    /// <exception cref="ArgumentException">The number is NaN or infinite.</exception>
    public static double Finite(double value, string name)
    {
        return double.IsFinite(value)
            ? value
            : throw new ArgumentException(Invariant($"{name} must be a finite number; got {value}."), name);
    }

    private static string Invariant(FormattableString text) => text.ToString(CultureInfo.InvariantCulture);
}
