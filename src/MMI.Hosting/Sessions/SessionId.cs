namespace MMIHosting.Sessions;

/// <summary>
/// A session id as MOSIM clients send it: <c>"&lt;sceneId&gt;:&lt;avatarId&gt;"</c>. Anything that is not exactly two
/// non-empty parts is a scene id on its own with avatar <c>"0"</c>, as MOSIM's C# adapter reads it (ids of nested
/// co-simulations carry no <c>':'</c>).
/// </summary>
/// <param name="Scene">The scene part.</param>
/// <param name="Avatar">The avatar part (<see cref="DefaultAvatar"/> when the id names only a scene).</param>
public readonly record struct SessionId(string Scene, string Avatar)
{
    /// <summary>The avatar used when the id names only a scene.</summary>
    public const string DefaultAvatar = "0";

    /// <summary>Splits a session id; null or empty ids give <see langword="false"/>.</summary>
    /// <param name="text">The id as the client sent it.</param>
    /// <param name="id">The parts.</param>
    /// <returns>Whether there was an id.</returns>
    public static bool TryParse(string? text, out SessionId id)
    {
        if (string.IsNullOrEmpty(text))
        {
            id = default;
            return false;
        }

        var parts = text.Split(':');
        id = parts.Length == 2 && parts[0].Length > 0 && parts[1].Length > 0
            ? new SessionId(parts[0], parts[1])
            : new SessionId(text, DefaultAvatar);
        return true;
    }

    /// <summary>The id in MOSIM's form, <c>"&lt;scene&gt;:&lt;avatar&gt;"</c>.</summary>
    /// <returns>The id.</returns>
    public override string ToString() => $"{Scene}:{Avatar}";
}
