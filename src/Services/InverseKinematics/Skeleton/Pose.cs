using MMICSharp.Common.Numerics;

namespace MMIServices.InverseKinematics.Skeleton;

/// <summary>One posture's local joint state during a solve: the animated rotation q and translation t per joint (the
/// PostureData channels) and which joints the solver changed. Owned by one call, never shared.</summary>
internal sealed class Pose
{
    public Pose(int count)
    {
        Rotation = new QuaternionD[count];
        Translation = new Vector3D[count];
        Changed = new bool[count];
        Array.Fill(Rotation, QuaternionD.Identity);
    }

    /// <summary>Local animated rotation q per joint (unit).</summary>
    public QuaternionD[] Rotation { get; }

    /// <summary>Local animated translation t per joint (metres).</summary>
    public Vector3D[] Translation { get; }

    /// <summary>Joints whose values the solver set; only these are written back.</summary>
    public bool[] Changed { get; }

    /// <summary>Sets a joint's local rotation and marks it changed.</summary>
    public void SetRotation(int joint, QuaternionD rotation)
    {
        Rotation[joint] = rotation.Normalized();
        Changed[joint] = true;
    }

    /// <summary>Sets a joint's local translation and marks it changed.</summary>
    public void SetTranslation(int joint, Vector3D translation)
    {
        Translation[joint] = translation;
        Changed[joint] = true;
    }
}
