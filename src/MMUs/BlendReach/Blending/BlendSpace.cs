namespace MMUs.BlendReach.Blending;

/// <summary>How a 2D blend space turns a parameter point into clip weights (Unity's blend tree types of these names).</summary>
public enum BlendSpaceMode
{
    /// <summary>Gradient band interpolation in polar space (Johansen 2009, §6.3.1): clips are compared by direction and
    /// magnitude from the origin, so several clips along one direction (down, middle, up) blend smoothly. Needs a clip at
    /// the origin.</summary>
    FreeformDirectional,

    /// <summary>Gradient band interpolation in Cartesian space (Johansen 2009, §6.3): for clips whose two parameters are
    /// independent quantities rather than a direction.</summary>
    FreeformCartesian,
}

/// <summary>A 2D freeform blend space: clip positions and the gradient-band weight function.</summary>
/// <remarks>
/// Gradient band interpolation gives each clip i an influence <c>h_i(p) = min_j (1 − (p_ij · p_ip) / |p_ij|²)</c>,
/// clamped to [0, 1], over every other clip j, where p_ij is the vector from clip i to clip j and p_ip from clip i to the
/// query point; the weights are the influences normalised to sum 1. Each clip has weight 1 at its own position (every
/// other clip's band is 0 there), and the function is continuous because it is a minimum of continuous functions.
/// In the polar variant the vectors are measured as (difference of magnitudes / mean magnitude, angle difference · α),
/// with the angle signed in the rotation sense from p_i to p_j; a clip at the origin has no direction, so only the
/// magnitude part applies to its pairs.
/// </remarks>
public sealed class BlendSpace
{
    private readonly double[] _x;
    private readonly double[] _y;
    private readonly double[] _r;
    private readonly double[] _a;

    // Per ordered pair (i, j): the band's direction p_ij divided by |p_ij|², and for the polar variant the mean
    // magnitude, so a query costs a few multiplications per pair.
    private readonly double[] _bandX;
    private readonly double[] _bandY;
    private readonly double[] _mean;

    /// <summary>Creates a blend space.</summary>
    /// <param name="positions">The clip positions (at least two, all distinct).</param>
    /// <param name="mode">The interpolation.</param>
    /// <param name="angularWeight">Johansen's α: how much an angle (radians) counts against a relative change of
    /// magnitude in the polar variant; 2 by default.</param>
    public BlendSpace(IReadOnlyList<(double X, double Y)> positions, BlendSpaceMode mode = BlendSpaceMode.FreeformDirectional, double angularWeight = 2)
    {
        ArgumentNullException.ThrowIfNull(positions);
        if (positions.Count < 2)
        {
            throw new ArgumentException("A blend space needs at least two clips.", nameof(positions));
        }

        Mode = mode;
        AngularWeight = angularWeight;
        Count = positions.Count;
        _x = positions.Select(p => p.X).ToArray();
        _y = positions.Select(p => p.Y).ToArray();
        _r = positions.Select(p => Math.Sqrt((p.X * p.X) + (p.Y * p.Y))).ToArray();
        _a = positions.Select(p => Math.Atan2(p.Y, p.X)).ToArray();
        for (var i = 0; i < Count; i++)
        {
            for (var j = i + 1; j < Count; j++)
            {
                if (Math.Abs(_x[i] - _x[j]) < 1e-12 && Math.Abs(_y[i] - _y[j]) < 1e-12)
                {
                    throw new ArgumentException($"Clips {i} and {j} share the position ({_x[i]}, {_y[i]}).", nameof(positions));
                }
            }
        }

        if (mode == BlendSpaceMode.FreeformDirectional && !_r.Any(r => r < 1e-12))
        {
            throw new ArgumentException("A freeform directional blend space needs a clip at the origin.", nameof(positions));
        }

        _bandX = new double[Count * Count];
        _bandY = new double[Count * Count];
        _mean = new double[Count * Count];
        for (var i = 0; i < Count; i++)
        {
            for (var j = 0; j < Count; j++)
            {
                if (i == j)
                {
                    continue;
                }

                double bx, by;
                var mean = (_r[i] + _r[j]) / 2;
                if (mode == BlendSpaceMode.FreeformCartesian)
                {
                    bx = _x[j] - _x[i];
                    by = _y[j] - _y[i];
                }
                else
                {
                    bx = (_r[j] - _r[i]) / mean;
                    by = _r[i] > 1e-12 && _r[j] > 1e-12 ? Wrap(_a[j] - _a[i]) * angularWeight : 0;
                }

                var n = (bx * bx) + (by * by);
                _bandX[(i * Count) + j] = bx / n;
                _bandY[(i * Count) + j] = by / n;
                _mean[(i * Count) + j] = mean;
            }
        }
    }

    /// <summary>The interpolation.</summary>
    public BlendSpaceMode Mode { get; }

    /// <summary>Johansen's α of the polar variant.</summary>
    public double AngularWeight { get; }

    /// <summary>Number of clips.</summary>
    public int Count { get; }

    /// <summary>Position of clip <paramref name="i"/>.</summary>
    /// <param name="i">Clip index.</param>
    /// <returns>The position.</returns>
    public (double X, double Y) Position(int i) => (_x[i], _y[i]);

    /// <summary>The clip weights at (<paramref name="x"/>, <paramref name="y"/>): non-negative, summing to 1.</summary>
    /// <param name="x">First parameter.</param>
    /// <param name="y">Second parameter.</param>
    /// <param name="weights">Receives one weight per clip.</param>
    public void Weights(double x, double y, Span<double> weights)
    {
        if (weights.Length < Count)
        {
            throw new ArgumentException($"The weight buffer holds {weights.Length} values; the space has {Count} clips.", nameof(weights));
        }

        var pr = Math.Sqrt((x * x) + (y * y));
        var pa = Math.Atan2(y, x);
        var cartesian = Mode == BlendSpaceMode.FreeformCartesian;
        var sum = 0.0;
        for (var i = 0; i < Count; i++)
        {
            var h = 1.0;
            double ipx, ipy = 0;
            if (cartesian)
            {
                ipx = x - _x[i];
                ipy = y - _y[i];
            }
            else
            {
                ipx = pr - _r[i];
                if (_r[i] > 1e-12 && pr > 1e-12)
                {
                    ipy = Wrap(pa - _a[i]) * AngularWeight;
                }
            }

            var row = i * Count;
            for (var j = 0; j < Count && h > 0; j++)
            {
                if (j == i)
                {
                    continue;
                }

                var k = row + j;
                var px = cartesian ? ipx : ipx / _mean[k];
                h = Math.Min(h, 1 - ((_bandX[k] * px) + (_bandY[k] * ipy)));
            }

            h = Math.Max(0, h);
            weights[i] = h;
            sum += h;
        }

        if (sum <= 1e-300)
        {
            // Cannot happen for a well-formed space (the nearest clip always keeps a band); stay defined anyway.
            var nearest = 0;
            var best = double.MaxValue;
            for (var i = 0; i < Count; i++)
            {
                var d = ((x - _x[i]) * (x - _x[i])) + ((y - _y[i]) * (y - _y[i]));
                if (d < best)
                {
                    best = d;
                    nearest = i;
                }
            }

            weights[..Count].Clear();
            weights[nearest] = 1;
            return;
        }

        for (var i = 0; i < Count; i++)
        {
            weights[i] /= sum;
        }
    }

    /// <summary>Convenience overload returning a new array.</summary>
    /// <param name="x">First parameter.</param>
    /// <param name="y">Second parameter.</param>
    /// <returns>One weight per clip.</returns>
    public double[] Weights(double x, double y)
    {
        var w = new double[Count];
        Weights(x, y, w);
        return w;
    }

    private static double Wrap(double angle)
    {
        while (angle > Math.PI)
        {
            angle -= 2 * Math.PI;
        }

        while (angle <= -Math.PI)
        {
            angle += 2 * Math.PI;
        }

        return angle;
    }
}
