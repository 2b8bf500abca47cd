using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMIStandard;

namespace MyMmu.Tests;

/// <summary>
/// Steps the MMU in-process, the way a co-simulator does through the adapter: Initialize on the default avatar,
/// AssignInstruction, DoStep until <c>end</c>.
/// </summary>
public sealed class MyMmuMMUTests
{
    private const string AvatarId = "avatar";

    [Fact]
    public void The_neck_turns_to_the_angle_and_nothing_else_moves()
    {
        var avatar = DefaultAvatar.Create(AvatarId);
        var mmu = new MyMmuMMU();
        Assert.True(mmu.Initialize(avatar, []).Successful);

        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var zero = skeleton.GetCurrentPostureValues(AvatarId);
        var state = new MSimulationState(zero, zero) { Events = [], Constraints = [], SceneManipulations = [] };
        var instruction = new MInstruction("turn-1", "turn", "MMU_MOTION_TYPE")
        {
            Properties = new() { [MyMmuMMU.AngleParameter] = "40", [MyMmuMMU.AngularVelocityParameter] = "120" },
        };
        Assert.True(mmu.CheckPrerequisites(instruction).Successful);
        Assert.True(mmu.AssignInstruction(instruction, state).Successful);

        var events = new List<string>();
        MAvatarPostureValues last = zero;
        for (var frame = 0; frame < 300 && !events.Contains(mmiConstants.MSimulationEvent_End); frame++)
        {
            var result = mmu.DoStep(1.0 / 30, state);
            events.AddRange(result.Events.Select(e => e.Type));
            last = result.Posture;
        }

        // 40 degrees at 120 degrees per second: a third of a second.
        Assert.Equal([mmiConstants.MSimulationEvent_Start, mmiConstants.MSimulationEvent_End], events);

        skeleton.SetChannelData(last);
        var neck = skeleton.GetLocalJointRotation(AvatarId, MJointType.C4C5Joint);
        var expected = MQuaternionExtensions.AngleAxis(40, new MVector3(0, 1, 0));
        Assert.True(MQuaternionExtensions.Angle(neck, expected) < 1e-3, $"the neck is {MQuaternionExtensions.Angle(neck, expected)} degrees off");

        var neckValues = NeckValueIndices(avatar);
        for (var i = 0; i < zero.PostureData.Count; i++)
        {
            if (!neckValues.Contains(i))
            {
                Assert.True(Math.Abs(last.PostureData[i] - zero.PostureData[i]) < 1e-9, $"value {i} changed");
            }
        }
    }

    [Fact]
    public void A_checkpoint_resumes_the_turn()
    {
        var avatar = DefaultAvatar.Create(AvatarId);
        var mmu = new MyMmuMMU();
        mmu.Initialize(avatar, []);
        var zero = new IntermediateSkeleton();
        zero.InitializeAnthropometry(avatar);
        var posture = zero.GetCurrentPostureValues(AvatarId);
        var state = new MSimulationState(posture, posture) { Events = [], Constraints = [], SceneManipulations = [] };
        mmu.AssignInstruction(new MInstruction("turn-1", "turn", "MMU_MOTION_TYPE"), state);
        mmu.DoStep(0.1, state);

        var checkpoint = mmu.CreateCheckpoint();
        var next = mmu.DoStep(0.1, state).Posture.PostureData;
        Assert.True(mmu.RestoreCheckpoint(checkpoint).Successful);
        Assert.Equal(next, mmu.DoStep(0.1, state).Posture.PostureData);
    }

    [Fact]
    public void The_description_is_generated_from_the_attributes()
    {
        var description = MMUDescriptionGenerator.FromType(typeof(MyMmuMMU));
        Assert.Equal("MMU_VENDOR_DOMAIN:MyMmu/1.0", description.ID);
        Assert.Equal("MMU_MOTION_TYPE", description.MotionType);
        Assert.Contains(mmiConstants.MSimulationEvent_End, description.Events);
        Assert.Contains(description.Parameters, p => p.Name == MyMmuMMU.AngleParameter);
    }

    // Which PostureData entries belong to the neck, found by moving it in a skeleton of its own.
    private static HashSet<int> NeckValueIndices(MAvatarDescription avatar)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var before = skeleton.GetCurrentPostureValues(AvatarId).PostureData;
        skeleton.SetLocalJointRotation(AvatarId, MJointType.C4C5Joint, MQuaternionExtensions.FromEuler(new MVector3(10, 20, 30)));
        var after = skeleton.GetCurrentPostureValues(AvatarId).PostureData;
        return Enumerable.Range(0, before.Count).Where(i => before[i] != after[i]).ToHashSet();
    }
}
