using MMICSharp.Common;
using MMIStandard;

namespace MMICSharp.Tests.Math;

/// <summary>The call forms MOSIM MMUs use (api spec §8, §9.2), written the way the MMUs write them, so a rename or a
/// changed return type breaks this file at compile time; the values are checked against hand-derived results.</summary>
public class MosimCallFormsTests
{
    [Fact]
    public void Static_and_extension_call_forms_compile_and_agree()
    {
        var a = new MVector3(1, 0, 0);
        var b = new MVector3(0, 0, 2);

        float distance = a.Subtract(b).Magnitude();
        Assert.Equal((float)System.Math.Sqrt(5), distance);
        Assert.Equal(System.Math.Sqrt(5), MVector3Extensions.Distance(a, b), 12);
        Assert.Equal(90, MVector3Extensions.Angle(a, b), 9);
        Assert.Equal(0, MVector3Extensions.Dot(a, b));
        MathAssert.Near(new MVector3(0, -2, 0), MVector3Extensions.Cross(a, b), 0);
        MathAssert.Near(new MVector3(0.5, 0, 1), MVector3Extensions.Lerp(a, b, 0.5f), 1e-12);

        var turn = MQuaternionExtensions.FromEuler(new MVector3(0, 90, 0));
        var slerped = MQuaternionExtensions.Slerp(MQuaternionExtensions.Identity(), turn, 1f);
        double angle = MQuaternionExtensions.Angle(slerped, turn);
        Assert.Equal(0, angle, 5);
        MathAssert.Near(new MVector3(2, 0, 0), turn.Multiply(b), 1e-12);
        MathAssert.Near(MQuaternionExtensions.Identity(), MQuaternionExtensions.Inverse(turn).Multiply(turn), 1e-12);

        var transform = new MTransform("t", new MVector3(0, 1, 0), turn);
        MathAssert.Near(new MVector3(2, 1, 0), MTransformExtensions.TransformPoint(transform, b), 1e-12);
        MathAssert.Near(b, transform.InverseTransformPoint(transform.TransformPoint(b)), 1e-12);
        MTransform copy = transform.Clone();
        Assert.Equal("t", copy.ID);
    }

    [Fact]
    public void Mmu_skeleton_pattern_set_channel_data_query_modify_recompute()
    {
        // The MoveFingers/Gaze pattern: set the posture, read a local rotation, change it, recompute the values.
        MSkeletonAccess.Iface skeletonAccess = new IntermediateSkeleton();
        var description = IntermediateSkeleton.GenerateFromDescriptionFile("avatar");
        skeletonAccess.InitializeAnthropometry(description);
        var posture = skeletonAccess.GetCurrentPostureValues("avatar");
        skeletonAccess.SetChannelData(posture);

        var skeleton = (IntermediateSkeleton)skeletonAccess;
        var local = skeleton.GetLocalJointRotation("avatar", MJointType.LeftIndexMeta);
        var bent = local.Multiply(MQuaternionExtensions.FromEuler(new MVector3(0, 0, 45)));
        skeleton.SetLocalJointRotation("avatar", MJointType.LeftIndexMeta, bent);
        var result = skeleton.RecomputeCurrentPostureValues("avatar");

        Assert.Equal(bent.W, result.PostureData![83], 15);
        Assert.Equal(bent.Z, result.PostureData[86], 15);
        Assert.Equal(1.0, posture.PostureData![83]);
    }
}
