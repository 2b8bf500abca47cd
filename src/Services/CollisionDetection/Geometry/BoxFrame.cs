using System.Runtime.InteropServices;
using MMICSharp.Common.Numerics;

namespace MMIServices.CollisionDetection.Geometry;

/// <summary>A box shape unpacked into centre, unit axes and extents, with its corners and edges, for the queries.</summary>
[StructLayout(LayoutKind.Auto)]
internal readonly struct BoxFrame
{
    // Corner i has sign (+/−) on axis k when bit k of i is set/clear; an edge joins two corners differing in one bit.
    private static readonly (int A, int B)[] EdgeCorners =
    [
        (0, 1), (2, 3), (4, 5), (6, 7), // along X
        (0, 2), (1, 3), (4, 6), (5, 7), // along Y
        (0, 4), (1, 5), (2, 6), (3, 7), // along Z
    ];

    public BoxFrame(in ConvexShape box)
    {
        Center = box.SegmentStart;
        Rotation = box.Rotation;
        AxisX = box.Rotation * Vector3D.UnitX;
        AxisY = box.Rotation * Vector3D.UnitY;
        AxisZ = box.Rotation * Vector3D.UnitZ;
        Extents = box.HalfExtents;
    }

    public Vector3D Center { get; }

    public QuaternionD Rotation { get; }

    public Vector3D AxisX { get; }

    public Vector3D AxisY { get; }

    public Vector3D AxisZ { get; }

    public Vector3D Extents { get; }

    public Vector3D Axis(int k) => k switch { 0 => AxisX, 1 => AxisY, _ => AxisZ };

    /// <summary>Half the width of the box's projection onto the unit direction <paramref name="n"/>.</summary>
    public double Reach(Vector3D n) =>
        (Math.Abs(Vector3D.Dot(n, AxisX)) * Extents.X) + (Math.Abs(Vector3D.Dot(n, AxisY)) * Extents.Y) + (Math.Abs(Vector3D.Dot(n, AxisZ)) * Extents.Z);

    public Vector3D ToLocal(Vector3D world)
    {
        var d = world - Center;
        return new Vector3D(Vector3D.Dot(d, AxisX), Vector3D.Dot(d, AxisY), Vector3D.Dot(d, AxisZ));
    }

    public Vector3D ToWorld(Vector3D local) => Center + (AxisX * local.X) + (AxisY * local.Y) + (AxisZ * local.Z);

    public Vector3D Corner(int i) => ToWorld(new Vector3D(
        (i & 1) != 0 ? Extents.X : -Extents.X,
        (i & 2) != 0 ? Extents.Y : -Extents.Y,
        (i & 4) != 0 ? Extents.Z : -Extents.Z));

    public void Corners(Span<Vector3D> corners)
    {
        for (var i = 0; i < 8; i++)
        {
            corners[i] = Corner(i);
        }
    }

    public static (int A, int B) Edge(int e) => EdgeCorners[e];

    /// <summary>The point of the box nearest to <paramref name="world"/> and the distance to it (0 inside).</summary>
    public Vector3D ClosestPoint(Vector3D world, out double distance)
    {
        var local = ToLocal(world);
        var clamped = new Vector3D(
            Math.Clamp(local.X, -Extents.X, Extents.X),
            Math.Clamp(local.Y, -Extents.Y, Extents.Y),
            Math.Clamp(local.Z, -Extents.Z, Extents.Z));
        distance = (local - clamped).Length;
        return ToWorld(clamped);
    }

    /// <summary>The parameter range [t0, t1] ⊆ [0, 1] of the segment from <paramref name="a"/> to <paramref name="b"/>
    /// inside the closed box, or false when the segment misses it.</summary>
    public bool ClipSegment(Vector3D a, Vector3D b, out double t0, out double t1)
    {
        var la = ToLocal(a);
        var lb = ToLocal(b);
        t0 = 0;
        t1 = 1;
        for (var k = 0; k < 3; k++)
        {
            var start = la[k];
            var delta = lb[k] - start;
            var e = Extents[k];
            if (Math.Abs(delta) < 1e-300)
            {
                if (start < -e || start > e)
                {
                    return false;
                }

                continue;
            }

            var ta = (-e - start) / delta;
            var tb = (e - start) / delta;
            if (ta > tb)
            {
                (ta, tb) = (tb, ta);
            }

            t0 = Math.Max(t0, ta);
            t1 = Math.Min(t1, tb);
            if (t0 > t1)
            {
                return false;
            }
        }

        return true;
    }
}
