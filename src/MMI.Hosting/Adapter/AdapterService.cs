using System.Globalization;
using Microsoft.Extensions.Logging;
using MMICSharp.Common;
using MMIHosting.Instances;
using MMIHosting.Loading;
using MMIHosting.Server;
using MMIHosting.Sessions;
using MMIStandard;

namespace MMIHosting.Adapter;

/// <summary>
/// The <c>MMIAdapter</c> service: sessions, scene copies and MMU instances, with every MMU call forwarded to the right
/// instance. Nothing a client sends can take the adapter down: bad ids, calls out of order and throwing or hanging
/// MMUs are answered with a failure that says what went wrong.
/// </summary>
internal sealed class AdapterService : MMIAdapter.IAsync
{
    private readonly MmuCatalog _catalog;
    private readonly SessionRegistry _sessions;
    private readonly AdapterOptions _options;
    private readonly ILogger _logger;
    private readonly DateTime _runningSince = DateTime.UtcNow;
    private readonly MmuInstanceFactory _factory;
    private long _lastAccessTicks = DateTime.UtcNow.Ticks;

    public AdapterService(MmuCatalog catalog, SessionRegistry sessions, AdapterOptions options, MAdapterDescription description, ILoggerFactory loggers)
    {
        _catalog = catalog;
        _sessions = sessions;
        _options = options;
        _logger = loggers.CreateLogger("MMIAdapterCSharp.Service");
        Description = description;
        var register = _options.RegisterAddress;
        _factory = new MmuInstanceFactory(new MmuInstanceOptions
        {
            StepBudget = options.StepBudget,
            CallBudget = options.CallBudget,
            ServiceAccess = register is null ? null : session => new ServiceAccess(register, session.ToString()),
            AdapterEndpoint = new AdapterEndpoint { Instance = new MMIAdapter.SyncFromAsync(this), Description = description, MMIRegisterAddress = register },
        }, loggers);
    }

    /// <summary>How MMU calls ended other than normally (also in GetStatus).</summary>
    public MmuCallStatistics Statistics => _factory.Statistics;

    /// <summary>The adapter's registration record (Addresses[0] is where it listens).</summary>
    public MAdapterDescription Description { get; }

    // ---------------------------------------------------------------- MMU calls

    public async Task<MBoolResponse> Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties, string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        if (Resolve(sessionID, mmuID, out _, out var instance) is { } error)
        {
            return Failure("Initialize", error);
        }

        if (avatarDescription == null)
        {
            return Failure("Initialize", $"Initialize of MMU '{mmuID}' needs an avatar description; got none.");
        }

        CallOutcome<MBoolResponse> outcome;
        try
        {
            outcome = await instance!.InitializeAsync(avatarDescription, properties, cancellationToken).ConfigureAwait(false);
        }
        catch (ArgumentException e)
        {
            return Failure("Initialize", e.Message);
        }

        return Respond("Initialize", instance, sessionID, outcome);
    }

    public async Task<MBoolResponse> AssignInstruction(MInstruction instruction, MSimulationState simulationState, string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        if (Resolve(sessionID, mmuID, out var scene, out var instance, requireInitialized: true) is { } error)
        {
            return Failure("AssignInstruction", error);
        }

        if (instruction == null)
        {
            return Failure("AssignInstruction", $"AssignInstruction for MMU '{mmuID}' got no instruction.");
        }

        if (string.IsNullOrEmpty(instruction.ID))
        {
            return Failure("AssignInstruction", $"The instruction for MMU '{mmuID}' has no ID; events reference instructions by ID, so one is needed.");
        }

        var outcome = await instance!.InvokeAsync("AssignInstruction", unit => unit.AssignInstruction(instruction, simulationState), cancellationToken).ConfigureAwait(false);
        var response = Respond("AssignInstruction", instance, sessionID, outcome);
        if (response.Successful)
        {
            instance.CurrentInstructionId = instruction.ID;
        }

        return response;
    }

    public async Task<MSimulationResult> DoStep(double time, MSimulationState simulationState, string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        if (simulationState?.Current == null)
        {
            throw new MmiCallRefusedException($"DoStep for MMU '{mmuID}' in session '{sessionID}' needs a simulation state with the current posture; got none.");
        }

        if (Resolve(sessionID, mmuID, out var scene, out var instance, requireInitialized: true) is { } error)
        {
            return FailedStep(simulationState, null, error);
        }

        var outcome = await instance!.InvokeAsync("DoStep", unit => unit.DoStep(time, simulationState), cancellationToken).ConfigureAwait(false);
        switch (outcome.Status)
        {
            case CallStatus.Completed when outcome.Value is { Posture: not null } result:
                if (outcome.Elapsed > _options.StepBudget && _options.StepBudget != Timeout.InfiniteTimeSpan)
                {
                    Warn(instance, sessionID, $"DoStep took {Milliseconds(outcome.Elapsed)} ms, over the step budget of {Milliseconds(_options.StepBudget)} ms.");
                }

                return result;
            case CallStatus.Completed:
                return FailedStep(simulationState, instance, Warn(instance, sessionID, "DoStep returned no result (or one without a posture); the input posture is passed on."));
            default:
                return FailedStep(simulationState, instance, ExplainLines("DoStep", instance, sessionID, outcome, _options.StepBudget));
        }
    }

    public async Task<List<MConstraint>> GetBoundaryConstraints(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        var (scene, instance) = ResolveOrRefuse(sessionID, mmuID);
        var outcome = await instance.InvokeAsync("GetBoundaryConstraints", unit => unit.GetBoundaryConstraints(instruction), cancellationToken).ConfigureAwait(false);
        return Unwrap("GetBoundaryConstraints", instance, sessionID, outcome) ?? [];
    }

    public async Task<MBoolResponse> CheckPrerequisites(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        if (Resolve(sessionID, mmuID, out var scene, out var instance) is { } error)
        {
            return Failure("CheckPrerequisites", error);
        }

        if (instruction == null)
        {
            return Failure("CheckPrerequisites", $"CheckPrerequisites for MMU '{mmuID}' got no instruction.");
        }

        var outcome = await instance!.InvokeAsync("CheckPrerequisites", unit => unit.CheckPrerequisites(instruction), cancellationToken).ConfigureAwait(false);
        return Respond("CheckPrerequisites", instance, sessionID, outcome);
    }

    public async Task<MBoolResponse> Abort(string instructionID, string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        if (Resolve(sessionID, mmuID, out var scene, out var instance) is { } error)
        {
            return Failure("Abort", error);
        }

        var outcome = await instance!.InvokeAsync("Abort", unit => unit.Abort(instructionID), cancellationToken).ConfigureAwait(false);
        return Respond("Abort", instance, sessionID, outcome);
    }

    public async Task<MBoolResponse> Dispose(string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        if (Resolve(sessionID, mmuID, out var scene, out var instance) is { } error)
        {
            return Failure("Dispose", error);
        }

        var outcome = await instance!.InvokeAsync("Dispose", unit => unit.Dispose([]), cancellationToken).ConfigureAwait(false);
        instance.ResetInitialized();
        return Respond("Dispose", instance, sessionID, outcome);
    }

    public async Task<Dictionary<string, string>> ExecuteFunction(string name, Dictionary<string, string> parameters, string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        var (scene, instance) = ResolveOrRefuse(sessionID, mmuID);
        if (string.IsNullOrEmpty(name))
        {
            throw new MmiCallRefusedException($"ExecuteFunction for MMU '{mmuID}' needs a function name; got none.");
        }

        var outcome = await instance.InvokeAsync("ExecuteFunction", unit => unit.ExecuteFunction(name, parameters ?? []), cancellationToken).ConfigureAwait(false);
        return Unwrap($"ExecuteFunction '{name}'", instance, sessionID, outcome) ?? [];
    }

    public async Task<byte[]> CreateCheckpoint(string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        var (scene, instance) = ResolveOrRefuse(sessionID, mmuID);
        var outcome = await instance.InvokeAsync("CreateCheckpoint", unit => unit.CreateCheckpoint(), cancellationToken).ConfigureAwait(false);
        return Unwrap("CreateCheckpoint", instance, sessionID, outcome)
            ?? throw new MmiCallRefusedException(Warn(instance, sessionID, "CreateCheckpoint returned no data."));
    }

    public async Task<MBoolResponse> RestoreCheckpoint(string mmuID, string sessionID, byte[] checkpointData, CancellationToken cancellationToken = default)
    {
        if (Resolve(sessionID, mmuID, out var scene, out var instance) is { } error)
        {
            return Failure("RestoreCheckpoint", error);
        }

        if (checkpointData == null)
        {
            return Failure("RestoreCheckpoint", $"RestoreCheckpoint for MMU '{mmuID}' got no checkpoint data.");
        }

        var outcome = await instance!.InvokeAsync("RestoreCheckpoint", unit => unit.RestoreCheckpoint(checkpointData), cancellationToken).ConfigureAwait(false);
        return Respond("RestoreCheckpoint", instance, sessionID, outcome);
    }

    // ---------------------------------------------------------------- adapter, sessions and scenes

    public Task<Dictionary<string, string>> GetStatus(CancellationToken cancellationToken = default)
    {
        var status = new Dictionary<string, string>(StringComparer.Ordinal)
        {
            ["Running since"] = _runningSince.ToString("u", CultureInfo.InvariantCulture),
            ["Total Sessions"] = _sessions.SceneCount.ToString(CultureInfo.InvariantCulture),
            ["Avatars"] = _sessions.AvatarCount.ToString(CultureInfo.InvariantCulture),
            ["Loadable MMUs"] = _catalog.Loaded.Count.ToString(CultureInfo.InvariantCulture),
            ["Version"] = AdapterInfo.Version,
            ["Last Access"] = new DateTime(Interlocked.Read(ref _lastAccessTicks), DateTimeKind.Utc).ToString("u", CultureInfo.InvariantCulture),
            ["Address"] = $"{Description.Addresses[0].Address}:{Description.Addresses[0].Port}",
            ["MMU roots"] = string.Join(Path.PathSeparator, _catalog.Roots),
        };
        var problems = _catalog.Problems;
        status["Broken packages"] = problems.Count(p => p.Kind == PackageProblemKind.Broken).ToString(CultureInfo.InvariantCulture);
        status["Skipped packages"] = problems.Count(p => p.Kind == PackageProblemKind.Skipped).ToString(CultureInfo.InvariantCulture);
        foreach (var problem in problems)
        {
            status[$"{problem.Kind} {problem.PackagePath}"] = problem.Reason;
        }

        var calls = _factory.Statistics;
        status["Calls threw"] = calls.Threw.ToString(CultureInfo.InvariantCulture);
        status["Calls timed out"] = calls.TimedOut.ToString(CultureInfo.InvariantCulture);
        status["Calls busy"] = calls.Busy.ToString(CultureInfo.InvariantCulture);
        status["Calls cancelled"] = calls.Cancelled.ToString(CultureInfo.InvariantCulture);

        Touch();
        return Task.FromResult(status);
    }

    public Task<MAdapterDescription> GetAdapterDescription(CancellationToken cancellationToken = default) => Task.FromResult(Description);

    public Task<MBoolResponse> CreateSession(string sessionID, CancellationToken cancellationToken = default)
    {
        Touch();
        if (!SessionId.TryParse(sessionID, out var id))
        {
            return Task.FromResult(Failure("CreateSession", "CreateSession needs a session id (\"<scene>:<avatar>\"); got an empty one."));
        }

        var response = _sessions.Create(id) switch
        {
            SessionCreation.NewScene => new MBoolResponse(true, $"Created scene '{id.Scene}' with avatar '{id.Avatar}'."),
            SessionCreation.NewAvatar => new MBoolResponse(true, $"Added avatar '{id.Avatar}' to scene '{id.Scene}'."),
            _ => new MBoolResponse(false, $"Session '{id}' exists already; it was left as it is."),
        };
        _logger.LogInformation("CreateSession {Session}: {Result}", id, response.LogData[0]);
        return Task.FromResult(response);
    }

    public async Task<MBoolResponse> CloseSession(string sessionID, CancellationToken cancellationToken = default)
    {
        Touch();
        if (!SessionId.TryParse(sessionID, out var id))
        {
            return Failure("CloseSession", "CloseSession needs a session id; got an empty one.");
        }

        if (_sessions.Close(id) is not { } closed)
        {
            return Failure("CloseSession", UnknownSession(sessionID));
        }

        await CloseInstancesAsync(closed, null).ConfigureAwait(false);
        return new MBoolResponse(true, $"Closed session '{id}'.");
    }

    public Task<MBoolResponse> PushScene(MSceneUpdate sceneUpdates, string sessionID, CancellationToken cancellationToken = default)
    {
        Touch();
        if (!SessionId.TryParse(sessionID, out var id) || _sessions.FindScene(id) is not { } scene)
        {
            return Task.FromResult(Failure("PushScene", UnknownSession(sessionID)));
        }

        if (sceneUpdates == null)
        {
            return Task.FromResult(Failure("PushScene", $"PushScene for session '{sessionID}' got no scene update."));
        }

        MBoolResponse? response = null;
        if (!scene.TryWrite(_options.CallBudget, s => response = s.Apply(sceneUpdates), cancellationToken))
        {
            return Task.FromResult(Failure("PushScene", $"The scene of session '{sessionID}' is in use by an MMU that has not returned for {Milliseconds(_options.CallBudget)} ms; the update was not applied."));
        }

        return Task.FromResult(response!);
    }

    public Task<List<MMUDescription>> GetLoadableMMUs(CancellationToken cancellationToken = default)
    {
        Touch();
        return Task.FromResult(_catalog.Loaded.Select(m => m.Description).ToList());
    }

    public Task<List<MMUDescription>> GetMMus(string sessionID, CancellationToken cancellationToken = default)
    {
        var (_, avatar) = ResolveSessionOrRefuse(sessionID);
        return Task.FromResult(avatar.Instances.Select(i => i.Mmu.Description).OrderBy(d => d.ID, StringComparer.Ordinal).ToList());
    }

    public Task<MMUDescription> GetDescription(string mmuID, string sessionID, CancellationToken cancellationToken = default)
    {
        Touch();
        // MOSIM's adapter looks the argument up by Name; clients that pass the ID are served as well.
        var loaded = _catalog.Loaded;
        var match = loaded.FirstOrDefault(m => string.Equals(m.ID, mmuID, StringComparison.Ordinal)) ?? loaded.FirstOrDefault(m => string.Equals(m.Description.Name, mmuID, StringComparison.Ordinal));
        if (match == null && SessionId.TryParse(sessionID, out var id) && _sessions.Find(id) is { } session)
        {
            match = session.Avatar.Instances.Select(i => i.Mmu).FirstOrDefault(m => string.Equals(m.ID, mmuID, StringComparison.Ordinal) || string.Equals(m.Description.Name, mmuID, StringComparison.Ordinal));
        }

        return Task.FromResult(match?.Description
            ?? throw new MmiCallRefusedException($"No MMU with ID or Name '{mmuID}' is loadable here; loadable: {ListIds(loaded)}."));
    }

    public Task<List<MSceneObject>> GetScene(string sessionID, CancellationToken cancellationToken = default)
    {
        var (scene, _) = ResolveSessionOrRefuse(sessionID);
        return Task.FromResult(scene.Read(s => s.GetSceneObjects()));
    }

    public Task<MSceneUpdate> GetSceneChanges(string sessionID, CancellationToken cancellationToken = default)
    {
        var (scene, _) = ResolveSessionOrRefuse(sessionID);
        return Task.FromResult(scene.Read(s => s.GetSceneChanges()));
    }

    public async Task<Dictionary<string, string>> LoadMMUs(List<string> mmus, string sessionID, CancellationToken cancellationToken = default)
    {
        Touch();
        if (!SessionId.TryParse(sessionID, out var id) || _sessions.FindOrAddAvatar(id) is not var (scene, avatar))
        {
            throw new MmiCallRefusedException(UnknownSession(sessionID));
        }

        var loaded = new Dictionary<string, string>(StringComparer.Ordinal);
        // One LoadMMUs per avatar at a time, waited for without holding a thread: a constructor that hangs holds up only
        // its own avatar, and only for the call budget.
        await avatar.LoadGate.WaitAsync(cancellationToken).ConfigureAwait(false);
        try
        {
            foreach (var mmuId in (mmus ?? []).Where(m => m != null).Distinct(StringComparer.Ordinal))
            {
                if (avatar.TryGet(mmuId, out var existing))
                {
                    loaded[mmuId] = existing.InstanceId;
                    continue;
                }

                if (_catalog.FindById(mmuId) is not { } mmu)
                {
                    _logger.LogWarning("LoadMMUs {Session}: no loadable MMU has ID '{MmuId}'; skipped. Loadable: {Loadable}", id, mmuId, ListIds(_catalog.Loaded));
                    continue;
                }

                var created = await _factory.CreateAsync(mmu, scene, id, cancellationToken).ConfigureAwait(false);
                if (created.Instance is not { } instance)
                {
                    _logger.LogError("LoadMMUs {Session}: {Message}", id, created.Error);
                    continue;
                }

                if (!avatar.TryAdd(mmuId, instance))
                {
                    // The session was closed while the MMU was being created: nobody may keep the instance.
                    await instance.CloseAsync().ConfigureAwait(false);
                    throw new MmiCallRefusedException($"Session '{sessionID}' was closed while its MMUs were being loaded.");
                }

                loaded[mmuId] = instance.InstanceId;
            }
        }
        finally
        {
            avatar.LoadGate.Release();
        }

        return loaded;
    }

    // ---------------------------------------------------------------- session lifetime

    /// <summary>Closes the scenes idle for longer than the session timeout.</summary>
    public async Task<int> CloseIdleSessionsAsync()
    {
        var idle = _sessions.RemoveIdle(_options.SessionTimeout);
        foreach (var (scene, instances) in idle)
        {
            _logger.LogInformation("Closed scene '{Scene}' ({Instances} MMU instances): idle for more than {Timeout}.", scene.SceneId, instances.Count, _options.SessionTimeout);
            await CloseInstancesAsync(instances, null).ConfigureAwait(false);
        }

        return idle.Count;
    }

    /// <summary>Closes every session (shutdown); an MMU still running gets <paramref name="budget"/> to return before it is left behind.</summary>
    public Task CloseAllSessionsAsync(TimeSpan? budget = null) => CloseInstancesAsync(_sessions.RemoveAll(), budget);

    private static async Task CloseInstancesAsync(IReadOnlyList<MmuInstance> instances, TimeSpan? budget)
    {
        // The MMUs get their Dispose in parallel; whatever each does, its instance is given back.
        await Task.WhenAll(instances.Select(i => i.CloseAsync(budget))).ConfigureAwait(false);
    }

    // ---------------------------------------------------------------- helpers

    private void Touch() => Interlocked.Exchange(ref _lastAccessTicks, DateTime.UtcNow.Ticks);

    private string? Resolve(string sessionID, string mmuID, out SceneSession? scene, out MmuInstance? instance, bool requireInitialized = false)
    {
        Touch();
        scene = null;
        instance = null;
        if (!SessionId.TryParse(sessionID, out var id) || _sessions.Find(id) is not { } session)
        {
            return UnknownSession(sessionID);
        }

        scene = session.Scene;
        if (string.IsNullOrEmpty(mmuID) || !session.Avatar.TryGet(mmuID, out instance))
        {
            var loaded = session.Avatar.MmuIds.Order(StringComparer.Ordinal).ToArray();
            return $"MMU '{mmuID}' is not loaded in session '{sessionID}' (loaded: {(loaded.Length == 0 ? "none" : string.Join(", ", loaded))}); call LoadMMUs first.";
        }

        if (requireInitialized && !instance.IsInitialized)
        {
            return $"MMU '{mmuID}' in session '{sessionID}' is not initialized; call Initialize first.";
        }

        return null;
    }

    private (SceneSession Scene, MmuInstance Instance) ResolveOrRefuse(string sessionID, string mmuID)
    {
        if (Resolve(sessionID, mmuID, out var scene, out var instance) is { } error)
        {
            throw new MmiCallRefusedException(error);
        }

        return (scene!, instance!);
    }

    private (SceneSession Scene, AvatarSession Avatar) ResolveSessionOrRefuse(string sessionID)
    {
        Touch();
        if (!SessionId.TryParse(sessionID, out var id) || _sessions.Find(id) is not { } session)
        {
            throw new MmiCallRefusedException(UnknownSession(sessionID));
        }

        return session;
    }

    private string UnknownSession(string? sessionID) => string.IsNullOrEmpty(sessionID)
        ? "No session id given; call CreateSession(\"<scene>:<avatar>\") and pass that id."
        : $"Unknown session '{sessionID}': call CreateSession first (it may have been closed, or idle for longer than {_options.SessionTimeout}).";

    private static string ListIds(IEnumerable<LoadedMmu> mmus)
    {
        var ids = mmus.Select(m => m.ID).ToArray();
        return ids.Length == 0 ? "none" : string.Join(", ", ids);
    }

    private MBoolResponse Failure(string method, string message)
    {
        _logger.LogWarning("{Method} refused: {Message}", method, message);
        return new MBoolResponse(false, message);
    }

    private MBoolResponse Respond(string method, MmuInstance instance, string sessionID, CallOutcome<MBoolResponse> outcome)
    {
        return outcome.Status switch
        {
            CallStatus.Completed when outcome.Value != null => outcome.Value,
            CallStatus.Completed => new MBoolResponse(false, Warn(instance, sessionID, $"{method} returned no response.")),
            _ => new MBoolResponse(false, ExplainLines(method, instance, sessionID, outcome, _options.CallBudget)),
        };
    }

    private T? Unwrap<T>(string method, MmuInstance instance, string sessionID, CallOutcome<T> outcome) where T : class
    {
        if (outcome.Status == CallStatus.Completed)
        {
            return outcome.Value;
        }

        throw new MmiCallRefusedException(string.Join(Environment.NewLine, ExplainLines(method, instance, sessionID, outcome, _options.CallBudget)));
    }

    private string[] ExplainLines<T>(string method, MmuInstance instance, string sessionID, CallOutcome<T> outcome, TimeSpan budget)
    {
        var message = Explain(method, instance, sessionID, outcome, budget);
        var top = outcome.Error?.StackTrace?.Split('\n', 2)[0].Trim();
        return string.IsNullOrEmpty(top) ? [message] : [message, top];
    }

    private string Explain<T>(string method, MmuInstance instance, string sessionID, CallOutcome<T> outcome, TimeSpan budget)
    {
        var message = outcome.Status switch
        {
            CallStatus.Threw => $"MMU '{instance.MmuId}' threw {outcome.Error!.GetType().Name} in {method}: {outcome.Error.Message}",
            CallStatus.TimedOut => $"MMU '{instance.MmuId}' did not return from {method} within its budget of {Milliseconds(budget)} ms; the call was answered without its result and the MMU refuses calls until it returns.",
            CallStatus.Busy => $"MMU '{instance.MmuId}' is still running {outcome.BusyWith}, which exceeded its budget; {method} was not started.",
            CallStatus.Cancelled => $"{method} of MMU '{instance.MmuId}' was cancelled: the caller hung up or the adapter is stopping.",
            CallStatus.Disposed => $"MMU '{instance.MmuId}' of session '{sessionID}' was disposed (its session closed); {method} was not started.",
            _ => $"{method} of MMU '{instance.MmuId}' failed.",
        };
        _logger.LogWarning("Session {Session}: {Message}", sessionID, message);
        if (outcome.Error != null)
        {
            _logger.LogDebug(outcome.Error, "{Method} of MMU {MmuId} threw", method, instance.MmuId);
        }

        return message;
    }

    private string Warn(MmuInstance instance, string sessionID, string message)
    {
        _logger.LogWarning("Session {Session}, MMU {MmuId}: {Message}", sessionID, instance.MmuId, message);
        return message;
    }

    private MSimulationResult FailedStep(MSimulationState state, MmuInstance? instance, params string[] message)
    {
        if (instance == null)
        {
            _logger.LogWarning("DoStep refused: {Message}", message[0]);
        }

        return new MSimulationResult
        {
            Posture = state.Current,
            Constraints = state.Constraints ?? [],
            Events = [new MSimulationEvent { Name = "DoStep failed", Type = mmiConstants.MSimulationEvent_Exception, Reference = instance?.CurrentInstructionId ?? string.Empty }],
            SceneManipulations = [],
            DrawingCalls = [],
            LogData = [.. message],
        };
    }

    private static string Milliseconds(TimeSpan span) => span.TotalMilliseconds.ToString("0.#", CultureInfo.InvariantCulture);
}
