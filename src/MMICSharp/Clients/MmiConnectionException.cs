namespace MMICSharp.Clients;

/// <summary>
/// A call to an MMI peer failed in transport: the connection could not be made, broke, or timed out. The peer's own
/// errors are not reported this way; they arrive as <see cref="Thrift.TApplicationException"/>.
/// </summary>
/// <remarks>
/// The client that threw has already closed the connection; its next call connects again. Whether the peer executed
/// the failed call is unknown.
/// </remarks>
public class MmiConnectionException : Exception
{
    /// <summary>Creates the exception for a failed call of <paramref name="method"/> on <paramref name="service"/>.</summary>
    /// <param name="message">The complete message; it should name the peer and the method.</param>
    /// <param name="service">The IDL service, e.g. <c>MMIAdapter</c>.</param>
    /// <param name="method">The IDL method, e.g. <c>DoStep</c>.</param>
    /// <param name="host">Host name or IP address of the peer.</param>
    /// <param name="port">TCP port of the peer.</param>
    /// <param name="innerException">The transport error, if there was one.</param>
    public MmiConnectionException(string message, string service, string method, string host, int port, Exception? innerException)
        : base(message, innerException)
    {
        Service = service;
        Method = method;
        Host = host;
        Port = port;
    }

    /// <summary>The IDL service the call was made on, e.g. <c>MMIAdapter</c>.</summary>
    public string Service { get; }

    /// <summary>The IDL method that failed, e.g. <c>DoStep</c>; <c>ConnectAsync</c> for an explicit <see cref="ThriftClient{TClient}.ConnectAsync"/>.</summary>
    public string Method { get; }

    /// <summary>Host name or IP address of the peer.</summary>
    public string Host { get; }

    /// <summary>TCP port of the peer.</summary>
    public int Port { get; }
}
