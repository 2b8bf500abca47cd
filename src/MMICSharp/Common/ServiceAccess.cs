using MMICSharp.Clients;
using MMIStandard;
using Thrift;
using Thrift.Protocol;

namespace MMICSharp.Common;

/// <summary>
/// Finds MMI services through the MMI register and connects to them on first use, one persistent connection per
/// service, as MOSIM's adapters give it to their MMUs.
/// </summary>
/// <remarks>
/// Each service is a <see cref="ThriftClient{TClient}"/> behind the service's synchronous interface: it connects at its
/// first call, bounds every call by <see cref="ClientOptions"/>, reconnects after a failure, and serialises calls from
/// several threads. A transport failure surfaces as <see cref="MmiConnectionException"/>; an error the service reports
/// as <see cref="TApplicationException"/>.
/// </remarks>
public sealed class ServiceAccess : IServiceAccess, IDisposable
{
    // The MMIServiceBase methods every service answers that only read; the services' own methods are left to their
    // authors' semantics and never repeated.
    private static readonly string[] ServiceBaseReads = { "GetStatus", "GetDescription" };

    private readonly MIPAddress _registerAddress;
    private readonly string _sessionId;
    private readonly Lock _gate = new();
    private readonly Dictionary<string, object> _services = new(StringComparer.Ordinal);
    private readonly List<IDisposable> _clients = new();
    private List<MServiceDescription>? _registered;
    private bool _disposed;

    /// <summary>Creates access through the register at <paramref name="registerAddress"/> for a session.</summary>
    /// <param name="registerAddress">Address of the MMI register (MOSIM's default port is 9009).</param>
    /// <param name="sessionID">The session the calls belong to (passed to the register).</param>
    public ServiceAccess(MIPAddress registerAddress, string sessionID)
    {
        _registerAddress = registerAddress ?? throw new ArgumentNullException(nameof(registerAddress));
        _sessionId = sessionID ?? string.Empty;
    }

    /// <summary>
    /// Timeouts and retry policy of the clients this instance creates; <see cref="ThriftClientOptions.Default"/> unless set.
    /// Applies to the clients created after it is set (each service's client is created at its first use).
    /// </summary>
    public ThriftClientOptions ClientOptions { get; set; } = ThriftClientOptions.Default;

    /// <summary>Time allowed for each connection attempt: <see cref="ThriftClientOptions.ConnectTimeout"/> of <see cref="ClientOptions"/> (default 5 seconds).</summary>
    public TimeSpan ConnectTimeout
    {
        get => ClientOptions.ConnectTimeout;
        set => ClientOptions = ClientOptions with { ConnectTimeout = value };
    }

    /// <summary>Fetches the registered services from the register.</summary>
    /// <exception cref="InvalidOperationException">The register cannot be reached.</exception>
    public void Initialize()
    {
        try
        {
            var services = RegisterService.GetRegisteredServices(_sessionId) ?? new List<MServiceDescription>();
            lock (_gate)
            {
                _registered = services;
            }
        }
        catch (Exception exception) when (exception is not InvalidOperationException)
        {
            throw new InvalidOperationException(
                $"The MMI register at {_registerAddress.Address}:{_registerAddress.Port} cannot be reached: {exception.Message}", exception);
        }
    }

    /// <inheritdoc/>
    public MGraspPoseService.Iface GraspService => GraspPoseService;

    /// <inheritdoc/>
    public MInverseKinematicsService.Iface IKService =>
        Service(ServiceNames.InverseKinematics, a => new MInverseKinematicsService.SyncFromAsync(Connect<MInverseKinematicsService.IAsync, MInverseKinematicsService.Client>(a, p => new(p))));

    /// <inheritdoc/>
    public MPathPlanningService.Iface PathPlanningService =>
        Service(ServiceNames.PathPlanning, a => new MPathPlanningService.SyncFromAsync(Connect<MPathPlanningService.IAsync, MPathPlanningService.Client>(a, p => new(p))));

    /// <inheritdoc/>
    public MRetargetingService.Iface RetargetingService =>
        Service(ServiceNames.Retargeting, a => new MRetargetingService.SyncFromAsync(Connect<MRetargetingService.IAsync, MRetargetingService.Client>(a, p => new(p))));

    /// <inheritdoc/>
    public MCollisionDetectionService.Iface CollisionDetectionService =>
        Service(ServiceNames.CollisionDetection, a => new MCollisionDetectionService.SyncFromAsync(Connect<MCollisionDetectionService.IAsync, MCollisionDetectionService.Client>(a, p => new(p))));

    /// <inheritdoc/>
    public MGraspPoseService.Iface GraspPoseService =>
        Service(ServiceNames.GraspPose, a => new MGraspPoseService.SyncFromAsync(Connect<MGraspPoseService.IAsync, MGraspPoseService.Client>(a, p => new(p))));

    /// <inheritdoc/>
    public MPostureBlendingService.Iface PostureBlendingService =>
        Service(ServiceNames.PostureBlending, a => new MPostureBlendingService.SyncFromAsync(Connect<MPostureBlendingService.IAsync, MPostureBlendingService.Client>(a, p => new(p))));

    /// <inheritdoc/>
    public MWalkPointEstimationService.Iface WalkPointEstimationService =>
        Service(ServiceNames.WalkPointEstimation, a => new MWalkPointEstimationService.SyncFromAsync(Connect<MWalkPointEstimationService.IAsync, MWalkPointEstimationService.Client>(a, p => new(p))));

    /// <inheritdoc/>
    public MMIRegisterService.Iface RegisterService
    {
        get
        {
            lock (_gate)
            {
                ObjectDisposedException.ThrowIf(_disposed, this);
                if (!_services.TryGetValue("<register>", out var register))
                {
                    var client = new MMIRegisterServiceClient(_registerAddress, ClientOptions);
                    _clients.Add(client);
                    register = new MMIRegisterService.SyncFromAsync(client);
                    _services["<register>"] = register;
                }

                return (MMIRegisterService.Iface)register;
            }
        }
    }

    /// <inheritdoc/>
    public Dictionary<string, string> Consume(MIPAddress address, Dictionary<string, string> parameters)
    {
        ArgumentNullException.ThrowIfNull(address);
        using var client = new ThriftServiceClient<MMIServiceBase.IAsync, MMIServiceBase.Client>(address, p => new(p), ClientOptions);
        return new MMIServiceBase.SyncFromAsync(client.Service).Consume(parameters ?? new Dictionary<string, string>(StringComparer.Ordinal));
    }

    /// <summary>Closes every connection this instance opened.</summary>
    public void Dispose()
    {
        lock (_gate)
        {
            if (_disposed)
            {
                return;
            }

            _disposed = true;
            foreach (var client in _clients)
            {
                client.Dispose();
            }

            _clients.Clear();
            _services.Clear();
        }
    }

    private T Service<T>(string name, Func<MIPAddress, T> connect)
        where T : class
    {
        if (_registered == null)
        {
            Initialize();
        }

        lock (_gate)
        {
            ObjectDisposedException.ThrowIf(_disposed, this);
            if (_services.TryGetValue(name, out var existing))
            {
                return (T)existing;
            }

            var description = _registered!.FirstOrDefault(s => string.Equals(s.Name, name, StringComparison.Ordinal));
            if (description == null || description.Addresses == null || description.Addresses.Count == 0)
            {
                var known = _registered!.Count == 0 ? "none" : string.Join(", ", _registered.Select(s => s.Name));
                throw new InvalidOperationException(
                    $"No service named '{name}' is registered at the MMI register {_registerAddress.Address}:{_registerAddress.Port} (registered: {known}).");
            }

            var service = connect(description.Addresses[0]);
            _services[name] = service;
            return service;
        }
    }

    // Called under _gate.
    private TService Connect<TService, TClient>(MIPAddress address, Func<TProtocol, TClient> create)
        where TService : class
        where TClient : TBaseClient, TService
    {
        var client = new ThriftServiceClient<TService, TClient>(address, create, ClientOptions, ServiceBaseReads);
        _clients.Add(client);
        return client.Service;
    }
}
