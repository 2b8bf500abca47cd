using static MMIServices.InverseKinematics.Solving.RotationMath;

namespace MMIServices.InverseKinematics.Anatomy;

/// <summary>
/// The ranges of motion the solver keeps joints in (radians), from standard clinical ranges of an adult (AAOS /
/// Kapandji), rounded. Angles are measured from the intermediate skeleton's zero posture (a T-pose with palms down,
/// legs straight), which is neutral for the forearm, the wrist, the knee and the ankle; the shoulder's rotation is
/// measured from the arm hanging down with the elbow crease forward. README.md lists them in degrees.
/// </summary>
internal static class HumanLimits
{
    /// <summary>Elbow flexion, 0 (straight; no hyperextension) to 150°.</summary>
    public static readonly double ElbowFlexionMax = Rad(150);

    /// <summary>Forearm pronation and supination from neutral (palm down in the T-pose is neutral): 85° each way.</summary>
    public static readonly double ForearmTwist = Rad(85);

    /// <summary>Wrist flexion (palm side) 80°, extension 70°.</summary>
    public static readonly double WristFlexion = Rad(80);

    /// <summary>Wrist extension 70°.</summary>
    public static readonly double WristExtension = Rad(70);

    /// <summary>Radial deviation (towards the thumb) 20°.</summary>
    public static readonly double WristRadial = Rad(20);

    /// <summary>Ulnar deviation 35°.</summary>
    public static readonly double WristUlnar = Rad(35);

    /// <summary>Humeral rotation from the arm-down neutral, each way (internal and external rotation together span
    /// about 180° with the arm abducted); widened towards the arm pointing straight up, where the measure is singular.</summary>
    public static readonly double HumeralTwist = Rad(95);

    /// <summary>How far the upper arm may point behind the body's frontal plane, as the sine of the angle: 40°
    /// (horizontal abduction and extension reach about 45° and 50°).</summary>
    public static readonly double ArmBehind = Math.Sin(Rad(40));

    /// <summary>Knee flexion, 0 (straight) to 150°.</summary>
    public static readonly double KneeFlexionMax = Rad(150);

    /// <summary>Rotation of the foot about the shank (knee and subtalar rotation together), each way.</summary>
    public static readonly double ShankTwist = Rad(25);

    /// <summary>Plantarflexion (toes down) 45°.</summary>
    public static readonly double AnklePlantar = Rad(45);

    /// <summary>Dorsiflexion (toes up) 30°: standing and crouching put weight on the ankle, which then bends further than
    /// the 20° of a free foot.</summary>
    public static readonly double AnkleDorsal = Rad(30);

    /// <summary>Inversion (sole inwards) 30°.</summary>
    public static readonly double AnkleInversion = Rad(30);

    /// <summary>Eversion (sole outwards) 20°.</summary>
    public static readonly double AnkleEversion = Rad(20);

    /// <summary>Hip flexion (thigh forward) 120°.</summary>
    public static readonly double HipFlexion = Rad(120);

    /// <summary>Hip extension (thigh backward) 20°.</summary>
    public static readonly double HipExtension = Rad(20);

    /// <summary>Hip abduction (thigh outwards) 45°.</summary>
    public static readonly double HipAbduction = Rad(45);

    /// <summary>Hip adduction (thigh across) 25°.</summary>
    public static readonly double HipAdduction = Rad(25);

    /// <summary>Hip rotation from the zero posture, each way: 40°.</summary>
    public static readonly double HipTwist = Rad(40);

    /// <summary>Forward bend of the lumbar and thoracic spine together (hips excluded): 75°.</summary>
    public static readonly double SpineFlexion = Rad(75);

    /// <summary>Backward bend of the spine: 25°.</summary>
    public static readonly double SpineExtension = Rad(25);

    /// <summary>Side bend of the spine, each way: 30°.</summary>
    public static readonly double SpineLateral = Rad(30);

    /// <summary>Axial rotation of the spine, each way: 40°.</summary>
    public static readonly double SpineAxial = Rad(40);

    /// <summary>Head on torso, turning left or right (neck and head joint together): 80°.</summary>
    public static readonly double HeadYaw = Rad(80);

    /// <summary>Head on torso, nodding down: 60°.</summary>
    public static readonly double HeadFlexion = Rad(60);

    /// <summary>Head on torso, looking up: 55°.</summary>
    public static readonly double HeadExtension = Rad(55);

    /// <summary>Head on torso, tilting to a shoulder: 40°.</summary>
    public static readonly double HeadTilt = Rad(40);
}
