using MMICSharp.Common;
using MMIServices.CollisionDetection.Floor;
using MMIServices.CollisionDetection.ServiceSupport;

namespace MMIServices.WalkPoints.Estimation;

/// <summary>How <see cref="WalkPointEstimator"/> looks for stand points; <see cref="WalkPointEstimator"/>'s remarks say how
/// each value is used.</summary>
public sealed record WalkPointOptions
{
    /// <summary>The person's proportions (default: <see cref="DefaultAvatar"/>'s at 1.75 m).</summary>
    public AvatarReach Avatar { get; init; } = AvatarReach.FromBodyHeight(DefaultAvatar.DefaultBodyHeight);

    /// <summary>The avatar's radius (metres, default 0.3, as MOSIM's path planning call): a stand point keeps at least this
    /// distance from every collider's footprint, so it is also a valid goal for the path planner.</summary>
    public double AvatarRadius { get; init; } = 0.3;

    /// <summary>The floor clearance (metres, default 0.05): colliders entirely below it do not block a stand point.</summary>
    public double FloorClearance { get; init; } = 0.05;

    /// <summary>Spacing of the candidate grid around the target (metres, default 0.05).</summary>
    public double SampleSpacing { get; init; } = 0.05;

    /// <summary>The least distance between two returned stand points (metres, default 0.25), so the answer offers
    /// alternatives rather than neighbours of the best point.</summary>
    public double MinSeparation { get; init; } = 0.25;

    /// <summary>The comfortable reach as a fraction of <see cref="AvatarReach.ArmReach"/> (default 0.75): the elbow
    /// slightly bent, where the reach score is highest.</summary>
    public double ComfortableReachFraction { get; init; } = 0.75;

    /// <summary>Whether the straight line from the shoulder to the reached point must be free of other colliders
    /// (default true), so a target behind a wall or inside a closed cabinet is not "reached" through it.</summary>
    public bool RequireLineOfReach { get; init; } = true;

    /// <summary>The most candidates examined (default 250,000); a larger search area is sampled more coarsely.</summary>
    public int MaxSamples { get; init; } = 250_000;

    /// <summary>The heights the standing person occupies: <see cref="FloorClearance"/> to the body height.</summary>
    public FloorBand Band => new(FloorClearance, Avatar.BodyHeight);

    /// <summary>Reads the options from an <c>EstimateWalkPoints</c> call's properties (<see cref="WalkPointProperties"/>).</summary>
    /// <param name="properties">The properties; null counts as empty.</param>
    /// <param name="setUpAvatar">Looks up an avatar set up with <c>Setup</c> by ID; null when none was.</param>
    /// <returns>The options.</returns>
    /// <exception cref="ServicePropertyException">A value is malformed or out of range, or <c>avatarID</c> names an avatar
    /// that was not set up.</exception>
    public static WalkPointOptions FromProperties(IReadOnlyDictionary<string, string>? properties, Func<string, AvatarReach?>? setUpAvatar)
    {
        AvatarReach avatar;
        if (ServiceProperties.Text(properties, WalkPointProperties.AvatarId) is { } avatarId)
        {
            avatar = setUpAvatar?.Invoke(avatarId)
                ?? throw new ServicePropertyException(WalkPointProperties.AvatarId, avatarId, $"Property 'avatarID' = '{avatarId}' names no avatar set up with Setup.");
        }
        else
        {
            avatar = AvatarReach.FromBodyHeight(ServiceProperties.Number(properties, WalkPointProperties.AvatarHeight, DefaultAvatar.DefaultBodyHeight, 0.5, 3, "m"));
        }

        var arm = ServiceProperties.Number(properties, WalkPointProperties.ArmReach, avatar.ArmReach, 0.1, 2, "m");
        avatar = avatar with { ArmReach = arm };
        var clearance = ServiceProperties.Number(properties, WalkPointProperties.FloorClearance, 0.05, 0, 0.5, "m");
        return new WalkPointOptions
        {
            Avatar = avatar,
            AvatarRadius = ServiceProperties.Number(properties, WalkPointProperties.Radius, 0.3, 0, 2, "m"),
            FloorClearance = clearance,
            SampleSpacing = ServiceProperties.Number(properties, WalkPointProperties.SampleSpacing, 0.05, 0.01, 1, "m"),
            MinSeparation = ServiceProperties.Number(properties, WalkPointProperties.MinSeparation, 0.25, 0, 5, "m"),
            RequireLineOfReach = ServiceProperties.Boolean(properties, WalkPointProperties.LineOfReach, true),
        };
    }

    /// <summary>Checks every value.</summary>
    /// <exception cref="ArgumentException">A value is out of range.</exception>
    public void Validate()
    {
        Check(Avatar is not null, nameof(Avatar), "set");
        Check(Avatar!.IsPlausible(out var problem), nameof(Avatar), "plausible, not " + problem);
        Check(AvatarRadius >= 0 && AvatarRadius <= 2, nameof(AvatarRadius), "0 to 2 m");
        Check(FloorClearance >= 0 && FloorClearance < Avatar.BodyHeight, nameof(FloorClearance), "0 m up to the body height");
        Check(SampleSpacing >= 0.005 && SampleSpacing <= 1, nameof(SampleSpacing), "0.005 to 1 m");
        Check(MinSeparation >= 0 && MinSeparation <= 10, nameof(MinSeparation), "0 to 10 m");
        Check(ComfortableReachFraction > 0 && ComfortableReachFraction < 1, nameof(ComfortableReachFraction), "between 0 and 1");
        Check(MaxSamples >= 100, nameof(MaxSamples), "at least 100");
    }

    private static void Check(bool ok, string name, string expected)
    {
        if (!ok)
        {
            throw new ArgumentException($"The walk point option {name} must be {expected}.", name);
        }
    }
}

/// <summary>The property keys <c>EstimateWalkPoints</c> reads. Numbers are JSON numbers as MOSIM writes them ("0.3").</summary>
public static class WalkPointProperties
{
    /// <summary><c>avatarID</c>: use the proportions of an avatar given to <c>Setup</c> (measured from its skeleton).</summary>
    public const string AvatarId = "avatarID";

    /// <summary><c>avatarHeight</c>: body height (metres, 0.5–3, default 1.75) when no <c>avatarID</c> is given; the
    /// proportions are the intermediate skeleton's default ones scaled to it.</summary>
    public const string AvatarHeight = "avatarHeight";

    /// <summary><c>armReach</c>: overrides the arm's reach from shoulder to grip (metres, 0.1–2; default 0.356 × height).</summary>
    public const string ArmReach = "armReach";

    /// <summary><c>radius</c>: the avatar's radius (metres, 0–2, default 0.3).</summary>
    public const string Radius = "radius";

    /// <summary><c>floorClearance</c>: colliders entirely below it do not block (metres, 0–0.5, default 0.05).</summary>
    public const string FloorClearance = "floorClearance";

    /// <summary><c>sampleSpacing</c>: the candidate grid's spacing (metres, 0.01–1, default 0.05).</summary>
    public const string SampleSpacing = "sampleSpacing";

    /// <summary><c>minSeparation</c>: the least distance between two returned points (metres, 0–5, default 0.25).</summary>
    public const string MinSeparation = "minSeparation";

    /// <summary><c>lineOfReach</c>: whether the reach must not pass through other colliders ("true"/"false", default true).</summary>
    public const string LineOfReach = "lineOfReach";
}
