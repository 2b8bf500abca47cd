namespace MMIStandard;

/// <summary>Reads the target position (metres) of an <see cref="MTranslationConstraint"/>: the centre of its limits.
/// Missing limits count as [0, 0].</summary>
public static class MTranslationConstraintExtensions
{
    /// <summary>The centre of the limits on all three axes.</summary>
    /// <param name="constraint">The constraint.</param>
    /// <returns>A new vector (metres).</returns>
    public static MVector3 GetVector3(this MTranslationConstraint constraint)
    {
        ArgumentNullException.ThrowIfNull(constraint);
        return MIntervalExtensions.Centre(constraint.Limits);
    }

    /// <summary>Centre of the X limits (metres).</summary>
    /// <param name="constraint">The constraint.</param>
    /// <returns>The midpoint.</returns>
    public static double X(this MTranslationConstraint constraint) => GetVector3(constraint).X;

    /// <summary>Centre of the Y limits (metres).</summary>
    /// <param name="constraint">The constraint.</param>
    /// <returns>The midpoint.</returns>
    public static double Y(this MTranslationConstraint constraint) => GetVector3(constraint).Y;

    /// <summary>Centre of the Z limits (metres).</summary>
    /// <param name="constraint">The constraint.</param>
    /// <returns>The midpoint.</returns>
    public static double Z(this MTranslationConstraint constraint) => GetVector3(constraint).Z;
}
