using System.Globalization;
using MMICSharp.Common;
using MMIServices.GraspPoses;
using MMIStandard;
using ScottPlot;

namespace MmuPictures;

/// <summary>docs/images/grasps.png: hands of the grasp pose service's best candidates on a few objects, drawn from
/// the intermediate skeleton after setting the candidate's wrist pose and finger rotations, in three views.</summary>
internal static class GraspPicture
{
    private const string AvatarId = "picture-avatar";

    public static int Render(FileInfo output, int width, int height)
    {
        if (width < 300 || height < 300)
        {
            Console.Error.WriteLine("The picture must be at least 300 x 300 pixels.");
            return 2;
        }

        var avatar = DefaultAvatar.Create(AvatarId);
        var planner = new GraspPlanner(avatar);
        var rest = RestPosture(avatar);
        var tilted = MQuaternionExtensions.FromEuler(new MVector3(0, 35, 20));
        var scenes = new (string Title, MSceneObject Object, Func<IReadOnlyList<(HandSide Hand, GraspCandidate Grasp)>> Grasps)[]
        {
            ("Box 12 × 20 × 10 cm, right hand, best top grasp", Box("box", new MVector3(0.22, 1.05, 0.3), new MVector3(0.12, 0.2, 0.1), null), null!),
            ("Same box, best grasp (side)", Box("box", new MVector3(0.22, 1.05, 0.3), new MVector3(0.12, 0.2, 0.1), null), null!),
            ("Tilted box 30 × 8 × 15 cm, right hand", Box("tilted", new MVector3(0.15, 1.05, 0.32), new MVector3(0.3, 0.08, 0.15), tilted), null!),
            ("Bottle (cylinder r 3.5 cm, 24 cm), right hand", Cylinder("bottle", new MVector3(0.22, 1.0, 0.3), 0.035, 0.24), null!),
            ("Box 40 × 25 × 30 cm, both hands", Box("crate", new MVector3(0, 0.95, 0.35), new MVector3(0.4, 0.25, 0.3), null), null!),
            ("Ball (sphere r 6 cm), left hand", Sphere("ball", new MVector3(-0.22, 1.05, 0.3), 0.06), null!),
        };
        scenes[0].Grasps = () => [(HandSide.Right, planner.Plan(rest, HandSide.Right, scenes[0].Object).First(g => g.Kind == GraspKind.Top))];
        scenes[1].Grasps = () => [(HandSide.Right, planner.Plan(rest, HandSide.Right, scenes[1].Object)[0])];
        scenes[2].Grasps = () => [(HandSide.Right, planner.Plan(rest, HandSide.Right, scenes[2].Object)[0])];
        scenes[3].Grasps = () => [(HandSide.Right, planner.Plan(rest, HandSide.Right, scenes[3].Object)[0])];
        scenes[4].Grasps = () =>
        {
            var pair = planner.PlanTwoHanded(rest, scenes[4].Object)[0];
            return [(HandSide.Left, pair.Left), (HandSide.Right, pair.Right)];
        };
        scenes[5].Grasps = () => [(HandSide.Left, planner.Plan(rest, HandSide.Left, scenes[5].Object)[0])];

        var views = new (string Name, Func<MVector3, (double, double)> Project, string X, string Y)[]
        {
            ("front, seen by the avatar", v => (v.X, v.Y), "x (right) [m]", "y (up) [m]"),
            ("side, from the right", v => (v.Z, v.Y), "z (forward) [m]", "y (up) [m]"),
            ("top", v => (v.X, v.Z), "x (right) [m]", "z (forward) [m]"),
        };

        var multiplot = new Multiplot();
        multiplot.AddPlots(scenes.Length * views.Length);
        multiplot.Layout = new ScottPlot.MultiplotLayouts.Grid(scenes.Length, views.Length);
        for (var s = 0; s < scenes.Length; s++)
        {
            var grasps = scenes[s].Grasps();
            var edges = Wireframe(scenes[s].Object);
            var hands = grasps.Select(g => HandLines(avatar, rest, g.Hand, g.Grasp)).ToList();
            for (var v = 0; v < views.Length; v++)
            {
                var plot = multiplot.GetPlot((s * views.Length) + v);
                plot.Title(v == 0 ? scenes[s].Title : views[v].Name, 12);
                plot.XLabel(views[v].X, 10);
                plot.YLabel(views[v].Y, 10);
                foreach (var edge in edges)
                {
                    Line(plot, edge.Select(views[v].Project).ToArray(), Colors.Gray, 1);
                }

                foreach (var hand in hands)
                {
                    foreach (var (points, isThumb) in hand)
                    {
                        var projected = points.Select(views[v].Project).ToArray();
                        Line(plot, projected, isThumb ? Colors.OrangeRed : Colors.Blue, 2);
                        var tip = plot.Add.Marker(projected[^1].Item1, projected[^1].Item2, MarkerShape.FilledCircle, 5, isThumb ? Colors.OrangeRed : Colors.Blue);
                        tip.LegendText = string.Empty;
                    }
                }

                plot.Axes.SquareUnits();
            }
        }

        output.Directory?.Create();
        multiplot.SavePng(output.FullName, width, height);
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"wrote {output.FullName} ({width} x {height})"));
        return 0;
    }

    /// <summary>Standing with the arms hanging down a little away from the body.</summary>
    internal static MAvatarPostureValues RestPosture(MAvatarDescription avatar)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        // A turn about +Z takes +X toward +Y, so the right arm (along +X in the T-pose) comes down by a negative angle.
        foreach (var (shoulder, sign) in new[] { (MJointType.LeftShoulder, 1.0), (MJointType.RightShoulder, -1.0) })
        {
            var down = MQuaternionExtensions.AngleAxis(sign * 80, new MVector3(0, 0, 1));
            skeleton.SetGlobalJointRotation(AvatarId, shoulder, down.Multiply(skeleton.GetGlobalJointRotation(AvatarId, shoulder)));
        }

        return skeleton.RecomputeCurrentPostureValues(AvatarId);
    }

    /// <summary>Wrist-to-tip polylines of every finger of a grasp, read from the skeleton after setting the wrist and the
    /// finger rotations the way an MMU would.</summary>
    private static List<(MVector3[] Points, bool IsThumb)> HandLines(MAvatarDescription avatar, MAvatarPostureValues rest, HandSide hand, GraspCandidate grasp)
    {
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        skeleton.SetChannelData(rest);
        var wrist = HandSides.Wrist(hand);
        skeleton.SetGlobalJointRotation(AvatarId, wrist, grasp.WristRotation);
        skeleton.SetGlobalJointPosition(AvatarId, wrist, grasp.WristPosition);
        foreach (var (joint, rotation) in grasp.Closure.LocalRotations)
        {
            skeleton.SetLocalJointRotation(AvatarId, joint, rotation);
        }

        var wristPosition = skeleton.GetGlobalJointPosition(AvatarId, wrist);
        var lines = new List<(MVector3[] Points, bool IsThumb)>();
        foreach (var finger in HandSides.Fingers)
        {
            MVector3[] points = [wristPosition, .. HandSides.Chain(hand, finger).Select(j => skeleton.GetGlobalJointPosition(AvatarId, j))];
            lines.Add((points, finger == Finger.Thumb));
        }

        return lines;
    }

    private static void Line(Plot plot, (double X, double Y)[] points, Color color, float width)
    {
        var line = plot.Add.ScatterLine(points.Select(p => p.X).ToArray(), points.Select(p => p.Y).ToArray(), color);
        line.LineWidth = width;
        line.MarkerSize = 0;
    }

    private static List<MVector3[]> Wireframe(MSceneObject sceneObject)
    {
        var rotation = sceneObject.Transform.Rotation;
        var centre = sceneObject.Transform.Position;
        MVector3 World(double x, double y, double z) => rotation.Multiply(new MVector3(x, y, z)).Add(centre);
        var collider = sceneObject.Collider!;
        var lines = new List<MVector3[]>();
        switch (collider.Type)
        {
            case MColliderType.Box:
                var h = collider.BoxColliderProperties!.Size.Multiply(0.5);
                foreach (var a in new[] { -1, 1 })
                {
                    foreach (var b in new[] { -1, 1 })
                    {
                        lines.Add([World(-h.X, a * h.Y, b * h.Z), World(h.X, a * h.Y, b * h.Z)]);
                        lines.Add([World(a * h.X, -h.Y, b * h.Z), World(a * h.X, h.Y, b * h.Z)]);
                        lines.Add([World(a * h.X, b * h.Y, -h.Z), World(a * h.X, b * h.Y, h.Z)]);
                    }
                }

                break;
            case MColliderType.Cylinder:
                var (r, half) = (collider.CylinderColliderProperties!.Radius, collider.CylinderColliderProperties.Height / 2);
                foreach (var y in new[] { -half, half })
                {
                    lines.Add([.. Enumerable.Range(0, 49).Select(i => World(r * Math.Cos(i * Math.PI / 24), y, r * Math.Sin(i * Math.PI / 24)))]);
                }

                foreach (var angle in new[] { 0, 0.5, 1, 1.5 })
                {
                    lines.Add([World(r * Math.Cos(angle * Math.PI), -half, r * Math.Sin(angle * Math.PI)), World(r * Math.Cos(angle * Math.PI), half, r * Math.Sin(angle * Math.PI))]);
                }

                break;
            case MColliderType.Sphere:
                var radius = collider.SphereColliderProperties!.Radius;
                var circle = Enumerable.Range(0, 49).Select(i => (Math.Cos(i * Math.PI / 24) * radius, Math.Sin(i * Math.PI / 24) * radius)).ToArray();
                lines.Add([.. circle.Select(c => World(c.Item1, c.Item2, 0))]);
                lines.Add([.. circle.Select(c => World(0, c.Item1, c.Item2))]);
                lines.Add([.. circle.Select(c => World(c.Item1, 0, c.Item2))]);
                break;
            default:
                break;
        }

        return lines;
    }

    private static MSceneObject Box(string id, MVector3 position, MVector3 size, MQuaternion? rotation) =>
        new(id, id, new MTransform(id, position, rotation ?? new MQuaternion(0, 0, 0, 1)))
        {
            Collider = new MCollider(id, MColliderType.Box) { BoxColliderProperties = new MBoxColliderProperties(size) },
        };

    private static MSceneObject Cylinder(string id, MVector3 position, double radius, double height) =>
        new(id, id, new MTransform(id, position, new MQuaternion(0, 0, 0, 1)))
        {
            Collider = new MCollider(id, MColliderType.Cylinder) { CylinderColliderProperties = new MCylinderColliderProperties(radius, height) },
        };

    private static MSceneObject Sphere(string id, MVector3 position, double radius) =>
        new(id, id, new MTransform(id, position, new MQuaternion(0, 0, 0, 1)))
        {
            Collider = new MCollider(id, MColliderType.Sphere) { SphereColliderProperties = new MSphereColliderProperties(radius) },
        };
}
