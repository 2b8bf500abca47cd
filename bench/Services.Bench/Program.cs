using System.Diagnostics;
using System.Globalization;
using MMICSharp.Common;
using MMIServices.GraspPoses;
using MMIServices.PostureBlending;
using MMIServices.SkeletonAccess;
using MMIStandard;

namespace ServicesBench;

/// <summary>Measures the three services in-process. Usage: <c>services-bench [objects]</c> (default 200 random objects).</summary>
internal static class Program
{
    private const string AvatarId = "bench";

    public static int Main(string[] args)
    {
        CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
        var objects = args.Length > 0 ? int.Parse(args[0], CultureInfo.InvariantCulture) : 200;
        Console.WriteLine($"Services benchmark: {Environment.ProcessorCount} cores, {Environment.OSVersion}, .NET {Environment.Version}");
        var avatar = DefaultAvatar.Create(AvatarId);
        var rest = Rest(avatar);
        var ok = Grasps(avatar, rest, objects);
        Blending(avatar, rest);
        Skeletons(avatar, rest);
        Console.WriteLine(ok ? "No finger entered an object." : "A FINGER ENTERED AN OBJECT.");
        return ok ? 0 : 1;
    }

    private static bool Grasps(MAvatarDescription avatar, MAvatarPostureValues rest, int count)
    {
        var service = new GraspPoseService();
        service.Setup(avatar, []);
        var random = new Random(20260101);
        var scene = Enumerable.Range(0, count).Select(i => RandomObject(random, i)).ToArray();
        service.GetGraspPoses(rest, MJointType.RightWrist, scene[0], true);

        var times = new List<double>();
        var candidates = 0;
        var wellClosed = 0;
        var worstInside = 0.0;
        var planner = service.PlannerFor(AvatarId);
        foreach (var sceneObject in scene)
        {
            var watch = Stopwatch.StartNew();
            var constraints = service.GetGraspPoses(rest, MJointType.RightWrist, sceneObject, true);
            times.Add(watch.Elapsed.TotalMilliseconds);
            candidates += constraints.Count / 6;

            // Quality from the skeleton, the way an MMU would apply the best grasp: set the wrist, close the fingers.
            var best = planner.Plan(rest, HandSide.Right, sceneObject)[0];
            var skeleton = new IntermediateSkeleton();
            skeleton.InitializeAnthropometry(avatar);
            skeleton.SetChannelData(rest);
            skeleton.SetGlobalJointRotation(AvatarId, MJointType.RightWrist, best.WristRotation);
            skeleton.SetGlobalJointPosition(AvatarId, MJointType.RightWrist, best.WristPosition);
            foreach (var (joint, rotation) in best.Closure.LocalRotations)
            {
                skeleton.SetLocalJointRotation(AvatarId, joint, rotation);
            }

            var tips = HandSides.Tips(HandSide.Right).Select(t => Distance(sceneObject, skeleton.GetGlobalJointPosition(AvatarId, t))).ToArray();
            wellClosed += tips.Count(d => d < 0.02) >= 4 ? 1 : 0;
            foreach (var joint in HandSides.FingerJoints(HandSide.Right).Concat(HandSides.Tips(HandSide.Right)))
            {
                worstInside = Math.Max(worstInside, -Distance(sceneObject, skeleton.GetGlobalJointPosition(AvatarId, joint)));
            }
        }

        Console.WriteLine();
        Console.WriteLine($"GetGraspPoses over {count} random boxes, cylinders, spheres and capsules within reach (right hand):");
        Console.WriteLine($"  {Summary(times)} per call, {candidates / (double)count:F1} candidates per object on average");
        Console.WriteLine($"  best grasp with >= 4 of 5 fingertips within 2 cm of the surface: {100.0 * wellClosed / count:F1} %");
        Console.WriteLine($"  deepest finger joint inside an object: {Math.Max(0, worstInside) * 1000:F3} mm");
        foreach (var workers in new[] { 1, 2, 4 })
        {
            Console.WriteLine($"  {workers} parallel callers: {Throughput(workers, TimeSpan.FromSeconds(3), i => service.GetGraspPoses(rest, MJointType.RightWrist, scene[i % scene.Length], true)):F1} calls/s");
        }

        return worstInside <= 0;
    }

    private static void Blending(MAvatarDescription avatar, MAvatarPostureValues rest)
    {
        var service = new PostureBlendingService();
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        skeleton.SetChannelData(rest);
        skeleton.SetLocalJointRotation(AvatarId, MJointType.RightElbow, MQuaternionExtensions.FromEuler(new MVector3(0, 20, 90)));
        skeleton.SetLocalJointRotation(AvatarId, MJointType.LeftKnee, MQuaternionExtensions.FromEuler(new MVector3(-60, 0, 0)));
        var target = skeleton.RecomputeCurrentPostureValues(AvatarId);
        var mask = new Dictionary<MJointType, double> { [MJointType.Root] = 0.5, [MJointType.RightElbow] = 0.75 };
        var weights = Enumerable.Range(0, 30).Select(i => i / 29.0).ToList();
        service.Blend(rest, target, 0.5, mask, []);

        var single = Time(2000, () => service.Blend(rest, target, 0.37, mask, []));
        var many = Time(100, () => service.BlendMany(rest, target, weights, mask, []));
        Console.WriteLine();
        Console.WriteLine("Posture blending (258 values, masked):");
        Console.WriteLine($"  Blend {single * 1000:F1} µs per call, BlendMany of 30 weights {many * 1000:F0} µs per call");
        foreach (var workers in new[] { 1, 2, 4 })
        {
            Console.WriteLine($"  {workers} parallel callers: {Throughput(workers, TimeSpan.FromSeconds(2), _ => service.Blend(rest, target, 0.37, mask, [])):F0} blends/s");
        }
    }

    private static void Skeletons(MAvatarDescription avatar, MAvatarPostureValues rest)
    {
        var service = new SkeletonAccessService();
        var ids = Enumerable.Range(0, 8).Select(i => "avatar-" + i).ToArray();
        foreach (var id in ids)
        {
            service.InitializeAnthropometry(DefaultAvatar.Create(id));
        }

        void Step(int i)
        {
            var id = ids[i % ids.Length];
            service.SetChannelData(new MAvatarPostureValues(id, rest.PostureData));
            service.GetGlobalJointPosition(id, MJointType.RightWrist);
            service.SetLocalJointRotation(id, MJointType.C4C5Joint, MQuaternionExtensions.FromEuler(new MVector3(0, 10, 0)));
            service.RecomputeCurrentPostureValues(id);
        }

        Step(0);
        Console.WriteLine();
        Console.WriteLine("Skeleton access (SetChannelData, GetGlobalJointPosition, SetLocalJointRotation, RecomputeCurrentPostureValues):");
        Console.WriteLine($"  {Time(5000, () => Step(0)) * 1000:F1} µs per round");
        foreach (var workers in new[] { 1, 2, 4 })
        {
            Console.WriteLine($"  {workers} parallel callers on 8 avatars: {Throughput(workers, TimeSpan.FromSeconds(2), Step):F0} rounds/s");
        }
    }

    /// <summary>Milliseconds per call, averaged over <paramref name="repeats"/> calls.</summary>
    private static double Time(int repeats, Action call)
    {
        var watch = Stopwatch.StartNew();
        for (var i = 0; i < repeats; i++)
        {
            call();
        }

        return watch.Elapsed.TotalMilliseconds / repeats;
    }

    /// <summary>Calls per second when <paramref name="workers"/> threads call as fast as they can for <paramref name="duration"/>.</summary>
    private static double Throughput(int workers, TimeSpan duration, Action<int> call)
    {
        var total = 0L;
        var watch = Stopwatch.StartNew();
        var threads = Enumerable.Range(0, workers).Select(w => new Thread(() =>
        {
            var done = 0L;
            for (var i = w; watch.Elapsed < duration; i += workers)
            {
                call(i);
                done++;
            }

            Interlocked.Add(ref total, done);
        })).ToList();
        threads.ForEach(t => t.Start());
        threads.ForEach(t => t.Join());
        return total / watch.Elapsed.TotalSeconds;
    }

    private static string Summary(List<double> milliseconds)
    {
        var sorted = milliseconds.Order().ToArray();
        return $"median {sorted[sorted.Length / 2]:F1} ms, 95th percentile {sorted[(int)(sorted.Length * 0.95)]:F1} ms, max {sorted[^1]:F1} ms";
    }

    /// <summary>Standing with the arms hanging down (a turn about +Z by −80° brings the right arm down from the T-pose).</summary>
    private static MAvatarPostureValues Rest(MAvatarDescription avatar)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        foreach (var (shoulder, degrees) in new[] { (MJointType.LeftShoulder, 80.0), (MJointType.RightShoulder, -80.0) })
        {
            var down = MQuaternionExtensions.AngleAxis(degrees, new MVector3(0, 0, 1));
            skeleton.SetGlobalJointRotation(AvatarId, shoulder, down.Multiply(skeleton.GetGlobalJointRotation(AvatarId, shoulder)));
        }

        return skeleton.RecomputeCurrentPostureValues(AvatarId);
    }

    /// <summary>A box, cylinder, sphere or capsule of 3 to 25 cm, turned at random, in front of the right shoulder.</summary>
    private static MSceneObject RandomObject(Random random, int index)
    {
        double Between(double a, double b) => a + ((b - a) * random.NextDouble());
        var id = "object-" + index.ToString(CultureInfo.InvariantCulture);
        var position = new MVector3(Between(0.0, 0.35), Between(0.95, 1.35), Between(0.25, 0.4));
        var rotation = MQuaternionExtensions.FromEuler(new MVector3(Between(-30, 30), Between(0, 360), Between(-30, 30)));
        var collider = new MCollider(id, (MColliderType)(index % 4) switch
        {
            MColliderType.Box => MColliderType.Box,
            MColliderType.Sphere => MColliderType.Sphere,
            MColliderType.Capsule => MColliderType.Capsule,
            _ => MColliderType.Cylinder,
        });
        switch (collider.Type)
        {
            case MColliderType.Box:
                collider.BoxColliderProperties = new MBoxColliderProperties(new MVector3(Between(0.03, 0.25), Between(0.03, 0.25), Between(0.03, 0.25)));
                break;
            case MColliderType.Sphere:
                collider.SphereColliderProperties = new MSphereColliderProperties(Between(0.02, 0.1));
                break;
            case MColliderType.Capsule:
                collider.CapsuleColliderProperties = new MCapsuleColliderProperties(Between(0.015, 0.05), Between(0.1, 0.4));
                break;
            default:
                collider.CylinderColliderProperties = new MCylinderColliderProperties(Between(0.015, 0.06), Between(0.05, 0.3));
                break;
        }

        return new MSceneObject(id, id, new MTransform(id, position, rotation)) { Collider = collider };
    }

    /// <summary>Distance of a point from the object's surface (negative inside), from the collider, with MMIStandard math.</summary>
    private static double Distance(MSceneObject sceneObject, MVector3 point)
    {
        var collider = sceneObject.Collider!;
        var local = MQuaternionExtensions.Inverse(sceneObject.Transform.Rotation).Multiply(point.Subtract(sceneObject.Transform.Position));
        switch (collider.Type)
        {
            case MColliderType.Box:
                {
                    var size = collider.BoxColliderProperties!.Size;
                    var q = new[] { Math.Abs(local.X) - (size.X / 2), Math.Abs(local.Y) - (size.Y / 2), Math.Abs(local.Z) - (size.Z / 2) };
                    var outside = Math.Sqrt(q.Sum(c => Math.Max(c, 0) * Math.Max(c, 0)));
                    return outside > 0 ? outside : q.Max();
                }

            case MColliderType.Sphere:
                return local.Magnitude() - collider.SphereColliderProperties!.Radius;

            case MColliderType.Capsule:
                {
                    var segment = Math.Max(0, (collider.CapsuleColliderProperties!.Height / 2) - collider.CapsuleColliderProperties.Radius);
                    return local.Subtract(new MVector3(0, Math.Clamp(local.Y, -segment, segment), 0)).Magnitude() - collider.CapsuleColliderProperties.Radius;
                }

            default:
                {
                    var (radius, half) = (collider.CylinderColliderProperties!.Radius, collider.CylinderColliderProperties.Height / 2);
                    var radial = Math.Sqrt((local.X * local.X) + (local.Z * local.Z)) - radius;
                    var axial = Math.Abs(local.Y) - half;
                    return radial > 0 || axial > 0
                        ? Math.Sqrt((Math.Max(radial, 0) * Math.Max(radial, 0)) + (Math.Max(axial, 0) * Math.Max(axial, 0)))
                        : Math.Max(radial, axial);
                }
        }
    }
}
