using InverseKinematics.Tests.Support;
using MMICSharp.Common;
using MMIServices.InverseKinematics.Service;
using MMIStandard;

namespace InverseKinematics.Tests.Service;

/// <summary>Concurrent calls on several service instances sharing the per-avatar state give the answers one thread gets.</summary>
public sealed class ConcurrencyTests
{
    [Fact]
    public async Task Concurrent_calls_from_many_connections_match_sequential_calls_bit_for_bit()
    {
        var registry = new IKAvatarRegistry();
        var bodies = new[] { 1.52, 1.66, 1.81, 1.97 }.Select((h, i) => new HumanReach(DefaultAvatar.Create("avatar-" + i, h))).ToArray();
        var setupService = new InverseKinematicsService(registry);

        // Two avatars are set up, two are not (MOSIM's Carry, Move and Turn never call Setup); each uses its own skeleton.
        setupService.Setup(bodies[0].Description, []);
        setupService.Setup(bodies[2].Description, null!);
        var random = new Random(31);
        var requests = new List<(MAvatarPostureValues Posture, MConstraint Constraint)>();
        for (var i = 0; i < 160; i++)
        {
            var body = bodies[i % bodies.Length];
            var posture = i % bodies.Length is 1 or 3 ? new HumanReach(MMIServices.InverseKinematics.Skeleton.MosimDefaultSkeleton.CreateDescription(body.Description.AvatarID)).Zero : body.Zero;
            var left = random.Next(2) == 0;
            var target = body.DrawPosition(random, left);
            requests.Add((posture, Kit.MosimConstraint(HumanReach.Wrist(left), target, body.DrawRotation(random, left, target))));
        }

        var expected = requests.Select(r => setupService.CalculateIKPosture(r.Posture, [r.Constraint], []).Posture.PostureData).ToArray();

        // Eight "connections", each its own service instance on the shared registry, racing a Setup that re-registers
        // an avatar with the same description (as Reach does on every AssignInstruction).
        var results = new List<double>[requests.Count];
        var workers = Enumerable.Range(0, 8).Select(w => Task.Run(() =>
        {
            var connection = new InverseKinematicsService(registry);
            for (var i = w; i < requests.Count; i += 8)
            {
                if (i % 20 == 0)
                {
                    connection.Setup(bodies[0].Description, []);
                }

                results[i] = connection.CalculateIKPosture(requests[i].Posture, [requests[i].Constraint], []).Posture.PostureData;
            }
        })).ToArray();
        await Task.WhenAll(workers);

        for (var i = 0; i < requests.Count; i++)
        {
            Assert.Equal(expected[i].Select(BitConverter.DoubleToInt64Bits), results[i].Select(BitConverter.DoubleToInt64Bits));
        }
    }
}
