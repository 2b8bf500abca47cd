namespace MMUs.BlendReach.Synthesis;

/// <summary>One synthetic source motion for the right arm: where the wrist ends up and how much the torso helps.</summary>
/// <param name="Name">Clip name, also the BVH file name.</param>
/// <param name="AzimuthDegrees">Horizontal direction of the reach from the shoulder: 0 forward, +90 to the right side,
/// negative across the body, above 90 behind.</param>
/// <param name="ElevationDegrees">Vertical angle of the shoulder-to-wrist line: negative down, positive up.</param>
/// <param name="ReachFraction">Shoulder-to-wrist distance as a fraction of the arm length (upper arm + forearm).</param>
/// <param name="DurationSeconds">Length of the motion.</param>
/// <param name="TwistDegrees">Torso turn about the vertical axis, positive turning the chest to the right.</param>
/// <param name="LeanDegrees">Forward lean of the torso.</param>
/// <param name="SideLeanDegrees">Lean towards the reaching side.</param>
/// <param name="BlendX">Position of the clip in the blend space, first axis.</param>
/// <param name="BlendY">Position of the clip in the blend space, second axis.</param>
internal sealed record ReachClipSpec(
    string Name,
    double AzimuthDegrees,
    double ElevationDegrees,
    double ReachFraction,
    double DurationSeconds,
    double TwistDegrees,
    double LeanDegrees,
    double SideLeanDegrees,
    double BlendX,
    double BlendY)
{
    /// <summary>True for the rest clip at the blend-space origin (no motion).</summary>
    public bool IsIdle => ReachFraction <= 0;

    /// <summary>The default source motions: the idle clip, the paper's six (front/side × down/middle/up) and two more
    /// directions, across the body and behind, each with the same three heights.</summary>
    /// <remarks>In the blend space a clip's direction encodes where the arm goes (behind at 0°, side 30°, front 60°,
    /// across 90°) and its distance from the origin how high (down, middle, up at 1/3, 2/3 and 1 of the way to the
    /// border of the unit square), so the gradient-band interpolation in polar space blends heights along rays and
    /// directions across them, and the normalised square [0,1]² is covered without a wasted corner.</remarks>
    public static IReadOnlyList<ReachClipSpec> Defaults { get; } = Create();

    private static List<ReachClipSpec> Create()
    {
        var list = new List<ReachClipSpec> { new("idle", 0, 0, 0, 1.2, 0, 0, 0, 0, 0) };
        var directions = new (string Name, double BlendAngle, double Azimuth, double Twist, double Lean, double Side)[]
        {
            ("behind", 0, 135, 22, -2, 2),
            ("side", 30, 85, 6, 2, 3),
            ("front", 60, 12, 4, 5, 0),
            ("across", 90, -40, -14, 5, -1),
        };
        var heights = new (string Name, double Fraction, double Elevation, double Reach, double LeanScale, double Duration)[]
        {
            ("down", 1.0 / 3, -38, 0.86, 2.2, 1.2),
            ("middle", 2.0 / 3, 0, 0.92, 1.0, 1.25),
            ("up", 1.0, 48, 0.92, -0.4, 1.35),
        };
        foreach (var d in directions)
        {
            var angle = d.BlendAngle * Math.PI / 180;
            var border = 1 / Math.Max(Math.Cos(angle), Math.Sin(angle));
            foreach (var h in heights)
            {
                var r = h.Fraction * border;
                list.Add(new ReachClipSpec(
                    $"{d.Name}-{h.Name}",
                    d.Azimuth,
                    h.Elevation,
                    h.Reach,
                    h.Duration + (d.Name == "behind" ? 0.15 : 0),
                    d.Twist * (0.6 + (0.4 * h.Fraction)),
                    d.Lean * h.LeanScale,
                    d.Side,
                    Math.Round(r * Math.Cos(angle), 6),
                    Math.Round(r * Math.Sin(angle), 6)));
            }
        }

        return list;
    }
}
