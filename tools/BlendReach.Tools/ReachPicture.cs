using System.Globalization;
using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMIStandard;
using MMUs.BlendReach;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Synthesis;
using ScottPlot;
using SkiaSharp;

namespace BlendReach.Tools;

/// <summary>Draws the reachable volume of the default avatar's right arm as slices (horizontal ones at several heights,
/// one vertical through the shoulder), coloured by the reach-distance parameter, with the anatomical region a reach MMU
/// must cover outlined, and the arm's final postures and wrist paths for a few targets of that region.</summary>
internal static class ReachPicture
{
    private const int Bins = 6;
    private const double Raster = 0.01;

    // Targets of the anatomical region to show the arm at: (azimuth degrees, elevation degrees, distance / arm length).
    private static readonly (double Azimuth, double Elevation, double Reach)[] Shown =
        [(0, 0, 0.85), (45, -40, 0.62), (-25, 25, 0.5), (60, 20, 0.8), (15, -65, 0.75), (-30, -25, 0.46)];

    public static void Render(string clipsFolder, string output, string? panelsFolder = null)
    {
        var avatar = DefaultAvatar.Create("picture");
        var mmu = new BlendReachMMU();
        var defaultClips = string.Equals(Path.GetFullPath(clipsFolder), Path.GetFullPath(Path.Combine("src", "MMUs", "BlendReach", "Clips")), StringComparison.Ordinal);
        var init = mmu.Initialize(avatar, defaultClips ? [] : new(global::System.StringComparer.Ordinal) { ["ClipsFolder"] = clipsFolder });
        if (!init.Successful)
        {
            throw new InvalidOperationException(string.Join("; ", init.LogData));
        }

        var model = mmu.Model!;
        var library = model.Library;
        var skeleton = library.Skeleton;
        var rest = library.RestPose();
        var gp = new Vector3D[skeleton.Count];
        var gr = new QuaternionD[skeleton.Count];
        skeleton.Forward(rest, gp, gr);
        var arm = library.RightArm;
        var pelvis = gp[arm.Pelvis];
        var shoulder = gp[arm.Shoulder];
        var length = arm.UpperLength + arm.LowerLength;
        var hip = gp[skeleton[MJointType.RightHip]].Y;
        var head = gp[skeleton[MJointType.HeadJoint]].Y;

        bool Inside(Vector3D world, out double w)
        {
            var plan = model.Plan(world - pelvis, ReachSide.Right, interpolate: true, polish: false);
            w = plan.W;
            return plan.Gap < 0.003;
        }

        var panels = new List<Plot>();
        foreach (var dy in new[] { 0.15, 0.0, -0.2, -0.4 })
        {
            var y = shoulder.Y + dy;
            var plot = Slice((x, z) => new Vector3D(x, y, z), Inside, -0.45, 0.85, -0.55, 0.8);
            Bones(plot, skeleton, gp, p => p.X, p => p.Z, Colors.Gray);
            Region(plot, shoulder, length, dy, y >= hip && y <= head);
            plot.Title(string.Create(CultureInfo.InvariantCulture, $"slice {y:F2} m high (shoulder {(dy >= 0 ? "+" : "−")}{Math.Abs(dy):F2} m), top view"));
            plot.XLabel("right [m]");
            plot.YLabel("forward [m]");
            panels.Add(plot);
        }

        var side = Slice((z, y) => new Vector3D(shoulder.X, y, z), Inside, -0.55, 0.8, 0.6, 2.05);
        Bones(side, skeleton, gp, p => p.Z, p => p.Y, Colors.Gray);
        side.Title("vertical slice through the shoulder, side view");
        side.XLabel("forward [m]");
        side.YLabel("up [m]");
        var hipLine = side.Add.HorizontalLine(hip, 1, Colors.Black, LinePattern.Dotted);
        var headLine = side.Add.HorizontalLine(head, 1, Colors.Black, LinePattern.Dotted);
        _ = (hipLine, headLine);
        panels.Add(side);

        var (front, top, sideArm) = ArmViews(mmu, library, skeleton, shoulder, length);
        panels.Add(front);
        panels.Add(sideArm);
        panels.Add(top);

        const int w = 700;
        const int h = 640;
        using var surface = SKSurface.Create(new SKImageInfo(4 * w, 2 * h));
        surface.Canvas.Clear(SKColors.White);
        for (var n = 0; n < panels.Count; n++)
        {
            using var bitmap = SKBitmap.Decode(panels[n].GetImage(w, h).GetImageBytes());
            surface.Canvas.DrawBitmap(bitmap, n % 4 * w, n / 4 * h);
        }

        if (panelsFolder != null)
        {
            // Each panel on its own, larger, for looking at the details.
            Directory.CreateDirectory(panelsFolder);
            for (var n = 0; n < panels.Count; n++)
            {
                panels[n].SavePng(Path.Combine(panelsFolder, $"panel-{n + 1}.png"), 1000, 900);
            }
        }

        Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(output))!);
        using var image = surface.Snapshot();
        using var data = image.Encode(SKEncodedImageFormat.Png, 100);
        using var file = File.Create(output);
        data.SaveTo(file);
        Console.WriteLine($"Wrote {output}");
    }

    private delegate bool InsideTest(Vector3D world, out double w);

    private static Plot Slice(Func<double, double, Vector3D> at, InsideTest inside, double x0, double x1, double y0, double y1)
    {
        var plot = new Plot();
        var xs = Enumerable.Range(0, Bins).Select(_ => new List<double>()).ToArray();
        var ys = Enumerable.Range(0, Bins).Select(_ => new List<double>()).ToArray();
        for (var a = x0; a <= x1; a += Raster)
        {
            for (var b = y0; b <= y1; b += Raster)
            {
                if (inside(at(a, b), out var w))
                {
                    var bin = Math.Min((int)(w * Bins), Bins - 1);
                    xs[bin].Add(a);
                    ys[bin].Add(b);
                }
            }
        }

        for (var bin = 0; bin < Bins; bin++)
        {
            // Blue (elbow bent) to red (arm extended).
            var hue = 240f * (1 - ((bin + 0.5f) / Bins)) / 360f;
            var markers = plot.Add.Markers(xs[bin].ToArray(), ys[bin].ToArray(), MarkerShape.FilledSquare, 3.5f, Color.FromHSL(hue, 0.75f, 0.6f));
            markers.LegendText = bin == 0 ? "elbow bent (w = 0)" : bin == Bins - 1 ? "arm extended (w = 1)" : string.Empty;
        }

        plot.Axes.SetLimits(x0, x1, y0, y1);
        plot.Axes.SquareUnits();
        plot.ShowLegend(Alignment.LowerRight);
        return plot;
    }

    private static void Region(Plot plot, Vector3D shoulder, double length, double dy, bool inBand)
    {
        // The anatomical region of the issue: 0.25–0.50 m from the shoulder of a 0.56 m arm (scaled to this arm),
        // 30° across the body to 60° to the side, hip to head height; at this height a ring sector.
        if (!inBand)
        {
            return;
        }

        var inner = Math.Sqrt(Math.Max(0, Math.Pow(0.25 / 0.56 * length, 2) - (dy * dy)));
        var outer = Math.Sqrt(Math.Max(0, Math.Pow(0.50 / 0.56 * length, 2) - (dy * dy)));
        var xs = new List<double>();
        var ys = new List<double>();
        for (var a = -30.0; a <= 60; a += 2)
        {
            xs.Add(shoulder.X + (outer * Math.Sin(a * Math.PI / 180)));
            ys.Add(shoulder.Z + (outer * Math.Cos(a * Math.PI / 180)));
        }

        for (var a = 60.0; a >= -30; a -= 2)
        {
            xs.Add(shoulder.X + (inner * Math.Sin(a * Math.PI / 180)));
            ys.Add(shoulder.Z + (inner * Math.Cos(a * Math.PI / 180)));
        }

        xs.Add(xs[0]);
        ys.Add(ys[0]);
        var line = plot.Add.ScatterLine(xs.ToArray(), ys.ToArray(), Colors.Black);
        line.LineWidth = 2;
        line.LegendText = "anatomical region";
    }

    private static void Bones(Plot plot, SkeletonModel skeleton, Vector3D[] gp, Func<Vector3D, double> x, Func<Vector3D, double> y, Color color)
    {
        for (var i = 0; i < skeleton.Count; i++)
        {
            var p = skeleton.Parent[i];
            if (p < 0 || skeleton.Types[i] == MJointType.PelvisCentre)
            {
                continue;
            }

            var line = plot.Add.Line(x(gp[p]), y(gp[p]), x(gp[i]), y(gp[i]));
            line.Color = color;
            line.LineWidth = 2;
        }
    }

    private static (Plot Front, Plot Top, Plot Side) ArmViews(BlendReachMMU mmu, MMUs.BlendReach.Blending.ClipLibrary library, SkeletonModel skeleton, Vector3D shoulder, double length)
    {
        var front = new Plot();
        var top = new Plot();
        var side = new Plot();
        var rest = skeleton.ToValues(library.RestPose());
        var arm = library.RightArm;
        var gp = new Vector3D[skeleton.Count];
        var gr = new QuaternionD[skeleton.Count];
        skeleton.Forward(library.RestPose(), gp, gr);
        foreach (var plot in new[] { front, top, side })
        {
            var view = plot == front ? ((Func<Vector3D, double>)(p => p.X), (Func<Vector3D, double>)(p => p.Y)) : plot == top ? (p => p.X, p => p.Z) : (p => p.Z, p => p.Y);
            Bones(plot, skeleton, gp, view.Item1, view.Item2, Colors.LightGray);
        }

        var palette = new ScottPlot.Palettes.Category10();
        for (var n = 0; n < Shown.Length; n++)
        {
            var (az, el, reach) = Shown[n];
            var target = shoulder + (ReachSynthesizer.Direction(az, el) * (reach * length));
            var instruction = new MInstruction($"picture-{n}", "reach", "Pose/Reach")
            {
                Properties = new(StringComparer.Ordinal) { ["TargetPosition"] = FormattableString.Invariant($"{target.X:R},{target.Y:R},{target.Z:R}") },
            };
            var start = new MAvatarPostureValues("picture", rest);
            if (!mmu.AssignInstruction(instruction, new MSimulationState(start, start)).Successful)
            {
                throw new InvalidOperationException($"The picture's target {n} was refused.");
            }

            var path = new List<Vector3D>();
            var posture = rest;
            for (var step = 0; step < 300; step++)
            {
                var result = mmu.DoStep(1 / 30.0, new MSimulationState(start, new MAvatarPostureValues("picture", posture)));
                posture = result.Posture.PostureData;
                skeleton.Forward(skeleton.FromValues(posture), gp, gr);
                path.Add(gp[arm.Wrist]);
                if (result.Events.Any(e => string.Equals(e.Type, "end", StringComparison.Ordinal)))
                {
                    break;
                }
            }

            var color = palette.GetColor(n);
            foreach (var (plot, x, y) in new (Plot, Func<Vector3D, double>, Func<Vector3D, double>)[] { (front, p => p.X, p => p.Y), (top, p => p.X, p => p.Z), (side, p => p.Z, p => p.Y) })
            {
                var wristPath = plot.Add.ScatterLine(path.Select(x).ToArray(), path.Select(y).ToArray(), color);
                wristPath.LinePattern = LinePattern.Dotted;
                wristPath.LineWidth = 1.5f;
                foreach (var (a, b) in new[] { (skeleton.Parent[arm.Spine[0]], arm.Spine[0]), (arm.Spine[0], arm.Spine[1]), (arm.Spine[1], arm.Spine[2]), (arm.Spine[2], arm.Shoulder), (arm.Shoulder, arm.Elbow), (arm.Elbow, arm.Wrist) })
                {
                    var bone = plot.Add.Line(x(gp[a]), y(gp[a]), x(gp[b]), y(gp[b]));
                    bone.Color = color;
                    bone.LineWidth = 3;
                }

                var marker = plot.Add.Marker(x(target), y(target), MarkerShape.OpenCircle, 12, color);
                _ = marker;
            }
        }

        front.Title("the arm at six targets of the region, front view\n(circles: targets, dotted: wrist paths from rest)");
        front.XLabel("right [m]");
        front.YLabel("up [m]");
        side.Title("the same reaches, side view");
        side.XLabel("forward [m]");
        side.YLabel("up [m]");
        top.Title("the same reaches, top view");
        top.XLabel("right [m]");
        top.YLabel("forward [m]");
        front.Axes.SetLimits(-0.35, 0.75, 0.75, 1.85);
        side.Axes.SetLimits(-0.4, 0.7, 0.75, 1.85);
        top.Axes.SetLimits(-0.35, 0.75, -0.35, 0.75);
        foreach (var plot in new[] { front, top, side })
        {
            plot.Axes.SquareUnits();
        }

        return (front, top, side);
    }
}
