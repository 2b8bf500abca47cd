using MMICSharp.Common.Communication;
using MMIHosting.Adapter;
using MMIStandard;

namespace MMI.Hosting.Tests.Support;

/// <summary>An adapter started in-process on a free loopback port, with its MMU root, and clients to it.</summary>
internal sealed class RunningAdapter : IAsyncDisposable
{
    private readonly List<IDisposable> _clients = [];

    private RunningAdapter(AdapterHost host, TempRoot? root)
    {
        Host = host;
        Root = root;
    }

    public AdapterHost Host { get; }

    public TempRoot? Root { get; }

    public static RunningAdapter Start(TempRoot root, Func<AdapterOptions, AdapterOptions>? configure = null, Microsoft.Extensions.Logging.ILoggerFactory? loggers = null)
    {
        var options = new AdapterOptions
        {
            Address = new MIPAddress("127.0.0.1", 0),
            MmuRoots = [root.Path],
            RescanInterval = TimeSpan.Zero,
        };
        return new RunningAdapter(AdapterHost.Start(configure?.Invoke(options) ?? options, loggers), root);
    }

    public static RunningAdapter StartWith(params string[] packages) => Start(FixturePackages.CreateRoot(packages));

    public async Task<MMIAdapter.Client> ConnectAsync()
    {
        var client = new MMIAdapter.Client(await ThriftConnection.OpenAsync(Host.Address));
        _clients.Add(client);
        return client;
    }

    public async ValueTask DisposeAsync()
    {
        foreach (var client in _clients)
        {
            client.Dispose();
        }

        await Host.StopAsync();
        Root?.Dispose();
    }
}
