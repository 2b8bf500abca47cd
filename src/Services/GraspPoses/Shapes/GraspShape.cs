using System.Globalization;
using MMICSharp.Common.Numerics;
using MMIServices.Common;
using MMIStandard;

namespace MMIServices.GraspPoses;

/// <summary>
/// The solid a hand grasps, in world coordinates (metres), built from a scene object's collider. Every shape is convex,
/// so its signed distance is a convex function and the closest approach of a straight finger bone can be found by a
/// one-dimensional search along it.
/// </summary>
internal abstract class GraspShape
{
    // Golden-section steps for the closest point of a segment: the bracket shrinks to 0.618^16 ≈ 0.0005 of the segment,
    // a few hundredths of a millimetre on a finger bone, far inside the finger's radius.
    private const int SegmentSearchSteps = 16;
    private static readonly double InverseGolden = (Math.Sqrt(5) - 1) / 2;

    protected GraspShape(Vector3D centre, string description)
    {
        Centre = centre;
        Description = description;
    }

    /// <summary>The shape's centre in the world (metres).</summary>
    public Vector3D Centre { get; }

    /// <summary>What the shape is, with its size, for messages.</summary>
    public string Description { get; }

    /// <summary>Distance from the surface (metres): positive outside, negative inside.</summary>
    public abstract double SignedDistance(Vector3D point);

    /// <summary>The direction of the shape's longest extent (unit, world) and how elongated it is: 1 − (second-longest
    /// extent / longest extent), 0 for shapes without one longest direction (cubes, spheres, flat discs).</summary>
    public abstract (Vector3D Axis, double Elongation) LongAxis();

    /// <summary>The elongation of extents along an axis (<paramref name="along"/>) and across it (<paramref name="across"/>).</summary>
    protected static (Vector3D Axis, double Elongation) AxisIfLonger(Vector3D axis, double along, double across) =>
        along > across ? (axis, 1 - (across / along)) : (axis, 0);

    /// <summary>The smallest signed distance of any point of the segment from <paramref name="a"/> to <paramref name="b"/>;
    /// when it is at least <paramref name="enough"/>, possibly only a lower bound that is itself at least that.</summary>
    public double SegmentDistance(Vector3D a, Vector3D b, double enough = double.PositiveInfinity)
    {
        // A signed distance changes by at most the distance moved, so no point of the segment is closer than the
        // midpoint's distance minus half the length; that settles most tests without a search.
        var bound = SignedDistance(Vector3D.Lerp(a, b, 0.5)) - (Vector3D.Distance(a, b) / 2);
        if (bound >= enough)
        {
            return bound;
        }

        var lo = 0.0;
        var hi = 1.0;
        var x1 = hi - (InverseGolden * (hi - lo));
        var x2 = lo + (InverseGolden * (hi - lo));
        var f1 = SignedDistance(Vector3D.Lerp(a, b, x1));
        var f2 = SignedDistance(Vector3D.Lerp(a, b, x2));
        for (var i = 0; i < SegmentSearchSteps; i++)
        {
            if (f1 < f2)
            {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - (InverseGolden * (hi - lo));
                f1 = SignedDistance(Vector3D.Lerp(a, b, x1));
            }
            else
            {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + (InverseGolden * (hi - lo));
                f2 = SignedDistance(Vector3D.Lerp(a, b, x2));
            }
        }

        return Math.Min(Math.Min(f1, f2), Math.Min(SignedDistance(a), SignedDistance(b)));
    }

    /// <summary>The shape of a scene object's collider, placed by the object's transform and the collider's offsets.</summary>
    /// <param name="sceneObject">The object.</param>
    /// <returns>A box (also for mesh colliders: their bounds), cylinder, sphere or capsule.</returns>
    /// <exception cref="ArgumentException">The object is null, has no valid transform, has no collider, has a cone,
    /// custom or compound collider, or a collider without (positive, finite) sizes.</exception>
    public static GraspShape FromSceneObject(MSceneObject sceneObject)
    {
        if (sceneObject == null)
        {
            throw new ArgumentException("The scene object is null.", nameof(sceneObject));
        }

        var name = $"Scene object '{sceneObject.Name}' ({sceneObject.ID})";
        Require.Transform(sceneObject.Transform, name + " Transform");
        var collider = sceneObject.Collider ?? throw new ArgumentException(
            $"{name} has no collider; grasp poses need the object's size from a Box, Cylinder, Sphere, Capsule or Mesh collider.",
            nameof(sceneObject));

        var objectRotation = QuaternionD.From(sceneObject.Transform.Rotation).Normalized();
        var offset = collider.PositionOffset == null ? Vector3D.Zero : Vector3D.From(Require.FiniteVector(collider.PositionOffset, name + " collider PositionOffset"));
        var offsetRotation = collider.RotationOffset == null ? QuaternionD.Identity : QuaternionD.From(Require.Rotation(collider.RotationOffset, name + " collider RotationOffset")).Normalized();
        var centre = Vector3D.From(sceneObject.Transform.Position) + (objectRotation * offset);
        var rotation = (objectRotation * offsetRotation).Normalized();

        switch (collider.Type)
        {
            case MColliderType.Box:
                {
                    var size = collider.BoxColliderProperties?.Size
                        ?? throw new ArgumentException($"{name} has a Box collider without BoxColliderProperties.Size.", nameof(sceneObject));
                    Require.FiniteVector(size, name + " box size");
                    var half = new Vector3D(Math.Abs(size.X), Math.Abs(size.Y), Math.Abs(size.Z)) * 0.5;
                    if (Math.Min(half.X, Math.Min(half.Y, half.Z)) <= 0)
                    {
                        throw new ArgumentException(Invariant($"{name} has a Box collider of size ({size.X}, {size.Y}, {size.Z}) m; every side must be longer than zero."), nameof(sceneObject));
                    }

                    return new BoxShape(centre, rotation, half);
                }

            case MColliderType.Sphere:
                {
                    var properties = collider.SphereColliderProperties
                        ?? throw new ArgumentException($"{name} has a Sphere collider without SphereColliderProperties.", nameof(sceneObject));
                    return new SphereShape(centre, Positive(properties.Radius, name + " sphere radius"));
                }

            case MColliderType.Cylinder:
                {
                    var properties = collider.CylinderColliderProperties
                        ?? throw new ArgumentException($"{name} has a Cylinder collider without CylinderColliderProperties.", nameof(sceneObject));
                    return new CylinderShape(
                        centre,
                        rotation * Vector3D.UnitY,
                        Positive(properties.Radius, name + " cylinder radius"),
                        Positive(properties.Height, name + " cylinder height") / 2);
                }

            case MColliderType.Capsule:
                {
                    var properties = collider.CapsuleColliderProperties
                        ?? throw new ArgumentException($"{name} has a Capsule collider without CapsuleColliderProperties.", nameof(sceneObject));
                    var radius = Positive(properties.Radius, name + " capsule radius");
                    var height = Require.Finite(properties.Height, name + " capsule height");
                    var axis = Vector3D.UnitY;
                    if (properties.MainAxis != null)
                    {
                        axis = Vector3D.From(Require.FiniteVector(properties.MainAxis, name + " capsule MainAxis")).Normalized();
                        if (axis == Vector3D.Zero)
                        {
                            throw new ArgumentException($"{name} has a Capsule collider whose MainAxis is the zero vector.", nameof(sceneObject));
                        }
                    }

                    // Unity's capsule height includes both caps; a height below the diameter is a sphere.
                    return new CapsuleShape(centre, rotation * axis, radius, Math.Max(0, (Math.Abs(height) / 2) - radius));
                }

            case MColliderType.Mesh:
                {
                    var vertices = collider.MeshColliderProperties?.Vertices;
                    if (vertices == null || vertices.Count == 0)
                    {
                        throw new ArgumentException($"{name} has a Mesh collider without vertices.", nameof(sceneObject));
                    }

                    var min = new Vector3D(double.PositiveInfinity, double.PositiveInfinity, double.PositiveInfinity);
                    var max = -min;
                    foreach (var vertex in vertices)
                    {
                        var v = Vector3D.From(Require.FiniteVector(vertex, name + " mesh vertex"));
                        min = new Vector3D(Math.Min(min.X, v.X), Math.Min(min.Y, v.Y), Math.Min(min.Z, v.Z));
                        max = new Vector3D(Math.Max(max.X, v.X), Math.Max(max.Y, v.Y), Math.Max(max.Z, v.Z));
                    }

                    // The bounds of a flat mesh are given a millimetre of thickness so that they still have faces.
                    var half = (max - min) * 0.5;
                    half = new Vector3D(Math.Max(half.X, 0.0005), Math.Max(half.Y, 0.0005), Math.Max(half.Z, 0.0005));
                    return new BoxShape(centre + (rotation * ((min + max) * 0.5)), rotation, half, "bounds of a mesh");
                }

            default:
                throw new ArgumentException(
                    $"{name} has a {collider.Type} collider; grasp poses support Box, Cylinder, Sphere, Capsule and Mesh colliders.",
                    nameof(sceneObject));
        }
    }

    protected static string Invariant(FormattableString text) => text.ToString(CultureInfo.InvariantCulture);

    private static double Positive(double value, string name)
    {
        return double.IsFinite(value) && value > 0
            ? value
            : throw new ArgumentException(Invariant($"{name} must be a positive number of metres; got {value}."), name);
    }
}

/// <summary>A box: centre, rotation and half the side lengths along its local axes.</summary>
internal sealed class BoxShape : GraspShape
{
    private readonly QuaternionD _toLocal;

    public BoxShape(Vector3D centre, QuaternionD rotation, Vector3D halfExtents, string kind = "box")
        : base(centre, Invariant($"{kind} {2 * halfExtents.X:0.###} × {2 * halfExtents.Y:0.###} × {2 * halfExtents.Z:0.###} m"))
    {
        Rotation = rotation;
        HalfExtents = halfExtents;
        _toLocal = rotation.Conjugate;
    }

    /// <summary>The box's rotation in the world.</summary>
    public QuaternionD Rotation { get; }

    /// <summary>Half the side lengths along the box's local X, Y and Z axes (metres).</summary>
    public Vector3D HalfExtents { get; }

    /// <summary>The world direction of the box's local axis 0, 1 or 2.</summary>
    public Vector3D Axis(int axis) => Rotation * (axis switch { 0 => Vector3D.UnitX, 1 => Vector3D.UnitY, _ => Vector3D.UnitZ });

    public override (Vector3D Axis, double Elongation) LongAxis()
    {
        var extents = new[] { (Axis: 0, Extent: HalfExtents.X), (Axis: 1, Extent: HalfExtents.Y), (Axis: 2, Extent: HalfExtents.Z) }
            .OrderByDescending(e => e.Extent)
            .ToArray();
        return (Axis(extents[0].Axis), 1 - (extents[1].Extent / extents[0].Extent));
    }

    public override double SignedDistance(Vector3D point)
    {
        var local = _toLocal * (point - Centre);
        var qx = Math.Abs(local.X) - HalfExtents.X;
        var qy = Math.Abs(local.Y) - HalfExtents.Y;
        var qz = Math.Abs(local.Z) - HalfExtents.Z;
        var outside = new Vector3D(Math.Max(qx, 0), Math.Max(qy, 0), Math.Max(qz, 0)).Length;
        return outside + Math.Min(Math.Max(qx, Math.Max(qy, qz)), 0);
    }
}

/// <summary>A cylinder: centre, unit axis, radius and half height.</summary>
internal sealed class CylinderShape : GraspShape
{
    public CylinderShape(Vector3D centre, Vector3D axis, double radius, double halfHeight)
        : base(centre, Invariant($"cylinder of radius {radius:0.###} m and height {2 * halfHeight:0.###} m"))
    {
        Axis = axis.Normalized();
        Radius = radius;
        HalfHeight = halfHeight;
    }

    public Vector3D Axis { get; }

    public double Radius { get; }

    public double HalfHeight { get; }

    public override (Vector3D Axis, double Elongation) LongAxis() => AxisIfLonger(Axis, HalfHeight, Radius);

    public override double SignedDistance(Vector3D point)
    {
        var relative = point - Centre;
        var along = Vector3D.Dot(relative, Axis);
        var radial = (relative - (Axis * along)).Length;
        var dr = radial - Radius;
        var dh = Math.Abs(along) - HalfHeight;
        return Math.Min(Math.Max(dr, dh), 0) + new Vector3D(Math.Max(dr, 0), Math.Max(dh, 0), 0).Length;
    }
}

/// <summary>A sphere: centre and radius.</summary>
internal sealed class SphereShape : GraspShape
{
    public SphereShape(Vector3D centre, double radius)
        : base(centre, Invariant($"sphere of radius {radius:0.###} m"))
    {
        Radius = radius;
    }

    public double Radius { get; }

    public override (Vector3D Axis, double Elongation) LongAxis() => (Vector3D.UnitY, 0);

    public override double SignedDistance(Vector3D point) => Vector3D.Distance(point, Centre) - Radius;
}

/// <summary>A capsule: the points within <see cref="Radius"/> of the segment of half length <see cref="HalfLength"/>
/// along <see cref="Axis"/> through the centre.</summary>
internal sealed class CapsuleShape : GraspShape
{
    public CapsuleShape(Vector3D centre, Vector3D axis, double radius, double halfLength)
        : base(centre, Invariant($"capsule of radius {radius:0.###} m and height {(2 * halfLength) + (2 * radius):0.###} m"))
    {
        Axis = axis.Normalized();
        Radius = radius;
        HalfLength = halfLength;
    }

    public Vector3D Axis { get; }

    public double Radius { get; }

    /// <summary>Half the length of the cylindrical part (metres); zero for a sphere.</summary>
    public double HalfLength { get; }

    public override (Vector3D Axis, double Elongation) LongAxis() => AxisIfLonger(Axis, HalfLength + Radius, Radius);

    public override double SignedDistance(Vector3D point)
    {
        var along = Math.Clamp(Vector3D.Dot(point - Centre, Axis), -HalfLength, HalfLength);
        return Vector3D.Distance(point, Centre + (Axis * along)) - Radius;
    }
}
