using MMICSharp.Common;
using MMICSharp.Skeleton.Bvh;
using MMIStandard;

namespace BlendReach.Tests;

public class BvhTests
{
    [Fact]
    public void Text_round_trip_is_exact()
    {
        foreach (var file in Directory.GetFiles(TestAvatars.ClipsFolder, "*.bvh"))
        {
            var text = File.ReadAllText(file);
            var document = BvhReader.Parse(text, Path.GetFileName(file));
            Assert.Equal(text, BvhWriter.Write(document));
        }
    }

    [Theory]
    [InlineData(true, 100.0)]
    [InlineData(false, 1.0)]
    public void Postures_round_trip_through_bvh_within_1e6(bool rightHanded, double unitsPerMetre)
    {
        // Random postures of every joint (root and spine translations included) written to BVH text, read back
        // and compared joint by joint in world space, the way the co-simulator will export runs.
        var avatar = DefaultAvatar.Create("bvh", 1.8);
        var random = new Random(11);
        var postures = Enumerable.Range(0, 5).Select(_ => RandomPosture(avatar, random)).ToList();
        var options = new BvhConversionOptions { RightHanded = rightHanded, UnitsPerMetre = unitsPerMetre };
        var text = BvhWriter.Write(BvhSkeletonConverter.FromPostures(avatar, postures, 1 / 30.0, options));
        var back = BvhSkeletonConverter.ToPostures(BvhReader.Parse(text), avatar, options);

        Assert.Equal(postures.Count, back.Count);
        var original = new IntermediateSkeleton();
        original.InitializeAnthropometry(avatar);
        var restored = new IntermediateSkeleton();
        restored.InitializeAnthropometry(avatar);
        for (var f = 0; f < postures.Count; f++)
        {
            original.SetChannelData(postures[f]);
            restored.SetChannelData(back[f]);
            var a = original.GetCurrentGlobalPosture("bvh").Joints;
            var b = restored.GetCurrentGlobalPosture("bvh").Joints;
            for (var j = 0; j < a.Count; j++)
            {
                Assert.True(Distance(a[j].Position, b[j].Position) < 1e-6, $"frame {f} joint {a[j].ID}: positions differ");
                // MOSIM's offset rotations are single-precision constants, not exactly unit quaternions, so compare
                // the normalised rotations.
                var qa = a[j].Rotation;
                var qb = b[j].Rotation;
                var dot = Math.Abs((qa.X * qb.X) + (qa.Y * qb.Y) + (qa.Z * qb.Z) + (qa.W * qb.W)) / (Norm(qa) * Norm(qb));
                Assert.True(dot > 1 - 1e-12, $"frame {f} joint {a[j].ID}: rotations differ ({1 - dot})");
            }

            // The values themselves agree too (a quaternion may come back negated, which is the same rotation).
            for (var k = 0; k < postures[f].PostureData.Count; k++)
            {
                Assert.True(Math.Abs(Math.Abs(postures[f].PostureData[k]) - Math.Abs(back[f].PostureData[k])) < 1e-6, $"frame {f} value {k}");
            }
        }
    }

    [Fact]
    public void A_mocap_style_file_maps_through_a_joint_name_map()
    {
        // A right-handed centimetre file with its own joint names and an extra joint the avatar lacks; its rest pose is
        // a T-pose, so a rotation of its right forearm becomes the same world rotation of the avatar's right elbow.
        const string text = """
            HIERARCHY
            ROOT Hips
            {
              OFFSET 0 90 0
              CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
              JOINT Chest
              {
                OFFSET 0 50 0
                CHANNELS 3 Zrotation Xrotation Yrotation
                JOINT RShoulder
                {
                  OFFSET -15 0 0
                  CHANNELS 3 Zrotation Xrotation Yrotation
                  JOINT RForearm
                  {
                    OFFSET -28 0 0
                    CHANNELS 3 Zrotation Xrotation Yrotation
                    End Site
                    {
                      OFFSET -25 0 0
                    }
                  }
                }
              }
            }
            MOTION
            Frames: 1
            Frame Time: 0.0333333
            10 90 -20 0 0 0 0 0 0 0 0 0 0 0 90
            """;
        var document = BvhReader.Parse(text);
        var avatar = DefaultAvatar.Create("mocap");
        var map = new Dictionary<string, MJointType>(StringComparer.Ordinal)
        {
            ["Hips"] = MJointType.PelvisCentre,
            ["RShoulder"] = MJointType.RightShoulder,
            ["RForearm"] = MJointType.RightElbow,
        };
        var posture = BvhSkeletonConverter.ToPostures(document, avatar, new BvhConversionOptions { JointMap = map }).Single();
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        skeleton.SetChannelData(posture);

        // The pelvis goes where the hips are (x mirrored into Unity's axes, centimetres to metres).
        var pelvis = skeleton.GetGlobalJointPosition("mocap", MJointType.PelvisCentre);
        Assert.Equal(-0.10, pelvis.X, 6);
        Assert.Equal(0.90, pelvis.Y, 6);
        Assert.Equal(-0.20, pelvis.Z, 6);

        // A 90° turn of the forearm about the vertical axis swings the hand from out to the side to straight forward
        // (in the file, Y rotation of +90° turns −X into +Z: right-handed; the avatar sees the same motion).
        var elbow = skeleton.GetGlobalJointPosition("mocap", MJointType.RightElbow);
        var wrist = skeleton.GetGlobalJointPosition("mocap", MJointType.RightWrist);
        var forearm = new[] { wrist.X - elbow.X, wrist.Y - elbow.Y, wrist.Z - elbow.Z };
        var length = Math.Sqrt(forearm.Sum(c => c * c));
        Assert.Equal(0, forearm[0] / length, 6);
        Assert.Equal(0, forearm[1] / length, 6);
        Assert.Equal(1, Math.Abs(forearm[2] / length), 6);
    }

    [Fact]
    public void Malformed_text_is_reported_with_a_line()
    {
        var e = Assert.Throws<BvhFormatException>(() => BvhReader.Parse("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0\nCHANNELS 0\n}\n"));
        Assert.Contains("line", e.Message, StringComparison.Ordinal);
    }

    private static MAvatarPostureValues RandomPosture(MAvatarDescription avatar, Random random)
    {
        var values = new List<double>();
        foreach (var joint in avatar.ZeroPosture.Joints)
        {
            var channels = joint.Channels ?? [];
            if (channels.Count == 7)
            {
                values.AddRange([(random.NextDouble() - 0.5) * 0.2, (random.NextDouble() - 0.5) * 0.2, (random.NextDouble() - 0.5) * 0.2]);
            }

            if (channels.Count >= 4)
            {
                double w = random.NextDouble() - 0.5, x = random.NextDouble() - 0.5, y = random.NextDouble() - 0.5, z = random.NextDouble() - 0.5;
                var n = Math.Sqrt((w * w) + (x * x) + (y * y) + (z * z));
                values.AddRange([w / n, x / n, y / n, z / n]);
            }
        }

        return new MAvatarPostureValues(avatar.AvatarID, values);
    }

    private static double Norm(MQuaternion q) => Math.Sqrt((q.X * q.X) + (q.Y * q.Y) + (q.Z * q.Z) + (q.W * q.W));

    private static double Distance(MVector3 a, MVector3 b) => Math.Sqrt(Math.Pow(a.X - b.X, 2) + Math.Pow(a.Y - b.Y, 2) + Math.Pow(a.Z - b.Z, 2));
}
