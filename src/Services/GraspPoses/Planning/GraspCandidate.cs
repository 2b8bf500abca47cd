using MMIStandard;

namespace MMIServices.GraspPoses;

/// <summary>How a grasp holds the object.</summary>
public enum GraspKind
{
    /// <summary>The palm rests on a side of the object (its surface normal there is within 45° of horizontal).</summary>
    Side,

    /// <summary>The palm rests on the top of the object (surface normal within 45° of straight up), palm down.</summary>
    Top,

    /// <summary>The hand stays where the posture has it and only the fingers close (<c>repositionHand = false</c>).</summary>
    Current,
}

/// <summary>
/// One way for a hand to grasp an object: the wrist's global pose (an intermediate-skeleton wrist target, as MOSIM's
/// reach and IK use it), the finger closure at that pose, and how suitable it is for the avatar's current posture.
/// </summary>
public sealed class GraspCandidate
{
    internal GraspCandidate(GraspKind kind, MVector3 contactPoint, MVector3 contactNormal, MVector3 fingerDirection, HandClosureResult closure, double suitability)
    {
        Kind = kind;
        ContactPoint = contactPoint;
        ContactNormal = contactNormal;
        FingerDirection = fingerDirection;
        Closure = closure;
        Suitability = suitability;
    }

    /// <summary>Which hand.</summary>
    public HandSide Hand => Closure.Hand;

    /// <summary>How the grasp holds the object.</summary>
    public GraspKind Kind { get; }

    /// <summary>Global position of the wrist joint (metres).</summary>
    public MVector3 WristPosition => Closure.WristPosition;

    /// <summary>Global rotation of the wrist joint.</summary>
    public MQuaternion WristRotation => Closure.WristRotation;

    /// <summary>Where the centre of the palm surface meets the object's surface (metres, world); for a palm wrapped over
    /// an edge, the point past the edge the knuckles are placed at.</summary>
    public MVector3 ContactPoint { get; }

    /// <summary>The object's outward surface normal where the palm rests (unit, world); the palm faces the opposite way.</summary>
    public MVector3 ContactNormal { get; }

    /// <summary>Direction of the straight fingers (unit, world).</summary>
    public MVector3 FingerDirection { get; }

    /// <summary>The closed fingers at this wrist pose: local finger rotations and fingertip positions.</summary>
    public HandClosureResult Closure { get; }

    /// <summary>Score for the current posture, higher is better (see <see cref="GraspPlanner"/>); only comparable
    /// among candidates of one call.</summary>
    public double Suitability { get; }

    /// <summary>The grasp in the shape of MOSIM's grasp pose service: six geometry constraints with
    /// <c>ParentObjectID = ""</c> and world transforms whose ID is the joint's name — the wrist (its global rotation),
    /// then the thumb, index, middle, ring and little fingertips (identity rotation).</summary>
    /// <returns>A new list of six constraints.</returns>
    public List<MGeometryConstraint> ToConstraints()
    {
        var constraints = new List<MGeometryConstraint>(6)
        {
            new(string.Empty) { ParentToConstraint = new MTransform(HandSides.Wrist(Hand).ToString(), Copy(WristPosition), new MQuaternion(WristRotation.X, WristRotation.Y, WristRotation.Z, WristRotation.W)) },
        };
        foreach (var tip in HandSides.Tips(Hand))
        {
            constraints.Add(new MGeometryConstraint(string.Empty) { ParentToConstraint = new MTransform(tip.ToString(), Copy(Closure.TipPositions[tip]), new MQuaternion(0, 0, 0, 1)) });
        }

        return constraints;
    }

    private static MVector3 Copy(MVector3 v) => new(v.X, v.Y, v.Z);
}

/// <summary>A grasp with both hands on opposite sides of the object, fingers pointing the same way.</summary>
public sealed class TwoHandedGrasp
{
    internal TwoHandedGrasp(GraspCandidate left, GraspCandidate right, double suitability)
    {
        Left = left;
        Right = right;
        Suitability = suitability;
    }

    /// <summary>The left hand's grasp.</summary>
    public GraspCandidate Left { get; }

    /// <summary>The right hand's grasp.</summary>
    public GraspCandidate Right { get; }

    /// <summary>Score for the current posture, higher is better; only comparable among pairs of one call.</summary>
    public double Suitability { get; }
}
