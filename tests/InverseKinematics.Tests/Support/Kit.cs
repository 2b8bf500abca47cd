using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;

namespace InverseKinematics.Tests.Support;

/// <summary>Builds MOSIM-shaped requests and measures postures with MMICSharp's IntermediateSkeleton (not the solver's
/// own forward kinematics).</summary>
internal static class Kit
{
    /// <summary>A constraint exactly as MOSIM's MMUs build it (ConstraintManager): a new GUID, a joint constraint whose
    /// geometry constraint has ParentObjectID "" and ParentToConstraint = world position and world IS rotation.</summary>
    public static MConstraint MosimConstraint(MJointType joint, Vector3D position, QuaternionD rotation) => new(Guid.NewGuid().ToString())
    {
        JointConstraint = new MJointConstraint(joint)
        {
            GeometryConstraint = new MGeometryConstraint(string.Empty)
            {
                ParentToConstraint = new MTransform(Guid.NewGuid().ToString(), position.ToMVector3(), rotation.ToMQuaternion()),
            },
        },
    };

    /// <summary>Global position of a joint of <paramref name="posture"/> (metres).</summary>
    public static Vector3D Position(IntermediateSkeleton skeleton, MAvatarPostureValues posture, MJointType joint)
    {
        skeleton.SetChannelData(posture);
        return Vector3D.From(skeleton.GetGlobalJointPosition(posture.AvatarID, joint));
    }

    /// <summary>Global rotation of a joint of <paramref name="posture"/>.</summary>
    public static QuaternionD Rotation(IntermediateSkeleton skeleton, MAvatarPostureValues posture, MJointType joint)
    {
        skeleton.SetChannelData(posture);
        return QuaternionD.From(skeleton.GetGlobalJointRotation(posture.AvatarID, joint));
    }

    /// <summary>Angle between two rotations in degrees.</summary>
    public static double Degrees(QuaternionD a, QuaternionD b) => QuaternionD.AngleRadians(a, b) * 180 / Math.PI;

    /// <summary>Indices of the PostureData values whose bits differ.</summary>
    public static List<int> ChangedValues(MAvatarPostureValues before, MAvatarPostureValues after)
    {
        Assert.Equal(before.PostureData.Count, after.PostureData.Count);
        var changed = new List<int>();
        for (var i = 0; i < before.PostureData.Count; i++)
        {
            if (BitConverter.DoubleToInt64Bits(before.PostureData[i]) != BitConverter.DoubleToInt64Bits(after.PostureData[i]))
            {
                changed.Add(i);
            }
        }

        return changed;
    }

    /// <summary>The PostureData index range [start, end) of a joint in the avatar's layout (depth-first order).</summary>
    public static (int Start, int End) Values(MAvatarDescription description, MJointType joint)
    {
        // The default joint list is already in depth-first order, so list order is PostureData order (mmi-wire.md B.1).
        var start = 0;
        foreach (var j in description.ZeroPosture.Joints)
        {
            var count = j.Channels?.Count ?? 0;
            if (j.Type == joint)
            {
                return (start, start + count);
            }

            start += count;
        }

        throw new ArgumentException($"No joint {joint}.", nameof(joint));
    }

    /// <summary>The set of joints whose values differ between two postures.</summary>
    public static HashSet<MJointType> ChangedJoints(MAvatarDescription description, MAvatarPostureValues before, MAvatarPostureValues after)
    {
        var changed = ChangedValues(before, after);
        var joints = new HashSet<MJointType>();
        foreach (var j in description.ZeroPosture.Joints)
        {
            var (start, end) = Values(description, j.Type);
            if (changed.Any(i => i >= start && i < end))
            {
                joints.Add(j.Type);
            }
        }

        return joints;
    }

    /// <summary>A copy of a posture with some values set.</summary>
    public static MAvatarPostureValues With(MAvatarPostureValues posture, params (int Index, double Value)[] values)
    {
        var data = new List<double>(posture.PostureData);
        foreach (var (index, value) in values)
        {
            data[index] = value;
        }

        return new MAvatarPostureValues(posture.AvatarID, data);
    }

    /// <summary>A posture in which every finger joint and both thumbs are curled a little (random but fixed), so that
    /// "preserved bit for bit" is tested on values that are not the zero posture's.</summary>
    public static MAvatarPostureValues WithCurledFingers(MAvatarDescription description, MAvatarPostureValues posture, int seed)
    {
        var random = new Random(seed);
        var data = new List<double>(posture.PostureData);
        foreach (var joint in description.ZeroPosture.Joints)
        {
            var name = joint.Type.ToString();
            if (!(name.Contains("Thumb", StringComparison.Ordinal) || name.Contains("Index", StringComparison.Ordinal) || name.Contains("Middle", StringComparison.Ordinal)
                || name.Contains("Ring", StringComparison.Ordinal) || name.Contains("Little", StringComparison.Ordinal)) || (joint.Channels?.Count ?? 0) == 0)
            {
                continue;
            }

            var (_, end) = Values(description, joint.Type);
            var q = QuaternionD.FromAxisAngleRadians(new Vector3D(random.NextDouble(), random.NextDouble(), random.NextDouble()), random.NextDouble());
            data[end - 4] = q.W;
            data[end - 3] = q.X;
            data[end - 2] = q.Y;
            data[end - 1] = q.Z;
        }

        return new MAvatarPostureValues(posture.AvatarID, data);
    }
}
