using MMIStandard;

namespace MMIServices.Common;

/// <summary>
/// The <see cref="MMIServiceBase.Iface"/> part every in-process MMI service of MMI.NET shares: its name and ID for
/// <see cref="GetDescription"/>, a status, and the lifecycle methods with defaults a service overrides where it keeps
/// state.
/// </summary>
/// <remarks>
/// Error contract of the services built on it: bad input (null, NaN, unknown avatars, unsupported values) is refused with
/// an <see cref="ArgumentException"/> whose message says what was wrong; methods answering <see cref="MBoolResponse"/>
/// answer <c>Successful = false</c> with the reason in <see cref="MBoolResponse.LogData"/> instead. Nothing else is
/// thrown for caller mistakes. A Thrift host serving such a service turns the exceptions into
/// <c>MMICSharp.Common.Communication.MmiCallRefusedException</c>, so the client receives the message.
/// Implementations are thread-safe and serve concurrent calls in parallel.
/// </remarks>
public abstract class ServiceBase : MMIServiceBase.Iface
{
    /// <summary>The language reported in <see cref="GetDescription"/>, as MOSIM's C# services report it.</summary>
    public const string Language = "C#";

    /// <summary>Creates the service identity.</summary>
    /// <param name="name">The name the service registers under (MOSIM's lookup name, e.g. <c>graspPoseService</c>).</param>
    /// <param name="id">The service ID; default null, a new GUID.</param>
    /// <exception cref="ArgumentException"><paramref name="name"/> is null or empty.</exception>
    protected ServiceBase(string name, string? id)
    {
        if (string.IsNullOrEmpty(name))
        {
            throw new ArgumentException("A service needs a name.", nameof(name));
        }

        Name = name;
        Id = string.IsNullOrEmpty(id) ? Guid.NewGuid().ToString() : id;
    }

    /// <summary>The name the service registers under (<see cref="MServiceDescription.Name"/>).</summary>
    public string Name { get; }

    /// <summary>The service ID (<see cref="MServiceDescription.ID"/>).</summary>
    public string Id { get; }

    /// <summary>The service's status.</summary>
    /// <returns><c>{"Running": "True"}</c> plus what <see cref="AddStatus"/> adds.</returns>
    public Dictionary<string, string> GetStatus()
    {
        var status = new Dictionary<string, string>(StringComparer.Ordinal) { ["Running"] = "True" };
        AddStatus(status);
        return status;
    }

    /// <summary>The service description: <see cref="Name"/>, <see cref="Id"/>, language <see cref="Language"/> and no
    /// addresses (an in-process service has none; a host that serves it over Thrift adds its own).</summary>
    /// <returns>A new description.</returns>
    public MServiceDescription GetDescription() => new(Name, Id, Language, []);

    /// <summary>Prepares the service for an avatar. The default accepts every call and keeps nothing.</summary>
    /// <param name="avatar">The avatar's description.</param>
    /// <param name="properties">Service-specific options; may be null.</param>
    /// <returns>Success, or a refusal with the reason in <see cref="MBoolResponse.LogData"/>.</returns>
    public virtual MBoolResponse Setup(MAvatarDescription avatar, Dictionary<string, string> properties) => new(true);

    /// <summary>Generic call with string properties. The default answers an empty map.</summary>
    /// <param name="properties">The call's properties; may be null.</param>
    /// <returns>A new map.</returns>
    public virtual Dictionary<string, string> Consume(Dictionary<string, string> properties) => [];

    /// <summary>Releases what the service keeps. The default keeps nothing and answers success.</summary>
    /// <param name="properties">Service-specific options; may be null.</param>
    /// <returns>Success, or a refusal with the reason in <see cref="MBoolResponse.LogData"/>.</returns>
    public virtual MBoolResponse Dispose(Dictionary<string, string> properties) => new(true);

    /// <summary>Forgets every piece of state (<see cref="Reset"/>) and answers success.</summary>
    /// <param name="properties">Ignored.</param>
    /// <returns>Success.</returns>
    public MBoolResponse Restart(Dictionary<string, string> properties)
    {
        Reset();
        return new MBoolResponse(true);
    }

    /// <summary>A refusal for methods that answer <see cref="MBoolResponse"/>.</summary>
    /// <param name="reason">What was wrong, in words the caller can act on.</param>
    /// <returns><c>Successful = false</c> with <paramref name="reason"/> as the only log line.</returns>
    protected static MBoolResponse Refusal(string reason) => new(false) { LogData = [reason] };

    /// <summary>Adds service-specific entries to <see cref="GetStatus"/>; the default adds none.</summary>
    /// <param name="status">The status being built.</param>
    protected virtual void AddStatus(Dictionary<string, string> status)
    {
    }

    /// <summary>Forgets the service's state for <see cref="Restart"/>; the default has none.</summary>
    protected virtual void Reset()
    {
    }
}
