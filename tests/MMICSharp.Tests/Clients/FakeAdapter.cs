using MMIStandard;
using Thrift.Transport;

namespace MMICSharp.Tests.Clients;

/// <summary>
/// An adapter handler whose behaviour each test sets: the calls the client tests need answer or misbehave on demand;
/// every other method fails as a server-side error.
/// </summary>
internal sealed class FakeAdapter : MMIAdapter.IAsync
{
    private int _inExecute;
    private int _maxInExecute;

    /// <summary>GetStatus calls received (including those that failed).</summary>
    public int StatusCalls;

    /// <summary>CreateSession calls received (including those that failed).</summary>
    public int CreateSessionCalls;

    /// <summary>How many of the next GetStatus/CreateSession calls drop their connection without a reply.</summary>
    public int DropNextCalls;

    /// <summary>Set when a DoStep call has arrived.</summary>
    public TaskCompletionSource StepArrived { get; } = new(TaskCreationOptions.RunContinuationsAsynchronously);

    /// <summary>The most ExecuteFunction calls that ran at the same time.</summary>
    public int MaxConcurrentExecutes => Volatile.Read(ref _maxInExecute);

    public Task<Dictionary<string, string>> GetStatus(CancellationToken cancellationToken = default)
    {
        Interlocked.Increment(ref StatusCalls);
        DropIfAsked();
        return Task.FromResult(new Dictionary<string, string>(StringComparer.Ordinal) { ["Running"] = "True" });
    }

    public Task<MBoolResponse> CreateSession(string sessionID, CancellationToken cancellationToken = default)
    {
        Interlocked.Increment(ref CreateSessionCalls);
        DropIfAsked();
        return Task.FromResult(new MBoolResponse(true));
    }

    /// <summary>Never answers: waits until the server stops.</summary>
    public async Task<MSimulationResult> DoStep(double time, MSimulationState simulationState, string mmuID, string sessionID,
        CancellationToken cancellationToken = default)
    {
        StepArrived.TrySetResult();
        await Task.Delay(Timeout.Infinite, cancellationToken);
        return new MSimulationResult(simulationState.Current);
    }

    /// <summary>Echoes its parameters after a pause long enough for overlapping calls to show.</summary>
    public async Task<Dictionary<string, string>> ExecuteFunction(string name, Dictionary<string, string> parameters, string mmuID,
        string sessionID, CancellationToken cancellationToken = default)
    {
        var now = Interlocked.Increment(ref _inExecute);
        int seen;
        while (now > (seen = Volatile.Read(ref _maxInExecute)) && Interlocked.CompareExchange(ref _maxInExecute, now, seen) != seen)
        {
        }

        await Task.Delay(1, cancellationToken);
        Interlocked.Decrement(ref _inExecute);
        return new Dictionary<string, string>(parameters, StringComparer.Ordinal) { ["function"] = name, ["mmu"] = mmuID, ["session"] = sessionID };
    }

    public Task<MBoolResponse> CheckPrerequisites(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        throw new InvalidOperationException("the MMU failed");

    /// <summary>Answers null, which the generated code reports as a missing result.</summary>
    public Task<MMUDescription> GetDescription(string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        Task.FromResult<MMUDescription>(null!);

    public Task<MAdapterDescription> GetAdapterDescription(CancellationToken cancellationToken = default) =>
        Task.FromResult(new MAdapterDescription("fake", "fake-1", "C#", new List<MIPAddress>()));

    public Task<MBoolResponse> Initialize(MAvatarDescription avatarDescription, Dictionary<string, string> properties, string mmuID, string sessionID,
        CancellationToken cancellationToken = default) => throw new NotSupportedException("not used by these tests");

    public Task<MBoolResponse> AssignInstruction(MInstruction instruction, MSimulationState simulationState, string mmuID, string sessionID,
        CancellationToken cancellationToken = default) => throw new NotSupportedException("not used by these tests");

    public Task<List<MConstraint>> GetBoundaryConstraints(MInstruction instruction, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException("not used by these tests");

    public Task<MBoolResponse> Abort(string instructionID, string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException("not used by these tests");

    public Task<MBoolResponse> Dispose(string mmuID, string sessionID, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException("not used by these tests");

    public Task<MBoolResponse> CloseSession(string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException("not used by these tests");

    public Task<MBoolResponse> PushScene(MSceneUpdate sceneUpdates, string sessionID, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException("not used by these tests");

    public Task<List<MMUDescription>> GetLoadableMMUs(CancellationToken cancellationToken = default) => throw new NotSupportedException("not used by these tests");

    public Task<List<MMUDescription>> GetMMus(string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException("not used by these tests");

    public Task<List<MSceneObject>> GetScene(string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException("not used by these tests");

    public Task<MSceneUpdate> GetSceneChanges(string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException("not used by these tests");

    public Task<Dictionary<string, string>> LoadMMUs(List<string> mmus, string sessionID, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException("not used by these tests");

    public Task<byte[]> CreateCheckpoint(string mmuID, string sessionID, CancellationToken cancellationToken = default) => throw new NotSupportedException("not used by these tests");

    public Task<MBoolResponse> RestoreCheckpoint(string mmuID, string sessionID, byte[] checkpointData, CancellationToken cancellationToken = default) =>
        throw new NotSupportedException("not used by these tests");

    // The generated processor passes a TTransportException on instead of answering: the server closes the connection.
    private void DropIfAsked()
    {
        if (DropNextCalls > 0)
        {
            DropNextCalls--;
            throw new TTransportException(TTransportException.ExceptionType.Unknown, "the test drops this connection");
        }
    }
}
