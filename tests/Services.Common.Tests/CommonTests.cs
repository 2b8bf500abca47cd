using MMIServices.Common;
using MMIStandard;

namespace Services.Common.Tests;

public class CommonTests
{
    private sealed class Probe : ServiceBase
    {
        public Probe(string? id)
            : base("probeService", id)
        {
        }

        public int Resets { get; private set; }

        public static MBoolResponse Refuse(string reason) => Refusal(reason);

        protected override void AddStatus(Dictionary<string, string> status) => status["Extra"] = "1";

        protected override void Reset() => Resets++;
    }

    [Fact]
    public void The_base_gives_name_id_status_and_lifecycle_defaults()
    {
        var probe = new Probe("p-1");
        var description = probe.GetDescription();
        Assert.Equal("probeService", description.Name);
        Assert.Equal("p-1", description.ID);
        Assert.Equal("C#", description.Language);
        Assert.Empty(description.Addresses);
        Assert.Equal("True", probe.GetStatus()["Running"]);
        Assert.Equal("1", probe.GetStatus()["Extra"]);
        Assert.True(probe.Setup(null!, null!).Successful);
        Assert.Empty(probe.Consume(null!));
        Assert.True(probe.Dispose(null!).Successful);
        Assert.True(probe.Restart(null!).Successful);
        Assert.Equal(1, probe.Resets);
        var refusal = Probe.Refuse("why");
        Assert.False(refusal.Successful);
        Assert.Equal(["why"], refusal.LogData);
    }

    [Fact]
    public void Without_an_id_each_service_gets_its_own_guid()
    {
        var a = new Probe(null).Id;
        var b = new Probe(string.Empty).Id;
        Assert.True(Guid.TryParse(a, out _));
        Assert.False(string.Equals(a, b, StringComparison.Ordinal));
    }

    [Fact]
    public void Require_names_the_argument_and_the_offending_value()
    {
        Assert.Contains("v is null", Assert.Throws<ArgumentException>(() => Require.FiniteVector(null, "v")).Message, StringComparison.Ordinal);
        Assert.Contains("NaN", Assert.Throws<ArgumentException>(() => Require.FiniteVector(new MVector3(0, double.NaN, 0), "v")).Message, StringComparison.Ordinal);
        Assert.Contains("zero length", Assert.Throws<ArgumentException>(() => Require.Rotation(new MQuaternion(0, 0, 0, 1e-12), "q")).Message, StringComparison.Ordinal);
        Assert.Contains("finite", Assert.Throws<ArgumentException>(() => Require.Rotation(new MQuaternion(0, double.PositiveInfinity, 0, 1), "q")).Message, StringComparison.Ordinal);
        Assert.Contains("t.Rotation", Assert.Throws<ArgumentException>(() => Require.Transform(new MTransform("t", new MVector3(0, 0, 0), null!), "t")).Message, StringComparison.Ordinal);
        Assert.Contains("no AvatarID", Assert.Throws<ArgumentException>(() => Require.PostureValues(new MAvatarPostureValues(string.Empty, []), "p")).Message, StringComparison.Ordinal);
        Assert.Contains("index 2", Assert.Throws<ArgumentException>(() => Require.PostureValues(new MAvatarPostureValues("a", [0, 1, double.NegativeInfinity]), "p")).Message, StringComparison.Ordinal);
        Assert.Contains("w must be a finite number", Assert.Throws<ArgumentException>(() => Require.Finite(double.NaN, "w")).Message, StringComparison.Ordinal);

        var fine = new MQuaternion(0, 0, 0, 1);
        Assert.Same(fine, Require.Rotation(fine, "q"));
        Assert.Equal(0.5, Require.Finite(0.5, "w"));
    }
}
