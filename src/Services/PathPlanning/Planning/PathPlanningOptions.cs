using MMICSharp.Common;
using MMIServices.CollisionDetection.Floor;
using MMIServices.CollisionDetection.Geometry;
using MMIServices.CollisionDetection.ServiceSupport;

namespace MMIServices.PathPlanning.Planning;

/// <summary>
/// How <see cref="PathPlanner"/> plans: the person's size and the grid. <see cref="FromProperties"/> reads them from a
/// <c>ComputePath</c> call's properties (<see cref="PathPlanningProperties"/>).
/// </summary>
public sealed record PathPlanningOptions
{
    /// <summary>The avatar's radius when none is given (metres): MOSIM's locomotion MMU sends 0.3.</summary>
    public const double DefaultRadius = 0.3;

    /// <summary>The grid's cell size when none is given (metres).</summary>
    public const double DefaultResolution = 0.1;

    /// <summary>The floor clearance when none is given (metres).</summary>
    public const double DefaultFloorClearance = 0.05;

    /// <summary>How far a start or goal inside an obstacle is moved to free space at most, when none is given (metres).</summary>
    public const double DefaultSnapDistance = 0.5;

    /// <summary>The search weight when none is given: 1, the shortest cell path.</summary>
    public const double DefaultSearchWeight = 1;

    /// <summary>The most grid cells one query may use when none is given (about 16 MB of working memory).</summary>
    public const int DefaultMaxCells = 2_000_000;

    /// <summary>The avatar's radius (metres, default <see cref="DefaultRadius"/>): the path keeps at least this distance
    /// from every obstacle's footprint.</summary>
    public double AvatarRadius { get; init; } = DefaultRadius;

    /// <summary>The grid's cell size (metres, default <see cref="DefaultResolution"/>). Smaller cells find narrower
    /// passages and cost time with the square of the scene's extent over it.</summary>
    public double Resolution { get; init; } = DefaultResolution;

    /// <summary>The person's height (metres, default 1.75, <see cref="DefaultAvatar.DefaultBodyHeight"/>): colliders
    /// entirely above it are walked under.</summary>
    public double AvatarHeight { get; init; } = DefaultAvatar.DefaultBodyHeight;

    /// <summary>The floor clearance (metres, default <see cref="DefaultFloorClearance"/>): colliders entirely below it —
    /// the floor itself, mats, cable covers — are walked over.</summary>
    public double FloorClearance { get; init; } = DefaultFloorClearance;

    /// <summary>How far a start or goal that lies inside an inflated obstacle may be moved to the nearest free cell
    /// (metres, default <see cref="DefaultSnapDistance"/>); 0 refuses such starts and goals.</summary>
    public double SnapDistance { get; init; } = DefaultSnapDistance;

    /// <summary>The time one query may take (default 1 s); a query that runs out answers
    /// <see cref="PathPlanningStatus.TimedOut"/>.</summary>
    public TimeSpan TimeBudget { get; init; } = TimeSpan.FromSeconds(1);

    /// <summary>The weight w ≥ 1 on A*'s heuristic (default <see cref="DefaultSearchWeight"/>): the cell path found is at
    /// most w times as long as the shortest 8-connected one through the grid, and straightening only shortens it;
    /// 1 finds the shortest cell path, larger values expand fewer cells in cluttered scenes.</summary>
    public double SearchWeight { get; init; } = DefaultSearchWeight;

    /// <summary>The most grid cells one query may use (default <see cref="DefaultMaxCells"/>). A scene larger than that at
    /// <see cref="Resolution"/> is searched in the largest window around start and goal that fits.</summary>
    public int MaxCells { get; init; } = DefaultMaxCells;

    /// <summary>The heights the walking person occupies: <see cref="FloorClearance"/> to <see cref="AvatarHeight"/>.</summary>
    public FloorBand Band => new(FloorClearance, AvatarHeight);

    /// <summary>Reads the options from a <c>ComputePath</c> call's properties (keys in <see cref="PathPlanningProperties"/>).</summary>
    /// <param name="properties">The properties; null counts as empty.</param>
    /// <returns>The options.</returns>
    /// <exception cref="ServicePropertyException">A value is malformed or out of range.</exception>
    public static PathPlanningOptions FromProperties(IReadOnlyDictionary<string, string>? properties)
    {
        var clearance = ServiceProperties.Number(properties, PathPlanningProperties.FloorClearance, DefaultFloorClearance, 0, 1, "m");
        var options = new PathPlanningOptions
        {
            AvatarRadius = ServiceProperties.Number(properties, PathPlanningProperties.Radius, DefaultRadius, 0, 5, "m"),
            Resolution = ServiceProperties.Number(properties, PathPlanningProperties.Resolution, DefaultResolution, 0.01, 2, "m"),
            FloorClearance = clearance,
            AvatarHeight = ServiceProperties.Number(properties, PathPlanningProperties.AvatarHeight, DefaultAvatar.DefaultBodyHeight, 0.1, 4, "m"),
            SnapDistance = ServiceProperties.Number(properties, PathPlanningProperties.SnapDistance, DefaultSnapDistance, 0, 10, "m"),
            TimeBudget = TimeSpan.FromSeconds(ServiceProperties.Number(properties, PathPlanningProperties.Time, 1, 0.001, 60, "s")),
        };
        if (options.AvatarHeight <= clearance)
        {
            throw new ServicePropertyException(PathPlanningProperties.AvatarHeight, Invariant.Number(options.AvatarHeight), $"Property '{PathPlanningProperties.AvatarHeight}' ({Invariant.Number(options.AvatarHeight)} m) must be above '{PathPlanningProperties.FloorClearance}' ({Invariant.Number(clearance)} m).");
        }

        return options;
    }

    /// <summary>Checks every value.</summary>
    /// <exception cref="ArgumentException">A value is not finite or out of its range.</exception>
    public void Validate()
    {
        Check(AvatarRadius >= 0 && AvatarRadius <= 5, nameof(AvatarRadius), "0 to 5 m");
        Check(Resolution >= 0.001 && Resolution <= 10, nameof(Resolution), "0.001 to 10 m");
        Check(FloorClearance >= 0 && FloorClearance < AvatarHeight, nameof(FloorClearance), "0 m up to the avatar height");
        Check(AvatarHeight > 0 && AvatarHeight <= 10, nameof(AvatarHeight), "0 to 10 m");
        Check(SnapDistance >= 0 && SnapDistance <= 100, nameof(SnapDistance), "0 to 100 m");
        Check(TimeBudget > TimeSpan.Zero, nameof(TimeBudget), "a positive time");
        Check(MaxCells >= 16, nameof(MaxCells), "at least 16");
        Check(SearchWeight >= 1 && SearchWeight <= 10, nameof(SearchWeight), "1 to 10");
    }

    private static void Check(bool ok, string name, string expected)
    {
        if (!ok)
        {
            throw new ArgumentException($"The path planning option {name} must be {expected}.", name);
        }
    }
}

/// <summary>The property keys <c>ComputePath</c> reads. Numbers are JSON numbers as MOSIM writes them ("0.3").</summary>
public static class PathPlanningProperties
{
    /// <summary><c>mode</c>: "2D" (the default when absent). MOSIM's "3D" is refused: this planner plans on the floor.</summary>
    public const string Mode = "mode";

    /// <summary><c>radius</c>: the avatar's radius (metres, 0–5, default 0.3). Sent by MOSIM.</summary>
    public const string Radius = "radius";

    /// <summary><c>resolution</c>: the grid's cell size (metres, 0.01–2, default 0.1).</summary>
    public const string Resolution = "resolution";

    /// <summary><c>avatarHeight</c>: the person's height (metres, 0.1–4, default 1.75); colliders entirely above are walked under.</summary>
    public const string AvatarHeight = "avatarHeight";

    /// <summary><c>floorClearance</c>: the floor clearance (metres, 0–1, default 0.05); colliders entirely below are walked over.</summary>
    public const string FloorClearance = "floorClearance";

    /// <summary><c>snapDistance</c>: how far a start or goal inside an obstacle may be moved to free space (metres, 0–10, default 0.5).</summary>
    public const string SnapDistance = "snapDistance";

    /// <summary><c>time</c>: the time budget of the query (seconds, 0.001–60, default 1). MOSIM sends 1.0.</summary>
    public const string Time = "time";

    /// <summary><c>height</c>: sent by MOSIM (0.5) and <b>ignored</b>. It parameterised the agent of MOSIM's Unity NavMesh
    /// planner and does not describe the walking person; taken as the person's height it would let the path run under
    /// every table. The person's height is <see cref="AvatarHeight"/>.</summary>
    public const string Height = "height";
}
