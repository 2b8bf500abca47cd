using Microsoft.Extensions.Logging;
using MMICSharp.Common;
using MMIServices.CollisionDetection.Floor;
using MMIServices.CollisionDetection.Geometry;
using MMIServices.CollisionDetection.ServiceSupport;
using MMIServices.PathPlanning.Planning;
using MMIStandard;

namespace MMIServices.PathPlanning.Service;

/// <summary>
/// MOSIM's <c>pathPlanningService</c> (<see cref="MPathPlanningService.Iface"/>) in-process: a walk on the floor plane
/// from <c>start</c> to <c>goal</c> around the scene objects' colliders, answered in the shape MOSIM's Unity planner
/// answers and its locomotion MMU reads.
/// </summary>
/// <remarks>
/// <para><b>Call.</b> <c>start</c> and <c>goal</c> are <see cref="MVector"/>s of two values [x, z] (world, metres). The
/// properties are those of <see cref="PathPlanningProperties"/>; MOSIM's <c>{"mode":"2D", "time":"1", "radius":"0.3",
/// "height":"0.5"}</c> is accepted as it is (<c>height</c> is ignored, see there). Obstacles are the scene objects'
/// collider parts between the floor clearance and the avatar's height (<see cref="FloorScene"/>): a table top at 0.75 m
/// is one, a lamp at 2.5 m is not, objects without a collider never are.</para>
/// <para><b>Answer.</b> One <see cref="MGeometryConstraint"/> per corner, from start to goal: ParentObjectID "",
/// ParentToConstraint at (x, 0, z) with identity rotation, and a BOX TranslationConstraint x ± 0.1, y 0..0, z ± 0.1 —
/// so callers that read ParentToConstraint and callers that read the interval centres get the same points.</para>
/// <para><b>No path.</b> When start and goal are not connected, a start or goal lies inside an obstacle beyond the
/// snap distance, the scene is too large for the grid or the time budget runs out, the answer is an empty path (MOSIM's
/// convention for "no path"); the reason is logged at Warning through the logger given to the constructor, and
/// <see cref="Plan"/> returns it with the rest of the outcome.</para>
/// <para><b>Refused</b> with an <see cref="ArgumentException"/> saying what is wrong: start or goal null, not two
/// values or not finite; a property malformed or out of range; mode "3D"; a null entry in the scene list; a scene
/// object whose transform or collider cannot be used (<see cref="CollisionDetection.Colliders.ColliderException"/>
/// naming it). A null scene list is an empty scene. The service keeps no state and serves concurrent calls in parallel.</para>
/// </remarks>
public sealed class PathPlanningService : InProcessServiceBase, MPathPlanningService.Iface
{
    /// <summary>The half-width of each corner's TranslationConstraint box (metres), as MOSIM's Unity planner gives it.</summary>
    public const double CornerTolerance = 0.1;

    /// <summary>Creates the service.</summary>
    /// <param name="logger">Where failures to find a path are logged (Warning) and found paths (Debug); none by default.</param>
    /// <param name="serviceId">The service ID for <see cref="InProcessServiceBase.GetDescription"/>; default
    /// <c>mmi.net:pathPlanningService</c>.</param>
    /// <param name="addresses">Where a host serves it, for the description; none in-process.</param>
    public PathPlanningService(ILogger? logger = null, string? serviceId = null, IEnumerable<MIPAddress>? addresses = null)
        : base(ServiceNames.PathPlanning, serviceId, addresses, logger)
    {
    }

    /// <summary>A path from <paramref name="start"/> to <paramref name="goal"/> as MOSIM expects it, or an empty path.</summary>
    /// <param name="start">[x, z] of the start (world, metres).</param>
    /// <param name="goal">[x, z] of the goal.</param>
    /// <param name="sceneObjects">The scene objects whose colliders are avoided; null is an empty scene.</param>
    /// <param name="properties">See <see cref="PathPlanningProperties"/>; null gives the defaults.</param>
    /// <returns>The corners, start first; none when there is no path.</returns>
    /// <exception cref="ArgumentException">The input is refused (see the class remarks).</exception>
    public MPathConstraint ComputePath(MVector start, MVector goal, List<MSceneObject> sceneObjects, Dictionary<string, string> properties) =>
        ToPathConstraint(Plan(start, goal, sceneObjects, properties).Points);

    /// <summary>Plans like <see cref="ComputePath"/> and returns the whole outcome: the points, or the status and reason
    /// why there are none.</summary>
    /// <param name="start">[x, z] of the start (world, metres).</param>
    /// <param name="goal">[x, z] of the goal.</param>
    /// <param name="sceneObjects">The scene objects whose colliders are avoided; null is an empty scene.</param>
    /// <param name="properties">See <see cref="PathPlanningProperties"/>; null gives the defaults.</param>
    /// <param name="cancellationToken">Stops the query early (answered as timed out).</param>
    /// <returns>The outcome.</returns>
    /// <exception cref="ArgumentException">The input is refused (see the class remarks).</exception>
    public PathPlanningResult Plan(MVector start, MVector goal, IEnumerable<MSceneObject>? sceneObjects, IReadOnlyDictionary<string, string>? properties, CancellationToken cancellationToken = default)
    {
        var from = ReadPoint(start, nameof(start));
        var to = ReadPoint(goal, nameof(goal));
        var mode = ServiceProperties.Text(properties, PathPlanningProperties.Mode);
        if (mode is not null && !string.Equals(mode.Trim(), "2D", StringComparison.OrdinalIgnoreCase))
        {
            throw new ServicePropertyException(PathPlanningProperties.Mode, mode, $"Property 'mode' = '{mode}' is not supported: this planner plans on the floor plane (mode 2D, start and goal as [x, z]).");
        }

        var options = PathPlanningOptions.FromProperties(properties);
        var scene = FloorScene.Build(sceneObjects, options.Band);
        var result = PathPlanner.Plan(from, to, scene.Obstacles, options, cancellationToken);
        if (result.Found)
        {
            Logger.LogDebug("Path from {Start} to {Goal}: {Corners} corners, {Length} m, {Obstacles} obstacles", Text(from), Text(to), result.Points.Count, result.Length, result.ObstacleCount);
        }
        else
        {
            Logger.LogWarning("No path from {Start} to {Goal} ({Status}): {Reason}", Text(from), Text(to), result.Status, result.Reason);
        }

        return result;
    }

    /// <summary>The answer MOSIM's Unity planner gives for a list of corners (see the class remarks).</summary>
    /// <param name="points">The corners (world X, Z, metres).</param>
    /// <returns>A new path constraint; an empty one for no points.</returns>
    public static MPathConstraint ToPathConstraint(IReadOnlyList<Vector2D> points)
    {
        ArgumentNullException.ThrowIfNull(points);
        var corners = new List<MGeometryConstraint>(points.Count);
        foreach (var p in points)
        {
            corners.Add(new MGeometryConstraint("")
            {
                ParentToConstraint = new MTransform("", new MVector3(p.X, 0, p.Z), MQuaternion.Identity),
                TranslationConstraint = new MTranslationConstraint(
                    MTranslationConstraintType.BOX,
                    new MInterval3(new MInterval(p.X - CornerTolerance, p.X + CornerTolerance), new MInterval(0, 0), new MInterval(p.Z - CornerTolerance, p.Z + CornerTolerance))),
            });
        }

        return new MPathConstraint(corners);
    }

    /// <inheritdoc/>
    protected override IEnumerable<MParameter> DescribeParameters() =>
    [
        new(PathPlanningProperties.Mode, "{2D}", "The mode of the path planning; only 2D (the floor plane) is supported. Default 2D.", false),
        new(PathPlanningProperties.Radius, "float", "Avatar radius in metres: the path keeps this distance from every collider. Default 0.3.", false),
        new(PathPlanningProperties.Resolution, "float", "Grid cell size in metres. Default 0.1.", false),
        new(PathPlanningProperties.AvatarHeight, "float", "Height of the person in metres; colliders entirely above are walked under. Default 1.75.", false),
        new(PathPlanningProperties.FloorClearance, "float", "Floor clearance in metres; colliders entirely below are walked over. Default 0.05.", false),
        new(PathPlanningProperties.SnapDistance, "float", "How far a start or goal inside an obstacle may be moved to free space, in metres. Default 0.5.", false),
        new(PathPlanningProperties.Time, "float", "Time budget of the query in seconds. Default 1.", false),
        new(PathPlanningProperties.Height, "float", "Sent by MOSIM's locomotion MMU; ignored (use avatarHeight).", false),
    ];

    private static Vector2D ReadPoint(MVector vector, string name)
    {
        ArgumentNullException.ThrowIfNull(vector, name);
        if (vector.Values is not { Count: 2 } values)
        {
            throw new ArgumentException($"The {name} must be an MVector of two values [x, z] (world metres); it has {vector.Values?.Count ?? 0}.", name);
        }

        var p = new Vector2D(values[0], values[1]);
        if (!p.IsFinite)
        {
            throw new ArgumentException($"The {name} [{Invariant.Number(p.X)}, {Invariant.Number(p.Z)}] is not finite.", name);
        }

        return p;
    }

    private static string Text(Vector2D p) => $"({Invariant.Number(p.X)}, {Invariant.Number(p.Z)})";
}
