namespace MMIServices.CollisionDetection.Floor;

/// <summary>
/// A bucket grid over obstacle footprints for "which obstacles are near here" on the floor plane, so that nearest-
/// obstacle and clear-segment tests cost the obstacles nearby, not all of them. Immutable once built; thread-safe.
/// </summary>
public sealed class FloorIndex
{
    // Footprints spanning more buckets than this are kept aside and tested on every query, which keeps the index
    // small when a few objects (a long wall, a big table) cover much of the scene.
    private const int MaxBucketsPerObstacle = 4096;
    private const int MaxBucketsPerSide = 512;

    private readonly FloorObstacle[] _obstacles;
    private readonly int[] _bucketStart;
    private readonly int[] _bucketItems;
    private readonly int[] _large;
    private readonly Rect2D _extent;
    private readonly int _columns;
    private readonly int _rows;
    private readonly double _bucketWidth;
    private readonly double _bucketDepth;

    /// <summary>Indexes the obstacles.</summary>
    /// <param name="obstacles">The obstacles; copied.</param>
    public FloorIndex(IEnumerable<FloorObstacle> obstacles)
    {
        ArgumentNullException.ThrowIfNull(obstacles);
        _obstacles = obstacles.ToArray();
        _extent = Rect2D.Empty;
        foreach (var o in _obstacles)
        {
            _extent = _extent.Union(o.Footprint.Bounds);
        }

        if (_obstacles.Length == 0)
        {
            _extent = new Rect2D(0, 0, 0, 0);
        }

        var cell = Math.Max(0.25, 2 * Math.Sqrt(Math.Max(_extent.Width * _extent.Depth, 1e-6) / Math.Max(1, _obstacles.Length)));
        _columns = Math.Clamp((int)Math.Ceiling(_extent.Width / cell), 1, MaxBucketsPerSide);
        _rows = Math.Clamp((int)Math.Ceiling(_extent.Depth / cell), 1, MaxBucketsPerSide);
        _bucketWidth = Math.Max(_extent.Width / _columns, 1e-9);
        _bucketDepth = Math.Max(_extent.Depth / _rows, 1e-9);

        var counts = new int[(_columns * _rows) + 1];
        var large = new List<int>();
        for (var i = 0; i < _obstacles.Length; i++)
        {
            var (c0, r0, c1, r1) = Span(_obstacles[i].Footprint.Bounds);
            if ((long)(c1 - c0 + 1) * (r1 - r0 + 1) > MaxBucketsPerObstacle)
            {
                large.Add(i);
                continue;
            }

            for (var r = r0; r <= r1; r++)
            {
                for (var c = c0; c <= c1; c++)
                {
                    counts[(r * _columns) + c + 1]++;
                }
            }
        }

        for (var b = 1; b < counts.Length; b++)
        {
            counts[b] += counts[b - 1];
        }

        _bucketStart = counts;
        _bucketItems = new int[counts[^1]];
        var fill = (int[])counts.Clone();
        var largeSet = new HashSet<int>(large);
        for (var i = 0; i < _obstacles.Length; i++)
        {
            if (largeSet.Contains(i))
            {
                continue;
            }

            var (c0, r0, c1, r1) = Span(_obstacles[i].Footprint.Bounds);
            for (var r = r0; r <= r1; r++)
            {
                for (var c = c0; c <= c1; c++)
                {
                    _bucketItems[fill[(r * _columns) + c]++] = i;
                }
            }
        }

        _large = large.ToArray();
    }

    /// <summary>The indexed obstacles.</summary>
    public IReadOnlyList<FloorObstacle> Obstacles => _obstacles;

    /// <summary>The nearest obstacle whose footprint is within <paramref name="maxDistance"/> of a point.</summary>
    /// <param name="point">The point.</param>
    /// <param name="maxDistance">How far to look (metres).</param>
    /// <returns>The obstacle and its distance (0 when the point is inside), or (null, +∞) when none is that near.</returns>
    public (FloorObstacle? Obstacle, double Distance) Nearest(Vector2D point, double maxDistance)
    {
        FloorObstacle? best = null;
        var bestDistance = double.PositiveInfinity;
        Visit(new Rect2D(point.X, point.Z, point.X, point.Z).Inflate(maxDistance), o =>
        {
            var d = o.Footprint.DistanceTo(point);
            if (d <= maxDistance && d < bestDistance)
            {
                best = o;
                bestDistance = d;
            }

            return bestDistance > 0;
        });
        return (best, bestDistance);
    }

    /// <summary>An obstacle whose footprint comes closer than <paramref name="clearance"/> to the segment from
    /// <paramref name="a"/> to <paramref name="b"/>, or null when the segment keeps that clearance from all.</summary>
    /// <param name="a">Start of the segment.</param>
    /// <param name="b">End of the segment.</param>
    /// <param name="clearance">The distance every footprint must keep (metres); touching at exactly this distance is allowed.</param>
    /// <returns>The first such obstacle found, or null.</returns>
    public FloorObstacle? FirstCloserThan(Vector2D a, Vector2D b, double clearance)
    {
        FloorObstacle? hit = null;
        Visit(Rect2D.Around(a, b).Inflate(clearance), o =>
        {
            if (o.Footprint.DistanceToSegment(a, b) < clearance)
            {
                hit = o;
                return false;
            }

            return true;
        });
        return hit;
    }

    /// <summary>Adds to <paramref name="results"/> every obstacle whose footprint's bounds meet <paramref name="area"/>.</summary>
    /// <param name="area">The area of interest.</param>
    /// <param name="results">Where the obstacles are added (each once).</param>
    public void Query(Rect2D area, List<FloorObstacle> results)
    {
        ArgumentNullException.ThrowIfNull(results);
        Visit(area, o =>
        {
            results.Add(o);
            return true;
        });
    }

    /// <summary>Calls <paramref name="visit"/> once for every obstacle whose bounds meet <paramref name="area"/>, until it
    /// returns false.</summary>
    private void Visit(Rect2D area, Func<FloorObstacle, bool> visit)
    {
        foreach (var i in _large)
        {
            if (_obstacles[i].Footprint.Bounds.Intersects(area) && !visit(_obstacles[i]))
            {
                return;
            }
        }

        var clipped = area.Intersect(_extent);
        if (clipped.IsEmpty)
        {
            return;
        }

        var (c0, r0, c1, r1) = Span(clipped);
        for (var r = r0; r <= r1; r++)
        {
            for (var c = c0; c <= c1; c++)
            {
                var bucket = (r * _columns) + c;
                for (var k = _bucketStart[bucket]; k < _bucketStart[bucket + 1]; k++)
                {
                    var o = _obstacles[_bucketItems[k]];
                    var common = o.Footprint.Bounds.Intersect(area);
                    if (common.IsEmpty)
                    {
                        continue;
                    }

                    // An obstacle sits in every bucket it covers; it is visited only from the bucket holding the corner
                    // of its overlap with the area, so each is seen once without a visited set.
                    if (Column(common.MinX) != c || Row(common.MinZ) != r)
                    {
                        continue;
                    }

                    if (!visit(o))
                    {
                        return;
                    }
                }
            }
        }
    }

    private (int C0, int R0, int C1, int R1) Span(Rect2D rect) =>
        (Column(rect.MinX), Row(rect.MinZ), Column(rect.MaxX), Row(rect.MaxZ));

    private int Column(double x) => Math.Clamp((int)Math.Floor((x - _extent.MinX) / _bucketWidth), 0, _columns - 1);

    private int Row(double z) => Math.Clamp((int)Math.Floor((z - _extent.MinZ) / _bucketDepth), 0, _rows - 1);
}
