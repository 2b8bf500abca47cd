namespace MMIStandard;

/// <summary>Helpers for <see cref="MAvatarPostureValues"/>.</summary>
public static class MAvatarPostureValuesExtensions
{
    /// <summary>Copies the avatar ID and the PostureData values into a new object (a new list).</summary>
    /// <param name="old">The values to copy.</param>
    /// <returns>A new <see cref="MAvatarPostureValues"/>; PartialJointList is not copied (as in MOSIM).</returns>
    public static MAvatarPostureValues Copy(this MAvatarPostureValues old)
    {
        ArgumentNullException.ThrowIfNull(old);
        return new MAvatarPostureValues(old.AvatarID, old.PostureData == null ? null : new List<double>(old.PostureData));
    }
}
