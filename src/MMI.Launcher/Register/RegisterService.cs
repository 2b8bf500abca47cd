using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Abstractions;
using MMICSharp.Clients;
using MMIStandard;

namespace MMILauncher.Register;

/// <summary>
/// The MMI register (<see cref="MMIRegisterService"/>): which adapters and services are up, where, and which MMUs they
/// offer. Thread-safe: the Thrift server calls it from every connection at once.
/// </summary>
/// <remarks>
/// <para>
/// Where it differs from MOSIM's register (Launcher/MMILauncher.Core/MMIRegisterServiceImplementation.cs): entries are
/// keyed by ID <em>and</em> endpoint (Addresses[0]), so several instances of one adapter kind coexist; registering an
/// ID/endpoint pair already present replaces its description (MOSIM kept the old one); unregistering a pair that is not
/// registered and invalid descriptions answer <c>Successful = false</c> with the reason in <c>LogData</c>. Who registers
/// does not matter: processes the launcher did not start are entries like any other. The <c>sessionID</c> arguments are
/// ignored, as in MOSIM.
/// </para>
/// <para>
/// The eight IDL methods are implemented explicitly because C# forbids a member named like its class
/// (<c>RegisterService</c>); call them through <see cref="MMIRegisterService.IAsync"/>.
/// </para>
/// </remarks>
internal sealed class RegisterService : MMIRegisterService.IAsync, IDisposable
{
    private readonly RegisterOptions _options;
    private readonly ThriftClientOptions _clientOptions;
    private readonly ILogger _logger;
    private readonly TimeProvider _time;
    private readonly Lock _lock = new();

    // Registration order is kept so lists and the status table do not reshuffle.
    private readonly OrderedDictionary<RegisterEntryKey, RegisteredEntry> _adapters = new();
    private readonly OrderedDictionary<RegisterEntryKey, RegisteredEntry> _services = new();

    // Counts every change of the adapter set; a cached MMU list is valid only for the count it was computed at.
    private long _adapterVersion;
    private readonly SemaphoreSlim _refresh = new(1, 1);
    private volatile MmuCache? _mmuCache;
    private bool _disposed;

    /// <summary>Creates an empty register.</summary>
    /// <param name="options">Timeouts and cache settings; defaults when null.</param>
    /// <param name="logger">Receives registrations, removals and unreachable adapters; silent when null.</param>
    /// <param name="time">Clock for timestamps and the cache; the system clock when null.</param>
    public RegisterService(RegisterOptions? options = null, ILogger? logger = null, TimeProvider? time = null)
    {
        _options = options ?? new RegisterOptions();
        _options.Validate();
        _logger = logger ?? NullLogger.Instance;
        _time = time ?? TimeProvider.System;
        _clientOptions = new ThriftClientOptions { ConnectTimeout = _options.CallTimeout, CallTimeout = _options.CallTimeout };
    }

    /// <summary>
    /// Raised after an entry was added, updated or removed, on the thread that made the change (a Thrift connection or
    /// the liveness loop). Handlers must be quick and must not call back into registering; an exception from a handler
    /// is logged and swallowed.
    /// </summary>
    public event EventHandler<RegisterChange>? Changed;

    /// <summary>The settings in force.</summary>
    public RegisterOptions Options => _options;

    /// <summary>The entries the liveness loop checks: every adapter and service, at this moment.</summary>
    public IReadOnlyList<RegisteredEntry> Entries()
    {
        lock (_lock)
        {
            return [.. _adapters.Values, .. _services.Values];
        }
    }

    /// <summary>The register right now, with the MMU list of the last query (which may be older than <see cref="RegisterOptions.MmuCacheTtl"/>).</summary>
    public RegisterSnapshot Snapshot()
    {
        RegisteredEntry[] adapters;
        RegisteredEntry[] services;
        lock (_lock)
        {
            adapters = [.. _adapters.Values];
            services = [.. _services.Values];
        }

        var cache = _mmuCache;
        return new RegisterSnapshot(_time.GetUtcNow(), adapters.Select(a => a.ToState()).ToList(), services.Select(s => s.ToState()).ToList(),
            cache?.Mmus ?? [], cache?.QueriedAt);
    }

    /// <summary>The register right now, with an MMU list no older than <see cref="RegisterOptions.MmuCacheTtl"/> (queried if needed).</summary>
    /// <param name="cancellationToken">Cancels the MMU query.</param>
    public async Task<RegisterSnapshot> GetSnapshotAsync(CancellationToken cancellationToken = default)
    {
        await GetMmusAsync(cancellationToken).ConfigureAwait(false);
        return Snapshot();
    }

    /// <summary>
    /// Every MMU of every registered adapter, merged by (ID, Name) as MOSIM does, with the endpoints of the adapters that
    /// can load it. Served from a cache while no adapter came, went or registered again and the last query is younger
    /// than <see cref="RegisterOptions.MmuCacheTtl"/>; otherwise every adapter is asked at once, each within
    /// <see cref="RegisterOptions.MmuQueryTimeout"/>, and one that fails contributes nothing (logged once until it answers again).
    /// </summary>
    /// <param name="cancellationToken">Cancels the query.</param>
    public async Task<IReadOnlyList<AvailableMmu>> GetMmusAsync(CancellationToken cancellationToken = default)
    {
        if (TryFresh(out var cached))
        {
            return cached;
        }

        // One query at a time: callers arriving during a query wait for it and take its result.
        await _refresh.WaitAsync(cancellationToken).ConfigureAwait(false);
        try
        {
            if (TryFresh(out cached))
            {
                return cached;
            }

            long version;
            RegisteredEntry[] adapters;
            lock (_lock)
            {
                version = _adapterVersion;
                adapters = [.. _adapters.Values];
            }

            var queriedAt = _time.GetUtcNow();
            var lists = await Task.WhenAll(adapters.Select(a => QueryMmusAsync(a, cancellationToken))).ConfigureAwait(false);
            var merged = Merge(adapters, lists);

            // Stored with the version seen before the query: if an adapter came or went meanwhile, the next call queries again.
            _mmuCache = new MmuCache(version, queriedAt, merged);
            return merged;
        }
        finally
        {
            _refresh.Release();
        }
    }

    /// <summary>
    /// Removes <paramref name="entry"/> if it is still registered (it may have been unregistered or replaced meanwhile),
    /// closes its connection, logs the removal and raises <see cref="Changed"/>.
    /// </summary>
    /// <returns>Whether the entry was removed by this call.</returns>
    public bool Remove(RegisteredEntry entry, RegisterRemovalReason reason, string detail)
    {
        ArgumentNullException.ThrowIfNull(entry);
        lock (_lock)
        {
            var entries = entry.Kind == RegisterEntryKind.Adapter ? _adapters : _services;
            if (!entries.TryGetValue(entry.Key, out var current) || !ReferenceEquals(current, entry))
            {
                return false;
            }

            entries.Remove(entry.Key);
            if (entry.Kind == RegisterEntryKind.Adapter)
            {
                Interlocked.Increment(ref _adapterVersion);
            }
        }

        var state = entry.ToState();
        entry.Dispose();
        var what = Describe(entry.Kind);
        if (reason is RegisterRemovalReason.Unreachable or RegisterRemovalReason.Replaced)
        {
            _logger.LogWarning("Removed {Kind} {Id} ({Name}) at {Endpoint}: {Detail}", what, state.Id, state.Name, state.Endpoint, detail);
        }
        else
        {
            _logger.LogInformation("Unregistered {Kind} {Id} ({Name}) at {Endpoint}.", what, state.Id, state.Name, state.Endpoint);
        }

        Raise(new RegisterChange(RegisterChangeKind.Removed, state, reason, detail));
        return true;
    }

    /// <summary>Closes the connection of every entry and empties the register (no events: the register itself is going away).</summary>
    public void Dispose()
    {
        RegisteredEntry[] all;
        lock (_lock)
        {
            if (_disposed)
            {
                return;
            }

            _disposed = true;
            all = [.. _adapters.Values, .. _services.Values];
            _adapters.Clear();
            _services.Clear();
            Interlocked.Increment(ref _adapterVersion);
        }

        foreach (var entry in all)
        {
            entry.Dispose();
        }
    }

    Task<List<MAdapterDescription>> MMIRegisterService.IAsync.GetRegisteredAdapters(string sessionID, CancellationToken cancellationToken)
    {
        lock (_lock)
        {
            return Task.FromResult(_adapters.Values.Select(a => a.AdapterDescription).ToList());
        }
    }

    Task<List<MServiceDescription>> MMIRegisterService.IAsync.GetRegisteredServices(string sessionID, CancellationToken cancellationToken)
    {
        lock (_lock)
        {
            return Task.FromResult(_services.Values.Select(s => s.ServiceDescription).ToList());
        }
    }

    /// <remarks>
    /// The answer is a map keyed by the struct MMUDescription. Keys are distinct by (ID, Name), and the generated C#
    /// MMUDescription compares by value, so a C# client decodes it without losing entries. A fresh map (with fresh
    /// lists) is built per call, so nothing the caller or the serializer does touches the cache.
    /// </remarks>
    async Task<Dictionary<MMUDescription, List<MIPAddress>>> MMIRegisterService.IAsync.GetAvailableMMUs(string sessionID, CancellationToken cancellationToken)
    {
        var mmus = await GetMmusAsync(cancellationToken).ConfigureAwait(false);
        var map = new Dictionary<MMUDescription, List<MIPAddress>>(mmus.Count);
        foreach (var mmu in mmus)
        {
            map[mmu.Description] = mmu.Addresses.Select(a => new MIPAddress(a.Address, a.Port)).ToList();
        }

        return map;
    }

    Task<MBoolResponse> MMIRegisterService.IAsync.RegisterAdapter(MAdapterDescription adapterDescription, CancellationToken cancellationToken) =>
        Task.FromResult(Register(RegisterEntryKind.Adapter, adapterDescription, null));

    Task<MBoolResponse> MMIRegisterService.IAsync.UnregisterAdapter(MAdapterDescription adapterDescription, CancellationToken cancellationToken) =>
        Task.FromResult(Unregister(RegisterEntryKind.Adapter, adapterDescription?.ID, adapterDescription?.Addresses, adapterDescription is null));

    Task<MBoolResponse> MMIRegisterService.IAsync.RegisterService(MServiceDescription serviceDescription, CancellationToken cancellationToken) =>
        Task.FromResult(Register(RegisterEntryKind.Service, null, serviceDescription));

    Task<MBoolResponse> MMIRegisterService.IAsync.UnregisterService(MServiceDescription serviceDescription, CancellationToken cancellationToken) =>
        Task.FromResult(Unregister(RegisterEntryKind.Service, serviceDescription?.ID, serviceDescription?.Addresses, serviceDescription is null));

    /// <remarks>
    /// A random (version 4) GUID in MOSIM's form (<c>d</c>: 32 hex digits with hyphens). Issued ids are not remembered
    /// (MOSIM kept every one forever, which grows without bound): 122 random bits make a repeat practically impossible,
    /// and nothing in the MMI asks the register whether an id was issued. The properties are ignored, as in MOSIM.
    /// </remarks>
    Task<string> MMIRegisterService.IAsync.CreateSessionID(Dictionary<string, string> properties, CancellationToken cancellationToken) =>
        Task.FromResult(Guid.NewGuid().ToString("D"));

    private MBoolResponse Register(RegisterEntryKind kind, MAdapterDescription? adapter, MServiceDescription? service)
    {
        var what = Describe(kind);
        if (adapter is null && service is null)
        {
            return Refuse($"Cannot register the {what}: the description is missing.");
        }

        var id = adapter?.ID ?? service!.ID;
        var addresses = adapter?.Addresses ?? service!.Addresses;
        if (!TryGetEndpoint(what, id, addresses, out var address, out var error))
        {
            return Refuse("Cannot register the " + error);
        }

        var key = RegisterEntryKey.Of(id, address);
        var now = _time.GetUtcNow();
        RegisteredEntry entry;
        RegisterChangeKind change;
        RegisteredEntry[] replaced;
        lock (_lock)
        {
            if (_disposed)
            {
                return Refuse($"Cannot register the {what} {id}: the register is stopping.");
            }

            var entries = kind == RegisterEntryKind.Adapter ? _adapters : _services;
            // A process that restarted on the same port with a new ID (as our adapter does) still answers the old entry's
            // liveness checks, so the old entry would never leave on its own.
            replaced = entries.Values.Where(e => string.Equals(e.Key.Host, key.Host, StringComparison.Ordinal) && e.Key.Port == key.Port && !string.Equals(e.Key.Id, key.Id, StringComparison.Ordinal)).ToArray();
            if (entries.TryGetValue(key, out var existing))
            {
                existing.Update(adapter, service, now);
                entry = existing;
                change = RegisterChangeKind.Updated;
            }
            else
            {
                entry = kind == RegisterEntryKind.Adapter
                    ? RegisteredEntry.ForAdapter(adapter!, key, address, now, _clientOptions)
                    : RegisteredEntry.ForService(service!, key, address, now, _clientOptions);
                entries.Add(key, entry);
                change = RegisterChangeKind.Added;
            }

            if (kind == RegisterEntryKind.Adapter)
            {
                // A new adapter, or one that restarted (maybe with other MMUs): the cached MMU list is out of date.
                Interlocked.Increment(ref _adapterVersion);
            }
        }

        foreach (var stale in replaced)
        {
            Remove(stale, RegisterRemovalReason.Replaced, $"{what} {id} registered at its address {stale.Endpoint}.");
        }

        var state = entry.ToState();
        var message = change == RegisterChangeKind.Added
            ? $"Registered {what} {id} ({state.Name}) at {state.Endpoint}."
            : $"Updated {what} {id} ({state.Name}) at {state.Endpoint}: it was registered there already.";
        _logger.LogInformation("{Message}", message);
        Raise(new RegisterChange(change, state, null, message));
        return new MBoolResponse(true, message);
    }

    private MBoolResponse Unregister(RegisterEntryKind kind, string? id, List<MIPAddress>? addresses, bool missing)
    {
        var what = Describe(kind);
        if (missing)
        {
            return Refuse($"Cannot unregister the {what}: the description is missing.");
        }

        if (!TryGetEndpoint(what, id, addresses, out var address, out var error))
        {
            return Refuse("Cannot unregister the " + error);
        }

        var key = RegisterEntryKey.Of(id!, address);
        RegisteredEntry? entry;
        string[] sameId;
        lock (_lock)
        {
            var entries = kind == RegisterEntryKind.Adapter ? _adapters : _services;
            entries.TryGetValue(key, out entry);
            sameId = entries.Values.Where(e => string.Equals(e.Key.Id, id, StringComparison.Ordinal)).Select(e => e.Endpoint).ToArray();
        }

        if (entry == null || !Remove(entry, RegisterRemovalReason.Unregistered, "unregistered"))
        {
            var where = sameId.Length == 0
                ? $"no {what} with this ID is registered."
                : $"it is registered only at {string.Join(", ", sameId)}.";
            return Refuse($"Cannot unregister {what} {id} at {address.Address}:{address.Port}: {where}");
        }

        return new MBoolResponse(true, $"Unregistered {what} {id} at {address.Address}:{address.Port}.");
    }

    /// <summary>Checks that a description has an ID and a usable Addresses[0]; <paramref name="error"/> (after "Cannot register the ") says why not.</summary>
    private static bool TryGetEndpoint(string what, string? id, List<MIPAddress>? addresses, out MIPAddress address, out string error)
    {
        address = null!;
        if (string.IsNullOrWhiteSpace(id))
        {
            error = $"{what}: the description has no ID.";
            return false;
        }

        var first = addresses is { Count: > 0 } ? addresses[0] : null;
        if (first is null)
        {
            error = $"{what} {id}: the description has no address (Addresses[0] is the endpoint it serves on).";
            return false;
        }

        if (string.IsNullOrWhiteSpace(first.Address) || first.Port is < 1 or > 65535)
        {
            error = $"{what} {id}: its address '{first.Address}:{first.Port}' is not a host with a port between 1 and 65535.";
            return false;
        }

        address = new MIPAddress(first.Address.Trim(), first.Port);
        error = string.Empty;
        return true;
    }

    private MBoolResponse Refuse(string reason)
    {
        _logger.LogWarning("{Reason}", reason);
        return new MBoolResponse(false, reason);
    }

    private bool TryFresh(out IReadOnlyList<AvailableMmu> mmus)
    {
        var cache = _mmuCache;
        if (cache != null && cache.Version == Interlocked.Read(ref _adapterVersion) && _time.GetUtcNow() - cache.QueriedAt < _options.MmuCacheTtl)
        {
            mmus = cache.Mmus;
            return true;
        }

        mmus = [];
        return false;
    }

    private async Task<List<MMUDescription>> QueryMmusAsync(RegisteredEntry adapter, CancellationToken cancellationToken)
    {
        using var timeout = CancellationTokenSource.CreateLinkedTokenSource(cancellationToken);
        timeout.CancelAfter(_options.MmuQueryTimeout);
        try
        {
            var mmus = await adapter.GetLoadableMMUsAsync(timeout.Token).ConfigureAwait(false) ?? [];
            if (adapter.ReportMmuQuery(failed: false))
            {
                _logger.LogInformation("Adapter {Id} at {Endpoint} lists its MMUs again.", adapter.Key.Id, adapter.Endpoint);
            }

            return mmus;
        }
        catch (Exception e) when (!cancellationToken.IsCancellationRequested)
        {
            var reason = e is OperationCanceledException ? $"no answer within {_options.MmuQueryTimeout.TotalMilliseconds:0} ms" : e.Message;
            if (adapter.ReportMmuQuery(failed: true))
            {
                _logger.LogWarning("Adapter {Id} at {Endpoint} did not list its MMUs ({Reason}); it contributes none until it answers.", adapter.Key.Id,
                    adapter.Endpoint, reason);
            }
            else
            {
                _logger.LogDebug("Adapter {Id} at {Endpoint} still does not list its MMUs ({Reason}).", adapter.Key.Id, adapter.Endpoint, reason);
            }

            return [];
        }
    }

    /// <summary>MOSIM's merge: one entry per (ID, Name), the first adapter's description, every adapter's endpoint once.</summary>
    private static List<AvailableMmu> Merge(RegisteredEntry[] adapters, List<MMUDescription>[] lists)
    {
        var order = new List<(MMUDescription Description, List<MIPAddress> Addresses)>();
        var index = new Dictionary<(string Id, string Name), int>();
        for (var i = 0; i < adapters.Length; i++)
        {
            var endpoint = adapters[i].Address;
            foreach (var mmu in lists[i])
            {
                if (mmu is null)
                {
                    continue;
                }

                var key = (mmu.ID ?? string.Empty, mmu.Name ?? string.Empty);
                if (!index.TryGetValue(key, out var at))
                {
                    at = order.Count;
                    index[key] = at;
                    order.Add((mmu, []));
                }

                var addresses = order[at].Addresses;
                if (!addresses.Any(a => a.Port == endpoint.Port && string.Equals(a.Address, endpoint.Address, StringComparison.OrdinalIgnoreCase)))
                {
                    addresses.Add(new MIPAddress(endpoint.Address, endpoint.Port));
                }
            }
        }

        return order.Select(o => new AvailableMmu(o.Description, o.Addresses)).ToList();
    }

    private void Raise(RegisterChange change)
    {
        try
        {
            Changed?.Invoke(this, change);
        }
        catch (Exception e)
        {
            _logger.LogError(e, "A handler of the register's Changed event failed.");
        }
    }

    private static string Describe(RegisterEntryKind kind) => kind == RegisterEntryKind.Adapter ? "adapter" : "service";

    private sealed record MmuCache(long Version, DateTimeOffset QueriedAt, IReadOnlyList<AvailableMmu> Mmus);
}
