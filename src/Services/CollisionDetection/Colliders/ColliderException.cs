namespace MMIServices.CollisionDetection.Colliders;

/// <summary>Why a collider or transform was refused (<see cref="ColliderException.Error"/>).</summary>
public enum ColliderError
{
    /// <summary>A collider is null (the argument, or an entry of a <c>Colliders</c> list).</summary>
    MissingCollider = 1,

    /// <summary>A transform, or its position or rotation, is null.</summary>
    MissingTransform = 2,

    /// <summary>A position, rotation, offset or size is NaN or infinite.</summary>
    NonFiniteValue = 3,

    /// <summary>A rotation quaternion is (nearly) zero, so it is no rotation.</summary>
    InvalidRotation = 4,

    /// <summary>The properties the collider's <c>Type</c> needs are missing (e.g. a Box without <c>BoxColliderProperties</c>).</summary>
    MissingProperties = 5,

    /// <summary>A radius or height is negative.</summary>
    InvalidSize = 6,

    /// <summary>A capsule's <c>MainAxis</c> is the zero vector.</summary>
    InvalidMainAxis = 7,

    /// <summary>A mesh collider has no vertices or a triangle index outside its vertex list.</summary>
    InvalidMesh = 8,

    /// <summary>The collider has no geometry this library understands: an unknown <c>Type</c> value, or
    /// <c>Custom</c> without nested colliders.</summary>
    UnsupportedType = 9,

    /// <summary>Nested <c>Colliders</c> go deeper than <see cref="ColliderGeometry.MaxNestingDepth"/> (or form a cycle).</summary>
    TooDeep = 10,

    /// <summary>A collider tree has more than <see cref="ColliderGeometry.MaxColliders"/> colliders.</summary>
    TooManyColliders = 11,

    /// <summary>Two compound colliders need more than <see cref="CompoundQueries.MaxPairTests"/>
    /// part-against-part tests.</summary>
    TooComplex = 12,
}

/// <summary>
/// A collider or transform that cannot be turned into geometry. Derives from <see cref="ArgumentException"/>, so a
/// service call with such input fails like any call with a bad argument; <see cref="Error"/> says what is wrong
/// without parsing the message, and <see cref="ColliderId"/> which collider of a tree it is.
/// </summary>
public sealed class ColliderException : ArgumentException
{
    /// <summary>Creates the exception.</summary>
    /// <param name="error">What is wrong.</param>
    /// <param name="colliderId">The ID of the offending collider (or of the scene object), if known.</param>
    /// <param name="message">A sentence saying what is wrong and where.</param>
    /// <param name="paramName">The service argument the collider came from, if known.</param>
    public ColliderException(ColliderError error, string? colliderId, string message, string? paramName = null)
        : base(message, paramName)
    {
        Error = error;
        ColliderId = colliderId;
    }

    /// <summary>What is wrong.</summary>
    public ColliderError Error { get; }

    /// <summary>The ID of the offending collider or scene object, if known.</summary>
    public string? ColliderId { get; }
}
