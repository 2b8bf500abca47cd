using MMICSharp.Clients;
using MMIStandard;

namespace MMILauncher.Register;

/// <summary>What a register entry is: an adapter (MMIAdapter) or a service (MMIServiceBase and derived).</summary>
internal enum RegisterEntryKind
{
    /// <summary>An MMI adapter; serves <see cref="MMIAdapter"/>.</summary>
    Adapter,

    /// <summary>An MMI service; serves a service derived from <see cref="MMIServiceBase"/>.</summary>
    Service,
}

/// <summary>
/// Identity of an entry: its ID and its endpoint (Addresses[0]). Two instances of one adapter kind share an ID and
/// differ in the endpoint, so both stay registered. Host names compare without case (DNS is case-insensitive);
/// <c>localhost</c> and <c>127.0.0.1</c> are different keys, as the register cannot know they are the same peer.
/// </summary>
/// <param name="Id">The description's ID, compared ordinally.</param>
/// <param name="Host">Host of Addresses[0], lower case.</param>
/// <param name="Port">Port of Addresses[0].</param>
internal readonly record struct RegisterEntryKey(string Id, string Host, int Port)
{
    /// <summary>The key of <paramref name="id"/> at <paramref name="address"/>.</summary>
    public static RegisterEntryKey Of(string id, MIPAddress address) => new(id, address.Address.ToLowerInvariant(), address.Port);
}

/// <summary>What the register knows about one entry at one moment (for the status table and events).</summary>
/// <param name="Kind">Adapter or service.</param>
/// <param name="Id">The description's ID.</param>
/// <param name="Name">The description's name.</param>
/// <param name="Language">The description's language.</param>
/// <param name="Address">The endpoint the entry is keyed by and checked at (Addresses[0]).</param>
/// <param name="AdapterDescription">The registered description of an adapter; null for a service.</param>
/// <param name="ServiceDescription">The registered description of a service; null for an adapter.</param>
/// <param name="RegisteredAt">When it was first registered.</param>
/// <param name="UpdatedAt">When it was last registered again (equal to <paramref name="RegisteredAt"/> if never).</param>
/// <param name="LastSeen">When the last liveness check succeeded; null before the first success.</param>
/// <param name="ConsecutiveFailures">Liveness checks failed in a row since the last success (0 = healthy).</param>
/// <param name="LastError">Why the last failed check failed; null once a check succeeds.</param>
internal sealed record RegisteredEntryState(
    RegisterEntryKind Kind,
    string Id,
    string Name,
    string Language,
    MIPAddress Address,
    MAdapterDescription? AdapterDescription,
    MServiceDescription? ServiceDescription,
    DateTimeOffset RegisteredAt,
    DateTimeOffset UpdatedAt,
    DateTimeOffset? LastSeen,
    int ConsecutiveFailures,
    string? LastError)
{
    /// <summary><c>host:port</c> of <see cref="Address"/>.</summary>
    public string Endpoint => $"{Address.Address}:{Address.Port}";
}

/// <summary>
/// One registered adapter or service: its description, its liveness counters and the one persistent connection the
/// register keeps to it (liveness checks and GetLoadableMMUs go over it, so checking never opens a connection per
/// check). The connection is closed when the entry is removed.
/// </summary>
internal sealed class RegisteredEntry : IDisposable
{
    private static readonly string[] IdempotentServiceMethods = ["GetStatus", "GetDescription"];
    private readonly Lock _lock = new();
    private readonly MMIAdapterClient? _adapterClient;
    private readonly ThriftServiceClient<MMIServiceBase.IAsync, MMIServiceBase.Client>? _serviceClient;
    private MAdapterDescription? _adapter;
    private MServiceDescription? _service;
    private DateTimeOffset _updatedAt;
    private DateTimeOffset? _lastSeen;
    private int _failures;
    private string? _lastError;
    private bool _mmuQueryFailing;
    private volatile bool _removed;

    private RegisteredEntry(RegisterEntryKind kind, RegisterEntryKey key, MIPAddress address, DateTimeOffset now, ThriftClientOptions clientOptions)
    {
        Kind = kind;
        Key = key;
        Address = address;
        RegisteredAt = now;
        _updatedAt = now;
        if (kind == RegisterEntryKind.Adapter)
        {
            _adapterClient = new MMIAdapterClient(address, clientOptions);
        }
        else
        {
            _serviceClient = new ThriftServiceClient<MMIServiceBase.IAsync, MMIServiceBase.Client>(address, p => new MMIServiceBase.Client(p), clientOptions,
                IdempotentServiceMethods);
        }
    }

    /// <summary>Adapter or service.</summary>
    public RegisterEntryKind Kind { get; }

    /// <summary>ID and endpoint.</summary>
    public RegisterEntryKey Key { get; }

    /// <summary>The endpoint (a copy of Addresses[0] at the first registration; the key guarantees it never changes).</summary>
    public MIPAddress Address { get; }

    /// <summary><c>host:port</c> of <see cref="Address"/>.</summary>
    public string Endpoint => $"{Address.Address}:{Address.Port}";

    /// <summary>When the entry was first registered.</summary>
    public DateTimeOffset RegisteredAt { get; }

    /// <summary>The current description of an adapter entry.</summary>
    public MAdapterDescription AdapterDescription => Volatile.Read(ref _adapter) ?? throw new InvalidOperationException("Not an adapter entry.");

    /// <summary>The current description of a service entry.</summary>
    public MServiceDescription ServiceDescription => Volatile.Read(ref _service) ?? throw new InvalidOperationException("Not a service entry.");

    /// <summary>Whether the entry has left the register (unregistered, unreachable or the register stopped).</summary>
    public bool IsRemoved => _removed;

    /// <summary>A new adapter entry with its (not yet connected) client.</summary>
    public static RegisteredEntry ForAdapter(MAdapterDescription description, RegisterEntryKey key, MIPAddress address, DateTimeOffset now, ThriftClientOptions clientOptions) =>
        new(RegisterEntryKind.Adapter, key, address, now, clientOptions) { _adapter = description };

    /// <summary>A new service entry with its (not yet connected) client.</summary>
    public static RegisteredEntry ForService(MServiceDescription description, RegisterEntryKey key, MIPAddress address, DateTimeOffset now, ThriftClientOptions clientOptions) =>
        new(RegisterEntryKind.Service, key, address, now, clientOptions) { _service = description };

    /// <summary>
    /// Replaces the description after a second registration at the same ID and endpoint. The peer has just proven it
    /// is alive, so the failure count starts again.
    /// </summary>
    public void Update(MAdapterDescription? adapter, MServiceDescription? service, DateTimeOffset now)
    {
        lock (_lock)
        {
            if (adapter != null)
            {
                Volatile.Write(ref _adapter, adapter);
            }

            if (service != null)
            {
                Volatile.Write(ref _service, service);
            }

            _updatedAt = now;
            _failures = 0;
            _lastError = null;
        }
    }

    /// <summary>One liveness check: GetStatus on the entry's connection.</summary>
    /// <exception cref="Exception">Whatever the client throws when the peer does not answer properly.</exception>
    public Task ProbeAsync(CancellationToken cancellationToken) =>
        _adapterClient != null ? _adapterClient.GetStatus(cancellationToken) : _serviceClient!.Service.GetStatus(cancellationToken);

    /// <summary>The MMUs the adapter can load (GetLoadableMMUs) over the entry's connection.</summary>
    public Task<List<MMUDescription>> GetLoadableMMUsAsync(CancellationToken cancellationToken) =>
        (_adapterClient ?? throw new InvalidOperationException("Not an adapter entry.")).GetLoadableMMUs(cancellationToken);

    /// <summary>Records a successful check; returns how many checks had failed before it.</summary>
    public int ReportSuccess(DateTimeOffset now)
    {
        lock (_lock)
        {
            var before = _failures;
            _failures = 0;
            _lastError = null;
            _lastSeen = now;
            return before;
        }
    }

    /// <summary>Records a failed check; returns the number of consecutive failures now.</summary>
    public int ReportFailure(string error)
    {
        lock (_lock)
        {
            _lastError = error;
            return ++_failures;
        }
    }

    /// <summary>Records the outcome of a GetLoadableMMUs query; returns true if it differs from the last one (worth logging once).</summary>
    public bool ReportMmuQuery(bool failed)
    {
        lock (_lock)
        {
            var changed = _mmuQueryFailing != failed;
            _mmuQueryFailing = failed;
            return changed;
        }
    }

    /// <summary>A consistent copy of the entry's state.</summary>
    public RegisteredEntryState ToState()
    {
        lock (_lock)
        {
            var adapter = Volatile.Read(ref _adapter);
            var service = Volatile.Read(ref _service);
            var name = adapter?.Name ?? service?.Name ?? string.Empty;
            var language = adapter?.Language ?? service?.Language ?? string.Empty;
            return new RegisteredEntryState(Kind, Key.Id, name, language, new MIPAddress(Address.Address, Address.Port), adapter, service, RegisteredAt,
                _updatedAt, _lastSeen, _failures, _lastError);
        }
    }

    /// <summary>Marks the entry removed and closes its connection; a check under way then fails and is ignored.</summary>
    public void Dispose()
    {
        _removed = true;
        _adapterClient?.Dispose();
        _serviceClient?.Dispose();
    }
}
