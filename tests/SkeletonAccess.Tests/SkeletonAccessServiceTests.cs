using MMICSharp.Common;
using MMIServices.SkeletonAccess;
using MMIStandard;

namespace SkeletonAccess.Tests;

public class SkeletonAccessServiceTests
{
    private static readonly MJointType[] Bent =
        [MJointType.PelvisCentre, MJointType.S1L5Joint, MJointType.LeftShoulder, MJointType.LeftElbow, MJointType.RightShoulder,
         MJointType.RightElbow, MJointType.RightWrist, MJointType.RightIndexProximal, MJointType.LeftKnee, MJointType.C4C5Joint];

    /// <summary>A posture with bent joints and a moved root, built on a plain skeleton.</summary>
    private static MAvatarPostureValues Posture(string avatarId, double height, int seed)
    {
        var random = new Random(seed);
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(DefaultAvatar.Create(avatarId, height));
        foreach (var joint in Bent)
        {
            var euler = new MVector3((random.NextDouble() * 80) - 40, (random.NextDouble() * 80) - 40, (random.NextDouble() * 80) - 40);
            skeleton.SetLocalJointRotation(avatarId, joint, MQuaternionExtensions.FromEuler(euler));
        }

        var values = skeleton.GetCurrentPostureValues(avatarId);
        values.PostureData![0] = random.NextDouble();
        values.PostureData[2] = -random.NextDouble();
        return values;
    }

    /// <summary>Structural equality of Thrift answers; lists (which compare by reference) element by element.</summary>
    private static bool Same(object expected, object actual) => expected is System.Collections.IList list && actual is System.Collections.IList other
        ? list.Count == other.Count && list.Cast<object>().Zip(other.Cast<object>()).All(pair => pair.First.Equals(pair.Second))
        : expected.Equals(actual);

    /// <summary>Runs one scripted sequence of MSkeletonAccess calls and records every answer.</summary>
    private static List<object> Script(MSkeletonAccess.Iface access, string avatarId, double height, int seed)
    {
        var answers = new List<object>();
        access.InitializeAnthropometry(DefaultAvatar.Create(avatarId, height));
        answers.Add(access.GetCurrentPostureValues(avatarId));
        access.SetChannelData(Posture(avatarId, height, seed));
        answers.Add(access.GetCurrentGlobalPosture(avatarId));
        answers.Add(access.GetCurrentLocalPosture(avatarId));
        answers.Add(access.GetCurrentPostureValues(avatarId));
        answers.Add(access.GetCurrentPostureValuesPartial(avatarId, [MJointType.RightElbow, MJointType.LeftKnee, MJointType.Root]));
        answers.Add(access.GetCurrentJointPositions(avatarId));
        answers.Add(access.GetRootPosition(avatarId));
        answers.Add(access.GetRootRotation(avatarId));
        foreach (var joint in new[] { MJointType.RightWrist, MJointType.LeftElbow, MJointType.HeadJoint, MJointType.RightIndexTip })
        {
            answers.Add(access.GetGlobalJointPosition(avatarId, joint));
            answers.Add(access.GetGlobalJointRotation(avatarId, joint));
            answers.Add(access.GetLocalJointPosition(avatarId, joint));
            answers.Add(access.GetLocalJointRotation(avatarId, joint));
        }

        access.SetGlobalJointRotation(avatarId, MJointType.RightWrist, MQuaternionExtensions.FromEuler(new MVector3(10, 20, 30)));
        access.SetGlobalJointPosition(avatarId, MJointType.LeftWrist, new MVector3(-0.3, 1.1, 0.4));
        access.SetLocalJointRotation(avatarId, MJointType.C4C5Joint, MQuaternionExtensions.FromEuler(new MVector3(0, 25, 0)));
        access.SetLocalJointPosition(avatarId, MJointType.S1L5Joint, new MVector3(0, 0.01, 0));
        answers.Add(access.GetCurrentGlobalPosture(avatarId));
        access.SetRootPosition(avatarId, new MVector3(1, 0, 2));
        access.SetRootRotation(avatarId, MQuaternionExtensions.FromEuler(new MVector3(0, 90, 0)));
        answers.Add(access.RecomputeCurrentPostureValues(avatarId));
        answers.Add(access.GetCurrentJointPositions(avatarId));
        access.SetAnimatedJoints(avatarId, [MJointType.RightShoulder, MJointType.RightElbow]);
        access.SetChannelData(new MAvatarPostureValues(avatarId, [.. Enumerable.Repeat(0.0, 7), 0.9, 0.1, 0.3, 0.1]));
        answers.Add(access.GetCurrentGlobalPosture(avatarId));
        answers.Add(access.GetAvatarDescription(avatarId));
        return answers;
    }

    [Theory]
    [InlineData("short", 1.5, 1)]
    [InlineData("tall", 2.0, 2)]
    public void The_service_answers_what_the_in_process_skeleton_answers(string avatarId, double height, int seed)
    {
        var expected = Script(new IntermediateSkeleton(), avatarId, height, seed);
        var actual = Script(new SkeletonAccessService(), avatarId, height, seed);

        Assert.Equal(expected.Count, actual.Count);
        for (var i = 0; i < expected.Count; i++)
        {
            Assert.True(Same(expected[i], actual[i]), $"Answer {i} ({expected[i].GetType().Name}) differs: {actual[i]} instead of {expected[i]}.");
        }
    }

    [Fact]
    public void Avatars_keep_their_own_state()
    {
        var service = new SkeletonAccessService();
        service.InitializeAnthropometry(DefaultAvatar.Create("a", 1.6));
        service.InitializeAnthropometry(DefaultAvatar.Create("b", 1.9));
        var posture = Posture("a", 1.6, 3);
        service.SetChannelData(posture);

        Assert.Equal(posture.PostureData, service.GetCurrentPostureValues("a").PostureData);
        var zero = new IntermediateSkeleton();
        zero.InitializeAnthropometry(DefaultAvatar.Create("b", 1.9));
        Assert.Equal(zero.GetCurrentJointPositions("b"), service.GetCurrentJointPositions("b"));
        Assert.Equal(["a", "b"], service.AvatarIds.Order(StringComparer.Ordinal), StringComparer.Ordinal);
    }

    [Fact]
    public void Unknown_or_missing_avatars_are_refused_with_the_id()
    {
        var service = new SkeletonAccessService();
        service.InitializeAnthropometry(DefaultAvatar.Create("known"));

        var error = Assert.Throws<ArgumentException>(() => service.GetCurrentPostureValues("ghost"));
        Assert.Contains("'ghost'", error.Message, StringComparison.Ordinal);
        Assert.Contains("InitializeAnthropometry", error.Message, StringComparison.Ordinal);
        Assert.Throws<ArgumentException>(() => service.SetChannelData(new MAvatarPostureValues("ghost", [])));
        Assert.Throws<ArgumentException>(() => service.SetLocalJointRotation("ghost", MJointType.RightElbow, MQuaternionExtensions.Identity()));
        Assert.Throws<ArgumentException>(() => service.GetGlobalJointPosition(null!, MJointType.RightElbow));
        Assert.Throws<ArgumentException>(() => service.GetRootPosition(string.Empty));
        Assert.Throws<ArgumentException>(() => service.InitializeAnthropometry(null!));
        Assert.Throws<ArgumentException>(() => service.InitializeAnthropometry(new MAvatarDescription(string.Empty, new MAvatarPosture(string.Empty, []))));
    }

    [Fact]
    public void Non_finite_and_degenerate_input_is_refused_and_changes_nothing()
    {
        var service = new SkeletonAccessService();
        service.InitializeAnthropometry(DefaultAvatar.Create("a"));
        var before = service.GetCurrentGlobalPosture("a");

        var bad = service.GetCurrentPostureValues("a");
        bad.PostureData![40] = double.NaN;
        var error = Assert.Throws<ArgumentException>(() => service.SetChannelData(bad));
        Assert.Contains("index 40", error.Message, StringComparison.Ordinal);
        Assert.Throws<ArgumentException>(() => service.SetChannelData(null!));
        Assert.Throws<ArgumentException>(() => service.SetChannelData(new MAvatarPostureValues("a", null!)));
        Assert.Throws<ArgumentException>(() => service.SetChannelData(new MAvatarPostureValues("a", [1, 2, 3])));
        Assert.Throws<ArgumentException>(() => service.SetRootPosition("a", new MVector3(double.PositiveInfinity, 0, 0)));
        Assert.Throws<ArgumentException>(() => service.SetGlobalJointRotation("a", MJointType.RightWrist, new MQuaternion(0, 0, 0, 0)));
        Assert.Throws<ArgumentException>(() => service.SetLocalJointRotation("a", MJointType.RightWrist, new MQuaternion(double.NaN, 0, 0, 1)));
        Assert.Throws<ArgumentException>(() => service.SetLocalJointPosition("a", MJointType.RightWrist, null!));
        Assert.Throws<ArgumentException>(() => service.GetGlobalJointPosition("a", MJointType.Undefined));
        Assert.Throws<ArgumentException>(() => service.SetAnimatedJoints("a", null!));

        var nanOffset = DefaultAvatar.Create("c");
        nanOffset.ZeroPosture.Joints[5].Position = new MVector3(0, double.NaN, 0);
        Assert.Throws<ArgumentException>(() => service.InitializeAnthropometry(nanOffset));
        Assert.DoesNotContain("c", service.AvatarIds, StringComparer.Ordinal);

        Assert.Equal(before, service.GetCurrentGlobalPosture("a"));
    }

    [Fact]
    public async Task Concurrent_callers_on_many_avatars_get_the_answers_of_a_lone_caller()
    {
        const int Avatars = 8;
        var service = new SkeletonAccessService();
        var expected = new List<object>[Avatars];
        for (var i = 0; i < Avatars; i++)
        {
            expected[i] = Script(new IntermediateSkeleton(), "avatar-" + i, 1.5 + (i * 0.06), i);
        }

        var tasks = Enumerable.Range(0, Avatars).Select(i => Task.Run(() =>
        {
            List<object> last = [];
            for (var round = 0; round < 20; round++)
            {
                last = Script(service, "avatar-" + i, 1.5 + (i * 0.06), i);
            }

            return last;
        }));
        var actual = await Task.WhenAll(tasks);

        for (var i = 0; i < Avatars; i++)
        {
            Assert.Equal(expected[i].Count, actual[i].Count);
            Assert.All(expected[i].Zip(actual[i]), pair => Assert.True(Same(pair.First, pair.Second)));
        }
    }

    [Fact]
    public void Description_status_dispose_and_restart()
    {
        var service = new SkeletonAccessService("skeleton-1");
        Assert.Equal("remoteSkeletonAccess", service.GetDescription().Name);
        Assert.Equal("skeleton-1", service.GetDescription().ID);
        Assert.Equal("C#", service.GetDescription().Language);
        Assert.True(service.Setup(DefaultAvatar.Create("x"), []).Successful);
        Assert.Empty(service.Consume([]));

        service.InitializeAnthropometry(DefaultAvatar.Create("a"));
        service.InitializeAnthropometry(DefaultAvatar.Create("b"));
        Assert.Equal("2", service.GetStatus()["Avatars"]);
        Assert.Equal("True", service.GetStatus()["Running"]);

        Assert.True(service.Dispose(null!).Successful);
        Assert.True(service.Dispose(new Dictionary<string, string>(StringComparer.Ordinal) { ["AvatarID"] = "a" }).Successful);
        Assert.Throws<ArgumentException>(() => service.GetRootPosition("a"));
        var refused = service.Dispose(new Dictionary<string, string>(StringComparer.Ordinal) { ["AvatarID"] = "a" });
        Assert.False(refused.Successful);
        Assert.Contains("'a'", refused.LogData[0], StringComparison.Ordinal);

        Assert.True(service.Restart([]).Successful);
        Assert.Empty(service.AvatarIds);
        Assert.Equal("0", service.GetStatus()["Avatars"]);
    }

    [Fact]
    public void Mosim_rounding_is_passed_to_every_avatar()
    {
        var rounded = new SkeletonAccessService(roundTranslationsToSingle: true);
        var reference = new IntermediateSkeleton { RoundTranslationsToSingle = true };
        foreach (var access in new MSkeletonAccess.Iface[] { rounded, reference })
        {
            access.InitializeAnthropometry(DefaultAvatar.Create("r"));
            var values = access.GetCurrentPostureValues("r");
            values.PostureData![0] = 0.1;
            access.SetChannelData(values);
        }

        Assert.Equal((double)0.1f, rounded.GetCurrentPostureValues("r").PostureData![0]);
        Assert.Equal(reference.GetCurrentJointPositions("r"), rounded.GetCurrentJointPositions("r"));
    }
}
