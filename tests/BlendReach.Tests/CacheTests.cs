using BlendReach.Testing;
using MMICSharp.Common;
using MMIStandard;
using MMUs.BlendReach;

namespace BlendReach.Tests;

/// <summary>Issue 16: the reach model of an avatar shape is built once and shared by the instances of avatars of the
/// same proportions.</summary>
public class CacheTests
{
    private static string Clips => TestAvatars.ClipsFolder;

    private static MAvatarDescription WithOffset(MAvatarDescription avatar, MJointType joint, double scale)
    {
        var moved = avatar.ZeroPosture.Joints.First(j => j.Type == joint);
        moved.Position = new MVector3(moved.Position.X * scale, moved.Position.Y * scale, moved.Position.Z * scale);
        return avatar;
    }

    [Fact]
    public void Avatars_of_the_same_proportions_share_one_model_whatever_their_ids_and_legs()
    {
        var cache = new ReachModelCache();
        var (first, cachedFirst) = cache.Get(Clips, null, IssueAvatars.IssueDefault("worker-1"));
        var (second, cachedSecond) = cache.Get(Clips, null, IssueAvatars.IssueDefault("worker-2"));
        var (longLegs, cachedLegs) = cache.Get(Clips, null, WithOffset(IssueAvatars.IssueDefault("worker-3"), MJointType.RightKnee, 1.2));
        Assert.False(cachedFirst);
        Assert.True(cachedSecond);
        Assert.True(cachedLegs);
        Assert.Same(first, second);
        Assert.Same(first, longLegs);

        var (longArm, cachedArm) = cache.Get(Clips, null, WithOffset(IssueAvatars.IssueDefault("worker-4"), MJointType.RightElbow, 1.1));
        Assert.False(cachedArm);
        Assert.NotSame(first, longArm);
        Assert.Equal((2, 2), cache.Statistics);
    }

    [Fact]
    public void Instances_report_that_they_share_the_model()
    {
        var a = BlendReachMmuTests.Initialized(DefaultAvatar.Create("cache-a", 1.62));
        var b = BlendReachMmuTests.Initialized(DefaultAvatar.Create("cache-b", 1.62));
        Assert.Same(a.Model, b.Model);
        Assert.Contains("shared with an avatar of the same proportions", b.TableReport, StringComparison.Ordinal);
    }

    [Fact]
    public void The_cache_keeps_at_most_its_capacity_and_drops_the_least_recently_used()
    {
        var cache = new ReachModelCache(capacity: 2);
        var shapes = new[] { 1.58, 1.68, 1.78 }.Select(h => DefaultAvatar.Create("a", h)).ToArray();
        cache.Get(Clips, null, shapes[0]);
        cache.Get(Clips, null, shapes[1]);
        Assert.True(cache.Get(Clips, null, shapes[0]).Cached);
        cache.Get(Clips, null, shapes[2]);
        Assert.Equal(2, cache.Count);
        Assert.True(cache.Get(Clips, null, shapes[0]).Cached);
        Assert.False(cache.Get(Clips, null, shapes[1]).Cached);
    }

    [Fact]
    public async Task Concurrent_requests_for_a_new_shape_build_it_once()
    {
        var cache = new ReachModelCache();
        using var gate = new ManualResetEventSlim();
        var tasks = Enumerable.Range(0, 6).Select(n => Task.Run(() =>
        {
            gate.Wait();
            return cache.Get(Clips, null, DefaultAvatar.Create($"a{n}", 1.66)).Model;
        })).ToArray();
        gate.Set();
        var models = await Task.WhenAll(tasks);
        Assert.All(models, m => Assert.Same(models[0], m));
        Assert.Equal(1, cache.Statistics.Misses);
    }

    [Fact]
    public void A_model_that_fails_to_build_is_not_kept()
    {
        var cache = new ReachModelCache();
        var missing = Path.Combine(Path.GetTempPath(), "no-such-clips-" + Guid.NewGuid().ToString("N"));
        Assert.ThrowsAny<IOException>(() => cache.Get(missing, null, DefaultAvatar.Create("a")));
        Assert.Equal(0, cache.Count);
    }
}
