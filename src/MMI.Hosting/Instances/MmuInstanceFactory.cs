using System.Reflection;
using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Abstractions;
using MMICSharp.Common;
using MMIHosting.Loading;
using MMIHosting.Sessions;

namespace MMIHosting.Instances;

/// <summary>What every MMU instance of one host gets: its time budgets, its services and its adapter endpoint.</summary>
public sealed record MmuInstanceOptions
{
    /// <summary>
    /// How long a DoStep may take before it is answered without the MMU's result. Defaults to 2 seconds;
    /// <see cref="Timeout.InfiniteTimeSpan"/> waits forever and runs the MMU on the caller's thread.
    /// </summary>
    public TimeSpan StepBudget { get; init; } = TimeSpan.FromSeconds(2);

    /// <summary>The same for every other MMU call, the constructor included. Defaults to 60 seconds.</summary>
    public TimeSpan CallBudget { get; init; } = TimeSpan.FromSeconds(60);

    /// <summary>The <c>ServiceAccess</c> for the MMU of a session; <see cref="ServiceAccessUnavailable"/> when null (the default).</summary>
    public Func<SessionId, IServiceAccess>? ServiceAccess { get; init; }

    /// <summary>The <c>AdapterEndpoint</c> MMUs get (MOSIM's nested MMUs use it); none when null (the default).</summary>
    public AdapterEndpoint? AdapterEndpoint { get; init; }
}

/// <summary>The outcome of <see cref="MmuInstanceFactory.CreateAsync"/>.</summary>
/// <param name="Instance">The new instance; null when it could not be created.</param>
/// <param name="Status">How the constructor and set-up ended.</param>
/// <param name="Error">Why no instance was created.</param>
public sealed record MmuCreation(MmuInstance? Instance, CallStatus Status, string? Error);

/// <summary>
/// The one place where MMU instances are made, used alike by the adapter (LoadMMUs), <c>mmi simulate</c> and the load
/// test of <c>mmi validate</c>, so an MMU runs the same way in each: the constructor and the set-up (ID and Name from
/// the manifest, the session's scene as <c>SceneAccess</c>, a fresh intermediate skeleton, the service access and the
/// adapter endpoint — property setters are MMU code too) under the call budget, on a pool thread, so a constructor
/// that hangs is answered like every other MMU call and an instance whose constructor returns too late is released.
/// </summary>
public sealed class MmuInstanceFactory
{
    private readonly ILoggerFactory _loggers;
    private readonly ILogger _logger;

    /// <summary>Creates the factory.</summary>
    /// <param name="options">Budgets and services; the defaults when null.</param>
    /// <param name="loggers">Where the MMUs' MOSIM-style log calls and the factory's messages go; nowhere when null.</param>
    public MmuInstanceFactory(MmuInstanceOptions? options = null, ILoggerFactory? loggers = null)
    {
        Options = options ?? new MmuInstanceOptions();
        _loggers = loggers ?? NullLoggerFactory.Instance;
        _logger = _loggers.CreateLogger("MMIHosting.Instances");
        if (loggers is not null)
        {
            MmuLogging.Install(_loggers.CreateLogger("MMIHosting.MMU"));
        }
    }

    /// <summary>The budgets and services instances get.</summary>
    public MmuInstanceOptions Options { get; }

    /// <summary>How the calls into the instances of this factory ended, other than normally.</summary>
    public MmuCallStatistics Statistics { get; } = new();

    /// <summary>Creates and sets up an instance of <paramref name="mmu"/> for <paramref name="session"/>.</summary>
    /// <param name="mmu">A loaded MMU package.</param>
    /// <param name="scene">The scene the instance reads (through copies).</param>
    /// <param name="session">The session (scene and avatar) the instance belongs to.</param>
    /// <param name="cancellation">Stops waiting for the constructor.</param>
    /// <returns>The instance, or why there is none.</returns>
    public async Task<MmuCreation> CreateAsync(LoadedMmu mmu, SceneSession scene, SessionId session, CancellationToken cancellation = default)
    {
        ArgumentNullException.ThrowIfNull(mmu);
        ArgumentNullException.ThrowIfNull(scene);
        var logger = _loggers.CreateLogger("MMU " + mmu.ID);
        var construction = Task.Run(() => Construct(mmu, scene, session, logger), CancellationToken.None);
        try
        {
            var completed = Options.CallBudget == Timeout.InfiniteTimeSpan
                ? await construction.WaitAsync(cancellation).ConfigureAwait(false)
                : await construction.WaitAsync(Options.CallBudget, cancellation).ConfigureAwait(false);
            return completed;
        }
        catch (Exception e) when (e is TimeoutException or OperationCanceledException)
        {
            // The constructor goes on in the background; whatever it makes is given back when it returns.
            _ = construction.ContinueWith(static (late, state) =>
            {
                if (late.Result.Instance is { } orphan)
                {
                    _ = orphan.CloseAsync();
                }
            }, null, CancellationToken.None, TaskContinuationOptions.ExecuteSynchronously, TaskScheduler.Default);
            var status = e is TimeoutException ? CallStatus.TimedOut : CallStatus.Cancelled;
            Statistics.Count(status);
            var message = status == CallStatus.TimedOut
                ? $"the constructor of MMU '{mmu.ID}' did not return within the call budget of {Options.CallBudget.TotalMilliseconds:0} ms; the MMU is not loaded (it is released when the constructor returns)."
                : $"creating MMU '{mmu.ID}' was cancelled (the caller stopped waiting).";
            _logger.LogWarning("Session {Session}: {Message}", session, message);
            return new MmuCreation(null, status, message);
        }
    }

    private MmuCreation Construct(LoadedMmu mmu, SceneSession scene, SessionId session, ILogger logger)
    {
        IMotionModelUnitDev unit;
        try
        {
            unit = MmuLogging.With(logger, session.ToString(), mmu.CreateInstance);
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            var inner = e is TargetInvocationException { InnerException: { } cause } ? cause : e;
            Statistics.Count(CallStatus.Threw);
            return new MmuCreation(null, CallStatus.Threw, $"creating MMU '{mmu.ID}' failed: its constructor threw {inner.GetType().Name}: {inner.Message}");
        }

        try
        {
            MmuLogging.With(logger, session.ToString(), () =>
            {
                unit.ID = mmu.Description.ID;
                unit.Name = mmu.Description.Name;
                unit.SceneAccess = scene.Access;
                unit.SkeletonAccess = new IntermediateSkeleton();
                unit.ServiceAccess = Options.ServiceAccess?.Invoke(session) ?? ServiceAccessUnavailable.Instance;
                unit.AdapterEndpoint = Options.AdapterEndpoint;
                return true;
            });
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            mmu.Release();
            Statistics.Count(CallStatus.Threw);
            return new MmuCreation(null, CallStatus.Threw, $"setting up MMU '{mmu.ID}' failed: {e.GetType().Name}: {e.Message}");
        }

        return new MmuCreation(new MmuInstance(mmu, unit, scene, session, Options, Statistics, logger), CallStatus.Completed, null);
    }
}
