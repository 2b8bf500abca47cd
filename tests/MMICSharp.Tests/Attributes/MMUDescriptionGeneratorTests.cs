using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMIStandard;

namespace MMICSharp.Tests.Attributes;

public class MMUDescriptionGeneratorTests
{
    [MMUDescription("Jane Doe <jane@example.org>", "1.2", "TestReach", "Pose/Reach", "Arm", "Reaches.", "Reaches for things.", VendorDomain = "example.org", Vendor = "Example")]
    [MDependency("ikService", MDependencyType.Service, "IK", 1.2f, 2.0f)]
    private sealed class DescribedMMU : MMUBase
    {
        [MParameter("TargetID", "ID", "Scene object to reach for.", true)]
        [MParameter("Hand", "string", "Left or Right; defaults to Right.", false)]
        public override MBoolResponse AssignInstruction(MInstruction instruction, MSimulationState simulationState) => new(true);

        [MSimulationEvent("end", mmiConstants.MSimulationEvent_End)]
        [MSimulationEvent("ready", mmiConstants.MSimulationEvent_Ready)]
        public override MSimulationResult DoStep(double time, MSimulationState simulationState) => base.DoStep(time, simulationState);
    }

    [MMUDescription("jane@example.org", "2.0", "Nod", "Pose/Nod", "", "", "")]
    private sealed class AuthorEmailMMU : MMUBase
    {
    }

    [MMUDescription("Jane", "1.0", "Plain", "Pose/Idle", "", "", "")]
    private sealed class PlainMMU : MMUBase
    {
    }

    private sealed class UndescribedMMU : MMUBase
    {
    }

    [Fact]
    public void Attributes_become_the_description()
    {
        var description = MMUDescriptionGenerator.FromType(typeof(DescribedMMU));

        Assert.Equal("TestReach", description.Name);
        Assert.Equal("example.org:TestReach/1.2", description.ID);
        Assert.Equal("MMICSharp.Tests.dll", description.AssemblyName);
        Assert.Equal("Pose/Reach", description.MotionType);
        Assert.Equal("C#", description.Language);
        Assert.Equal("Jane Doe <jane@example.org>", description.Author);
        Assert.Equal("1.2", description.Version);
        Assert.Equal("Reaches.", description.ShortDescription);
        Assert.Equal("Reaches for things.", description.LongDescription);
        Assert.Equal("Example", description.Vendor);
        Assert.Equal("Arm", description.Properties!["SubMotionType"]);
        Assert.Equal(new[] { "TargetID", "Hand" }, description.Parameters!.Select(p => p.Name), StringComparer.Ordinal);
        Assert.True(description.Parameters![0].Required);
        Assert.Equal(new[] { "end", "ready" }, description.Events, StringComparer.Ordinal);
        var dependency = Assert.Single(description.Dependencies!);
        Assert.Equal((1, 2), (dependency.MinVersion.Major, dependency.MinVersion.Minor));
        Assert.Equal((short)2, dependency.MaxVersion.Major);
    }

    [Fact]
    public void The_description_is_the_same_every_time()
    {
        Assert.Equal(MMUDescriptionGenerator.FromType(typeof(DescribedMMU)), MMUDescriptionGenerator.FromType(typeof(DescribedMMU)));
    }

    [Fact]
    public void Ids_fall_back_to_the_authors_email_then_the_assembly_name()
    {
        Assert.Equal("jane@example.org:Nod/2.0", MMUDescriptionGenerator.FromType(typeof(AuthorEmailMMU)).ID);
        Assert.Equal("MMICSharp.Tests:Plain/1.0", MMUDescriptionGenerator.FromType(typeof(PlainMMU)).ID);
        Assert.Equal("Custom.dll", MMUDescriptionGenerator.FromType(typeof(PlainMMU), "Custom.dll").AssemblyName);
    }

    [Fact]
    public void A_class_without_the_attribute_or_not_an_MMU_is_refused_clearly()
    {
        var missing = Assert.Throws<ArgumentException>(() => MMUDescriptionGenerator.FromType(typeof(UndescribedMMU)));
        Assert.Contains("MMUDescriptionAttribute", missing.Message, StringComparison.Ordinal);
        var notMmu = Assert.Throws<ArgumentException>(() => MMUDescriptionGenerator.FromType(typeof(string)));
        Assert.Contains("not an MMU class", notMmu.Message, StringComparison.Ordinal);
    }
}
