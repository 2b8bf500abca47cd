using System.Globalization;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIServices.CollisionDetection.Geometry;
using MMIStandard;

namespace MMIServices.WalkPoints.Estimation;

/// <summary>
/// The proportions of a person that decide where they can stand to reach something: body height, shoulder height and
/// width, and the arm's reach from the shoulder to the grip (the middle finger's knuckle). Metres.
/// </summary>
/// <param name="BodyHeight">Standing height, ground to top of head.</param>
/// <param name="ShoulderHeight">Height of the shoulder joints when standing upright.</param>
/// <param name="ShoulderHalfWidth">Half the distance between the shoulder joints.</param>
/// <param name="ArmReach">Shoulder to grip with the arm stretched: upper arm + forearm + wrist to knuckles.</param>
/// <param name="CrouchShoulderHeight">The lowest shoulder height, in a deep squat with the trunk leaning forward, to
/// reach something low.</param>
/// <param name="CrouchForward">How far the shoulders move forward in that squat.</param>
/// <remarks>Bending is modelled as the shoulders moving on a straight line from their standing position down to
/// <see cref="CrouchShoulderHeight"/> and <see cref="CrouchForward"/> ahead, which covers picking something up from the
/// floor in front of the feet.</remarks>
public sealed record AvatarReach(double BodyHeight, double ShoulderHeight, double ShoulderHalfWidth, double ArmReach, double CrouchShoulderHeight, double CrouchForward)
{
    /// <summary>The squatting shoulder height as a fraction of body height.</summary>
    public const double CrouchShoulderRatio = 0.35;

    /// <summary>How far the shoulders move forward in the squat, as a fraction of body height.</summary>
    public const double CrouchForwardRatio = 0.15;

    /// <summary>The proportions of <see cref="DefaultAvatar"/> (the intermediate skeleton's default adult) scaled to a
    /// body height: shoulders at 0.810 H, 0.090 H from the midline, arm reach (0.163 + 0.139 + 0.054) H = 0.356 H.</summary>
    /// <param name="bodyHeight">Body height in metres (0.5–3).</param>
    /// <returns>The proportions.</returns>
    /// <exception cref="ArgumentOutOfRangeException">The height is not between 0.5 and 3 m.</exception>
    public static AvatarReach FromBodyHeight(double bodyHeight)
    {
        if (!double.IsFinite(bodyHeight) || bodyHeight < 0.5 || bodyHeight > 3)
        {
            throw new ArgumentOutOfRangeException(nameof(bodyHeight), bodyHeight, "The body height must be 0.5 to 3 m.");
        }

        var palm = 0.054;
        return new AvatarReach(
            bodyHeight,
            DefaultAvatar.ShoulderHeightRatio * bodyHeight,
            DefaultAvatar.ShoulderHalfWidthRatio * bodyHeight,
            (DefaultAvatar.UpperArmRatio + DefaultAvatar.ForearmRatio + palm) * bodyHeight,
            CrouchShoulderRatio * bodyHeight,
            CrouchForwardRatio * bodyHeight);
    }

    /// <summary>Measures an avatar description's zero posture with the intermediate skeleton: shoulder height and width
    /// from the shoulder joints, the arm from shoulder, elbow, wrist and the middle finger's knuckle (right side), the
    /// body height from the <c>BodyHeight</c> property (<see cref="DefaultAvatar.BodyHeightProperty"/>) or the head tip.</summary>
    /// <param name="description">The avatar description.</param>
    /// <returns>The proportions.</returns>
    /// <exception cref="ArgumentException">The description cannot be measured or gives implausible proportions (e.g.
    /// MOSIM's unscaled unit skeleton).</exception>
    public static AvatarReach FromDescription(MAvatarDescription description)
    {
        ArgumentNullException.ThrowIfNull(description);
        var id = string.IsNullOrEmpty(description.AvatarID) ? "avatar" : description.AvatarID;
        var skeleton = new IntermediateSkeleton();
        Vector3D P(MJointType joint)
        {
            var v = skeleton.GetGlobalJointPosition(id, joint);
            return new Vector3D(v.X, v.Y, v.Z);
        }

        foreach (var joint in description.ZeroPosture?.Joints ?? [])
        {
            if (joint?.Position is not { } p || joint.Rotation is not { } q
                || !double.IsFinite(p.X) || !double.IsFinite(p.Y) || !double.IsFinite(p.Z)
                || !double.IsFinite(q.X) || !double.IsFinite(q.Y) || !double.IsFinite(q.Z) || !double.IsFinite(q.W))
            {
                throw new ArgumentException($"The avatar description of '{id}' has a joint without a finite position and rotation ({joint?.ID ?? "null"}).", nameof(description));
            }
        }

        double height;
        Vector3D shoulder, left, elbow, wrist, knuckle;
        try
        {
            var copy = new MAvatarDescription(id, description.ZeroPosture) { Properties = description.Properties };
            skeleton.InitializeAnthropometry(copy);
            shoulder = P(MJointType.RightShoulder);
            left = P(MJointType.LeftShoulder);
            elbow = P(MJointType.RightElbow);
            wrist = P(MJointType.RightWrist);
            knuckle = P(MJointType.RightMiddleProximal);
            height = description.Properties is { } properties && properties.TryGetValue(DefaultAvatar.BodyHeightProperty, out var text)
                && double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out var h) ? h : P(MJointType.HeadTip).Y;
        }
        catch (ArgumentException e)
        {
            throw new ArgumentException($"The avatar description of '{id}' cannot be measured: {e.Message}", nameof(description), e);
        }

        var reach = new AvatarReach(
            height,
            shoulder.Y,
            Math.Abs(shoulder.X - left.X) / 2,
            Vector3D.Distance(shoulder, elbow) + Vector3D.Distance(elbow, wrist) + Vector3D.Distance(wrist, knuckle),
            CrouchShoulderRatio * height,
            CrouchForwardRatio * height);
        return reach.IsPlausible(out var problem) ? reach : throw new ArgumentException($"The avatar description of '{id}' gives {problem}", nameof(description));
    }

    /// <summary>Whether the proportions describe a person.</summary>
    /// <param name="problem">When not, what is implausible; otherwise empty.</param>
    /// <returns>True when every value is finite and plausible.</returns>
    public bool IsPlausible(out string problem)
    {
        var ok = BodyHeight >= 0.5 && BodyHeight <= 3
            && ShoulderHeight > 0.2 * BodyHeight && ShoulderHeight < BodyHeight
            && ShoulderHalfWidth >= 0 && ShoulderHalfWidth < 0.5 * BodyHeight
            && ArmReach > 0.05 && ArmReach < BodyHeight
            && CrouchShoulderHeight > 0 && CrouchShoulderHeight <= ShoulderHeight
            && CrouchForward >= 0 && CrouchForward < 0.5 * BodyHeight;
        problem = ok ? "" : $"implausible proportions: body height {Invariant.Number(BodyHeight)} m, shoulders at {Invariant.Number(ShoulderHeight)} m and {Invariant.Number(ShoulderHalfWidth)} m from the midline, arm reach {Invariant.Number(ArmReach)} m, squatting shoulder height {Invariant.Number(CrouchShoulderHeight)} m and {Invariant.Number(CrouchForward)} m forward.";
        return ok;
    }
}
