using MMICSharp.Common;
using MMIServices.GraspPoses;
using MMIStandard;

namespace GraspPoses.Tests;

/// <summary>Avatars, postures, objects and an independent geometry check for the grasp tests.</summary>
internal static class TestScene
{
    public const string AvatarId = "worker";

    public static MAvatarDescription Avatar(double height = 1.75) => DefaultAvatar.Create(AvatarId, height);

    /// <summary>Standing, arms hanging down 80° from the T-pose (a turn about +Z takes +X toward +Y, so the right arm
    /// comes down by a negative angle).</summary>
    public static MAvatarPostureValues Rest(MAvatarDescription avatar)
    {
        var skeleton = Skeleton(avatar);
        foreach (var (shoulder, degrees) in new[] { (MJointType.LeftShoulder, 80.0), (MJointType.RightShoulder, -80.0) })
        {
            var down = MQuaternionExtensions.AngleAxis(degrees, new MVector3(0, 0, 1));
            skeleton.SetGlobalJointRotation(avatar.AvatarID, shoulder, down.Multiply(skeleton.GetGlobalJointRotation(avatar.AvatarID, shoulder)));
        }

        return skeleton.RecomputeCurrentPostureValues(avatar.AvatarID);
    }

    public static IntermediateSkeleton Skeleton(MAvatarDescription avatar)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        return skeleton;
    }

    public static MQuaternion Euler(double x, double y, double z) => MQuaternionExtensions.FromEuler(new MVector3(x, y, z));

    public static MSceneObject Box(MVector3 position, MVector3 size, MQuaternion? rotation = null, string id = "box") =>
        new(id, id, new MTransform(id, position, rotation ?? new MQuaternion(0, 0, 0, 1)))
        {
            Collider = new MCollider(id, MColliderType.Box) { BoxColliderProperties = new MBoxColliderProperties(size) },
        };

    public static MSceneObject Cylinder(MVector3 position, double radius, double height, MQuaternion? rotation = null, string id = "cylinder") =>
        new(id, id, new MTransform(id, position, rotation ?? new MQuaternion(0, 0, 0, 1)))
        {
            Collider = new MCollider(id, MColliderType.Cylinder) { CylinderColliderProperties = new MCylinderColliderProperties(radius, height) },
        };

    public static MSceneObject Sphere(MVector3 position, double radius, string id = "sphere") =>
        new(id, id, new MTransform(id, position, new MQuaternion(0, 0, 0, 1)))
        {
            Collider = new MCollider(id, MColliderType.Sphere) { SphereColliderProperties = new MSphereColliderProperties(radius) },
        };

    /// <summary>A capsule along its object's Y axis; <paramref name="height"/> includes both caps, as in Unity.</summary>
    public static MSceneObject Capsule(MVector3 position, double radius, double height, string id = "capsule") =>
        new(id, id, new MTransform(id, position, new MQuaternion(0, 0, 0, 1)))
        {
            Collider = new MCollider(id, MColliderType.Capsule) { CapsuleColliderProperties = new MCapsuleColliderProperties(radius, height) },
        };

    /// <summary>Distance of a point from the object's surface (metres; negative inside), computed here from the
    /// collider with the MMIStandard math, independently of the service.</summary>
    public static double Distance(MSceneObject sceneObject, MVector3 point)
    {
        var collider = sceneObject.Collider!;
        var rotation = sceneObject.Transform.Rotation;
        var local = MQuaternionExtensions.Inverse(rotation).Multiply(point.Subtract(sceneObject.Transform.Position));
        switch (collider.Type)
        {
            case MColliderType.Box:
                {
                    var size = collider.BoxColliderProperties!.Size;
                    var q = new[] { Math.Abs(local.X) - (size.X / 2), Math.Abs(local.Y) - (size.Y / 2), Math.Abs(local.Z) - (size.Z / 2) };
                    var outside = Math.Sqrt(q.Sum(c => Math.Max(c, 0) * Math.Max(c, 0)));
                    return outside > 0 ? outside : q.Max();
                }

            case MColliderType.Cylinder:
                {
                    var (radius, half) = (collider.CylinderColliderProperties!.Radius, collider.CylinderColliderProperties.Height / 2);
                    var radial = Math.Sqrt((local.X * local.X) + (local.Z * local.Z)) - radius;
                    var axial = Math.Abs(local.Y) - half;
                    return radial > 0 || axial > 0
                        ? Math.Sqrt((Math.Max(radial, 0) * Math.Max(radial, 0)) + (Math.Max(axial, 0) * Math.Max(axial, 0)))
                        : Math.Max(radial, axial);
                }

            case MColliderType.Sphere:
                return local.Magnitude() - collider.SphereColliderProperties!.Radius;

            case MColliderType.Capsule:
                {
                    var (radius, height) = (collider.CapsuleColliderProperties!.Radius, collider.CapsuleColliderProperties.Height);
                    var segment = Math.Max(0, (height / 2) - radius);
                    var nearest = new MVector3(0, Math.Clamp(local.Y, -segment, segment), 0);
                    return local.Subtract(nearest).Magnitude() - radius;
                }

            default:
                throw new ArgumentException("The test geometry knows boxes, cylinders, spheres and capsules.", nameof(sceneObject));
        }
    }

    /// <summary>The hand of a grasp as the intermediate skeleton puts it: the wrist set to the grasp's global pose and the
    /// fingers to the given local rotations (none: open), every hand joint read back in world coordinates.</summary>
    public static PlacedHand Place(MAvatarDescription avatar, MAvatarPostureValues posture, HandSide hand, MVector3 wristPosition, MQuaternion wristRotation, Dictionary<MJointType, MQuaternion>? fingers)
    {
        var skeleton = Skeleton(avatar);
        skeleton.SetChannelData(posture);
        var wrist = HandSides.Wrist(hand);
        skeleton.SetGlobalJointRotation(AvatarId, wrist, wristRotation);
        skeleton.SetGlobalJointPosition(AvatarId, wrist, wristPosition);
        foreach (var (joint, rotation) in fingers ?? [])
        {
            skeleton.SetLocalJointRotation(AvatarId, joint, rotation);
        }

        var joints = new Dictionary<MJointType, MVector3> { [wrist] = skeleton.GetGlobalJointPosition(AvatarId, wrist) };
        foreach (var finger in HandSides.Fingers)
        {
            foreach (var joint in HandSides.Chain(hand, finger))
            {
                joints[joint] = skeleton.GetGlobalJointPosition(AvatarId, joint);
            }
        }

        return new PlacedHand(hand, joints);
    }

    public static PlacedHand Open(MAvatarDescription avatar, MAvatarPostureValues posture, GraspCandidate grasp) =>
        Place(avatar, posture, grasp.Hand, grasp.WristPosition, grasp.WristRotation, null);

    public static PlacedHand Closed(MAvatarDescription avatar, MAvatarPostureValues posture, GraspCandidate grasp) =>
        Place(avatar, posture, grasp.Hand, grasp.WristPosition, grasp.WristRotation, grasp.Closure.LocalRotations);
}

/// <summary>World positions of a hand's joints, and its palm as anatomy defines it.</summary>
internal sealed record PlacedHand(HandSide Hand, Dictionary<MJointType, MVector3> Joints)
{
    public MVector3 Wrist => Joints[HandSides.Wrist(Hand)];

    public MVector3 Joint(Finger finger, int index) => Joints[HandSides.Chain(Hand, finger)[index]];

    public MVector3 Tip(Finger finger) => Joint(finger, 3);

    public IEnumerable<MVector3> Tips => HandSides.Fingers.Select(Tip);

    /// <summary>Middle of the palm: halfway from the wrist to the mean of the four knuckles.</summary>
    public MVector3 PalmCentre
    {
        get
        {
            var knuckles = new[] { Finger.Index, Finger.Middle, Finger.Ring, Finger.Little }.Select(f => Joint(f, 0)).ToArray();
            var mean = new MVector3(knuckles.Average(k => k.X), knuckles.Average(k => k.Y), knuckles.Average(k => k.Z));
            return Wrist.Add(mean).Multiply(0.5);
        }
    }

    /// <summary>Out of the palm, from an open hand: with the fingers F (middle knuckle to tip) and the thumb side T
    /// (little to index knuckle), a right palm faces F × T and a left one T × F in the left-handed MMI frame (a right
    /// hand, palm down and fingers forward, has its thumb on the left).</summary>
    public MVector3 PalmNormal
    {
        get
        {
            var fingers = Tip(Finger.Middle).Subtract(Joint(Finger.Middle, 0)).Normalize();
            var across = Joint(Finger.Index, 0).Subtract(Joint(Finger.Little, 0));
            var thumbSide = across.Subtract(fingers.Multiply(across.Dot(fingers))).Normalize();
            return (Hand == HandSide.Right ? fingers.Cross(thumbSide) : thumbSide.Cross(fingers)).Normalize();
        }
    }

    public MVector3 FingerDirection => Tip(Finger.Middle).Subtract(Joint(Finger.Middle, 0)).Normalize();
}
