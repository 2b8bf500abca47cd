using MMIStandard;

namespace MMIHosting.Adapter;

/// <summary>Settings of an adapter; the command line fills them, tests and benchmarks set them directly.</summary>
public sealed record AdapterOptions
{
    /// <summary>Where to listen. Defaults to 127.0.0.1:8900 (MOSIM's C# adapter port); port 0 picks a free one.</summary>
    public MIPAddress Address { get; init; } = new("127.0.0.1", 8900);

    /// <summary>The MMI register to register with, and that MMUs reach services through; null for none. Defaults to null.</summary>
    public MIPAddress? RegisterAddress { get; init; }

    /// <summary>Folders whose subfolders and <c>.zip</c> files are MMU packages.</summary>
    public IReadOnlyList<string> MmuRoots { get; init; } = [];

    /// <summary>Register with <see cref="RegisterAddress"/> (when one is given). Defaults to true.</summary>
    public bool Register { get; init; } = true;

    /// <summary>A scene with no call for this long is closed. Defaults to 30 minutes; <see cref="Timeout.InfiniteTimeSpan"/> never closes.</summary>
    public TimeSpan SessionTimeout { get; init; } = TimeSpan.FromMinutes(30);

    /// <summary>
    /// How long a DoStep may take before it is answered without the MMU's result (the input posture, an
    /// <c>exception</c> event). Defaults to 2 seconds; <see cref="Timeout.InfiniteTimeSpan"/> waits forever and runs the
    /// MMU on the connection's thread.
    /// </summary>
    public TimeSpan StepBudget { get; init; } = TimeSpan.FromSeconds(2);

    /// <summary>The same for every other MMU call (Initialize, AssignInstruction, checkpoints, …). Defaults to 60 seconds.</summary>
    public TimeSpan CallBudget { get; init; } = TimeSpan.FromSeconds(60);

    /// <summary>How often the MMU roots are rescanned even without file-system events. Defaults to 5 seconds; zero turns polling off.</summary>
    public TimeSpan RescanInterval { get; init; } = TimeSpan.FromSeconds(5);

    /// <summary>Largest Thrift message accepted, in bytes. Defaults to 64 MiB.</summary>
    public int MaxMessageSize { get; init; } = 64 * 1024 * 1024;

    /// <summary>How often the registration is checked (and renewed when the register restarted). Defaults to 3 seconds.</summary>
    public TimeSpan RegisterCheckInterval { get; init; } = TimeSpan.FromSeconds(3);

    /// <summary>
    /// On shutdown, how long calls that are running may take to finish before they are cancelled and their connections
    /// closed. Defaults to 5 seconds.
    /// </summary>
    public TimeSpan ShutdownGracePeriod { get; init; } = TimeSpan.FromSeconds(5);

    /// <summary>The adapter's name in its registration. Defaults to <c>MMIAdapterCSharp</c>.</summary>
    public string Name { get; init; } = "MMIAdapterCSharp";
}
