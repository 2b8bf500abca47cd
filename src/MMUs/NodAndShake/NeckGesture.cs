using MMIStandard;

namespace MMUs.NodAndShake;

/// <summary>
/// The planned neck motion of one instruction, as a function of the time since it started: an optional transition
/// from the incoming neck rotation to the straight neck, then the key points of the nod or shake, every piece at the
/// same constant angular speed (the paper's linear interpolation). Pure and deterministic, so a checkpoint only has to
/// keep the inputs and the elapsed time.
/// </summary>
internal sealed class NeckGesture
{
    private readonly double[] _keyPoints;
    private readonly double[] _keyTimes;
    private readonly MVector3 _gestureAxis;
    private readonly MVector3 _transitionAxis;
    private readonly double _transitionAngle;

    /// <param name="keyPoints">Angles in degrees about <paramref name="gestureAxis"/>; the first and last are 0.</param>
    /// <param name="gestureAxis">Unit axis in the neck's local frame; a positive angle turns the head up (nod) or right (shake).</param>
    /// <param name="initialRotation">The neck's local rotation when the instruction was assigned.</param>
    /// <param name="angularVelocity">Degrees per second, positive and finite.</param>
    public NeckGesture(IReadOnlyList<double> keyPoints, MVector3 gestureAxis, MQuaternion initialRotation, double angularVelocity)
    {
        _keyPoints = [.. keyPoints];
        _gestureAxis = gestureAxis;
        AngularVelocity = angularVelocity;

        (_transitionAngle, _transitionAxis) = ToAngleAxis(initialRotation);
        TransitionDuration = _transitionAngle / angularVelocity;

        _keyTimes = new double[_keyPoints.Length];
        _keyTimes[0] = TransitionDuration;
        for (var i = 1; i < _keyPoints.Length; i++)
        {
            _keyTimes[i] = _keyTimes[i - 1] + (Math.Abs(_keyPoints[i] - _keyPoints[i - 1]) / angularVelocity);
        }

        Duration = _keyTimes[^1];
    }

    public double AngularVelocity { get; }

    /// <summary>Seconds spent turning the head from the incoming pose to the straight start pose (0 for a straight neck).</summary>
    public double TransitionDuration { get; }

    /// <summary>Seconds from the start to the end of the whole motion, transition included.</summary>
    public double Duration { get; }

    /// <summary>The neck's local rotation <paramref name="time"/> seconds after the start (clamped to [0, Duration]).</summary>
    public MQuaternion Evaluate(double time)
    {
        if (time >= Duration)
        {
            return MQuaternionExtensions.AngleAxis(_keyPoints[^1], _gestureAxis);
        }

        if (time < TransitionDuration)
        {
            var remaining = 1 - (Math.Max(0, time) / TransitionDuration);
            return MQuaternionExtensions.AngleAxis(remaining * _transitionAngle, _transitionAxis);
        }

        // The key times are few (7 for two shakes, at most a few hundred), so a linear search is cheaper than clever.
        var segment = 1;
        while (segment < _keyTimes.Length - 1 && time > _keyTimes[segment])
        {
            segment++;
        }

        var start = _keyTimes[segment - 1];
        var length = _keyTimes[segment] - start;
        var fraction = length > 0 ? (time - start) / length : 1;
        var angle = _keyPoints[segment - 1] + ((_keyPoints[segment] - _keyPoints[segment - 1]) * fraction);
        return MQuaternionExtensions.AngleAxis(angle, _gestureAxis);
    }

    /// <summary>Angle in degrees (0 to 180) and unit axis of the shorter arc from identity to <paramref name="rotation"/>.</summary>
    private static (double Angle, MVector3 Axis) ToAngleAxis(MQuaternion rotation)
    {
        var q = rotation.Normalized();
        if (q.W < 0)
        {
            q = new MQuaternion(-q.X, -q.Y, -q.Z, -q.W);
        }

        var sine = Math.Sqrt((q.X * q.X) + (q.Y * q.Y) + (q.Z * q.Z));
        if (sine == 0)
        {
            return (0, new MVector3(0, 1, 0));
        }

        // atan2 rather than acos(w): it keeps full precision for the small angles a nearly straight neck has.
        var angle = 2 * Math.Atan2(sine, q.W) * (180 / Math.PI);
        return (angle, new MVector3(q.X / sine, q.Y / sine, q.Z / sine));
    }
}
