using MMICSharp.Common.Numerics;
using MMIStandard;

namespace InverseKinematics.Tests.Support;

/// <summary>
/// Measures a posture the way a person's joints are described (the tests' own definitions, from the zero posture: a
/// T-pose facing +Z with palms down, in which elbow flexion brings the forearm forward and the knee bends backward), so
/// that motion can be judged against human ranges without using the solver's internals.
/// </summary>
internal static class Anatomy
{
    private static readonly Vector3D Forward = Vector3D.UnitZ;
    private static readonly Vector3D Down = new(0, -1, 0);

    /// <summary>Angles of one arm, degrees.</summary>
    public sealed record ArmAngles(double ElbowFlexion, double ElbowBendsForward, double HingeOffPlane, double ForearmTwist, double WristFlexion, double WristDeviation, double UpperArmBehind);

    /// <summary>Angles of one leg, degrees (knee forward offset in metres).</summary>
    public sealed record LegAngles(double KneeFlexion, double KneeForward, double AnklePlantarflexion, double AnkleInversion);

    public static ArmAngles Arm(HumanReach body, MAvatarPostureValues posture, bool left)
    {
        var sk = body.Skeleton;
        var (shoulderType, elbowType, wristType) = left
            ? (MJointType.LeftShoulder, MJointType.LeftElbow, MJointType.LeftWrist)
            : (MJointType.RightShoulder, MJointType.RightElbow, MJointType.RightWrist);
        var zeroShoulder = body.Rotation(shoulderType);
        var zeroWrist = body.Rotation(wristType);
        var forearm0 = (body.Position(wristType) - body.Position(elbowType)).Normalized();
        var hinge0 = Vector3D.Cross(forearm0, Forward).Normalized();

        var s = Kit.Position(sk, posture, shoulderType);
        var e = Kit.Position(sk, posture, elbowType);
        var w = Kit.Position(sk, posture, wristType);
        var shoulderRotation = Kit.Rotation(sk, posture, shoulderType);
        var wristRotation = Kit.Rotation(sk, posture, wristType);
        var upper = (e - s).Normalized();
        var forearm = (w - e).Normalized();
        var flexion = Math.Acos(Math.Clamp(Vector3D.Dot(upper, forearm), -1, 1));

        // The hinge rides with the humerus; the forearm must bend about it, towards the upper arm's front.
        var carry = shoulderRotation * zeroShoulder.Conjugate;
        var hinge = carry * hinge0;
        var front = carry * Forward;
        var bend = Vector3D.Dot(forearm - (upper * Vector3D.Dot(forearm, upper)), front);

        // The hand in neutral rides with the forearm (no pronation, straight wrist); measure the rest.
        var neutral = QuaternionD.Align(forearm0, hinge0, forearm, hinge) * zeroWrist;
        var relative = wristRotation * neutral.Conjugate;
        var twist = TwistAngle(relative, forearm, out var swing);
        var rv = RotationVector(swing);
        var palm = neutral * (zeroWrist.Conjugate * Down);
        var thumb = neutral * (zeroWrist.Conjugate * Forward);
        var wristFlexion = Vector3D.Dot(rv, Vector3D.Cross(forearm, palm).Normalized());
        var wristDeviation = Vector3D.Dot(rv, Vector3D.Cross(forearm, thumb).Normalized());
        return new ArmAngles(Deg(flexion), bend, Deg(Math.Asin(Math.Clamp(Math.Abs(Vector3D.Dot(forearm, hinge)), 0, 1))), Deg(twist), Deg(wristFlexion), Deg(wristDeviation),
            Deg(Math.Asin(Math.Clamp(-upper.Z, -1, 1))));
    }

    public static LegAngles Leg(HumanReach body, MAvatarPostureValues posture, bool left)
    {
        var sk = body.Skeleton;
        var (hipType, kneeType, ankleType) = left
            ? (MJointType.LeftHip, MJointType.LeftKnee, MJointType.LeftAnkle)
            : (MJointType.RightHip, MJointType.RightKnee, MJointType.RightAnkle);
        var zeroAnkle = body.Rotation(ankleType);
        var zeroHip = body.Rotation(hipType);
        var shank0 = (body.Position(ankleType) - body.Position(kneeType)).Normalized();
        var hinge0 = Vector3D.Cross(shank0, -Forward).Normalized();
        var h = Kit.Position(sk, posture, hipType);
        var k = Kit.Position(sk, posture, kneeType);
        var a = Kit.Position(sk, posture, ankleType);
        var thigh = (k - h).Normalized();
        var shank = (a - k).Normalized();
        var flexion = Math.Acos(Math.Clamp(Vector3D.Dot(thigh, shank), -1, 1));
        var carry = Kit.Rotation(sk, posture, hipType) * zeroHip.Conjugate;
        var line = (a - h).Normalized();
        var kneeOffset = (k - h) - (line * Vector3D.Dot(k - h, line));
        var kneeForward = Vector3D.Dot(kneeOffset, carry * Forward);

        var hinge = carry * hinge0;
        var neutral = QuaternionD.Align(shank0, hinge0, shank, hinge) * zeroAnkle;
        var relative = Kit.Rotation(sk, posture, ankleType) * neutral.Conjugate;
        _ = TwistAngle(relative, shank, out var swing);
        var rv = RotationVector(swing);
        var foot0 = (body.Position(left ? MJointType.LeftBall : MJointType.RightBall) - body.Position(ankleType)).Normalized();
        var foot = neutral * (zeroAnkle.Conjugate * foot0);
        var sole = neutral * (zeroAnkle.Conjugate * Down);
        var medial = neutral * (zeroAnkle.Conjugate * new Vector3D(left ? 1 : -1, 0, 0));
        var plantar = Vector3D.Dot(rv, Vector3D.Cross(foot, sole).Normalized());
        var inversion = Vector3D.Dot(rv, Vector3D.Cross(sole, medial).Normalized());
        return new LegAngles(Deg(flexion), kneeForward, Deg(plantar), Deg(inversion));
    }

    private static double TwistAngle(QuaternionD q, Vector3D axis, out QuaternionD swing)
    {
        var along = (q.X * axis.X) + (q.Y * axis.Y) + (q.Z * axis.Z);
        var twist = new QuaternionD(axis.X * along, axis.Y * along, axis.Z * along, q.W).Normalized();
        swing = twist.Conjugate * q;
        var angle = 2 * Math.Atan2(along, q.W);
        return Math.IEEERemainder(angle, 2 * Math.PI);
    }

    private static Vector3D RotationVector(QuaternionD q)
    {
        if (q.W < 0)
        {
            q = new QuaternionD(-q.X, -q.Y, -q.Z, -q.W);
        }

        var v = new Vector3D(q.X, q.Y, q.Z);
        var sin = v.Length;
        return sin < 1e-15 ? v * 2 : v * (2 * Math.Atan2(sin, q.W) / sin);
    }

    private static double Deg(double radians) => radians * 180 / Math.PI;
}
