namespace MMILauncher.Supervision;

/// <summary>Where a supervised child is in its life.</summary>
internal enum ChildState
{
    /// <summary>Not started yet.</summary>
    Pending,

    /// <summary>The process runs.</summary>
    Running,

    /// <summary>It exited unexpectedly and waits for its restart.</summary>
    Restarting,

    /// <summary>It failed too often in a short time; the launcher gave up on it.</summary>
    CrashLoop,

    /// <summary>It could not be started at all (e.g. the interpreter is missing).</summary>
    Failed,

    /// <summary>Stopped by the launcher.</summary>
    Stopped,
}
