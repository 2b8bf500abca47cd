using MMICSharp.Common;
using MMIStandard;
using MMUs.NodAndShake;

namespace NodAndShake.Tests;

/// <summary>How a host may call the MMU: with an injected skeleton service, or with postures under another avatar ID.</summary>
public class HostingTests
{
    [Fact]
    public void An_injected_skeleton_that_does_not_know_the_avatar_yet_is_initialised()
    {
        var skeleton = new IntermediateSkeleton();
        var mmu = new NodAndShakeMMU { SkeletonAccess = skeleton };
        var avatar = DefaultAvatar.Create("injected");
        Assert.True(mmu.Initialize(avatar, []).Successful);
        Assert.Same(skeleton, mmu.SkeletonAccess);
        Assert.True(skeleton.HasAvatar("injected"));
    }

    [Fact]
    public void A_posture_labelled_with_another_avatar_id_is_animated_and_keeps_its_label()
    {
        var kit = new Kit();
        var bent = kit.WithNeck(MQuaternionExtensions.AngleAxis(30, new MVector3(0, 1, 0)));
        var foreign = new MAvatarPostureValues("0", bent.PostureData);
        kit.Assign(foreign, ("Response", "1"));
        var frames = kit.Run(foreign, 0.01);

        Assert.All(frames, f => Assert.Equal("0", f.Result.Posture.AvatarID));
        Assert.Equal(Kit.EndFrame((30 + 80) / NodAndShakeMMU.DefaultAngularVelocity, 0.01), frames.Count);
    }

    [Fact]
    public void A_posture_that_is_too_short_for_the_avatar_is_refused()
    {
        var kit = new Kit();
        var cut = new MAvatarPostureValues(Kit.AvatarId, kit.ZeroPosture.PostureData.Take(40).ToList());
        var response = kit.Mmu.AssignInstruction(Kit.Instruction(("Response", "1")), Kit.State(cut));
        Assert.False(response.Successful);
        Assert.Contains("258", string.Join(" ", response.LogData));

        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        Assert.Throws<ArgumentException>(() => kit.Mmu.DoStep(0.01, Kit.State(cut)));
    }

    [Fact]
    public void Negative_or_non_finite_time_steps_count_as_zero()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        kit.Mmu.DoStep(0.1, Kit.State(kit.ZeroPosture));
        var before = kit.Mmu.CreateCheckpoint();
        foreach (var bad in new[] { -0.5, double.NaN, double.PositiveInfinity })
        {
            var result = kit.Mmu.DoStep(bad, Kit.State(kit.ZeroPosture));
            Assert.NotEmpty(result.LogData);
            Assert.Empty(result.Events);
        }

        Assert.Equal(before, kit.Mmu.CreateCheckpoint());
    }
}
