using MMICSharp.Common;
using MMIStandard;
using NodAndShakeMMU;

namespace PaperListings.Tests;

public class NodAndShakeListingTests
{
    [Fact]
    public void The_listing_initialises_and_steps_on_the_default_avatar()
    {
        var mmu = new NodeAndShakeMMUImpl();
        var avatar = IntermediateSkeleton.GenerateFromDescriptionFile("listing");

        Assert.True(mmu.Initialize(avatar, new Dictionary<string, string>(StringComparer.Ordinal)).Successful);
        var neck = mmu.InitialNeckRotationForTest;
        Assert.Equal(1.0, neck.W, 12);

        var posture = mmu.SkeletonAccess.GetCurrentPostureValues("listing");
        var state = new MSimulationState(posture, posture);
        Assert.True(mmu.AssignInstruction(new MInstruction("i1", "NodAndShake", "Pose/Nod"), state).Successful);
        var result = mmu.DoStep(1 / 30.0, state);

        Assert.Same(posture, result.Posture);
        Assert.Empty(result.Events!);
    }

    [Fact]
    public void The_listing_helper_survives_parallel_vectors_without_NaN()
    {
        var rotation = NodeAndShakeMMUImpl.FromToRotationForTest(new MVector3(0, 0, 1), new MVector3(0, 0, 2));
        Assert.False(double.IsNaN(rotation.W + rotation.X + rotation.Y + rotation.Z));
        Assert.Equal(1.0, Math.Abs(rotation.W), 9);
    }
}
