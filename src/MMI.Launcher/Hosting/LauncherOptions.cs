using MMILauncher.Supervision;
using MMIStandard;

namespace MMILauncher.Hosting;

/// <summary>Settings of <c>mmi-launcher run</c> and of <see cref="LauncherHost.Start"/>.</summary>
public sealed record LauncherOptions
{
    /// <summary>The environment folder. Defaults to <c>./Environment</c>.</summary>
    public string Environment { get; init; } = "Environment";

    /// <summary>Where the register listens. Defaults to 127.0.0.1:9009 (MOSIM's port); port 0 picks a free one.</summary>
    public MIPAddress RegisterAddress { get; init; } = new("127.0.0.1", 9009);

    /// <summary>First port handed to children (adapters and services). Defaults to 8900, as MOSIM's launcher.</summary>
    public int FirstChildPort { get; init; } = 8900;

    /// <summary>Restart and stop behaviour of the children.</summary>
    public SupervisionPolicy Supervision { get; init; } = new();

    /// <summary>How often the register checks each registered adapter and service. Defaults to 3 s.</summary>
    public TimeSpan LivenessInterval { get; init; } = TimeSpan.FromSeconds(3);

    /// <summary>Consecutive failed checks after which an entry is removed. Defaults to 3.</summary>
    public int LivenessFailures { get; init; } = 3;
}
