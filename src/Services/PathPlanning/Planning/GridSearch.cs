using System.Buffers;
using System.Diagnostics;

namespace MMIServices.PathPlanning.Planning;

/// <summary>
/// Jump point search (Harabor and Grastien's pruned A*) over the free cells of an <see cref="OccupancyGrid"/>,
/// 8-connected with steps costing their length and diagonal steps allowed whenever the diagonal cell is free (such a
/// step crosses only the shared corner, which belongs to both free cells). The heuristic is the octile distance times a
/// weight w ≥ 1; the octile distance is consistent, so the path found is at most w times as long as the shortest cell
/// path (w = 1: shortest). Jump point search gives the same lengths as plain A* on the grid while pushing only the
/// cells where a shortest path may turn, which on open floor is a small fraction of the cells.
/// </summary>
internal static class GridSearch
{
    private static readonly double Diagonal = Math.Sqrt(2);

    // Ties in f are broken towards the goal (a hair more weight on h), which keeps the search from flooding open floor
    // where many paths are equally short; it lengthens a path by at most 1e-7 of its length.
    private const double TieBreak = 1e-7;

    /// <summary>The jump points of a path from <paramref name="start"/> to <paramref name="goal"/> (cell indices, start
    /// first), consecutive ones joined by a straight or diagonal run of free cells; null when there is none or time ran out.</summary>
    public static int[]? Search(OccupancyGrid grid, int start, int goal, double weight, long deadline, CancellationToken cancellationToken, out int expanded, out bool timedOut)
    {
        expanded = 0;
        timedOut = false;
        if (start == goal)
        {
            return [start];
        }

        var columns = grid.Columns;
        var n = columns * grid.Rows;
        var cost = ArrayPool<double>.Shared.Rent(n);
        var parent = ArrayPool<int>.Shared.Rent(n);
        var closed = ArrayPool<bool>.Shared.Rent(n);
        var hWeight = weight + TieBreak;
        try
        {
            Array.Fill(cost, double.PositiveInfinity, 0, n);
            Array.Clear(closed, 0, n);
            var goalColumn = goal % columns;
            var goalRow = goal / columns;
            using var open = new CellHeap(Math.Min(n, 1024));
            cost[start] = 0;
            parent[start] = -1;
            open.Push(start, 0);
            Span<(int Dx, int Dz)> directions = stackalloc (int, int)[8];
            while (open.TryPop(out var current))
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

                if ((++expanded & 255) == 0 && (Stopwatch.GetTimestamp() > deadline || cancellationToken.IsCancellationRequested))
                {
                    timedOut = true;
                    return null;
                }

                var column = current % columns;
                var row = current / columns;
                var count = Successors(grid, column, row, parent[current], columns, directions);
                for (var k = 0; k < count; k++)
                {
                    var (dx, dz) = directions[k];
                    var next = Jump(grid, column, row, dx, dz, goalColumn, goalRow);
                    if (next < 0 || closed[next])
                    {
                        continue;
                    }

                    var nc = next % columns;
                    var nr = next / columns;
                    var candidate = cost[current] + Octile(column, row, nc, nr, grid.Resolution);
                    if (candidate < cost[next])
                    {
                        cost[next] = candidate;
                        parent[next] = current;
                        open.Push(next, candidate + (hWeight * Octile(nc, nr, goalColumn, goalRow, grid.Resolution)));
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

    /// <summary>The directions worth searching from a jump point: all eight from the start, otherwise the natural and
    /// forced neighbours of the direction it was reached in.</summary>
    private static int Successors(OccupancyGrid grid, int c, int r, int parentIndex, int columns, Span<(int Dx, int Dz)> directions)
    {
        var count = 0;
        if (parentIndex < 0)
        {
            for (var dz = -1; dz <= 1; dz++)
            {
                for (var dx = -1; dx <= 1; dx++)
                {
                    if (dx != 0 || dz != 0)
                    {
                        directions[count++] = (dx, dz);
                    }
                }
            }

            return count;
        }

        var ddx = Math.Sign(c - (parentIndex % columns));
        var ddz = Math.Sign(r - (parentIndex / columns));
        if (ddx != 0 && ddz != 0)
        {
            directions[count++] = (ddx, 0);
            directions[count++] = (0, ddz);
            directions[count++] = (ddx, ddz);
            if (grid.IsBlocked(c - ddx, r))
            {
                directions[count++] = (-ddx, ddz);
            }

            if (grid.IsBlocked(c, r - ddz))
            {
                directions[count++] = (ddx, -ddz);
            }
        }
        else if (ddx != 0)
        {
            directions[count++] = (ddx, 0);
            if (grid.IsBlocked(c, r + 1))
            {
                directions[count++] = (ddx, 1);
            }

            if (grid.IsBlocked(c, r - 1))
            {
                directions[count++] = (ddx, -1);
            }
        }
        else
        {
            directions[count++] = (0, ddz);
            if (grid.IsBlocked(c + 1, r))
            {
                directions[count++] = (1, ddz);
            }

            if (grid.IsBlocked(c - 1, r))
            {
                directions[count++] = (-1, ddz);
            }
        }

        return count;
    }

    /// <summary>Walks from (c, r) in direction (dx, dz) over free cells to the next jump point: the goal, a cell with a
    /// forced neighbour, or (diagonally) a cell from which a straight walk finds one. −1 when the walk hits a blocked cell.</summary>
    private static int Jump(OccupancyGrid grid, int c, int r, int dx, int dz, int goalColumn, int goalRow)
    {
        while (true)
        {
            c += dx;
            r += dz;
            if (grid.IsBlocked(c, r))
            {
                return -1;
            }

            var index = (r * grid.Columns) + c;
            if (c == goalColumn && r == goalRow)
            {
                return index;
            }

            if (dx != 0 && dz != 0)
            {
                if ((grid.IsBlocked(c - dx, r) && !grid.IsBlocked(c - dx, r + dz)) || (grid.IsBlocked(c, r - dz) && !grid.IsBlocked(c + dx, r - dz)))
                {
                    return index;
                }

                if (Jump(grid, c, r, dx, 0, goalColumn, goalRow) >= 0 || Jump(grid, c, r, 0, dz, goalColumn, goalRow) >= 0)
                {
                    return index;
                }
            }
            else if (dx != 0)
            {
                if ((grid.IsBlocked(c, r + 1) && !grid.IsBlocked(c + dx, r + 1)) || (grid.IsBlocked(c, r - 1) && !grid.IsBlocked(c + dx, r - 1)))
                {
                    return index;
                }
            }
            else if ((grid.IsBlocked(c + 1, r) && !grid.IsBlocked(c + 1, r + dz)) || (grid.IsBlocked(c - 1, r) && !grid.IsBlocked(c - 1, r + dz)))
            {
                return index;
            }
        }
    }

    /// <summary>The octile distance between two cells (metres): the cost of the shortest 8-connected path on an empty
    /// grid, and the exact cost of a straight or diagonal run between them.</summary>
    private static double Octile(int column, int row, int goalColumn, int goalRow, double resolution)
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

    /// <summary>A binary min-heap of (cell, priority) on pooled arrays, so a search leaves no garbage behind (the
    /// framework's PriorityQueue grows fresh arrays, which for large searches land on the large object heap).</summary>
    private sealed class CellHeap : IDisposable
    {
        private int[] _cells;
        private double[] _priorities;
        private int _count;

        public CellHeap(int capacity)
        {
            _cells = ArrayPool<int>.Shared.Rent(capacity);
            _priorities = ArrayPool<double>.Shared.Rent(capacity);
        }

        public void Push(int cell, double priority)
        {
            if (_count == _cells.Length)
            {
                Grow();
            }

            var i = _count++;
            while (i > 0)
            {
                var parent = (i - 1) / 2;
                if (_priorities[parent] <= priority)
                {
                    break;
                }

                _cells[i] = _cells[parent];
                _priorities[i] = _priorities[parent];
                i = parent;
            }

            _cells[i] = cell;
            _priorities[i] = priority;
        }

        public bool TryPop(out int cell)
        {
            if (_count == 0)
            {
                cell = -1;
                return false;
            }

            cell = _cells[0];
            var lastCell = _cells[--_count];
            var lastPriority = _priorities[_count];
            var i = 0;
            while (true)
            {
                var child = (2 * i) + 1;
                if (child >= _count)
                {
                    break;
                }

                if (child + 1 < _count && _priorities[child + 1] < _priorities[child])
                {
                    child++;
                }

                if (_priorities[child] >= lastPriority)
                {
                    break;
                }

                _cells[i] = _cells[child];
                _priorities[i] = _priorities[child];
                i = child;
            }

            _cells[i] = lastCell;
            _priorities[i] = lastPriority;
            return true;
        }

        public void Dispose()
        {
            ArrayPool<int>.Shared.Return(_cells);
            ArrayPool<double>.Shared.Return(_priorities);
        }

        private void Grow()
        {
            var cells = ArrayPool<int>.Shared.Rent(_cells.Length * 2);
            var priorities = ArrayPool<double>.Shared.Rent(_priorities.Length * 2);
            Array.Copy(_cells, cells, _count);
            Array.Copy(_priorities, priorities, _count);
            ArrayPool<int>.Shared.Return(_cells);
            ArrayPool<double>.Shared.Return(_priorities);
            _cells = cells;
            _priorities = priorities;
        }
    }
}
