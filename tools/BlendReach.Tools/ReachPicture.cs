using MMICSharp.Common;
using MMICSharp.Common.Numerics;
using MMUs.BlendReach.Blending;
using MMUs.BlendReach.Kinematics;
using MMUs.BlendReach.Table;
using ScottPlot;
using SkiaSharp;

namespace BlendReach.Tools;

/// <summary>Draws the lookup table's reachable points around the default avatar, seen from above and from the side.</summary>
internal static class ReachPicture
{
    private const int Bins = 10;

    public static void Render(string clipsFolder, string output)
    {
        var avatar = DefaultAvatar.Create();
        var library = ClipLibrary.Load(clipsFolder, avatar);
        var table = ReachTable.Build(library, ReachSide.Right);
        var skeleton = library.Skeleton;
        var idle = library.Right[0].Frames[0].Clone();
        var leftIdle = library.Left[0].Frames[0];
        foreach (var j in library.LeftArm.Driven.Except(library.LeftArm.Spine))
        {
            idle.Rotation[j] = leftIdle.Rotation[j];
        }

        var gp = new Vector3D[skeleton.Count];
        var gr = new QuaternionD[skeleton.Count];
        skeleton.Forward(idle, gp, gr);
        var pelvis = gp[skeleton[MMIStandard.MJointType.PelvisCentre]];

        var top = Draw(table, skeleton, gp, pelvis, p => p.X, p => p.Z, "Top view (right arm)", "right of pelvis [m]", "forward of pelvis [m]");
        var side = Draw(table, skeleton, gp, pelvis, p => p.Z, p => p.Y, "Side view (right arm)", "forward of pelvis [m]", "up from pelvis [m]");

        const int w = 800;
        const int h = 800;
        using var surface = SKSurface.Create(new SKImageInfo(2 * w, h));
        surface.Canvas.Clear(SKColors.White);
        using (var a = SKBitmap.Decode(top.GetImage(w, h).GetImageBytes()))
        using (var b = SKBitmap.Decode(side.GetImage(w, h).GetImageBytes()))
        {
            surface.Canvas.DrawBitmap(a, 0, 0);
            surface.Canvas.DrawBitmap(b, w, 0);
        }

        Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(output))!);
        using var image = surface.Snapshot();
        using var data = image.Encode(SKEncodedImageFormat.Png, 100);
        using var file = File.Create(output);
        data.SaveTo(file);
        Console.WriteLine($"Wrote {output} ({table.Count} table points)");
    }

    private static Plot Draw(ReachTable table, SkeletonModel skeleton, Vector3D[] gp, Vector3D pelvis, Func<Vector3D, double> x, Func<Vector3D, double> y, string title, string xLabel, string yLabel)
    {
        var plot = new Plot();

        // Colour by the two normalised blend parameters: u from blue to red, v from dark to light.
        for (var bu = 0; bu < Bins; bu++)
        {
            for (var bv = 0; bv < Bins; bv++)
            {
                var xs = new List<double>();
                var ys = new List<double>();
                for (var k = 0; k < table.Count; k++)
                {
                    var u = table.U(k);
                    var v = table.V(k);
                    if (Math.Min((int)(u * Bins), Bins - 1) == bu && Math.Min((int)(v * Bins), Bins - 1) == bv)
                    {
                        xs.Add(x(table.Positions[k]));
                        ys.Add(y(table.Positions[k]));
                    }
                }

                var hue = 240f * (1 - ((bu + 0.5f) / Bins)) / 360f;
                var light = 0.3f + (0.4f * (bv + 0.5f) / Bins);
                var marker = plot.Add.Markers(xs.ToArray(), ys.ToArray(), MarkerShape.FilledCircle, 2.5f, Color.FromHSL(hue, 0.85f, light));
                _ = marker;
            }
        }

        // The avatar's bones in the idle pose, relative to the pelvis.
        for (var i = 0; i < skeleton.Count; i++)
        {
            var p = skeleton.Parent[i];
            if (p < 0 || skeleton.Types[i].ToString().Contains("Root", StringComparison.Ordinal))
            {
                continue;
            }

            var a = gp[p] - pelvis;
            var b = gp[i] - pelvis;
            var line = plot.Add.Line(x(a), y(a), x(b), y(b));
            line.Color = Colors.Black;
            line.LineWidth = 2;
        }

        plot.Title(title + "\ncolour: hue = u (blue 0 to red 1), lightness = v (dark 0 to light 1)");
        plot.XLabel(xLabel);
        plot.YLabel(yLabel);
        plot.Axes.SquareUnits();
        return plot;
    }
}
