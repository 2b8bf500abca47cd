using MMICSharp.Common;
using MMICSharp.Tests.Math;
using MMIStandard;

namespace MMICSharp.Tests.Skeleton;

public class IntermediateSkeletonFkTests
{
    private const double Tol = 1e-9;

    public static TheoryData<int> Cases()
    {
        var data = new TheoryData<int>();
        for (var i = 0; i < SkeletonFkVectors.CaseCount; i++)
        {
            data.Add(i);
        }

        return data;
    }

    public static TheoryData<int, bool> CasesAndModes()
    {
        var data = new TheoryData<int, bool>();
        for (var i = 0; i < SkeletonFkVectors.CaseCount; i++)
        {
            data.Add(i, false);
            data.Add(i, true);
        }

        return data;
    }

    /// <summary>The vector file follows MOSIM, which rounds translations to float when it applies PostureData. In MOSIM
    /// mode the raw case values go in; in the default double mode the test rounds them itself, so both modes must
    /// reproduce the file within 1e-9.</summary>
    private static (IntermediateSkeleton Skeleton, List<double> Applied) Posed(SkeletonFkVectors.FkCase fkCase, bool mosimRounding)
    {
        var skeleton = new IntermediateSkeleton { RoundTranslationsToSingle = mosimRounding };
        skeleton.InitializeAnthropometry(SkeletonFkVectors.Avatar());
        var rounded = SkeletonFkVectors.WithSingleTranslations(fkCase.PostureData);
        skeleton.SetChannelData(new MAvatarPostureValues(SkeletonFkVectors.AvatarId, mosimRounding ? fkCase.PostureData : rounded));
        return (skeleton, rounded);
    }

    [Fact]
    public void Vector_file_has_the_64_joint_avatar_and_four_cases()
    {
        Assert.Equal(64, SkeletonFkVectors.Avatar().ZeroPosture!.Joints!.Count);
        Assert.Equal(4, SkeletonFkVectors.CaseCount);
    }

    [Theory]
    [MemberData(nameof(CasesAndModes))]
    public void Every_joint_global_transform_matches_vector_file(int index, bool mosimRounding)
    {
        var fkCase = SkeletonFkVectors.Case(index);
        var description = SkeletonFkVectors.Avatar();
        var (skeleton, applied) = Posed(fkCase, mosimRounding);

        Assert.Equal(64, fkCase.Expected.Count);
        foreach (var joint in description.ZeroPosture!.Joints!)
        {
            var (position, rotation) = fkCase.Expected[joint.ID];
            MathAssert.Near(position, skeleton.GetGlobalJointPosition(SkeletonFkVectors.AvatarId, joint.Type), Tol, $"{fkCase.Name}: {joint.ID} position");
            MathAssert.SameRotation(rotation, skeleton.GetGlobalJointRotation(SkeletonFkVectors.AvatarId, joint.Type), Tol, $"{fkCase.Name}: {joint.ID} rotation");
        }

        // Reading the values back gives what was set: the layout is read and written the same way.
        var values = skeleton.GetCurrentPostureValues(SkeletonFkVectors.AvatarId).PostureData!;
        Assert.Equal(applied, values);
    }

    [Theory]
    [MemberData(nameof(Cases))]
    public void Global_posture_and_joint_positions_agree_with_vector_file(int index)
    {
        var fkCase = SkeletonFkVectors.Case(index);
        var (skeleton, _) = Posed(fkCase, mosimRounding: false);
        var posture = skeleton.GetCurrentGlobalPosture(SkeletonFkVectors.AvatarId);
        var positions = skeleton.GetCurrentJointPositions(SkeletonFkVectors.AvatarId);
        for (var i = 0; i < posture.Joints!.Count; i++)
        {
            var joint = posture.Joints[i];
            MathAssert.Near(fkCase.Expected[joint.ID].Position, joint.Position!, Tol, joint.ID);
            MathAssert.Near(fkCase.Expected[joint.ID].Position, positions[i], Tol, joint.ID);
            MathAssert.SameRotation(fkCase.Expected[joint.ID].Rotation, joint.Rotation!, Tol, joint.ID);
        }

        MathAssert.Near(fkCase.Expected["Root"].Position, skeleton.GetRootPosition(SkeletonFkVectors.AvatarId), Tol);
        MathAssert.SameRotation(fkCase.Expected["Root"].Rotation, skeleton.GetRootRotation(SkeletonFkVectors.AvatarId), Tol);
    }

    [Theory]
    [MemberData(nameof(Cases))]
    public void Local_posture_composes_to_the_global_posture(int index)
    {
        var fkCase = SkeletonFkVectors.Case(index);
        var (skeleton, _) = Posed(fkCase, mosimRounding: false);
        var local = skeleton.GetCurrentLocalPosture(SkeletonFkVectors.AvatarId).Joints!;
        var global = new Dictionary<string, (MVector3 P, MQuaternion R)>(StringComparer.Ordinal);
        foreach (var joint in local)
        {
            var (parentPosition, parentRotation) = joint.Parent == null ? (new MVector3(0, 0, 0), MQuaternionExtensions.Identity()) : global[joint.Parent];
            global[joint.ID] = (parentRotation.Multiply(joint.Position!).Add(parentPosition), parentRotation.Multiply(joint.Rotation!));
            MathAssert.Near(fkCase.Expected[joint.ID].Position, global[joint.ID].P, Tol, joint.ID);
            MathAssert.SameRotation(fkCase.Expected[joint.ID].Rotation, global[joint.ID].R, Tol, joint.ID);
        }
    }

    [Fact]
    public void Translation_channels_keep_double_precision()
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(SkeletonFkVectors.Avatar());
        var data = skeleton.GetCurrentPostureValues(SkeletonFkVectors.AvatarId).PostureData!;
        data[0] = 0.1;
        data[8] = -0.2;
        skeleton.SetChannelData(new MAvatarPostureValues(SkeletonFkVectors.AvatarId, data));
        var back = skeleton.GetCurrentPostureValues(SkeletonFkVectors.AvatarId).PostureData!;
        Assert.Equal(0.1, back[0]);
        Assert.Equal(-0.2, back[8]);
        Assert.Equal(0.1, skeleton.GetRootPosition(SkeletonFkVectors.AvatarId).X);

        var mosim = new IntermediateSkeleton { RoundTranslationsToSingle = true };
        mosim.InitializeAnthropometry(SkeletonFkVectors.Avatar());
        mosim.SetChannelData(new MAvatarPostureValues(SkeletonFkVectors.AvatarId, data));
        var rounded = mosim.GetCurrentPostureValues(SkeletonFkVectors.AvatarId).PostureData!;
        Assert.Equal((double)0.1f, rounded[0]);
        Assert.NotEqual(0.1, rounded[0]);
    }

    [Fact]
    public void Unrounded_doubles_differ_from_the_mosim_vectors_by_float_rounding_only()
    {
        // Documents why the MOSIM mode exists: fed the raw case values, double precision moves the root by
        // exactly the float rounding of its translation (about 1.5e-9 m for 0.1 m), more than the file's tolerance.
        var fkCase = SkeletonFkVectors.Case(1);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(SkeletonFkVectors.Avatar());
        skeleton.SetChannelData(new MAvatarPostureValues(SkeletonFkVectors.AvatarId, fkCase.PostureData));
        var root = skeleton.GetRootPosition(SkeletonFkVectors.AvatarId);
        var expected = fkCase.Expected["Root"].Position;
        Assert.True(System.Math.Abs(root.X - expected.X) > 1e-9);
        Assert.Equal((double)(float)fkCase.PostureData[0], expected.X);
    }
}
