namespace MMILauncher.Supervision;

/// <summary>How children are restarted and stopped.</summary>
public sealed record SupervisionPolicy
{
    /// <summary>Delay before the first restart; doubled after each further failure. Defaults to 0.5 s.</summary>
    public TimeSpan FirstRestartDelay { get; init; } = TimeSpan.FromMilliseconds(500);

    /// <summary>Longest delay between restarts. Defaults to 30 s.</summary>
    public TimeSpan MaxRestartDelay { get; init; } = TimeSpan.FromSeconds(30);

    /// <summary>A child that ran this long counts as healthy again: its backoff starts over. Defaults to 30 s.</summary>
    public TimeSpan StableAfter { get; init; } = TimeSpan.FromSeconds(30);

    /// <summary>Failures within <see cref="CrashLoopWindow"/> after which the launcher gives up on a child. Defaults to 5.</summary>
    public int CrashLoopLimit { get; init; } = 5;

    /// <summary>Window of <see cref="CrashLoopLimit"/>. Defaults to 2 minutes.</summary>
    public TimeSpan CrashLoopWindow { get; init; } = TimeSpan.FromMinutes(2);

    /// <summary>How long a child may take to exit after SIGTERM before it is killed. Defaults to 5 s.</summary>
    public TimeSpan StopTimeout { get; init; } = TimeSpan.FromSeconds(5);

    /// <summary>Lines of a child's output kept to show when it fails. Defaults to 20.</summary>
    public int TailLines { get; init; } = 20;
}
