using System.Text.Json;
using MMI.Tests;
using MMIStandard;

namespace MMICSharp.Tests.Skeleton;

/// <summary>Loads testdata/skeleton-fk/skeleton_fk.json: an avatar and PostureData cases with every joint's expected global
/// transform (where the file comes from: testdata/skeleton-fk/README.md).</summary>
internal static class SkeletonFkVectors
{
    private static readonly Lazy<JsonDocument> Document = new(() =>
        JsonDocument.Parse(File.ReadAllText(Path.Combine(RepositoryPaths.TestData, "skeleton-fk", "skeleton_fk.json"))));

    public const string AvatarId = "fk-avatar";

    public static MAvatarDescription Avatar()
    {
        var joints = new List<MJoint>();
        foreach (var j in Document.Value.RootElement.GetProperty("avatar").EnumerateArray())
        {
            var p = Doubles(j.GetProperty("position"));
            var r = Doubles(j.GetProperty("rotation"));
            var joint = new MJoint(j.GetProperty("id").GetString()!, Enum.Parse<MJointType>(j.GetProperty("type").GetString()!), new MVector3(p[0], p[1], p[2]), new MQuaternion(r[0], r[1], r[2], r[3]))
            {
                Channels = j.GetProperty("channels").EnumerateArray().Select(c => Enum.Parse<MChannel>(c.GetString()!)).ToList(),
            };
            if (j.GetProperty("parent").ValueKind == JsonValueKind.String)
            {
                joint.Parent = j.GetProperty("parent").GetString();
            }

            joints.Add(joint);
        }

        return new MAvatarDescription(AvatarId, new MAvatarPosture(AvatarId, joints));
    }

    public static int CaseCount => Document.Value.RootElement.GetProperty("cases").GetArrayLength();

    public static FkCase Case(int index)
    {
        var c = Document.Value.RootElement.GetProperty("cases")[index];
        var expected = new Dictionary<string, (MVector3 Position, MQuaternion Rotation)>(StringComparer.Ordinal);
        foreach (var joint in c.GetProperty("joints").EnumerateObject())
        {
            var p = Doubles(joint.Value.GetProperty("position"));
            var r = Doubles(joint.Value.GetProperty("rotation"));
            expected[joint.Name] = (new MVector3(p[0], p[1], p[2]), new MQuaternion(r[0], r[1], r[2], r[3]));
        }

        return new FkCase(c.GetProperty("name").GetString()!, Doubles(c.GetProperty("posture_data")), expected);
    }

    /// <summary>The case's PostureData with every translation channel rounded to float, as MOSIM applies it (the
    /// vector file's expected transforms were computed from these values).</summary>
    public static List<double> WithSingleTranslations(List<double> postureData)
    {
        var rounded = new List<double>(postureData);
        var index = 0;
        foreach (var joint in Avatar().ZeroPosture!.Joints!)
        {
            foreach (var channel in joint.Channels!)
            {
                if (channel is MChannel.XOffset or MChannel.YOffset or MChannel.ZOffset)
                {
                    rounded[index] = (float)rounded[index];
                }

                index++;
            }
        }

        return rounded;
    }

    private static List<double> Doubles(JsonElement array) => array.EnumerateArray().Select(e => e.GetDouble()).ToList();

    internal sealed record FkCase(string Name, List<double> PostureData, Dictionary<string, (MVector3 Position, MQuaternion Rotation)> Expected);
}
