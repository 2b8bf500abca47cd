using MMICSharp.Common.Numerics;
namespace MMUs.BlendReach.Kinematics;

/// <summary>Mirrors poses across the avatar's midplane (x = 0 of its zero posture): the left arm does what the right
/// arm did. Works on global rotations relative to the zero posture, because the intermediate skeleton's left and right
/// joint frames are not mirror images of each other (the wrists differ), so local values cannot simply be swapped.</summary>
internal sealed class PoseMirror
{
    private readonly SkeletonModel _s;
    private readonly int[] _partner;
    private readonly Vector3D[] _gp;
    private readonly QuaternionD[] _gr;

    public PoseMirror(SkeletonModel skeleton)
    {
        _s = skeleton;
        _partner = new int[skeleton.Count];
        for (var i = 0; i < skeleton.Count; i++)
        {
            var id = skeleton.Ids[i];
            var other = id.StartsWith("Left", StringComparison.Ordinal) ? "Right" + id[4..]
                : id.StartsWith("Right", StringComparison.Ordinal) ? "Left" + id[5..] : id;
            var p = skeleton.IndexOfId(other);
            _partner[i] = p >= 0 ? p : i;
        }

        _gp = new Vector3D[skeleton.Count];
        _gr = new QuaternionD[skeleton.Count];
    }

    public Pose Mirror(Pose pose)
    {
        var s = _s;
        s.Forward(pose, _gp, _gr);
        var delta = new QuaternionD[s.Count];
        var shift = new Vector3D[s.Count];
        for (var i = 0; i < s.Count; i++)
        {
            var p = s.Parent[i];
            var frame = (p < 0 ? QuaternionD.Identity : _gr[p]) * s.OffsetRotation[i];
            delta[i] = _gr[i] * s.ZeroGlobalRotation[i].Inverse;
            shift[i] = frame * pose.Translation[i];
        }

        var result = s.NewPose();
        var gr = new QuaternionD[s.Count];
        for (var i = 0; i < s.Count; i++)
        {
            var m = _partner[i];
            var d = delta[m];
            var mirrored = new QuaternionD(d.X, -d.Y, -d.Z, d.W);
            var w = shift[m];
            var p = s.Parent[i];
            var parentRotation = p < 0 ? QuaternionD.Identity : gr[p];
            var global = (mirrored * s.ZeroGlobalRotation[i]).Normalized();
            result.Rotation[i] = s.LocalFromGlobal(i, parentRotation, global);
            gr[i] = parentRotation * s.OffsetRotation[i] * result.Rotation[i];
            result.Translation[i] = (parentRotation * s.OffsetRotation[i]).Inverse * new Vector3D(-w.X, w.Y, w.Z);
        }

        return result;
    }
}
