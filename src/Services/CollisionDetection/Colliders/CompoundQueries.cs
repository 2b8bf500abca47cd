using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Geometry;

namespace MMIServices.CollisionDetection.Colliders;

/// <summary>
/// Collision and penetration between two colliders given as lists of parts (<see cref="ColliderGeometry.ToParts"/>):
/// a uniform grid over the parts' bounding boxes, then the exact <see cref="ShapeQueries"/> on the pairs whose boxes
/// overlap.
/// </summary>
/// <remarks>
/// For one part against one part the penetration is the exact minimal translation. For compound colliders, where the
/// minimal translation of a non-convex union is not a local property, it is built up: move A by the penetration of
/// the deepest-overlapping pair, look again, up to <see cref="MaxRounds"/> times. The sum separates A from B whenever
/// this settles (it does unless A is wedged between parts of B that push it back and forth); it is not guaranteed to be
/// the shortest such translation.
/// </remarks>
public static class CompoundQueries
{
    /// <summary>The most part-against-part bounding-box tests one query may make (both lists of 100,000 parts spread out
    /// need far fewer); beyond it the query is refused with <see cref="ColliderError.TooComplex"/>.</summary>
    public const long MaxPairTests = 50_000_000;

    /// <summary>The most rounds of resolving the deepest pair in <see cref="Penetration"/>.</summary>
    public const int MaxRounds = 32;

    /// <summary>Whether any part of A overlaps any part of B by more than <see cref="ShapeQueries.ContactTolerance"/>.</summary>
    /// <param name="a">The parts of A.</param>
    /// <param name="b">The parts of B.</param>
    /// <returns>True when they collide; false for an empty list.</returns>
    /// <exception cref="ColliderException">More than <see cref="MaxPairTests"/> tests would be needed.</exception>
    public static bool Collide(IReadOnlyList<ColliderPart> a, IReadOnlyList<ColliderPart> b)
    {
        ArgumentNullException.ThrowIfNull(a);
        ArgumentNullException.ThrowIfNull(b);
        var found = false;
        ForEachCandidatePair(a, b, Vector3D.Zero, (i, j) =>
        {
            found = ShapeQueries.Overlaps(a[i].Shape, b[j].Shape);
            return !found;
        });
        return found;
    }

    /// <summary>The translation of A (metres) that separates it from B, see the remarks; the zero vector when they do
    /// not collide.</summary>
    /// <param name="a">The parts of A, the collider that would be moved.</param>
    /// <param name="b">The parts of B.</param>
    /// <returns>The translation; for one part each, exactly <see cref="ShapeQueries.Penetrate"/>'s vector.</returns>
    /// <exception cref="ColliderException">More than <see cref="MaxPairTests"/> tests would be needed in a round.</exception>
    public static Vector3D Penetration(IReadOnlyList<ColliderPart> a, IReadOnlyList<ColliderPart> b)
    {
        ArgumentNullException.ThrowIfNull(a);
        ArgumentNullException.ThrowIfNull(b);
        if (a.Count == 1 && b.Count == 1)
        {
            return ShapeQueries.Penetrate(a[0].Shape, b[0].Shape).Vector;
        }

        var offset = Vector3D.Zero;
        for (var round = 0; round < MaxRounds; round++)
        {
            var deepest = Geometry.Penetration.None;
            var shift = offset;
            ForEachCandidatePair(a, b, shift, (i, j) =>
            {
                var p = ShapeQueries.Penetrate(a[i].Shape.Translated(shift), b[j].Shape);
                if (p.Depth > deepest.Depth)
                {
                    deepest = p;
                }

                return true;
            });

            if (!deepest.IsOverlap)
            {
                break;
            }

            offset += deepest.Vector;
        }

        return offset;
    }

    /// <summary>Calls <paramref name="visit"/> for every pair (i of A shifted by <paramref name="shiftA"/>, j of B)
    /// whose bounding boxes overlap, until it returns false.</summary>
    private static void ForEachCandidatePair(IReadOnlyList<ColliderPart> a, IReadOnlyList<ColliderPart> b, Vector3D shiftA, Func<int, int, bool> visit)
    {
        if (a.Count == 0 || b.Count == 0)
        {
            return;
        }

        var boundsB = new Aabb[b.Count];
        for (var j = 0; j < b.Count; j++)
        {
            boundsB[j] = b[j].Shape.Bounds;
        }

        if ((long)a.Count * b.Count <= 4096)
        {
            for (var i = 0; i < a.Count; i++)
            {
                var boundsA = a[i].Shape.Bounds.Translated(shiftA);
                for (var j = 0; j < b.Count; j++)
                {
                    if (boundsA.Overlaps(boundsB[j]) && !visit(i, j))
                    {
                        return;
                    }
                }
            }

            return;
        }

        var grid = new PartGrid(boundsB);
        long budget = MaxPairTests;
        for (var i = 0; i < a.Count; i++)
        {
            if (!grid.ForEachOverlapping(a[i].Shape.Bounds.Translated(shiftA), ref budget, j => visit(i, j)))
            {
                return;
            }
        }
    }

    /// <summary>A uniform grid over B's parts' bounding boxes, with cells about the size of a typical part, so a query
    /// costs the parts near it whatever their number.</summary>
    private sealed class PartGrid
    {
        // Parts covering more cells than this are kept in a list that every query scans, so one huge part (a floor)
        // does not fill the grid.
        private const int MaxCellsPerPart = 64;

        private readonly Aabb[] _bounds;
        private readonly Dictionary<(long X, long Y, long Z), List<int>> _cells = [];
        private readonly List<int> _large = [];
        private readonly double _cell;

        public PartGrid(Aabb[] bounds)
        {
            _bounds = bounds;
            var sizes = bounds.Select(box => Math.Max(box.Size.X, Math.Max(box.Size.Y, box.Size.Z))).Order().ToArray();
            var all = bounds.Aggregate((x, y) => Aabb.Union(x, y));
            var span = Math.Max(all.Size.X, Math.Max(all.Size.Y, all.Size.Z));
            _cell = Math.Max(Math.Max(sizes[sizes.Length / 2], span / 100_000), 1e-9);
            for (var j = 0; j < bounds.Length; j++)
            {
                var (lo, hi) = Cells(bounds[j]);
                if ((hi.X - lo.X + 1) * (hi.Y - lo.Y + 1) * (hi.Z - lo.Z + 1) > MaxCellsPerPart)
                {
                    _large.Add(j);
                    continue;
                }

                for (var x = lo.X; x <= hi.X; x++)
                {
                    for (var y = lo.Y; y <= hi.Y; y++)
                    {
                        for (var z = lo.Z; z <= hi.Z; z++)
                        {
                            if (!_cells.TryGetValue((x, y, z), out var list))
                            {
                                list = [];
                                _cells[(x, y, z)] = list;
                            }

                            list.Add(j);
                        }
                    }
                }
            }
        }

        public bool ForEachOverlapping(Aabb query, ref long budget, Func<int, bool> visit)
        {
            budget -= _large.Count;
            foreach (var j in _large)
            {
                if (query.Overlaps(_bounds[j]) && !visit(j))
                {
                    return false;
                }
            }

            var (lo, hi) = Cells(query);
            if ((hi.X - lo.X + 1) * (hi.Y - lo.Y + 1) * (hi.Z - lo.Z + 1) > _cells.Count)
            {
                // A query larger than the occupied grid: walk the occupied cells instead of the empty ones.
                foreach (var ((x, y, z), list) in _cells)
                {
                    if (x >= lo.X && x <= hi.X && y >= lo.Y && y <= hi.Y && z >= lo.Z && z <= hi.Z && !VisitCell(query, (x, y, z), list, ref budget, visit))
                    {
                        return false;
                    }
                }

                return true;
            }

            for (var x = lo.X; x <= hi.X; x++)
            {
                for (var y = lo.Y; y <= hi.Y; y++)
                {
                    for (var z = lo.Z; z <= hi.Z; z++)
                    {
                        if (_cells.TryGetValue((x, y, z), out var list) && !VisitCell(query, (x, y, z), list, ref budget, visit))
                        {
                            return false;
                        }
                    }
                }
            }

            return true;
        }

        private bool VisitCell(in Aabb query, (long X, long Y, long Z) cell, List<int> list, ref long budget, Func<int, bool> visit)
        {
            budget -= list.Count;
            if (budget < 0)
            {
                throw new ColliderException(ColliderError.TooComplex, null, $"The two colliders need more than {MaxPairTests} part-against-part tests; split the query or simplify the colliders.");
            }

            foreach (var j in list)
            {
                var other = _bounds[j];
                if (!query.Overlaps(other))
                {
                    continue;
                }

                // A part sits in every cell it covers; it is visited only from the cell holding the low corner of its
                // overlap with the query, so each pair is seen once.
                var corner = new Vector3D(Math.Max(query.Min.X, other.Min.X), Math.Max(query.Min.Y, other.Min.Y), Math.Max(query.Min.Z, other.Min.Z));
                if (Index(corner.X) != cell.X || Index(corner.Y) != cell.Y || Index(corner.Z) != cell.Z)
                {
                    continue;
                }

                if (!visit(j))
                {
                    return false;
                }
            }

            return true;
        }

        private ((long X, long Y, long Z) Lo, (long X, long Y, long Z) Hi) Cells(in Aabb box) =>
            ((Index(box.Min.X), Index(box.Min.Y), Index(box.Min.Z)), (Index(box.Max.X), Index(box.Max.Y), Index(box.Max.Z)));

        private long Index(double coordinate) => (long)Math.Floor(coordinate / _cell);
    }
}
