using System.Runtime.InteropServices;
using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Colliders;
using MMIServices.CollisionDetection.Floor;
using MMIServices.CollisionDetection.Geometry;
using MMIStandard;

namespace MMIServices.WalkPoints.Estimation;

/// <summary>Which hand reaches the target from a stand point.</summary>
public enum ReachingHand
{
    /// <summary>The right hand.</summary>
    Right = 0,

    /// <summary>The left hand.</summary>
    Left = 1,
}

/// <summary>A stand point and how it was scored.</summary>
/// <param name="Position">Where to stand (world X, Z, metres; the floor is at Y = 0).</param>
/// <param name="Yaw">The heading (radians about world Y; 0 faces +Z, π/2 faces +X), towards the target.</param>
/// <param name="Suitability">0.55 × <paramref name="ReachScore"/> + 0.30 × <paramref name="SpaceScore"/> + 0.15 × <paramref name="FrontScore"/>, in [0, 1].</param>
/// <param name="Hand">The hand that reaches.</param>
/// <param name="ReachDistance">Shoulder to the reached point (metres), at most the arm's reach.</param>
/// <param name="ShoulderHeight">The shoulder height used (metres): standing, or lower when bending to reach low.</param>
/// <param name="ReachPoint">The point of the target reached (world, metres).</param>
/// <param name="Clearance">Free space beyond the avatar's radius to the nearest collider (metres, capped at 0.5).</param>
/// <param name="ReachScore">1 at the comfortable reach standing; lower nearer or farther, and when bending (see <see cref="WalkPointEstimator"/>).</param>
/// <param name="SpaceScore"><paramref name="Clearance"/> / 0.5 m.</param>
/// <param name="FrontScore">1 in front of the target (its +Z), 0.5 beside it, 0 behind it.</param>
public sealed record WalkPointCandidate(
    Vector2D Position,
    double Yaw,
    double Suitability,
    ReachingHand Hand,
    double ReachDistance,
    double ShoulderHeight,
    Vector3D ReachPoint,
    double Clearance,
    double ReachScore,
    double SpaceScore,
    double FrontScore)
{
    /// <summary>The rotation about world Y by <see cref="Yaw"/>: the avatar's forward (+Z) then points at the target.</summary>
    /// <returns>A unit quaternion.</returns>
    public QuaternionD Rotation() => QuaternionD.FromAxisAngleRadians(Vector3D.UnitY, Yaw);
}

/// <summary>The stand points found, best first, or why there are none.</summary>
public sealed class WalkPointResult
{
    internal WalkPointResult(IReadOnlyList<WalkPointCandidate> points, string reason, int samples, int free, int reachable)
    {
        Points = points;
        Reason = reason;
        Samples = samples;
        FreeSamples = free;
        ReachableSamples = reachable;
    }

    /// <summary>The stand points, by descending suitability.</summary>
    public IReadOnlyList<WalkPointCandidate> Points { get; }

    /// <summary>Why there are none; empty when there are.</summary>
    public string Reason { get; }

    /// <summary>How many candidate positions were examined.</summary>
    public int Samples { get; }

    /// <summary>How many of them were free of colliders.</summary>
    public int FreeSamples { get; }

    /// <summary>How many free ones reach the target.</summary>
    public int ReachableSamples { get; }
}

/// <summary>
/// Finds where a person can stand to reach a target object with a hand.
/// </summary>
/// <remarks>
/// <para>Candidates lie on a grid (<see cref="WalkPointOptions.SampleSpacing"/>) over the area within arm's reach plus
/// shoulder width of the target's bounds. A candidate is <b>free</b> when it keeps
/// <see cref="WalkPointOptions.AvatarRadius"/> from the footprint of every collider part between the floor clearance
/// and the body height — the rule of the path planner, so a walk point is a valid path goal; the target's own
/// colliders count.</para>
/// <para>The person faces the target's point nearest to their chest. A candidate <b>reaches</b> the target when a
/// shoulder (right or left, at the avatar's shoulder height and half width) is within
/// <see cref="AvatarReach.ArmReach"/> of the target — standing, or bending with the shoulder on the line down to
/// <see cref="AvatarReach.CrouchShoulderHeight"/> and <see cref="AvatarReach.CrouchForward"/> ahead for low targets — and, with
/// <see cref="WalkPointOptions.RequireLineOfReach"/>, the line from the shoulder to the reached point passes through no
/// other collider.</para>
/// <para><b>Suitability</b> = 0.55 × reach + 0.30 × space + 0.15 × front, each in [0, 1]. Reach: 1 at the comfortable
/// distance (<see cref="WalkPointOptions.ComfortableReachFraction"/> × arm reach), falling linearly to 0.3 at full
/// stretch and to 0.5 with the shoulder at the target, times (1 − 0.5 × the fraction of the bend used). Space: the
/// clearance beyond the radius to the nearest collider, over 0.5 m. Front: 1 when standing on the target's +Z side,
/// 0.5 beside, 0 behind (0.5 for a target facing straight up or down). The best candidates are returned with at least
/// <see cref="WalkPointOptions.MinSeparation"/> between any two. Pure and thread-safe.</para>
/// </remarks>
public static class WalkPointEstimator
{
    private const double SpaceScale = 0.5;
    private const double ReachWeight = 0.55;
    private const double SpaceWeight = 0.30;
    private const double FrontWeight = 0.15;

    // The line of reach stops this short of the target, so the surface the target stands on does not count as
    // blocking it.
    private const double ReachLineMargin = 0.05;

    /// <summary>Finds up to <paramref name="amount"/> stand points.</summary>
    /// <param name="target">The object to reach.</param>
    /// <param name="scene">The other scene objects (without the target), sorted for the band of <paramref name="options"/>.</param>
    /// <param name="amount">The most points to return (≥ 1).</param>
    /// <param name="options">Proportions and search settings; defaults when null.</param>
    /// <returns>The points, best first, or the reason there are none.</returns>
    /// <exception cref="ArgumentException">An argument is out of range.</exception>
    public static WalkPointResult Estimate(WalkTarget target, FloorScene scene, int amount, WalkPointOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(target);
        ArgumentNullException.ThrowIfNull(scene);
        ArgumentOutOfRangeException.ThrowIfLessThan(amount, 1);
        options ??= new WalkPointOptions();
        options.Validate();
        var avatar = options.Avatar;
        var band = options.Band;
        var radius = options.AvatarRadius;

        var targetBounds = target.Parts.Select(p => p.Bounds).Aggregate((a, b) => Aabb.Union(a, b));
        var horizontalReach = avatar.ArmReach + avatar.ShoulderHalfWidth + avatar.CrouchForward;
        var area = new Rect2D(targetBounds.Min.X, targetBounds.Min.Z, targetBounds.Max.X, targetBounds.Max.Z).Inflate(horizontalReach + options.SampleSpacing);
        var spacing = Math.Max(options.SampleSpacing, Math.Sqrt(area.Width * area.Depth / options.MaxSamples));

        // Only what is near matters: the obstacles around the area and the solids a reach from it could pass through.
        var near = area.Inflate(radius + SpaceScale);
        var obstacles = scene.Obstacles.Where(o => o.Footprint.Bounds.Intersects(near)).ToList();
        foreach (var part in target.Parts)
        {
            if (Footprint.Of(part, band) is { } footprint)
            {
                obstacles.Add(new FloorObstacle(target.Id, "target", new ColliderPart(part, target.Id, MColliderType.Custom, false), footprint));
            }
        }

        var index = new FloorIndex(obstacles);
        var occluders = options.RequireLineOfReach
            ? scene.Solids.Select(s => s.Part.Shape).Where(s => s.Bounds.Overlaps(new Aabb(new Vector3D(area.MinX, -1, area.MinZ), new Vector3D(area.MaxX, avatar.BodyHeight + avatar.ArmReach, area.MaxZ)))).ToList()
            : [];

        // A place farther than this from the target's bounds cannot reach it, however the person turns or bends.
        var targetArea = new Rect2D(targetBounds.Min.X, targetBounds.Min.Z, targetBounds.Max.X, targetBounds.Max.Z);
        var farthest = avatar.ArmReach + avatar.ShoulderHalfWidth + avatar.CrouchForward;
        var columns = Math.Max(1, (int)Math.Floor(area.Width / spacing));
        var rows = Math.Max(1, (int)Math.Floor(area.Depth / spacing));
        var candidates = new List<WalkPointCandidate>();
        int free = 0, reachable = 0;
        for (var r = 0; r < rows; r++)
        {
            for (var c = 0; c < columns; c++)
            {
                var p = new Vector2D(area.MinX + ((c + 0.5) * spacing), area.MinZ + ((r + 0.5) * spacing));
                var outsideX = Math.Max(0, Math.Max(targetArea.MinX - p.X, p.X - targetArea.MaxX));
                var outsideZ = Math.Max(0, Math.Max(targetArea.MinZ - p.Z, p.Z - targetArea.MaxZ));
                if ((outsideX * outsideX) + (outsideZ * outsideZ) > farthest * farthest)
                {
                    continue;
                }

                var (nearest, distance) = index.Nearest(p, radius + SpaceScale);
                if (nearest is not null && distance < radius)
                {
                    continue;
                }

                free++;
                var candidate = Evaluate(p, nearest is null ? SpaceScale : distance - radius, target, occluders, options);
                if (candidate is not null)
                {
                    reachable++;
                    candidates.Add(candidate);
                }
            }
        }

        var chosen = Select(candidates, amount, options.MinSeparation);
        var samples = columns * rows;
        var reason = chosen.Count > 0 ? ""
            : free == 0 ? $"No free place to stand near target '{target.Id}': every place within reach is within {Invariant.Number(radius)} m of a collider."
            : $"Target '{target.Id}' is out of reach from all {free} free places around it (arm reach {Invariant.Number(avatar.ArmReach)} m from shoulders at {Invariant.Number(avatar.CrouchShoulderHeight)}–{Invariant.Number(avatar.ShoulderHeight)} m high{(options.RequireLineOfReach ? ", without reaching through other colliders" : "")}).";
        return new WalkPointResult(chosen, reason, samples, free, reachable);
    }

    private static WalkPointCandidate? Evaluate(Vector2D p, double clearance, WalkTarget target, List<ConvexShape> occluders, WalkPointOptions options)
    {
        var avatar = options.Avatar;

        // Face the target's point nearest to the chest; straight above or below it, face its centre.
        var chest = new Vector3D(p.X, avatar.ShoulderHeight, p.Z);
        var facing = Nearest(target, chest).Point;
        var direction = new Vector2D(facing.X - p.X, facing.Z - p.Z);
        if (direction.Length < 1e-6)
        {
            direction = new Vector2D(target.Center.X - p.X, target.Center.Z - p.Z);
        }

        var yaw = direction.Length < 1e-6 ? 0 : Math.Atan2(direction.X, direction.Z);
        var right = new Vector2D(Math.Cos(yaw), -Math.Sin(yaw));
        var ahead = new Vector2D(Math.Sin(yaw), Math.Cos(yaw));

        Reach? best = null;
        foreach (var (hand, side) in new[] { (ReachingHand.Right, 1.0), (ReachingHand.Left, -1.0) })
        {
            var shoulder = p + (right * (side * avatar.ShoulderHalfWidth));
            if (BestReach(shoulder, ahead, hand, target, occluders, options) is { } reach && (best is null || reach.Score > best.Value.Score))
            {
                best = reach;
            }
        }

        if (best is not { } chosen)
        {
            return null;
        }

        var spaceScore = Math.Clamp(clearance / SpaceScale, 0, 1);
        var forward = new Vector2D(target.Forward.X, target.Forward.Z);
        var away = new Vector2D(p.X - target.Center.X, p.Z - target.Center.Z);
        var frontScore = forward.Length < 1e-6 || away.Length < 1e-9 ? 0.5 : (1 + (Vector2D.Dot(forward, away) / (forward.Length * away.Length))) / 2;
        var suitability = Math.Clamp((ReachWeight * chosen.Score) + (SpaceWeight * spaceScore) + (FrontWeight * frontScore), 0, 1);
        return new WalkPointCandidate(p, yaw, suitability, chosen.Hand, chosen.Distance, chosen.ShoulderHeight, chosen.Point, Math.Min(clearance, SpaceScale), chosen.Score, spaceScore, frontScore);
    }

    /// <summary>The best-scoring reach from one shoulder over its standing-to-squatting line, or null when none reaches
    /// (or all are blocked).</summary>
    private static Reach? BestReach(Vector2D shoulder, Vector2D ahead, ReachingHand hand, WalkTarget target, List<ConvexShape> occluders, WalkPointOptions options)
    {
        var avatar = options.Avatar;
        var arm = avatar.ArmReach;
        var comfortable = options.ComfortableReachFraction * arm;
        var top = new Vector3D(shoulder.X, avatar.ShoulderHeight, shoulder.Z);
        var low = new Vector3D(shoulder.X + (ahead.X * avatar.CrouchForward), avatar.CrouchShoulderHeight, shoulder.Z + (ahead.Z * avatar.CrouchForward));
        Vector3D At(double t) => Vector3D.Lerp(top, low, t);

        // The closest the shoulder range comes to the target, and where.
        var closest = double.PositiveInfinity;
        var closestT = 0.0;
        foreach (var part in target.Parts)
        {
            var proximity = ShapeQueries.ProximityToSegment(part, top, low);
            if (proximity.Distance < closest)
            {
                closest = proximity.Distance;
                closestT = proximity.SegmentParameter;
            }
        }

        if (closest > arm)
        {
            return null;
        }

        // Candidate bends: standing, else the least bend that reaches; the least bend that reaches comfortably when
        // standing does not; and the bend that comes closest.
        var standing = Nearest(target, top).Distance;
        Span<double> bends =
        [
            standing <= arm ? 0 : FirstWithin(target, At, closestT, arm),
            standing > comfortable && closest < comfortable ? FirstWithin(target, At, closestT, comfortable) : double.NaN,
            closestT,
        ];
        Reach? best = null;
        foreach (var t in bends)
        {
            if (double.IsNaN(t))
            {
                continue;
            }

            var from = At(t);
            var (distance, point) = Nearest(target, from);
            if (distance > arm)
            {
                continue;
            }

            var score = Comfort(distance, comfortable, arm) * (1 - (0.5 * t));
            if (best is { } b && score <= b.Score)
            {
                continue;
            }

            if (options.RequireLineOfReach && Blocked(from, point, occluders))
            {
                continue;
            }

            best = new Reach(hand, score, distance, from.Y, point);
        }

        return best;
    }

    /// <summary>A bend t ∈ [0, <paramref name="limit"/>] at which the target is within <paramref name="distance"/> of the
    /// shoulder, found by bisection from the standing end; NaN when even <paramref name="limit"/> is not that close.</summary>
    private static double FirstWithin(WalkTarget target, Func<double, Vector3D> at, double limit, double distance)
    {
        if (Nearest(target, at(limit)).Distance > distance)
        {
            return double.NaN;
        }

        if (Nearest(target, at(0)).Distance <= distance)
        {
            return 0;
        }

        // 20 halvings place the shoulder to within a micrometre on its bend.
        double lo = 0, hi = limit;
        for (var i = 0; i < 20; i++)
        {
            var mid = (lo + hi) / 2;
            if (Nearest(target, at(mid)).Distance <= distance)
            {
                hi = mid;
            }
            else
            {
                lo = mid;
            }
        }

        return hi;
    }

    private static double Comfort(double distance, double comfortable, double arm)
    {
        var score = distance <= comfortable
            ? 1 - (0.5 * (comfortable - distance) / comfortable)
            : 1 - (0.7 * (distance - comfortable) / (arm - comfortable));
        return Math.Clamp(score, 0, 1);
    }

    private static (double Distance, Vector3D Point) Nearest(WalkTarget target, Vector3D from)
    {
        var best = double.PositiveInfinity;
        var point = target.Center;
        foreach (var part in target.Parts)
        {
            var q = ShapeQueries.ClosestPoint(part, from);
            var d = Vector3D.Distance(q, from);
            if (d < best)
            {
                best = d;
                point = q;
            }
        }

        return (best, point);
    }

    private static bool Blocked(Vector3D shoulder, Vector3D point, List<ConvexShape> occluders)
    {
        var line = point - shoulder;
        var length = line.Length;
        if (length <= ReachLineMargin)
        {
            return false;
        }

        var end = shoulder + (line * ((length - ReachLineMargin) / length));
        var bounds = new Aabb(
            new Vector3D(Math.Min(shoulder.X, end.X), Math.Min(shoulder.Y, end.Y), Math.Min(shoulder.Z, end.Z)),
            new Vector3D(Math.Max(shoulder.X, end.X), Math.Max(shoulder.Y, end.Y), Math.Max(shoulder.Z, end.Z)));
        foreach (var solid in occluders)
        {
            if (solid.Bounds.Overlaps(bounds) && ShapeQueries.ProximityToSegment(solid, shoulder, end).Distance <= ShapeQueries.ContactTolerance)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>The best candidates, at least <paramref name="separation"/> apart, best first (ties by position, so the
    /// answer does not depend on anything but the input).</summary>
    private static List<WalkPointCandidate> Select(List<WalkPointCandidate> candidates, int amount, double separation)
    {
        candidates.Sort((a, b) =>
        {
            var bySuitability = b.Suitability.CompareTo(a.Suitability);
            return bySuitability != 0 ? bySuitability : a.Position.X != b.Position.X ? a.Position.X.CompareTo(b.Position.X) : a.Position.Z.CompareTo(b.Position.Z);
        });
        var chosen = new List<WalkPointCandidate>();
        var cell = Math.Max(separation, 1e-6);
        var taken = new Dictionary<(long, long), List<Vector2D>>();
        foreach (var candidate in candidates)
        {
            if (chosen.Count >= amount)
            {
                break;
            }

            var cx = (long)Math.Floor(candidate.Position.X / cell);
            var cz = (long)Math.Floor(candidate.Position.Z / cell);
            var tooClose = false;
            for (var dx = -1; dx <= 1 && !tooClose; dx++)
            {
                for (var dz = -1; dz <= 1 && !tooClose; dz++)
                {
                    if (taken.TryGetValue((cx + dx, cz + dz), out var list))
                    {
                        tooClose = list.Exists(q => Vector2D.Distance(q, candidate.Position) < separation);
                    }
                }
            }

            if (tooClose)
            {
                continue;
            }

            chosen.Add(candidate);
            if (!taken.TryGetValue((cx, cz), out var here))
            {
                here = [];
                taken[(cx, cz)] = here;
            }

            here.Add(candidate.Position);
        }

        return chosen;
    }

    [StructLayout(LayoutKind.Auto)]
    private readonly record struct Reach(ReachingHand Hand, double Score, double Distance, double ShoulderHeight, Vector3D Point);
}
