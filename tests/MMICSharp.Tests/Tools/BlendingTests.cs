using MMICSharp.Common;
using MMICSharp.Common.Tools;
using MMICSharp.Tests.Math;
using MMIStandard;

namespace MMICSharp.Tests.Tools;

public class BlendingTests
{
    private const string Id = "blend";
    private const int RootTranslation = 0;
    private const int S1L5Translation = 14;
    private const int LeftElbowRotation = 53;
    private const int RightKneeRotation = 246;

    private static (IntermediateSkeleton Skeleton, MAvatarPostureValues From, MAvatarPostureValues To) Setup()
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(DefaultAvatar.Create(Id));
        var from = skeleton.GetCurrentPostureValues(Id);
        from.PostureData![RootTranslation] = 1.0;
        from.PostureData[S1L5Translation] = 0.02;

        var to = from.Copy();
        to.PostureData![RootTranslation] = 3.0;
        to.PostureData[RootTranslation + 2] = -2.0;
        to.PostureData[S1L5Translation] = 0.06;
        Write(to.PostureData, LeftElbowRotation, MQuaternionExtensions.FromEuler(new MVector3(0, 0, 60)));
        Write(to.PostureData, RightKneeRotation, MQuaternionExtensions.FromEuler(new MVector3(-80, 0, 0)));
        return (skeleton, from, to);
    }

    private static void Write(List<double> data, int index, MQuaternion q)
    {
        data[index] = q.W;
        data[index + 1] = q.X;
        data[index + 2] = q.Y;
        data[index + 3] = q.Z;
    }

    private static MQuaternion Read(List<double> data, int index) => new(data[index + 1], data[index + 2], data[index + 3], data[index]);

    [Theory]
    [InlineData(true)]
    [InlineData(false)]
    public void Weight_zero_and_one_give_the_end_postures(bool rootTransform)
    {
        var (skeleton, from, to) = Setup();
        var atOne = Blending.PerformBlend(skeleton, from, to, 1f, rootTransform);
        Assert.Equal(to.PostureData!, atOne.PostureData!);
        var atZero = Blending.PerformBlend(skeleton, from, to, 0f, rootTransform);
        // At weight 0 the root translation is from's only when it is blended; otherwise it, like every translation
        // below the root, comes from "to". Rotations are from's.
        var zero = atZero.PostureData!;
        var fromData = from.PostureData!;
        Assert.Equal((rootTransform ? fromData : to.PostureData!).Take(3), zero.Take(3));
        Assert.Equal(to.PostureData![S1L5Translation], zero[S1L5Translation]);
        Assert.Equal(fromData.Skip(LeftElbowRotation).Take(4), zero.Skip(LeftElbowRotation).Take(4));
        Assert.Equal(fromData.Skip(RightKneeRotation).Take(4), zero.Skip(RightKneeRotation).Take(4));
    }

    [Fact]
    public void Halfway_slerps_rotations_and_lerps_the_root()
    {
        var (skeleton, from, to) = Setup();
        var fromCopy = from.PostureData!.ToList();
        var toCopy = to.PostureData!.ToList();
        var half = Blending.PerformBlend(skeleton, from, to, 0.5f, true).PostureData!;

        MathAssert.Near(30, MQuaternionExtensions.Angle(MQuaternionExtensions.Identity(), Read(half, LeftElbowRotation)), 1e-6);
        MathAssert.Near(MQuaternionExtensions.FromEuler(new MVector3(0, 0, 30)), Read(half, LeftElbowRotation), 1e-9);
        MathAssert.Near(MQuaternionExtensions.FromEuler(new MVector3(-40, 0, 0)), Read(half, RightKneeRotation), 1e-9);
        Assert.Equal([2.0, 0, -1], half.Take(3));
        // MOSIM takes translations below the root from "to".
        Assert.Equal(0.06, half[S1L5Translation]);
        Assert.Equal(fromCopy, from.PostureData!);
        Assert.Equal(toCopy, to.PostureData!);
        // The skeleton is left in the blended posture.
        Assert.Equal(half, skeleton.GetCurrentPostureValues(Id).PostureData!);
    }

    [Fact]
    public void Without_root_transform_the_root_translation_comes_from_to()
    {
        var (skeleton, from, to) = Setup();
        var half = Blending.PerformBlend(skeleton, from, to, 0.5f, false).PostureData!;
        Assert.Equal([3.0, 0, -2], half.Take(3));
        MathAssert.Near(MQuaternionExtensions.FromEuler(new MVector3(0, 0, 30)), Read(half, LeftElbowRotation), 1e-9);
    }

    [Fact]
    public void Null_mask_blends_rotations_and_every_translation()
    {
        var (skeleton, from, to) = Setup();
        var half = Blending.PerformBlend(skeleton, from, to, 0.5f, blendingMask: null).PostureData!;
        MathAssert.Near(MQuaternionExtensions.FromEuler(new MVector3(0, 0, 30)), Read(half, LeftElbowRotation), 1e-9);
        Assert.Equal(2.0, half[RootTranslation], 12);
        Assert.Equal(0.04, half[S1L5Translation], 12);
    }

    [Fact]
    public void Left_arm_mask_moves_only_the_left_arm()
    {
        var (skeleton, from, to) = Setup();
        var result = Blending.PerformBlend(skeleton, from, to, 1f, BlendingMask.LeftArmRotations).PostureData!;
        MathAssert.Near(MQuaternionExtensions.FromEuler(new MVector3(0, 0, 60)), Read(result, LeftElbowRotation), 1e-12);
        Assert.Equal(from.PostureData!.Skip(RightKneeRotation).Take(4), result.Skip(RightKneeRotation).Take(4));
        Assert.Equal(from.PostureData!.Take(3), result.Take(3));
        Assert.Equal(from.PostureData![S1L5Translation], result[S1L5Translation]);
    }

    [Fact]
    public void Mask_rotation_weight_scales_the_blend()
    {
        var (skeleton, from, to) = Setup();
        var mask = BlendingMask.All;
        mask[MJointType.LeftElbow] = new BlendProperty(1, 0.25f);
        var result = Blending.PerformBlend(skeleton, from, to, 1f, mask).PostureData!;
        MathAssert.Near(MQuaternionExtensions.FromEuler(new MVector3(0, 0, 15)), Read(result, LeftElbowRotation), 1e-9);
        MathAssert.Near(MQuaternionExtensions.FromEuler(new MVector3(-80, 0, 0)), Read(result, RightKneeRotation), 1e-12);
        Assert.Equal(to.PostureData!.Take(3), result.Take(3));
    }

    [Fact]
    public void Root_transform_only_and_none_masks()
    {
        var (skeleton, from, to) = Setup();
        var rootOnly = Blending.PerformBlend(skeleton, from, to, 1f, BlendingMask.RootTransformOnly).PostureData!;
        Assert.Equal(to.PostureData!.Take(7), rootOnly.Take(7));
        Assert.Equal(from.PostureData!.Skip(7), rootOnly.Skip(7));
        var none = Blending.PerformBlend(skeleton, from, to, 1f, BlendingMask.None).PostureData!;
        Assert.Equal(from.PostureData!, none);
    }

    [Fact]
    public void Masks_cover_every_joint_type_and_are_fresh_copies()
    {
        var masks = new[]
        {
            BlendingMask.LeftArmRotations, BlendingMask.RightArmRotations, BlendingMask.UpperBodyRotations, BlendingMask.LowerBodyRotations,
            BlendingMask.LeftLegRotations, BlendingMask.RightLegRotations, BlendingMask.RotationsOnly, BlendingMask.PositionsOnly,
            BlendingMask.RootTransformAndRotations, BlendingMask.LocalRotationsOnly, BlendingMask.LocalPositionsOnly, BlendingMask.None,
            BlendingMask.All, BlendingMask.RootTransformOnly,
        };
        foreach (var mask in masks)
        {
            Assert.Equal(Enum.GetValues<MJointType>().Length, mask.Count);
        }

        Assert.Equal(1f, BlendingMask.LeftArmRotations[MJointType.LeftThumbTip].RotationWeight);
        Assert.Equal(0f, BlendingMask.LeftArmRotations[MJointType.RightWrist].RotationWeight);
        Assert.Equal(1f, BlendingMask.UpperBodyRotations[MJointType.RightLittleDistal].RotationWeight);
        Assert.Equal(0f, BlendingMask.UpperBodyRotations[MJointType.LeftKnee].RotationWeight);
        Assert.Equal(1f, BlendingMask.LowerBodyRotations[MJointType.PelvisCentre].RotationWeight);
        Assert.Equal(0f, BlendingMask.LocalRotationsOnly[MJointType.Root].RotationWeight);
        Assert.Equal(1f, BlendingMask.RootTransformAndRotations[MJointType.Root].PositionWeight);
        Assert.Equal(0f, BlendingMask.RootTransformAndRotations[MJointType.HeadJoint].PositionWeight);
        BlendingMask.All[MJointType.Root].RotationWeight = 0;
        Assert.Equal(1f, BlendingMask.All[MJointType.Root].RotationWeight);
    }

    [Theory]
    [InlineData(0.0)]
    [InlineData(1.0)]
    [InlineData(0.5)]
    [InlineData(0.25)]
    public void Joint_weights_give_the_blend_property_result_bit_for_bit(double weight)
    {
        var (skeleton, from, to) = Setup();
        var factors = new Dictionary<MJointType, double> { [MJointType.Root] = 0.5, [MJointType.LeftElbow] = 0.25, [MJointType.RightKnee] = 0, [MJointType.S1L5Joint] = 0.75 };
        var properties = factors.ToDictionary(p => p.Key, p => new BlendProperty((float)p.Value, (float)p.Value));

        var numeric = Blending.PerformBlend(skeleton, from, to, weight, factors).PostureData!;
        var masked = Blending.PerformBlend(skeleton, from, to, (float)weight, properties).PostureData!;

        Assert.Equal(masked, numeric);
    }

    [Fact]
    public void Joint_weights_scale_rotation_and_translation_and_missing_joints_follow_fully()
    {
        var (skeleton, from, to) = Setup();
        var factors = new Dictionary<MJointType, double> { [MJointType.LeftElbow] = 0.5, [MJointType.RightKnee] = 0, [MJointType.Root] = 0.5 };
        var result = Blending.PerformBlend(skeleton, from, to, 1.0, factors).PostureData!;

        MathAssert.Near(MQuaternionExtensions.FromEuler(new MVector3(0, 0, 30)), Read(result, LeftElbowRotation), 1e-9);
        Assert.Equal(from.PostureData!.Skip(RightKneeRotation).Take(4), result.Skip(RightKneeRotation).Take(4));
        Assert.Equal([2.0, 0, -1], result.Take(3));
        // S1L5 is not in the map, so it follows the blend fully.
        Assert.Equal(to.PostureData![S1L5Translation], result[S1L5Translation]);
    }

    [Fact]
    public void Null_joint_weights_blend_everything_like_a_null_mask()
    {
        var (skeleton, from, to) = Setup();
        var numeric = Blending.PerformBlend(skeleton, from, to, 0.5, null).PostureData!;
        var masked = Blending.PerformBlend(skeleton, from, to, 0.5f, blendingMask: null).PostureData!;
        Assert.Equal(masked, numeric);
    }

    [Theory]
    [InlineData(double.NaN, 1.0)]
    [InlineData(double.PositiveInfinity, 1.0)]
    [InlineData(0.5, double.NaN)]
    [InlineData(0.5, double.NegativeInfinity)]
    [InlineData(1e300, 1.0)]
    public void Non_finite_weights_or_factors_are_refused(double weight, double factor)
    {
        var (skeleton, from, to) = Setup();
        var error = Assert.Throws<ArgumentException>(() => Blending.PerformBlend(skeleton, from, to, weight, new Dictionary<MJointType, double> { [MJointType.LeftElbow] = factor }));
        Assert.Contains("finite", error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void Null_arguments_are_rejected()
    {
        var (skeleton, from, to) = Setup();
        Assert.Throws<ArgumentException>(() => Blending.PerformBlend(null!, from, to, 0.5f, true));
        Assert.Throws<ArgumentException>(() => Blending.PerformBlend(skeleton, null!, to, 0.5f, true));
        Assert.Throws<ArgumentException>(() => Blending.PerformBlend(skeleton, from, null!, 0.5f, blendingMask: null));
        Assert.Throws<ArgumentException>(() => Blending.PerformBlend(skeleton, from, new MAvatarPostureValues(Id, [1, 2]), 0.5f, true));
    }
}
