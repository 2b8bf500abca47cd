using System.Diagnostics;
using System.Globalization;
using MMICoSimulation.Recording;
using MMICoSimulation.Scenarios;
using MMICSharp.Clients;
using MMICSharp.Common;
using MMICSharp.Instructions;
using MMIStandard;
using Thrift;

namespace MMICoSimulation.Running;

/// <summary>One run of a scenario: discovery, sessions, the frame loop and clean-up. Not reusable.</summary>
internal sealed class ScenarioRun : IAsyncDisposable
{
    private readonly Scenario _scenario;
    private readonly MIPAddress _registerAddress;
    private readonly RunOptions _options;
    private readonly IProgress<RunProgress>? _progress;
    private readonly CancellationToken _cancellation;
    private readonly ThriftClientOptions _clientOptions;
    private readonly Dictionary<string, MMIAdapterClient> _clients = new(StringComparer.Ordinal);
    private readonly List<AvatarRun> _avatars = [];
    private readonly List<InstructionRun> _instructions = [];
    private readonly SimulationEventLog _log = new();
    private readonly MMIScene _scene = new();
    private readonly List<MSceneUpdate> _pendingSceneUpdates = [];
    private readonly Stopwatch _clock = new();
    private readonly double _dt;
    private readonly int _maxFrames;
    private int _frame;

    public ScenarioRun(Scenario scenario, MIPAddress register, RunOptions options, IProgress<RunProgress>? progress, CancellationToken cancellation)
    {
        _scenario = scenario;
        _registerAddress = register;
        _options = options;
        _progress = progress;
        _cancellation = cancellation;
        _clientOptions = new ThriftClientOptions { CallTimeout = options.CallTimeout, ConnectTimeout = options.ConnectTimeout };
        var frameRate = options.FrameRate ?? scenario.FrameRate;
        _dt = 1.0 / frameRate;
        _maxFrames = Math.Max(1, (int)Math.Ceiling((options.MaxDuration ?? scenario.MaxDuration) * frameRate - 1e-9));
        foreach (var avatar in scenario.Avatars)
        {
            _avatars.Add(new AvatarRun(avatar, _dt));
        }
    }

    public async Task<RunResult> ExecuteAsync()
    {
        _clock.Start();
        try
        {
            var sceneId = await DiscoverAndRouteAsync().ConfigureAwait(false);
            await OpenSessionsAsync(sceneId).ConfigureAwait(false);
            var error = await LoopAsync().ConfigureAwait(false);
            return Result(error);
        }
        catch (RunFailure failure)
        {
            return Result(failure.Message);
        }
        catch (OperationCanceledException) when (_cancellation.IsCancellationRequested)
        {
            return Result($"the run was cancelled after frame {FramesSimulated}");
        }
        catch (Exception e) when (e is not OperationCanceledException)
        {
            // Whatever else goes wrong (a peer's malformed answer, say) must not lose the recordings either.
            return Result($"the run failed at frame {_frame}: {e.GetType().Name}: {e.Message}");
        }
    }

    public async ValueTask DisposeAsync()
    {
        // Close every session this run opened, within CloseTimeout in all: a dead adapter must not hold up the result.
        using var close = new CancellationTokenSource(_options.CloseTimeout);
        foreach (var avatar in _avatars)
        {
            foreach (var session in avatar.Sessions.Values.Where(s => s.Opened))
            {
                try
                {
                    await session.Client.CloseSession(session.SessionId, close.Token).ConfigureAwait(false);
                }
                catch (Exception)
                {
                    // Closing is best effort: the adapter may be the one that died, and the result matters more.
                }
            }
        }

        foreach (var client in _clients.Values)
        {
            await client.DisposeAsync().ConfigureAwait(false);
        }
    }

    private RunResult Result(string? error)
    {
        _clock.Stop();
        return new RunResult(_scenario.Name, _avatars.Select(a => a.Recording).ToList(), error is null, error, FramesSimulated, _clock.Elapsed);
    }

    // Every avatar records every frame, also the one a failure interrupted.
    private int FramesSimulated => _avatars.Count == 0 ? 0 : _avatars.Min(a => a.Recording.Frames.Count) - 1;

    private async Task<string> DiscoverAndRouteAsync()
    {
        string sceneId;
        var offers = new Dictionary<string, (MMUDescription Description, List<MIPAddress> Addresses)>(StringComparer.Ordinal);
        var register = new MMIRegisterServiceClient(_registerAddress, _clientOptions);
        await using (register.ConfigureAwait(false))
        {
            try
            {
                sceneId = await register.CreateSessionID(new Dictionary<string, string>(StringComparer.Ordinal), _cancellation).ConfigureAwait(false);
                var available = await register.GetAvailableMMUs(sceneId, _cancellation).ConfigureAwait(false);
                foreach (var (description, addresses) in available ?? [])
                {
                    AddOffer(offers, description, addresses ?? []);
                }

                if (offers.Count == 0)
                {
                    // Registers that do not aggregate MMUs: ask every registered adapter what it can load.
                    foreach (var adapter in await register.GetRegisteredAdapters(sceneId, _cancellation).ConfigureAwait(false) ?? [])
                    {
                        foreach (var address in adapter.Addresses ?? [])
                        {
                            var loadable = await Client(address).GetLoadableMMUs(_cancellation).ConfigureAwait(false);
                            foreach (var description in loadable ?? [])
                            {
                                AddOffer(offers, description, [address]);
                            }
                        }
                    }
                }
            }
            catch (Exception e) when (IsCallFailure(e))
            {
                throw new RunFailure($"cannot use the register at {Key(_registerAddress)}: {Reason(e)}");
            }
        }

        if (string.IsNullOrEmpty(sceneId))
        {
            sceneId = Guid.NewGuid().ToString("N");
        }

        var order = 0;
        foreach (var spec in _scenario.Instructions)
        {
            (MMUDescription Description, List<MIPAddress> Addresses) offer;
            if (spec.MmuId is { } mmuId)
            {
                if (!offers.TryGetValue(mmuId, out offer))
                {
                    throw new RunFailure($"instruction {spec.Id}: no adapter offers MMU {mmuId} (available: {Available(offers)})");
                }
            }
            else
            {
                var match = offers.Values.Where(o => string.Equals(o.Description.MotionType, spec.MotionType, StringComparison.Ordinal))
                    .OrderBy(o => o.Description.ID, StringComparer.Ordinal).ToList();
                if (match.Count == 0)
                {
                    throw new RunFailure($"instruction {spec.Id}: no MMU offers motion type {spec.MotionType} (available: {Available(offers)})");
                }

                offer = match[0];
            }

            var avatarIndex = _avatars.FindIndex(a => string.Equals(a.Spec.Id, spec.AvatarId, StringComparison.Ordinal));
            var avatar = _avatars[avatarIndex];

            // Round robin over the adapters that offer the MMU, by avatar, so a large scene spreads over adapters.
            var addresses = offer.Addresses.OrderBy(Key, StringComparer.Ordinal).ToList();
            var address = addresses[avatarIndex % addresses.Count];
            var key = Key(address);
            if (!avatar.Sessions.TryGetValue(key, out var session))
            {
                avatar.Sessions[key] = session = new SessionRun(Client(address), key, $"{sceneId}:{avatar.Spec.Id}");
            }

            if (!session.MmuIds.Contains(offer.Description.ID))
            {
                session.MmuIds.Add(offer.Description.ID);
            }
            var motionType = spec.MotionType ?? offer.Description.MotionType;
            _instructions.Add(new InstructionRun(spec, avatar, session, offer.Description.ID, motionType, _scenario.PriorityOf(spec, motionType), order++));
        }

        return sceneId;
    }

    private async Task OpenSessionsAsync(string sceneId)
    {
        foreach (var sceneObject in _scenario.SceneObjects)
        {
            var mso = new MSceneObject(sceneObject.Id, sceneObject.Name, new MTransform(sceneObject.Id, sceneObject.Position, sceneObject.Rotation))
            {
                Properties = new Dictionary<string, string>(sceneObject.Properties, StringComparer.Ordinal),
            };
            _scene.Apply(new MSceneUpdate { AddedSceneObjects = [mso] }, deepCopy: true);
        }

        foreach (var avatar in _avatars)
        {
            foreach (var session in avatar.Sessions.Values)
            {
                var first = _instructions.First(i => i.Session == session);
                await Call(first, "CreateSession", async ct => Check(await session.Client.CreateSession(session.SessionId, ct).ConfigureAwait(false), "CreateSession")).ConfigureAwait(false);
                session.Opened = true;
                var loaded = await Call(first, "LoadMMUs", ct => session.Client.LoadMMUs([.. session.MmuIds], session.SessionId, ct)).ConfigureAwait(false);
                foreach (var mmuId in session.MmuIds)
                {
                    var user = _instructions.First(i => i.Session == session && string.Equals(i.MmuId, mmuId, StringComparison.Ordinal));
                    if (loaded is null || !loaded.ContainsKey(mmuId))
                    {
                        throw Failure(user, "the adapter could not load the MMU (LoadMMUs did not return it)");
                    }

                    await Call(user, "Initialize", async ct =>
                        Check(await session.Client.Initialize(avatar.Spec.Description, new Dictionary<string, string>(StringComparer.Ordinal), mmuId, session.SessionId, ct).ConfigureAwait(false), "Initialize")).ConfigureAwait(false);
                }

                // The full scene first; the frame loop pushes only deltas afterwards.
                var full = new MSceneUpdate { AddedSceneObjects = _scene.GetSceneObjects() };
                await Call(first, "PushScene", async ct => Check(await session.Client.PushScene(full, session.SessionId, ct).ConfigureAwait(false), "PushScene")).ConfigureAwait(false);
            }
        }

        _ = sceneId;
    }

    private async Task<string?> LoopAsync()
    {
        for (_frame = 1; _frame <= _maxFrames; _frame++)
        {
            _cancellation.ThrowIfCancellationRequested();
            var begin = (_frame - 1) * _dt;
            var end = _frame * _dt;
            await PushSceneChangesAsync().ConfigureAwait(false);

            // Starts and aborts are decided on the events up to the end of the previous frame.
            foreach (var instruction in _instructions.Where(i => i.Status == InstructionStatus.Waiting))
            {
                if (instruction.Spec.StartCondition is null || instruction.Spec.StartCondition.IsSatisfied(_log, begin + 1e-9))
                {
                    await StartAsync(instruction).ConfigureAwait(false);
                }
            }

            foreach (var instruction in _instructions.Where(i => i.Status == InstructionStatus.Running && !i.AbortRequested))
            {
                if (instruction.Spec.EndCondition is { } endCondition && endCondition.IsSatisfied(_log, begin + 1e-9))
                {
                    await Call(instruction, "Abort", async ct =>
                        Check(await instruction.Session.Client.Abort(instruction.Spec.Id, instruction.MmuId, instruction.Session.SessionId, ct).ConfigureAwait(false), "Abort")).ConfigureAwait(false);
                    instruction.AbortRequested = true;
                }
            }

            foreach (var avatar in _avatars)
            {
                await StepAvatarAsync(avatar, end).ConfigureAwait(false);
            }

            _progress?.Report(new RunProgress(_frame, _maxFrames, end, _instructions.Where(i => i.Status == InstructionStatus.Running).Select(i => i.Spec.Id).ToList()));

            if (_instructions.All(i => i.Status is InstructionStatus.Finished or InstructionStatus.Aborted))
            {
                return null;
            }

            var waiting = _instructions.Where(i => i.Status == InstructionStatus.Waiting).ToList();
            if (!_instructions.Any(i => i.Status == InstructionStatus.Running) && waiting.All(i => i.Spec.StartCondition!.GetSatisfactionTime(_log) is null))
            {
                // Nothing runs, so no event can come that would start the rest.
                return $"stopped at frame {_frame}: no instruction runs and these can never start: {string.Join(", ", waiting.Select(i => $"{i.Spec.Id} (start condition {i.Spec.StartCondition})"))}";
            }
        }

        _frame = _maxFrames;
        var unfinished = _instructions.Where(i => i.Status is InstructionStatus.Waiting or InstructionStatus.Running)
            .Select(i => i.Status == InstructionStatus.Running ? $"{i.Spec.Id} (running since frame {i.StartFrame})" : $"{i.Spec.Id} (waiting for {i.Spec.StartCondition})");
        return $"maximum duration of {(_maxFrames * _dt).ToString("0.###", CultureInfo.InvariantCulture)} s ({_maxFrames} frames) reached with instructions unfinished: {string.Join(", ", unfinished)}";
    }

    private async Task StartAsync(InstructionRun instruction)
    {
        // An avatar has one instance of each MMU per session, and a second AssignInstruction would silently replace
        // the running one (as in MOSIM); say so instead.
        if (_instructions.FirstOrDefault(i => i != instruction && i.Status == InstructionStatus.Running && i.Session == instruction.Session && string.Equals(i.MmuId, instruction.MmuId, StringComparison.Ordinal)) is { } busy)
        {
            throw Failure(instruction, $"its MMU is still running instruction {busy.Spec.Id} for avatar {instruction.Avatar.Spec.Id}; an MMU runs one instruction at a time per avatar, so start it after {busy.Spec.Id}:end");
        }

        var posture = instruction.Avatar.Recording.Frames[^1];
        var properties = new Dictionary<string, string>(instruction.Spec.Properties, StringComparer.Ordinal) { ["MMUID"] = instruction.MmuId };
        var mInstruction = new MInstruction(instruction.Spec.Id, instruction.Spec.Name, instruction.MotionType)
        {
            Properties = properties,
            Constraints = [.. instruction.Spec.Constraints],
        };
        if (instruction.Spec.StartCondition is { } start)
        {
            mInstruction.StartCondition = start.ToString();
        }

        if (instruction.Spec.EndCondition is { } endCondition)
        {
            mInstruction.EndCondition = endCondition.ToString();
        }

        await Call(instruction, "AssignInstruction", async ct =>
            Check(await instruction.Session.Client.AssignInstruction(mInstruction, new MSimulationState(Copy(posture), Copy(posture)), instruction.MmuId, instruction.Session.SessionId, ct).ConfigureAwait(false), "AssignInstruction")).ConfigureAwait(false);
        instruction.Status = InstructionStatus.Running;
        instruction.StartFrame = _frame;
        instruction.FadeFrom = posture.PostureData;
    }

    private async Task StepAvatarAsync(AvatarRun avatar, double end)
    {
        var previous = avatar.Recording.Frames[^1];
        var current = previous.PostureData;
        var running = _instructions.Where(i => i.Avatar == avatar && i.Status == InstructionStatus.Running)
            .OrderBy(i => i.Priority).ThenBy(i => i.Order).ToList();
        try
        {
            foreach (var instruction in running)
            {
                var state = new MSimulationState(Copy(previous), new MAvatarPostureValues(avatar.Spec.Id, [.. current]));
                var result = await Call(instruction, "DoStep", ct => instruction.Session.Client.DoStep(_dt, state, instruction.MmuId, instruction.Session.SessionId, ct)).ConfigureAwait(false);
                if (result?.Posture?.PostureData is not { } output || output.Count < avatar.Layout.ValueCount)
                {
                    throw Failure(instruction, $"DoStep returned no posture or a short one ({result?.Posture?.PostureData?.Count ?? 0} of {avatar.Layout.ValueCount} values)");
                }

                string? exception = null;
                foreach (var e in result.Events ?? [])
                {
                    var reference = string.IsNullOrEmpty(e.Reference) ? instruction.Spec.Id : e.Reference;
                    avatar.Recording.Events.Add(new RecordedEvent(_frame, end, avatar.Spec.Id, reference, instruction.MmuId, e.Type ?? string.Empty, e.Name ?? string.Empty));
                    _log.Record(reference, e.Type ?? string.Empty, end);
                    if (string.Equals(e.Type, mmiConstants.MSimulationEvent_Exception, StringComparison.Ordinal))
                    {
                        exception ??= string.IsNullOrEmpty(e.Name) ? "the MMU raised an exception event" : $"the MMU raised an exception event: {e.Name}";
                    }
                    else if (string.Equals(reference, instruction.Spec.Id, StringComparison.Ordinal) && string.Equals(e.Type, mmiConstants.MSimulationEvent_End, StringComparison.Ordinal))
                    {
                        instruction.Status = InstructionStatus.Finished;
                    }
                    else if (string.Equals(reference, instruction.Spec.Id, StringComparison.Ordinal) && string.Equals(e.Type, mmiConstants.MSimulationEvent_Abort, StringComparison.Ordinal))
                    {
                        instruction.Status = InstructionStatus.Aborted;
                    }
                }

                if (exception != null)
                {
                    var log = result.LogData is { Count: > 0 } lines ? " (" + string.Join("; ", lines) + ")" : string.Empty;
                    throw Failure(instruction, exception + log);
                }

                // Only the joints this MMU moved replace the lower-priority result, blended in over CrossFade seconds.
                current = avatar.Layout.FadeIn(current, output, instruction.FadeFrom, CrossFadeWeight(_frame - instruction.StartFrame + 1, _dt, _options.CrossFade));

                if (instruction.AbortRequested && instruction.Status == InstructionStatus.Running)
                {
                    // An MMU that does not confirm the abort with an event is still stopped; the log gets the event
                    // so that conditions on "<id>:abort" hold either way.
                    instruction.Status = InstructionStatus.Aborted;
                    avatar.Recording.Events.Add(new RecordedEvent(_frame, end, avatar.Spec.Id, instruction.Spec.Id, instruction.MmuId, mmiConstants.MSimulationEvent_Abort, instruction.Spec.Name));
                    _log.Record(instruction.Spec.Id, mmiConstants.MSimulationEvent_Abort, end);
                }

                CollectSceneManipulations(result);
            }
        }
        finally
        {
            // The frame is recorded even when a call failed, with what the MMUs before the failure produced, so the
            // recording has one posture per simulated frame.
            avatar.Recording.Frames.Add(new MAvatarPostureValues(avatar.Spec.Id, [.. current]));
        }
    }

    private void CollectSceneManipulations(MSimulationResult result)
    {
        foreach (var manipulation in result.SceneManipulations ?? [])
        {
            foreach (var transform in manipulation.Transforms ?? [])
            {
                if (string.IsNullOrEmpty(transform.Target))
                {
                    continue;
                }

                var delta = new MTransformUpdate();
                if (transform.Position is { } p)
                {
                    delta.Position = [p.X, p.Y, p.Z];
                }

                if (transform.Rotation is { } r)
                {
                    delta.Rotation = [r.X, r.Y, r.Z, r.W];
                }

                if (transform.Parent is { } parent)
                {
                    delta.Parent = parent;
                }

                var update = new MSceneUpdate { ChangedSceneObjects = [new MSceneObjectUpdate(transform.Target) { Transform = delta }] };
                _scene.Apply(update);
                _pendingSceneUpdates.Add(update);
            }
        }
    }

    private async Task PushSceneChangesAsync()
    {
        if (_pendingSceneUpdates.Count == 0)
        {
            return;
        }

        var delta = new MSceneUpdate { ChangedSceneObjects = _pendingSceneUpdates.SelectMany(u => u.ChangedSceneObjects).ToList() };
        _pendingSceneUpdates.Clear();
        foreach (var avatar in _avatars)
        {
            foreach (var session in avatar.Sessions.Values)
            {
                var first = _instructions.First(i => i.Session == session);
                await Call(first, "PushScene", async ct => Check(await session.Client.PushScene(delta, session.SessionId, ct).ConfigureAwait(false), "PushScene")).ConfigureAwait(false);
            }
        }
    }

    /// <summary>The weight of an instruction in its <paramref name="frames"/>-th frame (1 = the frame it started):
    /// rising linearly to 1 over <paramref name="crossFade"/> seconds; 1 at once when the cross-fade is off.</summary>
    internal static double CrossFadeWeight(int frames, double dt, double crossFade) =>
        crossFade > 0 ? Math.Min(1, frames * dt / crossFade) : 1;

    private async Task<T> Call<T>(InstructionRun instruction, string method, Func<CancellationToken, Task<T>> call)
    {
        try
        {
            return await call(_cancellation).ConfigureAwait(false);
        }
        catch (RefusedException refused)
        {
            throw Failure(instruction, refused.Message);
        }
        catch (Exception e) when (IsCallFailure(e))
        {
            throw Failure(instruction, $"{method}: {Reason(e)}");
        }
    }

    private static bool Check(MBoolResponse? response, string method)
    {
        if (response is { Successful: true })
        {
            return true;
        }

        var log = response?.LogData is { Count: > 0 } lines ? ": " + string.Join("; ", lines) : string.Empty;
        throw new RefusedException($"{method} refused{log}");
    }

    private RunFailure Failure(InstructionRun instruction, string reason) =>
        new($"instruction {instruction.Spec.Id} (MMU {instruction.MmuId} at {instruction.Session.AddressKey}) failed at frame {_frame}: {reason}");

    private bool IsCallFailure(Exception e) =>
        e is MmiConnectionException or TException or IOException or ObjectDisposedException
        || (e is OperationCanceledException && !_cancellation.IsCancellationRequested);

    private static string Reason(Exception e) => e switch
    {
        MmiTimeoutException t => t.Message,
        MmiConnectionException c => "connection failed: " + c.Message,
        TApplicationException a => "the adapter reported an error: " + a.Message,
        _ => e.Message,
    };

    private MMIAdapterClient Client(MIPAddress address)
    {
        var key = Key(address);
        if (!_clients.TryGetValue(key, out var client))
        {
            _clients[key] = client = new MMIAdapterClient(new MIPAddress(address.Address, address.Port), _clientOptions);
        }

        return client;
    }

    private static void AddOffer(Dictionary<string, (MMUDescription Description, List<MIPAddress> Addresses)> offers, MMUDescription description, IEnumerable<MIPAddress> addresses)
    {
        if (description?.ID is not { Length: > 0 } id)
        {
            return;
        }

        if (!offers.TryGetValue(id, out var offer))
        {
            offers[id] = offer = (description, []);
        }

        foreach (var address in addresses)
        {
            if (!offer.Addresses.Any(a => string.Equals(Key(a), Key(address), StringComparison.Ordinal)))
            {
                offer.Addresses.Add(address);
            }
        }

        if (offer.Addresses.Count == 0)
        {
            offers.Remove(id);
        }
    }

    private static string Available(Dictionary<string, (MMUDescription Description, List<MIPAddress> Addresses)> offers) =>
        offers.Count == 0 ? "none" : string.Join(", ", offers.Values.OrderBy(o => o.Description.ID, StringComparer.Ordinal).Select(o => $"{o.Description.ID} [{o.Description.MotionType}]"));

    private static string Key(MIPAddress address) => $"{address.Address}:{address.Port}";

    private static MAvatarPostureValues Copy(MAvatarPostureValues posture) => new(posture.AvatarID, [.. posture.PostureData]);

    /// <summary>Ends the run with a message that is already complete.</summary>
    private sealed class RunFailure(string message) : Exception(message);

    /// <summary>An MMU call answered Successful = false.</summary>
    private sealed class RefusedException(string message) : Exception(message);
}

internal enum InstructionStatus
{
    Waiting,
    Running,
    Finished,
    Aborted,
}

/// <summary>One avatar in a run: its layout, recording and sessions (one per adapter it uses).</summary>
internal sealed class AvatarRun
{
    public AvatarRun(ScenarioAvatar spec, double frameTime)
    {
        Spec = spec;
        Layout = new PostureLayout(spec.Description);
        Recording = new MotionRecording(spec.Description, frameTime);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(spec.Description);
        skeleton.SetRootPosition(spec.Id, spec.Position);
        skeleton.SetRootRotation(spec.Id, spec.Rotation);
        var initial = skeleton.GetCurrentPostureValues(spec.Id);
        initial.AvatarID = spec.Id;
        Recording.Frames.Add(initial);
    }

    public ScenarioAvatar Spec { get; }

    public PostureLayout Layout { get; }

    public MotionRecording Recording { get; }

    public Dictionary<string, SessionRun> Sessions { get; } = new(StringComparer.Ordinal);
}

/// <summary>An avatar's session on one adapter and the MMUs it loads there.</summary>
internal sealed class SessionRun(MMIAdapterClient client, string addressKey, string sessionId)
{
    public MMIAdapterClient Client { get; } = client;

    public string AddressKey { get; } = addressKey;

    public string SessionId { get; } = sessionId;

    public List<string> MmuIds { get; } = [];

    public bool Opened { get; set; }
}

/// <summary>An instruction in a run: where it is routed and how far it is.</summary>
internal sealed class InstructionRun(ScenarioInstruction spec, AvatarRun avatar, SessionRun session, string mmuId, string motionType, int priority, int order)
{
    public ScenarioInstruction Spec { get; } = spec;

    public AvatarRun Avatar { get; } = avatar;

    public SessionRun Session { get; } = session;

    public string MmuId { get; } = mmuId;

    public string MotionType { get; } = motionType;

    public int Priority { get; } = priority;

    public int Order { get; } = order;

    public InstructionStatus Status { get; set; }

    public int StartFrame { get; set; }

    public bool AbortRequested { get; set; }

    /// <summary>The avatar's posture when the instruction started: where its cross-fade starts from.</summary>
    public IReadOnlyList<double> FadeFrom { get; set; } = [];
}
