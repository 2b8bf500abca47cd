using System.Collections.Concurrent;
using System.Reflection;
using MMIStandard;
using Thrift;
using Thrift.Protocol;

namespace MMICSharp.Clients;

/// <summary>
/// A client for any MMI service without a typed client of its own (<see cref="MInverseKinematicsService"/>,
/// <see cref="MSceneAccess"/>, <see cref="MMIServiceBase"/>, ...): <see cref="Service"/> implements the service's
/// <c>IAsync</c> interface and sends every method through this <see cref="ThriftClient{TClient}"/> connection, with
/// its timeouts and reconnects.
/// </summary>
/// <typeparam name="TService">The service's generated <c>IAsync</c> interface, e.g. <see cref="MInverseKinematicsService.IAsync"/>.</typeparam>
/// <typeparam name="TClient">The service's generated client, e.g. <see cref="MInverseKinematicsService.Client"/>.</typeparam>
/// <example>
/// <code>
/// using var ik = new ThriftServiceClient&lt;MInverseKinematicsService.IAsync, MInverseKinematicsService.Client&gt;(
///     address, p =&gt; new MInverseKinematicsService.Client(p));
/// var result = await ik.Service.CalculateIKPosture(posture, constraints, properties);
/// </code>
/// </example>
/// <remarks>
/// Methods are dispatched by reflection, which costs a few microseconds per call; the hot paths (<see cref="MMIAdapterClient"/>,
/// <see cref="MMIRegisterServiceClient"/>) have typed clients instead. No method is repeated after a broken connection
/// unless it is named in <c>idempotentMethods</c>.
/// </remarks>
public sealed class ThriftServiceClient<TService, TClient> : ThriftClient<TClient>
    where TService : class
    where TClient : TBaseClient, TService
{
    private readonly HashSet<string> _idempotent;

    /// <summary>Prepares a client for the service at <paramref name="address"/>; it connects on the first call.</summary>
    /// <param name="address">Host and port of the service.</param>
    /// <param name="create">Builds the generated client on a connection's protocol, e.g. <c>p =&gt; new MInverseKinematicsService.Client(p)</c>.</param>
    /// <param name="options">Timeouts and retry policy; <see cref="ThriftClientOptions.Default"/> when null.</param>
    /// <param name="idempotentMethods">IDL names of the methods that only read state and may be repeated (<see cref="ThriftClientOptions.RetryIdempotentCalls"/>); none when null.</param>
    /// <exception cref="NotSupportedException"><typeparamref name="TService"/> is not an interface.</exception>
    /// <exception cref="ArgumentException">The address or options are invalid.</exception>
    public ThriftServiceClient(MIPAddress address, Func<TProtocol, TClient> create, ThriftClientOptions? options = null,
        IEnumerable<string>? idempotentMethods = null)
        : base(address, create, options)
    {
        if (!typeof(TService).IsInterface)
        {
            throw new NotSupportedException($"{typeof(TService)} is not an interface; pass the service's generated IAsync interface.");
        }

        _idempotent = new HashSet<string>(idempotentMethods ?? Array.Empty<string>(), StringComparer.Ordinal);
        var proxy = DispatchProxy.Create<TService, ServiceProxy>();
        ((ServiceProxy)(object)proxy).Owner = this;
        Service = proxy;
    }

    /// <summary>The service; each call goes through this client's connection. Valid until the client is disposed.</summary>
    public TService Service { get; }

    private Task<TResult> Forward<TResult>(MethodInfo method, int tokenIndex, object?[] arguments)
    {
        var callerToken = (CancellationToken)(arguments[tokenIndex] ?? CancellationToken.None);
        return CallAsync(method.Name, (client, token) =>
        {
            // A copy per attempt: a repeated call must not see the token of the attempt before.
            var withToken = (object?[])arguments.Clone();
            withToken[tokenIndex] = token;
            return (Task<TResult>)method.Invoke(client, BindingFlags.DoNotWrapExceptions, binder: null, withToken, culture: null)!;
        }, _idempotent.Contains(method.Name), callerToken);
    }

    private Task ForwardVoid(MethodInfo method, int tokenIndex, object?[] arguments)
    {
        var callerToken = (CancellationToken)(arguments[tokenIndex] ?? CancellationToken.None);
        return CallAsync(method.Name, (client, token) =>
        {
            var withToken = (object?[])arguments.Clone();
            withToken[tokenIndex] = token;
            return (Task)method.Invoke(client, BindingFlags.DoNotWrapExceptions, binder: null, withToken, culture: null)!;
        }, _idempotent.Contains(method.Name), callerToken);
    }

    // Not sealed and with a public constructor, as DispatchProxy derives the implementation of TService from it.
    private class ServiceProxy : DispatchProxy
    {
        private static readonly ConcurrentDictionary<MethodInfo, Func<ThriftServiceClient<TService, TClient>, object?[], object>> Forwarders = new();

        internal ThriftServiceClient<TService, TClient> Owner { get; set; } = null!;

        protected override object? Invoke(MethodInfo? targetMethod, object?[]? args)
        {
            ArgumentNullException.ThrowIfNull(targetMethod);
            return Forwarders.GetOrAdd(targetMethod, Bind)(Owner, args ?? Array.Empty<object?>());
        }

        private static Func<ThriftServiceClient<TService, TClient>, object?[], object> Bind(MethodInfo method)
        {
            var parameters = method.GetParameters();
            var tokenIndex = parameters.Length - 1;
            if (tokenIndex < 0 || parameters[tokenIndex].ParameterType != typeof(CancellationToken))
            {
                throw new NotSupportedException(
                    $"{method.DeclaringType}.{method.Name} does not end with a CancellationToken; only generated IAsync methods can be forwarded.");
            }

            var returnType = method.ReturnType;
            if (returnType == typeof(Task))
            {
                return (owner, arguments) => owner.ForwardVoid(method, tokenIndex, arguments);
            }

            if (returnType.IsGenericType && returnType.GetGenericTypeDefinition() == typeof(Task<>))
            {
                var forward = typeof(ThriftServiceClient<TService, TClient>)
                    .GetMethod(nameof(Forward), BindingFlags.Instance | BindingFlags.NonPublic)!
                    .MakeGenericMethod(returnType.GetGenericArguments()[0]);
                var typed = forward.CreateDelegate<Func<ThriftServiceClient<TService, TClient>, MethodInfo, int, object?[], object>>();
                return (owner, arguments) => typed(owner, method, tokenIndex, arguments);
            }

            throw new NotSupportedException($"{method.DeclaringType}.{method.Name} does not return a Task; only generated IAsync methods can be forwarded.");
        }
    }
}
