using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Abstractions;
using MMIStandard;

namespace MMIServices.CollisionDetection.ServiceSupport;

/// <summary>
/// The <see cref="MMIServiceBase.Iface"/> part shared by MMI.NET's in-process services (collision detection, path
/// planning, walk points): status, description, and the lifecycle calls, which have nothing to do because the services
/// keep no per-call state.
/// </summary>
/// <remarks>
/// A host that serves a service over Thrift passes the addresses it listens on, so <see cref="GetDescription"/> can
/// be registered as it is. Every member is thread-safe; the services answer concurrent calls in parallel.
/// </remarks>
public abstract class InProcessServiceBase : MMIServiceBase.Iface
{
    private readonly MIPAddress[] _addresses;

    /// <summary>Sets the service's identity.</summary>
    /// <param name="name">The name it registers under (<c>MMICSharp.Common.ServiceNames</c>).</param>
    /// <param name="id">The service ID; defaults to <c>mmi.net:&lt;name&gt;</c>.</param>
    /// <param name="addresses">Where the service is reachable, for <see cref="GetDescription"/>; none for in-process use.</param>
    /// <param name="logger">Where refusals and failures are logged; none by default.</param>
    protected InProcessServiceBase(string name, string? id, IEnumerable<MIPAddress>? addresses, ILogger? logger)
    {
        ArgumentException.ThrowIfNullOrEmpty(name);
        Name = name;
        Id = string.IsNullOrEmpty(id) ? "mmi.net:" + name : id;
        _addresses = addresses?.Select(a => new MIPAddress(a.Address, a.Port)).ToArray() ?? [];
        Logger = logger ?? NullLogger.Instance;
    }

    /// <summary>The name the service registers under (<c>MServiceDescription.Name</c>).</summary>
    public string Name { get; }

    /// <summary>The service ID (<c>MServiceDescription.ID</c>).</summary>
    public string Id { get; }

    /// <summary>The logger of this service.</summary>
    protected ILogger Logger { get; }

    /// <summary>Always <c>{"Running": "True"}</c>: an in-process service runs as long as its object exists.</summary>
    /// <returns>A new map.</returns>
    public virtual Dictionary<string, string> GetStatus() => new(StringComparer.Ordinal) { ["Running"] = "True" };

    /// <summary>The description to register: <see cref="Name"/>, <see cref="Id"/>, language "C#", the addresses given at
    /// construction and the properties the service reads (<see cref="MServiceDescription.Parameters"/>).</summary>
    /// <returns>A new description each call.</returns>
    public MServiceDescription GetDescription() =>
        new(Name, Id, "C#", _addresses.Select(a => new MIPAddress(a.Address, a.Port)).ToList())
        {
            Parameters = DescribeParameters().ToList(),
        };

    /// <summary>Accepts any avatar: these services need no set-up. Overridden where an avatar's proportions are used.</summary>
    /// <param name="avatar">The avatar description (ignored).</param>
    /// <param name="properties">Set-up properties (ignored).</param>
    /// <returns>Success.</returns>
    public virtual MBoolResponse Setup(MAvatarDescription avatar, Dictionary<string, string> properties) => new(true);

    /// <summary>Nothing to consume: answers an empty map.</summary>
    /// <param name="properties">Ignored.</param>
    /// <returns>A new empty map.</returns>
    public virtual Dictionary<string, string> Consume(Dictionary<string, string> properties) => new(StringComparer.Ordinal);

    /// <summary>Nothing to release in-process: answers success. (A host that serves the service over Thrift stops
    /// serving when it is told to.)</summary>
    /// <param name="properties">Ignored.</param>
    /// <returns>Success.</returns>
    public virtual MBoolResponse Dispose(Dictionary<string, string> properties) => new(true);

    /// <summary>Nothing to restart, since calls keep no state: answers success.</summary>
    /// <param name="properties">Ignored.</param>
    /// <returns>Success.</returns>
    public virtual MBoolResponse Restart(Dictionary<string, string> properties) => new(true);

    /// <summary>The properties the service's calls read, for <see cref="MServiceDescription.Parameters"/>.</summary>
    /// <returns>One parameter per property key.</returns>
    protected abstract IEnumerable<MParameter> DescribeParameters();
}
