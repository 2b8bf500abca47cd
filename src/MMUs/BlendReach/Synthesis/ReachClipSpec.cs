using System.Globalization;

namespace MMUs.BlendReach.Synthesis;

/// <summary>One synthetic source motion for the right arm: where, seen from the shoulder, the wrist goes.</summary>
/// <param name="Name">Clip name, also the BVH file name.</param>
/// <param name="AzimuthDegrees">Horizontal direction from the shoulder: 0 forward, +90 to the right side, negative
/// across the body, above 90 behind.</param>
/// <param name="ElevationDegrees">Vertical angle of the shoulder-to-wrist line: −90 straight down, positive up.</param>
/// <param name="ReachFraction">Shoulder-to-wrist distance at the end as a fraction of the arm length (upper arm + forearm).</param>
internal sealed record ReachClipSpec(string Name, double AzimuthDegrees, double ElevationDegrees, double ReachFraction)
{
    /// <summary>Azimuths of the default grid, degrees: across the body, forward, forward-out, to the side, behind.</summary>
    public static IReadOnlyList<double> DefaultAzimuths { get; } = [-45, 0, 45, 90, 125];

    /// <summary>Elevations of the default grid, degrees: straight down (the rest direction) to well above the head.</summary>
    public static IReadOnlyList<double> DefaultElevations { get; } = [-90, -50, -10, 30, 70];

    /// <summary>Reach distances of the default grid: elbow bent (hand near the shoulder), half bent, nearly extended.</summary>
    public static IReadOnlyList<double> DefaultReaches { get; } = [0.40, 0.68, 0.96];

    /// <summary>The default source motions: a 5 × 5 × 3 grid of azimuth × elevation × reach distance.</summary>
    /// <remarks>The grid spans the volume a standing person reaches with one hand without stepping: from 45° across the
    /// body to 125° (behind the shoulder line), from hanging straight down to 70° up, and from the hand near the shoulder
    /// (elbow bent ≈ 135°) to the arm nearly straight. The five clips of the bottom row all reach straight down and are
    /// therefore the same motion; the grid needs them so every cell is a cube of parameters.</remarks>
    public static IReadOnlyList<ReachClipSpec> Defaults { get; } = Create();

    /// <summary>The file-name form of a grid node, e.g. <c>az+045_el-50_r68</c>.</summary>
    public static string NameOf(double azimuth, double elevation, double reach) => string.Create(
        CultureInfo.InvariantCulture, $"az{(azimuth < 0 ? '-' : '+')}{Math.Abs(azimuth):000}_el{(elevation < 0 ? '-' : '+')}{Math.Abs(elevation):00}_r{reach * 100:00}");

    private static List<ReachClipSpec> Create() =>
        [.. from a in DefaultAzimuths from e in DefaultElevations from r in DefaultReaches select new ReachClipSpec(NameOf(a, e, r), a, e, r)];
}
