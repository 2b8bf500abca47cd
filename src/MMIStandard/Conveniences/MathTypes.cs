namespace MMIStandard;

/// <summary>3-D vector or point in metres, in the MMI frame (Unity's: left-handed, Y up) (IDL: math.thrift).</summary>
public partial class MVector3
{
    /// <summary>A new (0, 0, 0). A fresh instance each time, since the generated type is mutable.</summary>
    public static MVector3 Zero => new(0, 0, 0);
}

/// <summary>Rotation quaternion; fields in X, Y, Z, W order (IDL: math.thrift).</summary>
public partial class MQuaternion
{
    /// <summary>A new identity rotation (0, 0, 0, 1). A fresh instance each time, since the generated type is mutable.</summary>
    public static MQuaternion Identity => new(0, 0, 0, 1);
}

/// <summary>Identified rigid transform: position in metres, rotation as a quaternion, optional parent scene object (IDL: math.thrift).</summary>
public partial class MTransform
{
    /// <summary>A transform at the origin with identity rotation, identified by <paramref name="id"/>.</summary>
    public static MTransform Identity(string id) => new(id, MVector3.Zero, MQuaternion.Identity);
}
