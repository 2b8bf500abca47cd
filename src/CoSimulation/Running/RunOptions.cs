namespace MMICoSimulation.Running;

/// <summary>How <see cref="ScenarioRunner"/> runs a scenario.</summary>
public sealed record RunOptions
{
    /// <summary>Seconds over which an instruction that starts is blended in from the posture it was given, so no joint
    /// jumps (default 0.2 s; 0 switches the blend off). The weight rises linearly, reaching 1 after this time.</summary>
    public double CrossFade { get; init; } = 0.2;

    /// <summary>Longest time one call to the register or an adapter may take (default 30 s); a call that takes longer fails the run.</summary>
    public TimeSpan CallTimeout { get; init; } = TimeSpan.FromSeconds(30);

    /// <summary>Longest time opening a connection may take (default 5 s).</summary>
    public TimeSpan ConnectTimeout { get; init; } = TimeSpan.FromSeconds(5);

    /// <summary>Longest time closing the sessions at the end may take in all (default 5 s); it never fails a run.</summary>
    public TimeSpan CloseTimeout { get; init; } = TimeSpan.FromSeconds(5);

    /// <summary>Overrides the scenario's frame rate when set (frames per second).</summary>
    public double? FrameRate { get; init; }

    /// <summary>Overrides the scenario's maximum duration when set (seconds).</summary>
    public double? MaxDuration { get; init; }
}
