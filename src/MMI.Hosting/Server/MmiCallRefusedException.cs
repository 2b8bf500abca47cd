using Thrift.Transport;

namespace MMIHosting.Server;

/// <summary>
/// Thrown by a service handler to refuse a call with a message the client can read, e.g. an unknown session id.
/// A <see cref="ThriftServer"/> answers it with a <see cref="Thrift.TApplicationException"/> of type
/// <c>InternalError</c> carrying <see cref="Exception.Message"/>, and the connection stays open.
/// </summary>
/// <remarks>
/// It derives from <see cref="TTransportException"/> because the generated processors turn every other exception into
/// the fixed text <c>" Internal error."</c> and let only transport exceptions through, unanswered, to the server loop;
/// <see cref="ThriftServer"/> recognises this subtype there and writes the reply itself. Outside a
/// <see cref="ThriftServer"/> it behaves like a transport failure, so throw it only from handlers served by one.
/// </remarks>
public sealed class MmiCallRefusedException : TTransportException
{
    /// <summary>Creates the refusal.</summary>
    /// <param name="message">What was wrong with the call, in words the caller can act on.</param>
    public MmiCallRefusedException(string message)
        : base(ExceptionType.Unknown, message)
    {
    }
}
