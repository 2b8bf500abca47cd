using MMICSharp.Common.Numerics;
using MMIStandard;

namespace MMIServices.InverseKinematics.Solving;

/// <summary>Shape of an <see cref="IKTranslationRegion"/>.</summary>
public enum IKRegionShape
{
    /// <summary>An axis-aligned box (MTranslationConstraintType.BOX).</summary>
    Box = 0,

    /// <summary>An axis-aligned ellipsoid inscribed in the box (MTranslationConstraintType.ELLIPSOID).</summary>
    Ellipsoid = 1,
}

/// <summary>
/// Where a joint may be, as offsets from the goal's frame along the frame's axes (metres); MGeometryConstraint's
/// TranslationConstraint. A bound may be infinite (that axis is free); Min must not exceed Max.
/// </summary>
/// <param name="Shape">Box or ellipsoid.</param>
/// <param name="MinX">Lowest offset along the frame's X axis (metres).</param>
/// <param name="MaxX">Highest offset along X (metres).</param>
/// <param name="MinY">Lowest offset along Y (metres).</param>
/// <param name="MaxY">Highest offset along Y (metres).</param>
/// <param name="MinZ">Lowest offset along Z (metres).</param>
/// <param name="MaxZ">Highest offset along Z (metres).</param>
public sealed record IKTranslationRegion(IKRegionShape Shape, double MinX, double MaxX, double MinY, double MaxY, double MinZ, double MaxZ);

/// <summary>
/// Which rotations a joint may have relative to the goal's frame, as ranges of Unity Euler angles in <b>degrees</b>
/// (rotation = Y·X·Z, as <c>MQuaternionExtensions.FromEuler</c>); MGeometryConstraint's RotationConstraint. Angles are
/// compared in (−180, 180]; a range 360° wide or more leaves that axis free.
/// </summary>
/// <param name="MinX">Lowest pitch (degrees).</param>
/// <param name="MaxX">Highest pitch (degrees).</param>
/// <param name="MinY">Lowest yaw (degrees).</param>
/// <param name="MaxY">Highest yaw (degrees).</param>
/// <param name="MinZ">Lowest roll (degrees).</param>
/// <param name="MaxZ">Highest roll (degrees).</param>
public sealed record IKRotationRegion(double MinX, double MaxX, double MinY, double MaxY, double MinZ, double MaxZ);

/// <summary>
/// One target for the solver, in world coordinates (metres, Unity frame): where a joint should be and/or how it should
/// be turned. The goal's frame (<see cref="FramePosition"/>, <see cref="FrameRotation"/>) is the target itself, or the
/// origin of the regions when they are given. This is the solver's form of an <c>MJointConstraint</c> whose geometry
/// constraint has been resolved against the scene.
/// </summary>
/// <remarks>Joints: <see cref="MJointType.LeftWrist"/>, <see cref="MJointType.RightWrist"/>,
/// <see cref="MJointType.LeftAnkle"/>, <see cref="MJointType.RightAnkle"/>, <see cref="MJointType.LeftBall"/> and
/// <see cref="MJointType.RightBall"/> (both meaning the ankle, as MOSIM's co-simulation sends them),
/// <see cref="MJointType.PelvisCentre"/>, <see cref="MJointType.HeadJoint"/> and <see cref="MJointType.Root"/>.</remarks>
public sealed record IKGoal
{
    /// <summary>A goal on <paramref name="joint"/> with nothing constrained yet; set the properties.</summary>
    /// <param name="joint">The joint.</param>
    public IKGoal(MJointType joint)
    {
        Joint = joint;
    }

    /// <summary>The constrained joint.</summary>
    public MJointType Joint { get; init; }

    /// <summary>Origin of the goal's frame: the target position (metres, world). Default (0, 0, 0).</summary>
    public Vector3D FramePosition { get; init; } = Vector3D.Zero;

    /// <summary>Orientation of the goal's frame: the target global rotation of the joint (an intermediate-skeleton
    /// global joint rotation, as <c>GetGlobalJointRotation</c> gives it). Default identity.</summary>
    public QuaternionD FrameRotation { get; init; } = QuaternionD.Identity;

    /// <summary>Whether the joint's position is constrained (to <see cref="FramePosition"/> or <see cref="TranslationRegion"/>).</summary>
    public bool ConstrainsPosition { get; init; }

    /// <summary>Whether the joint's rotation is constrained (to <see cref="FrameRotation"/> or <see cref="RotationRegion"/>).</summary>
    public bool ConstrainsRotation { get; init; }

    /// <summary>Where in the frame the joint may be; null = exactly at the frame's origin.</summary>
    public IKTranslationRegion? TranslationRegion { get; init; }

    /// <summary>Which rotations relative to the frame the joint may have; null = exactly the frame's rotation.</summary>
    public IKRotationRegion? RotationRegion { get; init; }

    /// <summary>Priority in [0, 1] when goals conflict: 1 (the default) = must be met; below 1 = gives way to musts and
    /// to heavier goals (0 = a hint).</summary>
    public double Weight { get; init; } = 1;

    /// <summary>An optional label reported back in <see cref="IKGoalResult"/> (the MConstraint ID on the service path).</summary>
    public string? Label { get; init; }

    /// <summary>A goal for position and rotation.</summary>
    /// <param name="joint">The joint.</param>
    /// <param name="position">Target position (metres, world).</param>
    /// <param name="rotation">Target global rotation.</param>
    /// <param name="weight">Priority in [0, 1]; default 1 (must).</param>
    /// <returns>The goal.</returns>
    public static IKGoal Pose(MJointType joint, Vector3D position, QuaternionD rotation, double weight = 1) =>
        new(joint) { FramePosition = position, FrameRotation = rotation, ConstrainsPosition = true, ConstrainsRotation = true, Weight = weight };

    /// <summary>A goal for the position only; the solver chooses the rotation.</summary>
    /// <param name="joint">The joint.</param>
    /// <param name="position">Target position (metres, world).</param>
    /// <param name="weight">Priority in [0, 1]; default 1 (must).</param>
    /// <returns>The goal.</returns>
    public static IKGoal Position(MJointType joint, Vector3D position, double weight = 1) =>
        new(joint) { FramePosition = position, ConstrainsPosition = true, Weight = weight };

    /// <summary>A goal for the rotation only; the joint stays where it is unless something else moves it.</summary>
    /// <param name="joint">The joint.</param>
    /// <param name="rotation">Target global rotation.</param>
    /// <param name="weight">Priority in [0, 1]; default 1 (must).</param>
    /// <returns>The goal.</returns>
    public static IKGoal Rotation(MJointType joint, QuaternionD rotation, double weight = 1) =>
        new(joint) { FrameRotation = rotation, ConstrainsRotation = true, Weight = weight };
}
