using System.Globalization;
using MMICSharp.Common;
using MMIStandard;
using MMUs.NodAndShake;

namespace NodAndShake.Tests;

public class ParameterTests
{
    /// <summary>True when the instruction makes the head nod (pitch moves), false when it shakes (yaw moves).</summary>
    private static bool Nods(Kit kit, params (string Key, string Value)[] properties)
    {
        kit.Assign(kit.ZeroPosture, properties);
        var angles = kit.Run(kit.ZeroPosture, 0.01).Select(f => kit.HeadAngles(f.Result.Posture)).ToList();
        var pitch = angles.Max(a => Math.Abs(a.Nod));
        var yaw = angles.Max(a => Math.Abs(a.Shake));
        Assert.True((pitch > 5) ^ (yaw > 5), $"expected exactly one gesture, got pitch {pitch} and yaw {yaw}");
        return pitch > 5;
    }

    [Fact]
    public void Response_1_nods()
    {
        Assert.True(Nods(new Kit(), ("Response", "1")));
    }

    [Theory]
    [InlineData("0")]
    [InlineData("true")]
    [InlineData("yes")]
    [InlineData("")]
    [InlineData("2")]
    [InlineData(" 1")]
    [InlineData("1.0")]
    public void Any_other_Response_shakes(string value)
    {
        Assert.False(Nods(new Kit(), ("Response", value)));
    }

    [Fact]
    public void A_missing_Response_takes_the_documented_default()
    {
        Assert.False(NodAndShakeMMU.DefaultResponse);
        Assert.False(Nods(new Kit()));
    }

    [Fact]
    public void AngularVelocity_is_read_in_invariant_culture_whatever_the_host_culture()
    {
        var saved = CultureInfo.CurrentCulture;
        try
        {
            CultureInfo.CurrentCulture = new CultureInfo("de-DE");
            var kit = new Kit();
            kit.Assign(kit.ZeroPosture, ("Response", "1"), ("AngularVelocity", "62.5"));
            Assert.Equal(Kit.EndFrame(80 / 62.5, 0.01), kit.Run(kit.ZeroPosture, 0.01).Count);
        }
        finally
        {
            CultureInfo.CurrentCulture = saved;
        }
    }

    [Theory]
    [InlineData("AngularVelocity", "fast")]
    [InlineData("AngularVelocity", "0")]
    [InlineData("AngularVelocity", "-90")]
    [InlineData("AngularVelocity", "NaN")]
    [InlineData("AngularVelocity", "Infinity")]
    [InlineData("AngularVelocity", "90,5")]
    [InlineData("Shakes", "0")]
    [InlineData("Shakes", "101")]
    [InlineData("Shakes", "1.5")]
    [InlineData("Shakes", "two")]
    public void Unusable_numbers_are_refused_by_CheckPrerequisites_and_AssignInstruction(string key, string value)
    {
        var kit = new Kit();
        var instruction = Kit.Instruction(("Response", "1"), (key, value));

        var check = kit.Mmu.CheckPrerequisites(instruction);
        Assert.False(check.Successful);
        Assert.Contains(key, string.Join(" ", check.LogData));

        var assign = kit.Mmu.AssignInstruction(instruction, Kit.State(kit.ZeroPosture));
        Assert.False(assign.Successful);
        Assert.Contains(key, string.Join(" ", assign.LogData));

        // Nothing was started.
        Assert.Empty(kit.Mmu.DoStep(0.1, Kit.State(kit.ZeroPosture)).Events);
    }

    [Fact]
    public void CheckPrerequisites_accepts_a_usable_instruction_and_says_what_it_will_do()
    {
        var kit = new Kit();
        var nod = kit.Mmu.CheckPrerequisites(Kit.Instruction(("Response", "1")));
        Assert.True(nod.Successful);
        Assert.StartsWith("nod", Assert.Single(nod.LogData));

        var missing = kit.Mmu.CheckPrerequisites(Kit.Instruction());
        Assert.True(missing.Successful);
        Assert.Contains(missing.LogData, l => l.StartsWith("warning", StringComparison.Ordinal) && l.Contains("Response", StringComparison.Ordinal));
        Assert.Contains(missing.LogData, l => l.StartsWith("shake", StringComparison.Ordinal));

        var odd = kit.Mmu.CheckPrerequisites(Kit.Instruction(("Response", "yes")));
        Assert.True(odd.Successful);
        Assert.Contains(odd.LogData, l => l.Contains("\"yes\"", StringComparison.Ordinal));
    }

    [Fact]
    public void Nothing_works_before_Initialize()
    {
        var mmu = new NodAndShakeMMU();
        Assert.False(mmu.CheckPrerequisites(Kit.Instruction(("Response", "1"))).Successful);
        var kit = new Kit();
        Assert.False(mmu.AssignInstruction(Kit.Instruction(("Response", "1")), Kit.State(kit.ZeroPosture)).Successful);
        Assert.Empty(mmu.GetBoundaryConstraints(Kit.Instruction()));
    }

    [Fact]
    public void Initialize_refuses_an_avatar_without_the_neck_joint()
    {
        var avatar = DefaultAvatar.Create("no-neck");
        var neck = avatar.ZeroPosture.Joints.Single(j => j.Type == MJointType.C4C5Joint);
        neck.Type = MJointType.Undefined;
        var response = new NodAndShakeMMU().Initialize(avatar, []);
        Assert.False(response.Successful);
        Assert.Contains("C4C5Joint", string.Join(" ", response.LogData));
    }

    [Fact]
    public void A_failed_Initialize_leaves_the_MMU_uninitialised()
    {
        var kit = new Kit();
        var avatar = DefaultAvatar.Create("no-neck");
        avatar.ZeroPosture.Joints.Single(j => j.Type == MJointType.C4C5Joint).Type = MJointType.Undefined;
        Assert.False(kit.Mmu.Initialize(avatar, []).Successful);
        Assert.False(kit.Mmu.CheckPrerequisites(Kit.Instruction(("Response", "1"))).Successful);
        Assert.Empty(kit.Mmu.GetBoundaryConstraints(Kit.Instruction()));
    }

    [Theory]
    [InlineData("true", true)]
    [InlineData("True", true)]
    [InlineData("1", true)]
    [InlineData("false", false)]
    [InlineData("0", false)]
    public void InverseLogic_comes_from_the_Initialize_properties(string value, bool expected)
    {
        var kit = new Kit(new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = value });
        Assert.Equal(expected, kit.Mmu.InverseLogic);
        Assert.Equal(!expected, Nods(kit, ("Response", "1")));
    }

    [Fact]
    public void InverseLogic_defaults_to_false_and_an_unreadable_value_fails_Initialize()
    {
        Assert.False(new Kit().Mmu.InverseLogic);
        var response = new NodAndShakeMMU().Initialize(DefaultAvatar.Create("x"), new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "maybe" });
        Assert.False(response.Successful);
        Assert.Contains("maybe", string.Join(" ", response.LogData));
    }

    [Theory]
    [InlineData("Setup")]
    [InlineData("Consume")]
    [InlineData("consume")]
    public void Setup_and_Consume_through_ExecuteFunction_set_inverseLogic(string function)
    {
        var kit = new Kit();
        var answer = kit.Mmu.ExecuteFunction(function, new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "true" });
        Assert.Equal("true", answer["Successful"]);
        Assert.Equal("true", answer["inverseLogic"]);
        Assert.True(kit.Mmu.InverseLogic);
        Assert.False(Nods(kit, ("Response", "1")));

        answer = kit.Mmu.ExecuteFunction(function, new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "0" });
        Assert.Equal("false", answer["inverseLogic"]);
        Assert.True(Nods(kit, ("Response", "1")));
    }

    [Fact]
    public void Consume_without_the_key_reports_the_setting_and_a_bad_value_changes_nothing()
    {
        var kit = new Kit(new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "true" });
        var query = kit.Mmu.ExecuteFunction("Consume", new Dictionary<string, string>(StringComparer.Ordinal) { ["unrelated"] = "x" });
        Assert.Equal("true", query["Successful"]);
        Assert.Equal("true", query["inverseLogic"]);

        var bad = kit.Mmu.ExecuteFunction("Setup", new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "sometimes" });
        Assert.Equal("false", bad["Successful"]);
        Assert.Contains("sometimes", bad["Error"]);
        Assert.True(kit.Mmu.InverseLogic);

        var unknown = kit.Mmu.ExecuteFunction("Dance", []);
        Assert.Equal("false", unknown["Successful"]);
        Assert.Contains("Dance", unknown["Error"]);
    }

    [Fact]
    public void A_later_Initialize_without_the_key_keeps_the_persistent_setting()
    {
        var kit = new Kit();
        kit.Mmu.ExecuteFunction("Setup", new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "true" });
        Assert.True(kit.Mmu.Initialize(kit.Avatar, []).Successful);
        Assert.True(kit.Mmu.InverseLogic);
    }

    [Fact]
    public void A_running_instruction_keeps_its_gesture_when_the_setting_changes()
    {
        var kit = new Kit();
        kit.Assign(kit.ZeroPosture, ("Response", "1"));
        kit.Mmu.DoStep(0.01, Kit.State(kit.ZeroPosture));
        kit.Mmu.ExecuteFunction("Setup", new Dictionary<string, string>(StringComparer.Ordinal) { ["inverseLogic"] = "true" });
        var angles = kit.Run(kit.ZeroPosture, 0.01).Select(f => kit.HeadAngles(f.Result.Posture)).ToList();
        Assert.True(angles.Max(a => Math.Abs(a.Nod)) > 25);
        Assert.True(angles.Max(a => Math.Abs(a.Shake)) < 0.5);
    }
}
