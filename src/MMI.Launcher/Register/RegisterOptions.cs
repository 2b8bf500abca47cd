using System.Net;

namespace MMILauncher.Register;

/// <summary>Settings of the MMI register: where it listens, how it checks liveness, how it caches the MMU list.</summary>
/// <remarks>
/// The defaults suit peers on one machine: a dead adapter is gone from the lists within about
/// <see cref="LivenessInterval"/> × <see cref="MaxConsecutiveFailures"/> (9 s), while a peer that is busy for a moment
/// (a long DoStep, a garbage collection) is not dropped for one missed answer.
/// </remarks>
internal sealed record RegisterOptions
{
    /// <summary>MOSIM's register port (RuntimeData.MMIRegisterAddress).</summary>
    public const int DefaultPort = 9009;

    /// <summary>Interface and port the register listens on. Default 127.0.0.1:9009; port 0 lets the system choose (tests).</summary>
    public IPEndPoint Endpoint { get; init; } = new(IPAddress.Loopback, DefaultPort);

    /// <summary>Time between two liveness checks (GetStatus) of every registered adapter and service. Default 3 s.</summary>
    public TimeSpan LivenessInterval { get; init; } = TimeSpan.FromSeconds(3);

    /// <summary>Consecutive failed checks after which an entry is removed. Default 3.</summary>
    public int MaxConsecutiveFailures { get; init; } = 3;

    /// <summary>Connect and call timeout of the connection the register keeps to each peer (liveness checks). Default 2 s.</summary>
    public TimeSpan CallTimeout { get; init; } = TimeSpan.FromSeconds(2);

    /// <summary>
    /// How long a GetAvailableMMUs answer is reused while no adapter came or went. Default 2 s: long enough that a client
    /// asking repeatedly does not hit every adapter each time, short enough that an adapter which rescanned its MMU
    /// folder shows its new MMUs at once for a person watching.
    /// </summary>
    public TimeSpan MmuCacheTtl { get; init; } = TimeSpan.FromSeconds(2);

    /// <summary>Most time one adapter may take to answer GetLoadableMMUs (including waiting for its connection); a slower one contributes nothing to that answer. Default 2 s.</summary>
    public TimeSpan MmuQueryTimeout { get; init; } = TimeSpan.FromSeconds(2);

    /// <summary>Throws if a value cannot work (non-positive times, fewer than one failure).</summary>
    /// <exception cref="ArgumentOutOfRangeException">A setting is out of range.</exception>
    public void Validate()
    {
        // The settings are checked as one object; the "parameter" named is the setting that is wrong.
#pragma warning disable MA0015
        ArgumentNullException.ThrowIfNull(Endpoint, nameof(Endpoint));
        Positive(LivenessInterval, nameof(LivenessInterval));
        Positive(CallTimeout, nameof(CallTimeout));
        Positive(MmuQueryTimeout, nameof(MmuQueryTimeout));
        if (MmuCacheTtl < TimeSpan.Zero)
        {
            throw new ArgumentOutOfRangeException(nameof(MmuCacheTtl), MmuCacheTtl, "MmuCacheTtl must not be negative (0 disables the cache).");
        }

        if (MaxConsecutiveFailures < 1)
        {
            throw new ArgumentOutOfRangeException(nameof(MaxConsecutiveFailures), MaxConsecutiveFailures, "MaxConsecutiveFailures must be at least 1.");
        }

        static void Positive(TimeSpan value, string name)
        {
            if (value <= TimeSpan.Zero || value.TotalMilliseconds > int.MaxValue)
            {
                throw new ArgumentOutOfRangeException(name, value, $"{name} must be positive and at most {int.MaxValue} ms.");
            }
        }
#pragma warning restore MA0015
    }
}
