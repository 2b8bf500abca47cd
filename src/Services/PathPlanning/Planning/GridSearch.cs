using System.Buffers;
using System.Diagnostics;

namespace MMIServices.PathPlanning.Planning;

/// <summary>A* over the free cells of an <see cref="OccupancyGrid"/>, 8-connected (steps of one cell and of one cell
/// diagonally, costing their length), with the octile distance as heuristic: it returns a shortest cell path.</summary>
internal static class GridSearch
{
    private static readonly double Diagonal = Math.Sqrt(2);

    // Ties in f are broken towards the goal (a hair more weight on h), which keeps A* from flooding open floor where
    // many paths are equally short; it lengthens a path by at most 1e-7 of its length.
    private const double TieBreak = 1 + 1e-7;

    public static int[]? Search(OccupancyGrid grid, int start, int goal, long deadline, CancellationToken cancellationToken, out int expanded, out bool timedOut)
    {
        expanded = 0;
        timedOut = false;
        var n = grid.Columns * grid.Rows;
        var cost = ArrayPool<double>.Shared.Rent(n);
        var parent = ArrayPool<int>.Shared.Rent(n);
        var closed = ArrayPool<bool>.Shared.Rent(n);
        try
        {
            Array.Fill(cost, double.PositiveInfinity, 0, n);
            Array.Clear(closed, 0, n);
            var columns = grid.Columns;
            var goalColumn = goal % columns;
            var goalRow = goal / columns;
            var open = new PriorityQueue<int, double>();
            cost[start] = 0;
            parent[start] = -1;
            open.Enqueue(start, Heuristic(start % columns, start / columns, goalColumn, goalRow, grid.Resolution));
            while (open.TryDequeue(out var current, out _))
            {
                if (closed[current])
                {
                    continue;
                }

                closed[current] = true;
                if (current == goal)
                {
                    return Trace(parent, goal);
                }

                if ((++expanded & 1023) == 0 && (Stopwatch.GetTimestamp() > deadline || cancellationToken.IsCancellationRequested))
                {
                    timedOut = true;
                    return null;
                }

                var column = current % columns;
                var row = current / columns;
                for (var dz = -1; dz <= 1; dz++)
                {
                    for (var dx = -1; dx <= 1; dx++)
                    {
                        if ((dx == 0 && dz == 0) || grid.IsBlocked(column + dx, row + dz))
                        {
                            continue;
                        }

                        var next = current + (dz * columns) + dx;
                        if (closed[next])
                        {
                            continue;
                        }

                        var candidate = cost[current] + ((dx != 0 && dz != 0 ? Diagonal : 1) * grid.Resolution);
                        if (candidate < cost[next])
                        {
                            cost[next] = candidate;
                            parent[next] = current;
                            open.Enqueue(next, candidate + (TieBreak * Heuristic(column + dx, row + dz, goalColumn, goalRow, grid.Resolution)));
                        }
                    }
                }
            }

            return null;
        }
        finally
        {
            ArrayPool<double>.Shared.Return(cost);
            ArrayPool<int>.Shared.Return(parent);
            ArrayPool<bool>.Shared.Return(closed);
        }
    }

    /// <summary>The octile distance: the length of the shortest 8-connected path on an empty grid (metres).</summary>
    private static double Heuristic(int column, int row, int goalColumn, int goalRow, double resolution)
    {
        var dx = Math.Abs(column - goalColumn);
        var dz = Math.Abs(row - goalRow);
        return (Math.Max(dx, dz) + ((Diagonal - 1) * Math.Min(dx, dz))) * resolution;
    }

    private static int[] Trace(int[] parent, int goal)
    {
        var path = new List<int>();
        for (var cell = goal; cell >= 0; cell = parent[cell])
        {
            path.Add(cell);
        }

        path.Reverse();
        return [.. path];
    }
}
