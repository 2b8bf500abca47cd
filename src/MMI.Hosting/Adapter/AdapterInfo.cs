using System.Reflection;

namespace MMIHosting.Adapter;

/// <summary>Facts about this build of the adapter.</summary>
internal static class AdapterInfo
{
    /// <summary>The informational version of the adapter assembly.</summary>
    public static string Version { get; } =
        typeof(AdapterInfo).Assembly.GetCustomAttribute<AssemblyInformationalVersionAttribute>()?.InformationalVersion.Split('+')[0]
        ?? typeof(AdapterInfo).Assembly.GetName().Version?.ToString() ?? "0";
}
