namespace MMILauncher.Status;

/// <summary>One adapter or service in the status table.</summary>
/// <param name="Kind"><c>adapter</c> or <c>service</c>.</param>
/// <param name="Name">Its name.</param>
/// <param name="Address">host:port, or <c>-</c> before it got one.</param>
/// <param name="State">e.g. <c>running</c>, <c>registered</c>, <c>restarting</c>, <c>crash loop</c>.</param>
/// <param name="Restarts">Restarts by the launcher; <c>-</c> for processes the launcher did not start.</param>
internal sealed record ExecutableStatus(string Kind, string Name, string Address, string State, string Restarts);

/// <summary>One MMU and the adapters that can load it.</summary>
internal sealed record MmuStatus(string Name, string Id, string MotionType, IReadOnlyList<string> Adapters);

/// <summary>Everything the status table shows, from a running launcher or from a register queried remotely.</summary>
internal sealed record StatusSnapshot(string Register, IReadOnlyList<ExecutableStatus> Executables, IReadOnlyList<MmuStatus> Mmus, IReadOnlyList<string> Problems);
