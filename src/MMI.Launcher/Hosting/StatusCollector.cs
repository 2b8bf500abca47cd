using MMICSharp.Clients;
using MMILauncher.Status;
using MMILauncher.Supervision;
using MMIStandard;

namespace MMILauncher.Hosting;

/// <summary>
/// Builds the status table from what a register answers over Thrift (so <c>status</c> works against any register, ours
/// or MOSIM's) merged with the children the launcher supervises, if any.
/// </summary>
internal sealed class StatusCollector : IAsyncDisposable
{
    private readonly MIPAddress _register;
    private readonly MMIRegisterServiceClient _client;

    public StatusCollector(MIPAddress register, TimeSpan? callTimeout = null)
    {
        _register = register;
        var timeout = callTimeout ?? TimeSpan.FromSeconds(5);
        _client = new MMIRegisterServiceClient(register, new ThriftClientOptions { ConnectTimeout = timeout, CallTimeout = timeout });
    }

    /// <summary>Queries the register.</summary>
    /// <exception cref="MmiConnectionException">The register cannot be reached.</exception>
    public async Task<StatusSnapshot> CollectAsync(IReadOnlyCollection<ChildSupervisor>? children = null, IReadOnlyList<string>? problems = null, CancellationToken token = default)
    {
        var adapters = await _client.GetRegisteredAdapters(string.Empty, token).ConfigureAwait(false) ?? [];
        var services = await _client.GetRegisteredServices(string.Empty, token).ConfigureAwait(false) ?? [];
        var mmus = await _client.GetAvailableMMUs(string.Empty, token).ConfigureAwait(false) ?? [];
        var rows = new List<ExecutableStatus>();
        var claimed = new HashSet<string>(StringComparer.Ordinal);
        foreach (var child in (children ?? []).OrderBy(c => c.Entry.Kind).ThenBy(c => c.Entry.Name, StringComparer.Ordinal))
        {
            var address = child.Port == 0 ? "-" : $"{child.Host}:{child.Port}";
            var registered = (child.Entry.Kind == Environment.ExecutableKind.Adapter
                    ? adapters.Select(a => a.Addresses?.FirstOrDefault())
                    : services.Select(s => s.Addresses?.FirstOrDefault()))
                .Any(a => a != null && string.Equals($"{a.Address}:{a.Port}", address, StringComparison.Ordinal));
            if (registered)
            {
                claimed.Add(address);
            }

            var state = child.State switch
            {
                ChildState.Running => registered ? "registered" : "starting",
                ChildState.Restarting => "restarting",
                ChildState.CrashLoop => "crash loop",
                ChildState.Failed => "failed",
                ChildState.Stopped => "stopped",
                _ => "pending",
            };
            rows.Add(new ExecutableStatus(child.Entry.Kind == Environment.ExecutableKind.Adapter ? "adapter" : "service", child.Entry.Name, address, state,
                child.Restarts.ToString(System.Globalization.CultureInfo.InvariantCulture)));
        }

        rows.AddRange(adapters.Where(a => !claimed.Contains(Format(a.Addresses))).OrderBy(a => a.Name, StringComparer.Ordinal)
            .Select(a => new ExecutableStatus("adapter", a.Name, Format(a.Addresses), "registered", "-")));
        rows.AddRange(services.Where(s => !claimed.Contains(Format(s.Addresses))).OrderBy(s => s.Name, StringComparer.Ordinal)
            .Select(s => new ExecutableStatus("service", s.Name, Format(s.Addresses), "registered", "-")));

        var mmuRows = mmus.Select(pair => new MmuStatus(pair.Key.Name, pair.Key.ID, pair.Key.MotionType,
                (pair.Value ?? []).Select(a => $"{a.Address}:{a.Port}").Order(StringComparer.Ordinal).ToArray()))
            .OrderBy(m => m.Name, StringComparer.Ordinal).ThenBy(m => m.Id, StringComparer.Ordinal).ToArray();
        var allProblems = new List<string>(problems ?? []);
        allProblems.AddRange((children ?? []).Where(c => c.Problem != null).Select(c => $"{c.Entry.Name}: {c.Problem}"));
        return new StatusSnapshot($"{_register.Address}:{_register.Port}", rows, mmuRows, allProblems);
    }

    private static string Format(List<MIPAddress>? addresses) => addresses is { Count: > 0 } ? $"{addresses[0].Address}:{addresses[0].Port}" : "-";

    public ValueTask DisposeAsync() => _client.DisposeAsync();
}
