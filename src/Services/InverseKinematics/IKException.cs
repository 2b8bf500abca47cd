namespace MMIServices.InverseKinematics;

/// <summary>What was wrong with a request the IK refused (<see cref="IKException.Code"/>).</summary>
public enum IKErrorCode
{
    /// <summary>A required argument, list or list element is null.</summary>
    MissingArgument = 1,

    /// <summary>A number is NaN or infinite, or a quaternion has (nearly) zero length.</summary>
    InvalidNumber = 2,

    /// <summary>The PostureData has a different number of values than the avatar's skeleton defines.</summary>
    PostureLength = 3,

    /// <summary>A constraint names a joint the avatar's skeleton does not have.</summary>
    MissingJoint = 4,

    /// <summary>A constraint names a joint this solver does not drive (only wrists, ankles/balls, pelvis, head and root).</summary>
    UnsupportedJoint = 5,

    /// <summary>A constraint is of a kind this solver does not solve (not a joint geometry constraint) or is malformed
    /// (neither position nor rotation, an interval with Min &gt; Max, a weighting factor outside [0, 1], ...).</summary>
    InvalidConstraint = 6,

    /// <summary>A properties map holds a key the IK does not know, or a value it cannot parse.</summary>
    UnknownProperty = 7,

    /// <summary>A constraint is relative to a scene object, but no scene was given or the scene does not know the object.</summary>
    UnknownSceneObject = 8,

    /// <summary>The avatar description cannot be used (no joints, repeated IDs, a parent after its child, ...).</summary>
    InvalidAvatar = 9,

    /// <summary>A legacy <c>MIKProperty</c> is malformed (wrong number of values, unknown end effector).</summary>
    InvalidIKProperty = 10,
}

/// <summary>
/// The IK refused a request: the input was wrong, never the solver. <see cref="Exception.Message"/> says what is wrong
/// and where (constraint index and ID, joint, value index); <see cref="Code"/> classifies it so callers need not match
/// message text. A service host turns it into a Thrift <c>TApplicationException</c>; in-process callers catch it.
/// </summary>
public sealed class IKException : ArgumentException
{
    /// <summary>Creates a refusal.</summary>
    /// <param name="code">What kind of input was wrong.</param>
    /// <param name="message">What is wrong, in words a caller can act on.</param>
    public IKException(IKErrorCode code, string message)
        : base(message)
    {
        Code = code;
    }

    /// <summary>What kind of input was wrong.</summary>
    public IKErrorCode Code { get; }
}
