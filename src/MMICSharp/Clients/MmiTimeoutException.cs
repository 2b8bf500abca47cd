namespace MMICSharp.Clients;

/// <summary>A connection attempt or a call to an MMI peer did not finish in the time its options allow.</summary>
public sealed class MmiTimeoutException : MmiConnectionException
{
    /// <summary>Creates the exception for <paramref name="method"/> having exceeded <paramref name="timeout"/>.</summary>
    /// <param name="message">The complete message; it should name the peer, the method and the timeout.</param>
    /// <param name="service">The IDL service, e.g. <c>MMIAdapter</c>.</param>
    /// <param name="method">The IDL method, e.g. <c>DoStep</c>.</param>
    /// <param name="host">Host name or IP address of the peer.</param>
    /// <param name="port">TCP port of the peer.</param>
    /// <param name="timeout">The limit that elapsed.</param>
    /// <param name="whileConnecting">True when the connection could not be established in time; false when the call itself took too long.</param>
    /// <param name="innerException">The error the aborted operation ended with, if any.</param>
    public MmiTimeoutException(string message, string service, string method, string host, int port, TimeSpan timeout, bool whileConnecting,
        Exception? innerException)
        : base(message, service, method, host, port, innerException)
    {
        Timeout = timeout;
        WhileConnecting = whileConnecting;
    }

    /// <summary>The limit that elapsed: <see cref="ThriftClientOptions.ConnectTimeout"/> or <see cref="ThriftClientOptions.CallTimeout"/>.</summary>
    public TimeSpan Timeout { get; }

    /// <summary>True when the connection could not be established in time; false when the call itself took too long.</summary>
    public bool WhileConnecting { get; }
}
