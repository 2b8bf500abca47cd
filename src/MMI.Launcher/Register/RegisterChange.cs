using MMIStandard;

namespace MMILauncher.Register;

/// <summary>What happened to a register entry.</summary>
internal enum RegisterChangeKind
{
    /// <summary>A new ID/endpoint pair was registered.</summary>
    Added,

    /// <summary>An ID/endpoint pair already present was registered again; its description was replaced.</summary>
    Updated,

    /// <summary>The entry left the register; <see cref="RegisterChange.Reason"/> says why.</summary>
    Removed,
}

/// <summary>Why an entry left the register.</summary>
internal enum RegisterRemovalReason
{
    /// <summary>Its process (or someone on its behalf) called UnregisterAdapter/UnregisterService.</summary>
    Unregistered,

    /// <summary>It failed <see cref="RegisterOptions.MaxConsecutiveFailures"/> liveness checks in a row.</summary>
    Unreachable,

    /// <summary>Another ID registered at its address: only one process can listen there, so the old entry is stale.</summary>
    Replaced,
}

/// <summary>One change of the register, raised by <see cref="RegisterService.Changed"/> after the change took effect.</summary>
/// <param name="Kind">Added, updated or removed.</param>
/// <param name="Entry">The entry's state at the change.</param>
/// <param name="Reason">Why it was removed; null unless <paramref name="Kind"/> is <see cref="RegisterChangeKind.Removed"/>.</param>
/// <param name="Detail">A sentence for logs and the status table, e.g. the last liveness error.</param>
internal sealed class RegisterChange(RegisterChangeKind Kind, RegisteredEntryState Entry, RegisterRemovalReason? Reason, string Detail) : EventArgs
{
    public RegisterChangeKind Kind { get; } = Kind;

    public RegisteredEntryState Entry { get; } = Entry;

    public RegisterRemovalReason? Reason { get; } = Reason;

    public string Detail { get; } = Detail;
}

/// <summary>One MMU the register offers, with the endpoints of the adapters that can load it.</summary>
/// <param name="Description">The description the first adapter (in registration order) that lists this ID and name reported.</param>
/// <param name="Addresses">Addresses[0] of every adapter listing it, in registration order, without duplicates.</param>
internal sealed record AvailableMmu(MMUDescription Description, IReadOnlyList<MIPAddress> Addresses);

/// <summary>The register at one moment, for the status table.</summary>
/// <param name="TakenAt">When the snapshot was taken.</param>
/// <param name="Adapters">Registered adapters in registration order.</param>
/// <param name="Services">Registered services in registration order.</param>
/// <param name="Mmus">Available MMUs as of <paramref name="MmusQueriedAt"/>; empty if they were never queried.</param>
/// <param name="MmusQueriedAt">When the adapters were last asked for their MMUs; null if never.</param>
internal sealed record RegisterSnapshot(
    DateTimeOffset TakenAt,
    IReadOnlyList<RegisteredEntryState> Adapters,
    IReadOnlyList<RegisteredEntryState> Services,
    IReadOnlyList<AvailableMmu> Mmus,
    DateTimeOffset? MmusQueriedAt);
