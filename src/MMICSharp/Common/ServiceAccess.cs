using MMICSharp.Common.Communication;
using MMIStandard;
using Thrift.Protocol;

namespace MMICSharp.Common;

/// <summary>
/// Finds MMI services through the MMI register and connects to them on first use, one persistent connection per
/// service, as MOSIM's adapters give it to their MMUs.
/// </summary>
/// <remarks>Not thread-safe per service: one MMU instance calls its services from one thread at a time.</remarks>
public sealed class ServiceAccess : IServiceAccess, IDisposable
{
    private readonly MIPAddress _registerAddress;
    private readonly string _sessionId;
    private readonly object _gate = new();
    private readonly Dictionary<string, object> _services = new(StringComparer.Ordinal);
    private readonly List<IDisposable> _connections = new();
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

    /// <summary>Time allowed for each connection attempt. Defaults to 5 seconds.</summary>
    public TimeSpan ConnectTimeout { get; set; } = ThriftConnection.DefaultConnectTimeout;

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
        Service(ServiceNames.InverseKinematics, p => new MInverseKinematicsService.SyncFromAsync(Track(new MInverseKinematicsService.Client(p))));

    /// <inheritdoc/>
    public MPathPlanningService.Iface PathPlanningService =>
        Service(ServiceNames.PathPlanning, p => new MPathPlanningService.SyncFromAsync(Track(new MPathPlanningService.Client(p))));

    /// <inheritdoc/>
    public MRetargetingService.Iface RetargetingService =>
        Service(ServiceNames.Retargeting, p => new MRetargetingService.SyncFromAsync(Track(new MRetargetingService.Client(p))));

    /// <inheritdoc/>
    public MCollisionDetectionService.Iface CollisionDetectionService =>
        Service(ServiceNames.CollisionDetection, p => new MCollisionDetectionService.SyncFromAsync(Track(new MCollisionDetectionService.Client(p))));

    /// <inheritdoc/>
    public MGraspPoseService.Iface GraspPoseService =>
        Service(ServiceNames.GraspPose, p => new MGraspPoseService.SyncFromAsync(Track(new MGraspPoseService.Client(p))));

    /// <inheritdoc/>
    public MPostureBlendingService.Iface PostureBlendingService =>
        Service(ServiceNames.PostureBlending, p => new MPostureBlendingService.SyncFromAsync(Track(new MPostureBlendingService.Client(p))));

    /// <inheritdoc/>
    public MWalkPointEstimationService.Iface WalkPointEstimationService =>
        Service(ServiceNames.WalkPointEstimation, p => new MWalkPointEstimationService.SyncFromAsync(Track(new MWalkPointEstimationService.Client(p))));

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
                    var protocol = ThriftConnection.Open(_registerAddress, ConnectTimeout);
                    register = new MMIRegisterService.SyncFromAsync(Track(new MMIRegisterService.Client(protocol)));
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
        using var client = new MMIServiceBase.Client(ThriftConnection.Open(address, ConnectTimeout));
        return new MMIServiceBase.SyncFromAsync(client).Consume(parameters ?? new Dictionary<string, string>());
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
            foreach (var connection in _connections)
            {
                connection.Dispose();
            }

            _connections.Clear();
            _services.Clear();
        }
    }

    private T Service<T>(string name, Func<TProtocol, T> connect)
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

            var service = connect(ThriftConnection.Open(description.Addresses[0], ConnectTimeout));
            _services[name] = service;
            return service;
        }
    }

    private TClient Track<TClient>(TClient client)
        where TClient : IDisposable
    {
        _connections.Add(client);
        return client;
    }
}
