using System.Diagnostics;
using MMIServices.CollisionDetection.Floor;

namespace MMIServices.PathPlanning.Planning;

/// <summary>
/// The planner's grid on the floor plane: a cell is blocked when any of its points comes closer than the avatar's
/// radius to an obstacle's footprint (tested at the cell centre against radius + half the cell diagonal). Every point of
/// a free cell, borders included, therefore keeps the avatar's radius from every obstacle, and so does every segment
/// that only passes through free cells — which is what makes the planner's paths collision-free by construction.
/// </summary>
public sealed class OccupancyGrid
{
    private readonly byte[] _blocked;

    private OccupancyGrid(Rect2D area, double resolution, int columns, int rows, double margin, byte[] blocked)
    {
        OriginX = area.MinX;
        OriginZ = area.MinZ;
        Resolution = resolution;
        Columns = columns;
        Rows = rows;
        Margin = margin;
        _blocked = blocked;
    }

    /// <summary>World X of the grid's low corner (metres).</summary>
    public double OriginX { get; }

    /// <summary>World Z of the grid's low corner (metres).</summary>
    public double OriginZ { get; }

    /// <summary>Cell size (metres).</summary>
    public double Resolution { get; }

    /// <summary>Number of cells along X.</summary>
    public int Columns { get; }

    /// <summary>Number of cells along Z.</summary>
    public int Rows { get; }

    /// <summary>The footprint distance from a cell centre below which the cell is blocked: radius + half the cell's
    /// diagonal (metres).</summary>
    public double Margin { get; }

    /// <summary>Whether a cell is inside the grid.</summary>
    /// <param name="column">Column (X).</param>
    /// <param name="row">Row (Z).</param>
    /// <returns>True when inside.</returns>
    public bool Contains(int column, int row) => column >= 0 && row >= 0 && column < Columns && row < Rows;

    /// <summary>Whether a cell is blocked; cells outside the grid count as blocked.</summary>
    /// <param name="column">Column (X).</param>
    /// <param name="row">Row (Z).</param>
    /// <returns>True when blocked or outside.</returns>
    public bool IsBlocked(int column, int row) => !Contains(column, row) || _blocked[(row * Columns) + column] != 0;

    /// <summary>The centre of a cell (world X, Z, metres).</summary>
    /// <param name="column">Column (X).</param>
    /// <param name="row">Row (Z).</param>
    /// <returns>The centre.</returns>
    public Vector2D CellCenter(int column, int row) => new(OriginX + ((column + 0.5) * Resolution), OriginZ + ((row + 0.5) * Resolution));

    /// <summary>The cell a point lies in (it may be outside the grid).</summary>
    /// <param name="point">The point.</param>
    /// <returns>Column and row.</returns>
    public (int Column, int Row) CellOf(Vector2D point) =>
        ((int)Math.Floor((point.X - OriginX) / Resolution), (int)Math.Floor((point.Z - OriginZ) / Resolution));

    internal bool IsBlocked(int index) => _blocked[index] != 0;

    /// <summary>Copies the cells' blocked flags (1 blocked, 0 free) into the start of <paramref name="target"/>.</summary>
    internal void CopyBlocked(byte[] target) => Array.Copy(_blocked, target, _blocked.Length);

    /// <summary>Whether every point of the segment lies in a free cell (each cell it passes through is free), so that
    /// every point of it keeps the avatar's radius.</summary>
    internal bool LineOfSight(Vector2D a, Vector2D b)
    {
        var (c, r) = CellOf(a);
        var dx = b.X - a.X;
        var dz = b.Z - a.Z;
        var stepX = Math.Sign(dx);
        var stepZ = Math.Sign(dz);
        var tMaxX = dx != 0 ? ((OriginX + ((c + (stepX > 0 ? 1 : 0)) * Resolution)) - a.X) / dx : double.PositiveInfinity;
        var tMaxZ = dz != 0 ? ((OriginZ + ((r + (stepZ > 0 ? 1 : 0)) * Resolution)) - a.Z) / dz : double.PositiveInfinity;
        var tDeltaX = dx != 0 ? Resolution / Math.Abs(dx) : double.PositiveInfinity;
        var tDeltaZ = dz != 0 ? Resolution / Math.Abs(dz) : double.PositiveInfinity;
        var limit = Columns + Rows + 4;
        for (var i = 0; i < limit; i++)
        {
            if (IsBlocked(c, r))
            {
                return false;
            }

            // The segment ends inside the current (closed) cell.
            if (Math.Min(tMaxX, tMaxZ) > 1)
            {
                return true;
            }

            if (tMaxX < tMaxZ)
            {
                c += stepX;
                tMaxX += tDeltaX;
            }
            else if (tMaxZ < tMaxX)
            {
                r += stepZ;
                tMaxZ += tDeltaZ;
            }
            else
            {
                // Exactly through a grid corner: the corner belongs to the current (free) cell, so the two cells
                // beside it are not entered.
                c += stepX;
                r += stepZ;
                tMaxX += tDeltaX;
                tMaxZ += tDeltaZ;
            }
        }

        return false;
    }

    /// <summary>Rasterises the obstacles into a grid over <paramref name="area"/>, or returns null when the deadline
    /// passes first.</summary>
    internal static OccupancyGrid? Build(Rect2D area, double resolution, double radius, IReadOnlyList<FloorObstacle> obstacles, long deadline, CancellationToken cancellationToken)
    {
        var columns = Math.Max(1, (int)Math.Ceiling(area.Width / resolution));
        var rows = Math.Max(1, (int)Math.Ceiling(area.Depth / resolution));
        var margin = radius + (resolution * Math.Sqrt(0.5));
        var blocked = new byte[columns * rows];
        var grid = new OccupancyGrid(area, resolution, columns, rows, margin, blocked);
        for (var i = 0; i < obstacles.Count; i++)
        {
            if ((i & 63) == 0 && (Stopwatch.GetTimestamp() > deadline || cancellationToken.IsCancellationRequested))
            {
                return null;
            }

            var footprint = obstacles[i].Footprint;
            var reach = footprint.Bounds.Inflate(margin);

            // Cells whose centres lie in the inflated bounds.
            var c0 = Math.Max(0, (int)Math.Ceiling(((reach.MinX - grid.OriginX) / resolution) - 0.5));
            var c1 = Math.Min(columns - 1, (int)Math.Floor(((reach.MaxX - grid.OriginX) / resolution) - 0.5));
            var r0 = Math.Max(0, (int)Math.Ceiling(((reach.MinZ - grid.OriginZ) / resolution) - 0.5));
            var r1 = Math.Min(rows - 1, (int)Math.Floor(((reach.MaxZ - grid.OriginZ) / resolution) - 0.5));
            // The footprint grown by the margin is convex, so each row's blocked cells form one run: find its two
            // ends from outside and fill between them. The distance changes by at most the step along the row, so a
            // cell at distance d lets the scan skip the (d − margin) / resolution cells that cannot be blocked.
            for (var r = r0; r <= r1; r++)
            {
                var z = grid.OriginZ + ((r + 0.5) * resolution);
                var left = c0;
                while (left <= c1)
                {
                    var d = footprint.DistanceTo(new Vector2D(grid.OriginX + ((left + 0.5) * resolution), z));
                    if (d < margin)
                    {
                        break;
                    }

                    left += 1 + (int)Math.Min(columns, Math.Floor((d - margin) / resolution));
                }

                if (left > c1)
                {
                    continue;
                }

                var right = c1;
                while (right > left)
                {
                    var d = footprint.DistanceTo(new Vector2D(grid.OriginX + ((right + 0.5) * resolution), z));
                    if (d < margin)
                    {
                        break;
                    }

                    right -= 1 + (int)Math.Min(columns, Math.Floor((d - margin) / resolution));
                }

                right = Math.Max(right, left);
                Array.Fill(blocked, (byte)1, (r * columns) + left, right - left + 1);
            }
        }

        return grid;
    }
}
