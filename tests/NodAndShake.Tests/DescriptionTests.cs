using MMI.Tests;
using MMICSharp.Common.Attributes;
using MMICSharp.Manifests;
using MMIPackaging;
using MMIPackaging.Manifests;
using MMIStandard;
using MMUs.NodAndShake;

namespace NodAndShake.Tests;

public class DescriptionTests
{
    private static string PackageFolder => Path.Combine(RepositoryPaths.Artifacts, "mmus", "NodAndShake");

    private static string SourceDescription => Path.Combine(PackageFolder, Manifest.FileName);

    [Fact]
    public void The_built_description_is_what_the_attributes_generate()
    {
        // No description.json is written by hand: the build writes it from the class (MMI.Build.targets).
        Assert.False(File.Exists(Path.Combine(RepositoryPaths.Root, "src", "MMUs", "NodAndShake", Manifest.FileName)));
        var generated = MMUDescriptionGenerator.FromType(typeof(NodAndShakeMMU), "NodAndShake.dll");
        Assert.Equal(Manifest.Write(generated), File.ReadAllText(SourceDescription));
    }

    [Fact]
    public void The_description_is_valid_and_says_what_the_MMU_is()
    {
        var description = Manifest.ReadMmuDescription(SourceDescription);
        var validation = ManifestValidator.Validate(description);
        Assert.True(validation.IsValid, string.Join("\n", validation.Diagnostics));
        Assert.Empty(validation.Warnings);

        Assert.Equal("mmi.net:NodAndShake/1.0", description.ID);
        Assert.Equal("C#", description.Language);
        Assert.Equal("NodAndShake.dll", description.AssemblyName);
        Assert.Equal("Pose/NodAndShake", description.MotionType);
        Assert.Equal(["start", "ready", "end", "abort"], description.Events);
        Assert.Equal(
            ["Response", "AngularVelocity", "Shakes", "inverseLogic"],
            description.Parameters.Select(p => p.Name), StringComparer.Ordinal);
        Assert.All(description.Parameters, p => Assert.False(p.Required));
        Assert.All(description.Parameters, p => Assert.Contains("Default", p.Description, StringComparison.Ordinal));
    }

    [Fact]
    public void The_built_package_opens_without_errors()
    {
        var package = MmuPackage.Open(PackageFolder);
        Assert.True(package.Validation.IsValid, string.Join("\n", package.Validation.Diagnostics));
        Assert.Empty(package.Validation.Warnings);
        Assert.Equal("NodAndShake.dll", package.AssemblyFile.RelativePath);
        Assert.Equal("mmi.net:NodAndShake/1.0", package.Description.ID);
        Assert.DoesNotContain(package.Files, f => f.RelativePath.StartsWith("MMICSharp", StringComparison.Ordinal) || f.RelativePath.StartsWith("MMIStandard", StringComparison.Ordinal));
    }

    [Fact]
    public void The_boundary_constraint_is_the_straight_neck_relative_to_its_parent()
    {
        var kit = new Kit();
        var instruction = Kit.Instruction(("Response", "1"));
        var constraint = Assert.Single(kit.Mmu.GetBoundaryConstraints(instruction));
        Assert.Equal(instruction.ID + ":end-neck", constraint.ID);
        Assert.Equal(MJointType.C4C5Joint, constraint.JointConstraint.JointType);
        Assert.Equal("end", constraint.Properties["Boundary"]);
        Assert.Equal("Local", constraint.Properties["CoordinateSystem"]);

        var neck = kit.Avatar.ZeroPosture.Joints.Single(j => j.Type == MJointType.C4C5Joint);
        var geometry = constraint.JointConstraint.GeometryConstraint;
        Assert.Equal("T1T2Joint", geometry.ParentObjectID);
        Assert.Equal(neck.Position.GetValues(), geometry.ParentToConstraint.Position.GetValues());
        Assert.Equal(neck.Rotation.GetValues(), geometry.ParentToConstraint.Rotation.GetValues());
    }

    [Fact]
    public void The_global_boundary_constraint_predicts_where_the_neck_ends()
    {
        var kit = new Kit();
        var values = new List<double>(kit.WithNeck(MQuaternionExtensions.AngleAxis(40, new MVector3(1, 1, 0))).PostureData);
        var lean = MQuaternionExtensions.AngleAxis(20, new MVector3(1, 0, 0.3));
        (values[31], values[32], values[33], values[34]) = (lean.W, lean.X, lean.Y, lean.Z);
        var input = new MAvatarPostureValues(Kit.AvatarId, values);

        var instruction = Kit.Instruction(("Response", "0"));
        var constraint = Assert.Single(kit.Mmu.GetBoundaryConstraints(instruction, Kit.State(input)));
        Assert.Equal("Global", constraint.Properties["CoordinateSystem"]);
        var target = constraint.JointConstraint.GeometryConstraint.ParentToConstraint;

        Assert.True(kit.Mmu.AssignInstruction(instruction, Kit.State(input)).Successful);
        var final = kit.Run(input, 0.05)[^1].Result.Posture;
        kit.Skeleton.SetChannelData(final);
        var position = kit.Skeleton.GetGlobalJointPosition(Kit.AvatarId, MJointType.C4C5Joint);
        var rotation = kit.Skeleton.GetGlobalJointRotation(Kit.AvatarId, MJointType.C4C5Joint);
        Assert.InRange(MVector3Extensions.Distance(position, target.Position), 0, 1e-9);
        Assert.InRange(Kit.DegreesBetween(rotation, target.Rotation), 0, 1e-6);

        // The head did move away from that pose on the way: the constraint is about the end, not the start.
        kit.Skeleton.SetChannelData(input);
        Assert.True(Kit.DegreesBetween(kit.Skeleton.GetGlobalJointRotation(Kit.AvatarId, MJointType.C4C5Joint), target.Rotation) > 30);
    }
}
