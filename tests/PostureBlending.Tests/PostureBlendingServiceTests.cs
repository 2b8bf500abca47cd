using MMICSharp.Common;
using MMICSharp.Common.Tools;
using MMIServices.PostureBlending;
using MMIStandard;

namespace PostureBlending.Tests;

public class PostureBlendingServiceTests
{
    private const string AvatarId = "worker";

    private static readonly Dictionary<MJointType, double> ArmMask = new()
    {
        [MJointType.Root] = 0.5,
        [MJointType.RightShoulder] = 1,
        [MJointType.RightElbow] = 0.75,
        [MJointType.LeftKnee] = 0,
        [MJointType.S1L5Joint] = 0.25,
    };

    /// <summary>Two postures of a real avatar: bent joints, moved and turned root, a spine translation.</summary>
    private static (MAvatarPostureValues Start, MAvatarPostureValues Target) Postures(string avatarId = AvatarId, double height = 1.8)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(DefaultAvatar.Create(avatarId, height));
        skeleton.SetLocalJointRotation(avatarId, MJointType.RightElbow, MQuaternionExtensions.FromEuler(new MVector3(0, 0, 20)));
        skeleton.SetLocalJointRotation(avatarId, MJointType.LeftKnee, MQuaternionExtensions.FromEuler(new MVector3(-10, 0, 0)));
        var start = skeleton.GetCurrentPostureValues(avatarId);
        start.PostureData![0] = 0.4;

        skeleton.SetLocalJointRotation(avatarId, MJointType.RightElbow, MQuaternionExtensions.FromEuler(new MVector3(0, 30, 95)));
        skeleton.SetLocalJointRotation(avatarId, MJointType.RightShoulder, MQuaternionExtensions.FromEuler(new MVector3(40, 0, -30)));
        skeleton.SetLocalJointRotation(avatarId, MJointType.LeftKnee, MQuaternionExtensions.FromEuler(new MVector3(-70, 0, 0)));
        skeleton.SetLocalJointRotation(avatarId, MJointType.Root, MQuaternionExtensions.FromEuler(new MVector3(0, 90, 0)));
        skeleton.SetLocalJointPosition(avatarId, MJointType.S1L5Joint, new MVector3(0, 0.03, 0.01));
        var target = skeleton.GetCurrentPostureValues(avatarId);
        target.PostureData![0] = 1.4;
        target.PostureData[2] = -0.6;
        return (start, target);
    }

    private static IntermediateSkeleton SkeletonOf(string avatarId)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(DefaultAvatar.Create(avatarId, 1.8));
        return skeleton;
    }

    /// <summary>What an MMU gets from MMICSharp's Blending in-process, on a skeleton of the avatar's real description.</summary>
    private static MAvatarPostureValues InProcess(MAvatarPostureValues start, MAvatarPostureValues target, double weight, Dictionary<MJointType, double>? mask) =>
        Blending.PerformBlend(SkeletonOf(start.AvatarID), start, target, weight, mask);

    [Theory]
    [InlineData(0.0, false)]
    [InlineData(1.0, false)]
    [InlineData(0.5, false)]
    [InlineData(0.0, true)]
    [InlineData(1.0, true)]
    [InlineData(0.5, true)]
    [InlineData(0.3, true)]
    public void Blend_equals_the_in_process_blend_bit_for_bit(double weight, bool masked)
    {
        var (start, target) = Postures();
        var mask = masked ? ArmMask : null;
        var service = new PostureBlendingService();

        var answer = service.Blend(start, target, weight, mask!, null!);

        Assert.Equal(AvatarId, answer.AvatarID);
        Assert.Equal(InProcess(start, target, weight, mask).PostureData, answer.PostureData);
    }

    [Theory]
    [InlineData(0.0)]
    [InlineData(1.0)]
    [InlineData(0.5)]
    [InlineData(0.25)]
    public void Blend_equals_the_blend_property_mask_of_an_mmu_for_single_precision_weights(double weight)
    {
        var (start, target) = Postures();
        var properties = ArmMask.ToDictionary(p => p.Key, p => new BlendProperty((float)p.Value, (float)p.Value));

        var answer = new PostureBlendingService().Blend(start, target, weight, ArmMask, null!);

        Assert.Equal(Blending.PerformBlend(SkeletonOf(AvatarId), start, target, (float)weight, properties).PostureData, answer.PostureData);
        var unmasked = new PostureBlendingService().Blend(start, target, weight, null!, null!);
        Assert.Equal(Blending.PerformBlend(SkeletonOf(AvatarId), start, target, (float)weight, blendingMask: null).PostureData, unmasked.PostureData);
    }

    [Fact]
    public void The_root_is_lerped_and_weights_zero_and_one_give_the_inputs()
    {
        var (start, target) = Postures();
        var service = new PostureBlendingService();

        Assert.Equal(start.PostureData, service.Blend(start, target, 0, null!, null!).PostureData);
        Assert.Equal(target.PostureData, service.Blend(start, target, 1, null!, null!).PostureData);
        var half = service.Blend(start, target, 0.5, null!, null!).PostureData!;
        Assert.Equal(0.9, half[0], 12);
        Assert.Equal(-0.3, half[2], 12);
        var quarterRoot = service.Blend(start, target, 1, new Dictionary<MJointType, double> { [MJointType.Root] = 0.25 }, null!).PostureData!;
        Assert.Equal(0.65, quarterRoot[0], 12);
        // A mask of zeros keeps the start posture.
        var none = Enum.GetValues<MJointType>().ToDictionary(t => t, _ => 0.0);
        Assert.Equal(start.PostureData, service.Blend(start, target, 0.7, none, null!).PostureData);
    }

    [Fact]
    public void The_inputs_are_not_changed()
    {
        var (start, target) = Postures();
        var startCopy = start.PostureData!.ToList();
        var targetCopy = target.PostureData!.ToList();
        new PostureBlendingService().Blend(start, target, 0.5, ArmMask, null!);
        Assert.Equal(startCopy, start.PostureData);
        Assert.Equal(targetCopy, target.PostureData);
        Assert.Equal(AvatarId, start.AvatarID);
    }

    [Fact]
    public void BlendMany_is_one_blend_per_weight()
    {
        var (start, target) = Postures();
        var service = new PostureBlendingService();
        List<double> weights = [0, 0.1, 0.5, 0.5, 0.9, 1, 1.25, -0.2];

        var many = service.BlendMany(start, target, weights, ArmMask, null!);

        Assert.Equal(weights.Count, many.Count);
        for (var i = 0; i < weights.Count; i++)
        {
            Assert.Equal(service.Blend(start, target, weights[i], ArmMask, null!).PostureData, many[i].PostureData);
            Assert.Equal(AvatarId, many[i].AvatarID);
        }

        Assert.Empty(service.BlendMany(start, target, [], null!, null!));
    }

    [Fact]
    public void The_stored_mask_door_blends_like_the_per_call_mask()
    {
        var (start, target) = Postures();
        var service = new PostureBlendingService();
        MBlendingService.Iface older = service;

        Assert.Equal(service.Blend(start, target, 0.5, null!, null!).PostureData, older.Blend(start, target, 0.5).PostureData);
        Assert.True(older.SetBlendingMask(ArmMask, AvatarId).Successful);
        Assert.Equal(InProcess(start, target, 0.5, ArmMask).PostureData, older.Blend(start, target, 0.5).PostureData);

        // The mask is the avatar's own, and a copy.
        var (otherStart, otherTarget) = Postures("other");
        Assert.Equal(InProcess(otherStart, otherTarget, 0.5, null).PostureData, older.Blend(otherStart, otherTarget, 0.5).PostureData);
        var changing = new Dictionary<MJointType, double>(ArmMask);
        older.SetBlendingMask(changing, AvatarId);
        changing[MJointType.RightElbow] = 0;
        Assert.Equal(InProcess(start, target, 0.5, ArmMask).PostureData, older.Blend(start, target, 0.5).PostureData);

        Assert.True(older.SetBlendingMask(null!, AvatarId).Successful);
        Assert.Equal(InProcess(start, target, 0.5, null).PostureData, older.Blend(start, target, 0.5).PostureData);
    }

    [Fact]
    public void Any_avatar_is_blended_without_setup_and_setup_gives_another_layout()
    {
        var service = new PostureBlendingService();
        var (shortStart, shortTarget) = Postures("short", 1.5);
        Assert.Equal(InProcess(shortStart, shortTarget, 0.4, ArmMask).PostureData, service.Blend(shortStart, shortTarget, 0.4, ArmMask, null!).PostureData);

        // An avatar whose skeleton is only a root and a pelvis: 14 values per posture.
        var small = new MAvatarDescription("small", new MAvatarPosture("small", ISDescription.GetDefaultJointList().Take(2).ToList()));
        var start = new MAvatarPostureValues("small", [0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]);
        var turn = MQuaternionExtensions.FromEuler(new MVector3(0, 60, 0));
        var target = new MAvatarPostureValues("small", [2, 0, 0, turn.W, turn.X, turn.Y, turn.Z, 0, 0, 0, 1, 0, 0, 0]);
        Assert.Throws<ArgumentException>(() => service.Blend(start, target, 0.5, null!, null!));

        Assert.True(service.Setup(small, null!).Successful);
        var half = service.Blend(start, target, 0.5, null!, null!).PostureData!;
        Assert.Equal(1.0, half[0], 12);
        Assert.Equal(30, MQuaternionExtensions.Angle(MQuaternionExtensions.Identity(), new MQuaternion(half[4], half[5], half[6], half[3])), 6);

        Assert.True(service.Dispose(new Dictionary<string, string>(StringComparer.Ordinal) { ["AvatarID"] = "small" }).Successful);
        Assert.Throws<ArgumentException>(() => service.Blend(start, target, 0.5, null!, null!));
    }

    [Fact]
    public void Bad_input_is_refused_with_a_reason()
    {
        var (start, target) = Postures();
        var service = new PostureBlendingService();

        AssertRefused(() => service.Blend(null!, target, 0.5, null!, null!), "startPosture is null");
        AssertRefused(() => service.Blend(start, new MAvatarPostureValues(AvatarId, null!), 0.5, null!, null!), "no PostureData");
        var (otherStart, _) = Postures("other");
        AssertRefused(() => service.Blend(otherStart, target, 0.5, null!, null!), "two postures of one avatar");
        AssertRefused(() => service.Blend(start, new MAvatarPostureValues(AvatarId, target.PostureData!.Take(200).ToList()), 0.5, null!, null!), "same length");
        AssertRefused(
            () => service.Blend(new MAvatarPostureValues(AvatarId, [.. start.PostureData!, 0]), new MAvatarPostureValues(AvatarId, [.. target.PostureData!, 0]), 0.5, null!, null!),
            "259 PostureData values");
        var nan = new MAvatarPostureValues(AvatarId, [.. target.PostureData!]);
        nan.PostureData[100] = double.NaN;
        AssertRefused(() => service.Blend(start, nan, 0.5, null!, null!), "index 100");
        AssertRefused(() => service.Blend(start, target, double.NaN, null!, null!), "weight");
        AssertRefused(() => service.Blend(start, target, 0.5, new Dictionary<MJointType, double> { [MJointType.RightElbow] = double.PositiveInfinity }, null!), "RightElbow");
        var partial = new MAvatarPostureValues(AvatarId, [.. target.PostureData!]) { PartialJointList = [MJointType.RightElbow] };
        AssertRefused(() => service.Blend(start, partial, 0.5, null!, null!), "partial posture");
        AssertRefused(() => service.BlendMany(start, target, null!, null!, null!), "weights is null");
        AssertRefused(() => service.BlendMany(start, target, [0.5, double.NaN], null!, null!), "weights[1]");
        AssertRefused(() => ((MBlendingService.Iface)service).Blend(start, target, double.NegativeInfinity), "weight");

        var maskRefusal = service.SetBlendingMask(new Dictionary<MJointType, double> { [MJointType.Root] = double.NaN }, AvatarId);
        Assert.False(maskRefusal.Successful);
        Assert.Contains("Root", maskRefusal.LogData[0], StringComparison.Ordinal);
        Assert.False(service.SetBlendingMask(ArmMask, null!).Successful);
        Assert.False(service.Setup(null!, null!).Successful);
        var broken = service.Setup(new MAvatarDescription("broken", new MAvatarPosture("broken", [])), null!);
        Assert.False(broken.Successful);
        Assert.Contains("'broken'", broken.LogData[0], StringComparison.Ordinal);
    }

    private static void AssertRefused(Action call, string expected)
    {
        var error = Assert.ThrowsAny<ArgumentException>(call);
        Assert.Contains(expected, error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public async Task Concurrent_blends_answer_what_single_blends_answer()
    {
        var service = new PostureBlendingService();
        var (start, target) = Postures();
        var weights = Enumerable.Range(0, 32).Select(i => i / 31.0).ToArray();
        var expected = weights.Select(w => InProcess(start, target, w, ArmMask).PostureData).ToArray();

        var answers = await Task.WhenAll(weights.Select((w, i) => Task.Run(() =>
        {
            List<double>? last = null;
            for (var round = 0; round < 10; round++)
            {
                last = service.Blend(start, target, w, ArmMask, null!).PostureData;
            }

            return last!;
        })));

        for (var i = 0; i < weights.Length; i++)
        {
            Assert.Equal(expected[i], answers[i]);
        }
    }

    [Fact]
    public void Description_and_status()
    {
        var service = new PostureBlendingService("blend-1");
        var description = service.GetDescription();
        Assert.Equal("postureBlendingService", description.Name);
        Assert.Equal("blend-1", description.ID);
        service.SetBlendingMask(ArmMask, AvatarId);
        Assert.Equal("1", service.GetStatus()["StoredMasks"]);
        Assert.True(service.Restart(null!).Successful);
        Assert.Equal("0", service.GetStatus()["StoredMasks"]);
        Assert.Empty(service.Consume(null!));
    }
}
