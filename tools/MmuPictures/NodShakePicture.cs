using System.Globalization;
using MMICSharp.Common;
using MMIStandard;
using MMUs.NodAndShake;
using ScottPlot;

namespace MmuPictures;

/// <summary>docs/images/nod-shake.png: the head's pitch and yaw while the real NodAndShake MMU is stepped.</summary>
internal static class NodShakePicture
{
    private const string AvatarId = "picture-avatar";

    public static int Render(FileInfo output, int fps, int width, int height)
    {
        if (fps <= 0 || width < 200 || height < 200)
        {
            Console.Error.WriteLine("--fps must be positive and the picture at least 200 x 200 pixels.");
            return 2;
        }

        var dt = 1.0 / fps;
        var panels = new (string Title, Recording Recording)[]
        {
            ("Response=1 (yes): nod, up 10°, down 30°", Record(dt, straight: true, inverse: false, ["1"])),
            ("Response=0 (no): two shakes, -45° / +45°", Record(dt, straight: true, inverse: false, ["0"])),
            ("inverseLogic=true: Response=1 shakes, then Response=0 nods", Record(dt, straight: true, inverse: true, ["1", "0"])),
            ("", Record(dt, straight: false, inverse: false, ["1"])),
        };
        var bent = panels[^1].Recording;
        panels[^1].Title = string.Create(CultureInfo.InvariantCulture,
            $"Bent neck (pitch {bent.Nod[0]:0}°, yaw {bent.Shake[0]:0}°): turn to the start pose first, then nod (Response=1)");

        var duration = panels.Max(p => p.Recording.Time[^1]);
        var multiplot = new Multiplot();
        multiplot.AddPlots(panels.Length);
        for (var i = 0; i < panels.Length; i++)
        {
            var (title, recording) = panels[i];
            var plot = multiplot.GetPlot(i);
            plot.Title(title, 15);
            plot.XLabel("time [s]", 13);
            plot.YLabel("angle [°]", 13);

            var nod = plot.Add.ScatterLine(recording.Time, recording.Nod, Colors.Blue);
            nod.LegendText = "nod (pitch, + = up)";
            nod.LineWidth = 2;
            var shake = plot.Add.ScatterLine(recording.Time, recording.Shake, Colors.OrangeRed);
            shake.LegendText = "shake (yaw, + = right)";
            shake.LineWidth = 2;

            foreach (var (time, type) in recording.Events)
            {
                var line = plot.Add.VerticalLine(time, 1, Colors.Gray, LinePattern.Dashed);
                line.Text = type;
                line.LabelFontSize = 11;
                line.LabelOppositeAxis = true;
            }

            plot.Axes.SetLimits(-0.05, duration + 0.05, -55, 55);
            plot.ShowLegend(Alignment.LowerRight);
        }

        output.Directory?.Create();
        multiplot.SavePng(output.FullName, width, height);
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"wrote {output.FullName} ({width} x {height}, MMU stepped at {fps} fps)"));
        return 0;
    }

    /// <summary>Steps a fresh MMU through the given Response values one after the other and samples the head.</summary>
    private static Recording Record(double dt, bool straight, bool inverse, string[] responses)
    {
        var avatar = DefaultAvatar.Create(AvatarId);
        var mmu = new NodAndShakeMMU();
        var init = mmu.Initialize(avatar, new Dictionary<string, string>(StringComparer.Ordinal) { [NodAndShakeMMU.InverseLogicParameter] = inverse ? "true" : "false" });
        if (!init.Successful)
        {
            throw new InvalidOperationException(string.Join("; ", init.LogData));
        }

        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var zero = skeleton.GetCurrentPostureValues(AvatarId);
        var straightHead = skeleton.GetGlobalJointRotation(AvatarId, MJointType.HeadJoint);

        var posture = zero;
        if (!straight)
        {
            skeleton.SetLocalJointRotation(AvatarId, MJointType.C4C5Joint, MQuaternionExtensions.FromEuler(new MVector3(0, 30, 20)));
            posture = skeleton.RecomputeCurrentPostureValues(AvatarId);
        }

        var recording = new Recording();
        var time = 0.0;
        recording.Add(time, HeadAngles(skeleton, posture, straightHead));
        foreach (var response in responses)
        {
            var instruction = new MInstruction(MInstructionFactory.GenerateID(), "NodAndShake", "Pose/NodAndShake")
            {
                Properties = new Dictionary<string, string>(StringComparer.Ordinal) { [NodAndShakeMMU.ResponseParameter] = response },
            };
            var assigned = mmu.AssignInstruction(instruction, new MSimulationState(posture, posture));
            if (!assigned.Successful)
            {
                throw new InvalidOperationException(string.Join("; ", assigned.LogData));
            }

            for (var ended = false; !ended;)
            {
                var result = mmu.DoStep(dt, new MSimulationState(posture, posture) { Events = [] });
                posture = result.Posture;
                time += dt;
                recording.Add(time, HeadAngles(skeleton, posture, straightHead));
                foreach (var e in result.Events.Where(e => !string.Equals(e.Type, mmiConstants.MSimulationEvent_Start, StringComparison.Ordinal)))
                {
                    recording.Events.Add((time, e.Type));
                }

                ended = result.Events.Any(e => string.Equals(e.Type, mmiConstants.MSimulationEvent_End, StringComparison.Ordinal));
            }
        }

        return recording;
    }

    /// <summary>Pitch and yaw in degrees of the direction the head faces, relative to the straight head.</summary>
    private static (double Nod, double Shake) HeadAngles(IntermediateSkeleton skeleton, MAvatarPostureValues posture, MQuaternion straightHead)
    {
        skeleton.SetChannelData(posture);
        var delta = skeleton.GetGlobalJointRotation(AvatarId, MJointType.HeadJoint).Multiply(MQuaternionExtensions.Inverse(straightHead));
        var forward = delta.Multiply(new MVector3(0, 0, 1));
        return (Math.Asin(Math.Clamp(forward.Y, -1, 1)) * 180 / Math.PI, Math.Atan2(forward.X, forward.Z) * 180 / Math.PI);
    }

    private sealed class Recording
    {
        private readonly List<double> _time = [];
        private readonly List<double> _nod = [];
        private readonly List<double> _shake = [];

        public double[] Time => [.. _time];

        public double[] Nod => [.. _nod];

        public double[] Shake => [.. _shake];

        public List<(double Time, string Type)> Events { get; } = [];

        public void Add(double time, (double Nod, double Shake) angles)
        {
            _time.Add(time);
            _nod.Add(angles.Nod);
            _shake.Add(angles.Shake);
        }
    }
}
