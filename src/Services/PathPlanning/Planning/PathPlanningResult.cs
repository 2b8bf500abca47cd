using MMIServices.CollisionDetection.Floor;

namespace MMIServices.PathPlanning.Planning;

/// <summary>The outcome of a path query.</summary>
public enum PathPlanningStatus
{
    /// <summary>A path was found (<see cref="PathPlanningResult.Points"/>).</summary>
    Found = 0,

    /// <summary>Start and goal are in free space but not connected within the search area.</summary>
    NoPath = 1,

    /// <summary>The start lies inside an obstacle inflated by the avatar's radius and no free cell is within the snap distance.</summary>
    StartBlocked = 2,

    /// <summary>The goal lies inside an obstacle inflated by the avatar's radius and no free cell is within the snap distance.</summary>
    GoalBlocked = 3,

    /// <summary>Start and goal are so far apart that even the strip between them exceeds the grid's cell budget at this resolution.</summary>
    SearchAreaTooLarge = 4,

    /// <summary>The query ran out of its time budget (or was cancelled).</summary>
    TimedOut = 5,
}

/// <summary>A path on the floor plane, or why there is none.</summary>
public sealed class PathPlanningResult
{
    internal PathPlanningResult(PathPlanningStatus status, string reason, IReadOnlyList<Vector2D> points)
    {
        Status = status;
        Reason = reason;
        Points = points;
        for (var i = 1; i < points.Count; i++)
        {
            Length += Vector2D.Distance(points[i - 1], points[i]);
        }
    }

    /// <summary>The outcome.</summary>
    public PathPlanningStatus Status { get; }

    /// <summary>Whether a path was found.</summary>
    public bool Found => Status == PathPlanningStatus.Found;

    /// <summary>Why there is no path (a sentence naming the obstacle or limit); empty when one was found.</summary>
    public string Reason { get; }

    /// <summary>The corners of the path from start to goal (world X, Z in metres), at least two when found, none otherwise.
    /// The first is the start and the last the goal unless they were snapped (<see cref="StartSnapped"/>,
    /// <see cref="GoalSnapped"/>).</summary>
    public IReadOnlyList<Vector2D> Points { get; }

    /// <summary>The length of the path (metres); 0 when none was found.</summary>
    public double Length { get; }

    /// <summary>Whether the start was inside an inflated obstacle and the path begins at the nearest free cell instead.</summary>
    public bool StartSnapped { get; init; }

    /// <summary>Whether the goal was inside an inflated obstacle and the path ends at the nearest free cell instead.</summary>
    public bool GoalSnapped { get; init; }

    /// <summary>For <see cref="PathPlanningStatus.StartBlocked"/> and <see cref="PathPlanningStatus.GoalBlocked"/>, and for
    /// snapped ends: the ID of the scene object whose inflated collider contains the point.</summary>
    public string? BlockingObjectId { get; init; }

    /// <summary>Whether the scene was too large for the cell budget, so only a window around start and goal was searched.</summary>
    public bool Windowed { get; init; }

    /// <summary>How many collider parts were obstacles in the walking band.</summary>
    public int ObstacleCount { get; init; }

    /// <summary>The grid's size in cells (columns × rows); 0 when no grid was built.</summary>
    public long GridCells { get; init; }

    /// <summary>How many cells the search expanded.</summary>
    public int ExpandedCells { get; init; }
}
