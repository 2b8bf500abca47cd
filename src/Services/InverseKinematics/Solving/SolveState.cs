using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Skeleton;

namespace MMIServices.InverseKinematics.Solving;

/// <summary>The mutable state of one solve: the pose being changed and its global transforms. One per call.</summary>
internal sealed class SolveState
{
    public SolveState(SkeletonModel model)
    {
        Model = model;
        Pose = new Pose(model.Count);
        Positions = new Vector3D[model.Count];
        Rotations = new QuaternionD[model.Count];
    }

    public SkeletonModel Model { get; }

    public Pose Pose { get; }

    /// <summary>Global joint positions (metres).</summary>
    public Vector3D[] Positions { get; }

    /// <summary>Global joint rotations.</summary>
    public QuaternionD[] Rotations { get; }

    /// <summary>Recomputes every global transform.</summary>
    public void Forward() => Model.Forward(Pose, Positions, Rotations);
}
