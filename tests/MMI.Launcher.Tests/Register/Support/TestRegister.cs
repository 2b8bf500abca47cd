using System.Net;
using Microsoft.Extensions.Logging;
using MMI.Tests;
using MMICSharp.Clients;
using MMILauncher.Register;

namespace MMI.Launcher.Tests.Register.Support;

/// <summary>A register on a free loopback port with a client of it and a log the test can read.</summary>
internal sealed class TestRegister : IAsyncDisposable
{
    /// <summary>Liveness effectively off, so addresses nobody serves stay registered for the duration of a test.</summary>
    public static readonly RegisterOptions NoLiveness = new()
    {
        Endpoint = new IPEndPoint(IPAddress.Loopback, 0),
        LivenessInterval = TimeSpan.FromHours(1),
        MmuCacheTtl = TimeSpan.FromHours(1),
        // Generous: two cores run the tests in parallel and a first call JIT-compiles Thrift code; only dead or hanging
        // fakes are meant to fail, and those fail by refusal or by never answering.
        CallTimeout = TimeSpan.FromSeconds(5),
        MmuQueryTimeout = TimeSpan.FromSeconds(5),
    };

    /// <summary>Checks every 100 ms, removal after 2 failures.</summary>
    public static readonly RegisterOptions FastLiveness = NoLiveness with
    {
        LivenessInterval = TimeSpan.FromMilliseconds(100),
        MaxConsecutiveFailures = 2,
    };

    private readonly ILoggerFactory _logging;

    private TestRegister(RegisterServer server, ListLoggerProvider log, ILoggerFactory logging)
    {
        Server = server;
        Log = log;
        _logging = logging;
        Client = new MMIRegisterServiceClient(server.Address, new ThriftClientOptions { CallTimeout = TimeSpan.FromSeconds(10) });
    }

    public RegisterServer Server { get; }

    public MMIRegisterServiceClient Client { get; }

    public ListLoggerProvider Log { get; }

    public static TestRegister Start(RegisterOptions? options = null)
    {
        var log = new ListLoggerProvider();
        var factory = log.CreateFactory();
        return new TestRegister(RegisterServer.Start(options ?? NoLiveness, factory), log, factory);
    }

    public async ValueTask DisposeAsync()
    {
        await Client.DisposeAsync();
        await Server.DisposeAsync();
        _logging.Dispose();
    }
}
