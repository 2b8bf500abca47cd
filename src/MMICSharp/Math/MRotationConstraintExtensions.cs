namespace MMIStandard;

/// <summary>Reads the target rotation of an <see cref="MRotationConstraint"/>. The limits hold Euler angles in
/// <b>degrees</b> (as MOSIM's code uses them, although the IDL comment says radians); the target is their centre.</summary>
public static class MRotationConstraintExtensions
{
    /// <summary>The centre of the Euler limits, in degrees.</summary>
    /// <param name="constraint">The constraint.</param>
    /// <returns>A new vector of Euler angles (degrees).</returns>
    public static MVector3 GetVector3(this MRotationConstraint constraint)
    {
        ArgumentNullException.ThrowIfNull(constraint);
        return MIntervalExtensions.Centre(constraint.Limits);
    }

    /// <summary>The target rotation: <see cref="MQuaternionExtensions.FromEuler"/> of the limit centres (degrees, Unity convention).</summary>
    /// <param name="constraint">The constraint.</param>
    /// <returns>A new unit quaternion.</returns>
    public static MQuaternion GetQuaternion(this MRotationConstraint constraint) => MQuaternionExtensions.FromEuler(GetVector3(constraint));

    /// <summary>Centre of the X limits (degrees).</summary>
    /// <param name="constraint">The constraint.</param>
    /// <returns>The midpoint.</returns>
    public static double X(this MRotationConstraint constraint) => GetVector3(constraint).X;

    /// <summary>Centre of the Y limits (degrees).</summary>
    /// <param name="constraint">The constraint.</param>
    /// <returns>The midpoint.</returns>
    public static double Y(this MRotationConstraint constraint) => GetVector3(constraint).Y;

    /// <summary>Centre of the Z limits (degrees).</summary>
    /// <param name="constraint">The constraint.</param>
    /// <returns>The midpoint.</returns>
    public static double Z(this MRotationConstraint constraint) => GetVector3(constraint).Z;
}
