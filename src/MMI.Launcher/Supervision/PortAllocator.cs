using System.Net;
using System.Net.Sockets;

namespace MMILauncher.Supervision;

/// <summary>Hands out TCP ports for child processes: the first port from a range that is free right now and not promised to another child.</summary>
internal sealed class PortAllocator
{
    private readonly HashSet<int> _promised = [];
    private readonly IPAddress _address;
    private readonly int _first;
    private readonly int _last;

    /// <param name="address">The interface the children will listen on.</param>
    /// <param name="first">First port tried; MOSIM's launcher starts at 8900.</param>
    /// <param name="last">Last port tried.</param>
    public PortAllocator(IPAddress address, int first = 8900, int last = 9500)
    {
        _address = address;
        _first = first;
        _last = last;
    }

    /// <summary>A free port, promised until <see cref="Release"/>.</summary>
    /// <param name="preferred">Tried first (a restarted child keeps its port when it can).</param>
    /// <exception cref="InvalidOperationException">No port of the range is free.</exception>
    public int Allocate(int? preferred = null)
    {
        lock (_promised)
        {
            if (preferred is { } wish && IsFree(wish))
            {
                _promised.Add(wish);
                return wish;
            }

            for (var port = _first; port <= _last; port++)
            {
                if (!_promised.Contains(port) && IsFree(port))
                {
                    _promised.Add(port);
                    return port;
                }
            }
        }

        throw new InvalidOperationException($"No free TCP port between {_first} and {_last} on {_address}.");
    }

    public void Release(int port)
    {
        lock (_promised)
        {
            _promised.Remove(port);
        }
    }

    /// <summary>Whether something could listen on <paramref name="port"/> now (a bind test; the port is released at once).</summary>
    public bool IsFree(int port)
    {
        try
        {
            using var probe = new Socket(_address.AddressFamily, SocketType.Stream, ProtocolType.Tcp);
            probe.Bind(new IPEndPoint(_address, port));
            return true;
        }
        catch (SocketException)
        {
            return false;
        }
    }
}
