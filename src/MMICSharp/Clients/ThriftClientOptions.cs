namespace MMICSharp.Clients;

/// <summary>Timeouts and retry policy of a <see cref="ThriftClient{TClient}"/>.</summary>
/// <remarks>
/// A timeout is a positive <see cref="TimeSpan"/> or <see cref="Timeout.InfiniteTimeSpan"/> (no limit). The defaults
/// suit MMI peers on one machine or a LAN; a client of a peer that is known to compute for long (a planner, a
/// co-simulation step) should raise <see cref="CallTimeout"/> rather than disable it.
/// </remarks>
public sealed record ThriftClientOptions
{
    /// <summary>
    /// Time allowed to establish the TCP connection, per attempt. Default: 5 seconds (<see cref="DefaultConnectTimeout"/>).
    /// A refused connection fails at once, without waiting for it.
    /// </summary>
    public TimeSpan ConnectTimeout { get; init; } = DefaultConnectTimeout;

    /// <summary>
    /// Time allowed for one call from sending the request to having read the reply. Default: 30 seconds
    /// (<see cref="DefaultCallTimeout"/>). Time spent waiting for earlier calls on the same client and connecting is not
    /// counted.
    /// </summary>
    public TimeSpan CallTimeout { get; init; } = DefaultCallTimeout;

    /// <summary>
    /// Whether a call that only reads state (e.g. <c>GetStatus</c>, <c>GetRegisteredServices</c>) is sent once more, on
    /// a new connection, when the reused connection it went out on turns out to be broken. Default: <see langword="true"/>.
    /// </summary>
    /// <remarks>
    /// A peer that restarted leaves the old connection dead; this hides that for calls that are safe to repeat. Calls
    /// that change state are never repeated, because the peer may have executed them before the connection broke. A
    /// timed-out call is never repeated: the peer is slow, not gone, and a repeat would double the wait.
    /// </remarks>
    public bool RetryIdempotentCalls { get; init; } = true;

    /// <summary>Default of <see cref="ConnectTimeout"/>: 5 seconds.</summary>
    public static TimeSpan DefaultConnectTimeout { get; } = TimeSpan.FromSeconds(5);

    /// <summary>Default of <see cref="CallTimeout"/>: 30 seconds.</summary>
    public static TimeSpan DefaultCallTimeout { get; } = TimeSpan.FromSeconds(30);

    // Declared after the default values: static initialisers run in textual order.
    /// <summary>The options every client uses unless given others: the defaults of each property.</summary>
    public static ThriftClientOptions Default { get; } = new();

    internal void Validate()
    {
        Check(ConnectTimeout, nameof(ConnectTimeout));
        Check(CallTimeout, nameof(CallTimeout));

        static void Check(TimeSpan value, string name)
        {
            if (value != Timeout.InfiniteTimeSpan && (value <= TimeSpan.Zero || value.TotalMilliseconds > int.MaxValue))
            {
                throw new ArgumentOutOfRangeException(name, value,
                    $"{name} must be positive and at most {int.MaxValue} ms, or Timeout.InfiniteTimeSpan.");
            }
        }
    }
}
