namespace MMIStandard.Utils;

/// <summary>Creates scene objects with fresh ids, e.g. for tests and scripted scenes.</summary>
/// <remarks>Non-static, like MOSIM's class, so code that names the type keeps compiling.</remarks>
public class MSceneObjectFactory
{
    /// <summary>Creates a scene object at the origin with identity rotation.</summary>
    /// <param name="name">The object name.</param>
    /// <returns>A new object whose ID (a GUID) is also its transform's ID.</returns>
    public static MSceneObject CreateSceneObject(string name) =>
        CreateSceneObject(name, new MVector3(0, 0, 0), new MQuaternion(0, 0, 0, 1));

    /// <summary>Creates a scene object with a pose.</summary>
    /// <param name="name">The object name.</param>
    /// <param name="position">Position, copied so the caller's vector can be reused.</param>
    /// <param name="rotation">Rotation, copied likewise.</param>
    /// <param name="parent">Id of the parent transform, or null for a root object.</param>
    /// <returns>A new object whose ID (a GUID) is also its transform's ID.</returns>
    public static MSceneObject CreateSceneObject(string name, MVector3 position, MQuaternion rotation, string? parent = null)
    {
        ArgumentNullException.ThrowIfNull(name);
        ArgumentNullException.ThrowIfNull(position);
        ArgumentNullException.ThrowIfNull(rotation);
        // MOSIM gives the object and its transform the same GUID; code written against it finds either by one id.
        var id = Guid.NewGuid().ToString("D");
        var transform = new MTransform(id, new MVector3(position.X, position.Y, position.Z), new MQuaternion(rotation.X, rotation.Y, rotation.Z, rotation.W));
        if (parent is not null)
        {
            transform.Parent = parent;
        }

        return new MSceneObject(id, name, transform);
    }
}
