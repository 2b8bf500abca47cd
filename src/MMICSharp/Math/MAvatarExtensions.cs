namespace MMIStandard;

/// <summary>Helpers for <see cref="MAvatar"/>.</summary>
public static class MAvatarExtensions
{
    /// <summary>Shallow copy of an avatar (as in MOSIM): a new <see cref="MAvatar"/> whose Description and PostureValues
    /// are the same objects; the SceneObjects list and Properties map are new collections with the same entries.</summary>
    /// <param name="avatar">The avatar.</param>
    /// <returns>A new avatar.</returns>
    public static MAvatar Clone(this MAvatar avatar)
    {
        ArgumentNullException.ThrowIfNull(avatar);
        var copy = new MAvatar(avatar.ID, avatar.Name, avatar.Description, avatar.PostureValues);
        if (avatar.SceneObjects != null)
        {
            copy.SceneObjects = new List<string>(avatar.SceneObjects);
        }

        if (avatar.Properties != null)
        {
            copy.Properties = new Dictionary<string, string>(avatar.Properties, StringComparer.Ordinal);
        }

        return copy;
    }
}
