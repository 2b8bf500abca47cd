using MMIStandard;

namespace MMI.Hosting.Tests.Support;

internal static class Sessions
{
    /// <summary>CreateSession, LoadMMUs and Initialize (with the default avatar) — what every co-simulator does first.</summary>
    public static async Task<Dictionary<string, string>> OpenAsync(MMIAdapter.Client client, string sessionId, string mmuId, Dictionary<string, string>? properties = null)
    {
        Assert.True((await client.CreateSession(sessionId)).Successful);
        var loaded = await client.LoadMMUs([mmuId], sessionId);
        Assert.True(loaded.ContainsKey(mmuId), $"LoadMMUs did not load {mmuId}");
        var avatarId = sessionId.Contains(':') ? sessionId.Split(':')[1] : "0";
        var init = await client.Initialize(Postures.Avatar(avatarId), properties ?? [], mmuId, sessionId);
        Assert.True(init.Successful, string.Join(" ", init.LogData ?? []));
        return loaded;
    }
}
