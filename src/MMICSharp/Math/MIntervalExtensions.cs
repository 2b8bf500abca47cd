namespace MMIStandard;

/// <summary>Midpoints of the axes of an <see cref="MInterval3"/>. A missing interval counts as [0, 0].</summary>
public static class MIntervalExtensions
{
    /// <summary>Midpoint of the X interval.</summary>
    /// <param name="interval">The interval box.</param>
    /// <returns>(Min + Max) / 2 on X.</returns>
    public static double X(this MInterval3 interval)
    {
        ArgumentNullException.ThrowIfNull(interval);
        return Center(interval.X);
    }

    /// <summary>Midpoint of the Y interval.</summary>
    /// <param name="interval">The interval box.</param>
    /// <returns>(Min + Max) / 2 on Y.</returns>
    public static double Y(this MInterval3 interval)
    {
        ArgumentNullException.ThrowIfNull(interval);
        return Center(interval.Y);
    }

    /// <summary>Midpoint of the Z interval.</summary>
    /// <param name="interval">The interval box.</param>
    /// <returns>(Min + Max) / 2 on Z.</returns>
    public static double Z(this MInterval3 interval)
    {
        ArgumentNullException.ThrowIfNull(interval);
        return Center(interval.Z);
    }

    /// <summary>Midpoint of one interval.</summary>
    /// <param name="interval">The interval, or null.</param>
    /// <returns>(Min + Max) / 2, or 0 for null.</returns>
    public static double Center(this MInterval? interval) => interval == null ? 0 : (interval.Min + interval.Max) / 2;

    internal static MVector3 Centre(MInterval3? limits) =>
        limits == null ? new MVector3(0, 0, 0) : new MVector3(Center(limits.X), Center(limits.Y), Center(limits.Z));
}
