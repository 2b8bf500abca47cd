using System.Globalization;

namespace MMIServices.InverseKinematics.Solving;

/// <summary>
/// Tunables of a solve. The service reads them from the <c>properties</c> maps of <c>Setup</c> (defaults for that
/// avatar) and <c>CalculateIKPosture</c> (for that call), with the keys below; any other key is refused.
/// </summary>
public sealed record IKOptions
{
    /// <summary>Property key of <see cref="PositionTolerance"/> (metres, invariant culture).</summary>
    public const string PositionToleranceKey = "PositionTolerance";

    /// <summary>Property key of <see cref="RotationToleranceDegrees"/> (degrees, invariant culture).</summary>
    public const string RotationToleranceKey = "RotationTolerance";

    /// <summary>Property key of <see cref="UseSpine"/> ("true"/"false", any casing).</summary>
    public const string UseSpineKey = "UseSpine";

    /// <summary>The defaults: 1 mm, 1°, spine on.</summary>
    public static readonly IKOptions Default = new();

    /// <summary>Largest position error that still counts as met (metres). Default 0.001.</summary>
    public double PositionTolerance { get; init; } = 0.001;

    /// <summary>Largest rotation error that still counts as met (degrees). Default 1.</summary>
    public double RotationToleranceDegrees { get; init; } = 1;

    /// <summary>Whether the spine may bend and twist for hand targets beyond a comfortable reach and for head position
    /// targets. Default true. With false the spine keeps its values and far targets stay unmet.</summary>
    public bool UseSpine { get; init; } = true;

    /// <summary>The property keys this type reads.</summary>
    public static IReadOnlyList<string> Keys { get; } = [PositionToleranceKey, RotationToleranceKey, UseSpineKey];

    /// <summary>These options with the values of <paramref name="properties"/> applied.</summary>
    /// <param name="properties">A properties map; null and empty change nothing.</param>
    /// <returns>The combined options.</returns>
    /// <exception cref="IKException">A key is unknown or a value cannot be parsed or is out of range
    /// (<see cref="IKErrorCode.UnknownProperty"/>).</exception>
    public IKOptions With(IReadOnlyDictionary<string, string>? properties)
    {
        if (properties == null || properties.Count == 0)
        {
            return this;
        }

        var result = this;
        foreach (var (key, value) in properties)
        {
            switch (key)
            {
                case PositionToleranceKey:
                    result = result with { PositionTolerance = ParseTolerance(key, value) };
                    break;
                case RotationToleranceKey:
                    result = result with { RotationToleranceDegrees = ParseTolerance(key, value) };
                    break;
                case UseSpineKey:
                    result = result with
                    {
                        UseSpine = bool.TryParse(value, out var flag)
                            ? flag
                            : throw new IKException(IKErrorCode.UnknownProperty, $"Property '{key}' must be true or false, not '{value}'."),
                    };
                    break;
                default:
                    throw new IKException(
                        IKErrorCode.UnknownProperty,
                        $"Unknown IK property '{key}'. The IK reads only {string.Join(", ", Keys)}.");
            }
        }

        return result;
    }

    /// <summary>Checks the values set in code.</summary>
    /// <exception cref="IKException">A tolerance is negative or not finite.</exception>
    internal void Validate()
    {
        if (!double.IsFinite(PositionTolerance) || PositionTolerance < 0 || !double.IsFinite(RotationToleranceDegrees) || RotationToleranceDegrees < 0)
        {
            throw new IKException(IKErrorCode.InvalidNumber, "IK tolerances must be finite and not negative.");
        }
    }

    private static double ParseTolerance(string key, string value)
    {
        if (!double.TryParse(value, NumberStyles.Float, CultureInfo.InvariantCulture, out var number) || !double.IsFinite(number) || number < 0)
        {
            throw new IKException(IKErrorCode.UnknownProperty, $"Property '{key}' must be a non-negative number with '.' as decimal separator, not '{value}'.");
        }

        return number;
    }
}
