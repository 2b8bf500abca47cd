using System.CommandLine;
using System.Globalization;
using CsvHelper;
using InProcessDemo;
using MMICSharp.Common;
using MMIStandard;

var outOption = new Option<DirectoryInfo>("--out")
{
    Description = "Folder the neck angles (CSV) are written to.",
    DefaultValueFactory = _ => new DirectoryInfo(Path.Combine("artifacts", "demo")),
};
var fpsOption = new Option<int>("--fps")
{
    Description = "Frames per second of the simulation.",
    DefaultValueFactory = _ => 30,
};
var angleOption = new Option<double>("--angle")
{
    Description = "Head turn in degrees.",
    DefaultValueFactory = _ => 45,
};

var root = new RootCommand("Steps the NeckTurn MMU in-process on the default avatar and prints the neck angle per frame.");
root.Options.Add(outOption);
root.Options.Add(fpsOption);
root.Options.Add(angleOption);
root.SetAction(parse => Run(parse.GetValue(outOption)!, parse.GetValue(fpsOption), parse.GetValue(angleOption)));
return root.Parse(args).Invoke();

static int Run(DirectoryInfo output, int fps, double angle)
{
    if (fps <= 0)
    {
        Console.Error.WriteLine("--fps must be positive.");
        return 2;
    }

    const string avatarId = "demo-avatar";
    var avatar = DefaultAvatar.Create(avatarId);
    var mmu = new NeckTurnMMU();
    var init = mmu.Initialize(avatar, new Dictionary<string, string>(StringComparer.Ordinal));
    if (!init.Successful)
    {
        Console.Error.WriteLine("Initialize failed: " + string.Join("; ", init.LogData ?? new List<string>()));
        return 1;
    }

    var reader = new IntermediateSkeleton();
    reader.InitializeAnthropometry(avatar);
    var posture = reader.GetCurrentPostureValues(avatarId);

    var instruction = new MInstruction(MInstructionFactory.GenerateID(), "NeckTurn", "Pose/NeckTurn")
    {
        Properties = new Dictionary<string, string>(StringComparer.Ordinal) { ["Angle"] = angle.ToString(CultureInfo.InvariantCulture), ["Duration"] = "1.5" },
    };
    var assigned = mmu.AssignInstruction(instruction, new MSimulationState(posture, posture));
    if (!assigned.Successful)
    {
        Console.Error.WriteLine("AssignInstruction failed: " + string.Join("; ", assigned.LogData ?? new List<string>()));
        return 1;
    }

    output.Create();
    var csvPath = Path.Combine(output.FullName, "neck-angles.csv");
    using var writer = new StreamWriter(csvPath);
    using var csv = new CsvWriter(writer, CultureInfo.InvariantCulture);
    csv.WriteField("frame");
    csv.WriteField("time_s");
    csv.WriteField("neck_yaw_deg");
    csv.WriteField("events");
    csv.NextRecord();

    Console.WriteLine($"NeckTurn on {avatarId}: {posture.PostureData.Count} posture values, {fps} fps, target {angle.ToString(CultureInfo.InvariantCulture)} deg");
    Console.WriteLine("frame   time [s]   neck yaw [deg]   events");
    var dt = 1.0 / fps;
    var ended = false;
    for (var frame = 1; frame <= fps * 10 && !ended; frame++)
    {
        var result = mmu.DoStep(dt, new MSimulationState(posture, posture) { Events = new List<MSimulationEvent>() });
        posture = result.Posture;
        reader.SetChannelData(posture);
        var yaw = MQuaternionExtensions.ToEuler(reader.GetLocalJointRotation(avatarId, MJointType.C4C5Joint)).Y;
        yaw = yaw > 180 ? yaw - 360 : yaw;
        var events = string.Join(" ", (result.Events ?? new List<MSimulationEvent>()).Select(e => e.Type));
        ended = result.Events?.Any(e => string.Equals(e.Type, mmiConstants.MSimulationEvent_End, StringComparison.Ordinal)) == true;

        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{frame,5}   {frame * dt,8:0.000}   {yaw,14:0.00}   {events}"));
        csv.WriteField(frame);
        csv.WriteField(frame * dt);
        csv.WriteField(yaw);
        csv.WriteField(events);
        csv.NextRecord();
    }

    Console.WriteLine(ended ? $"end reached; neck angles written to {csvPath}" : "the MMU did not end within 10 s");
    return ended ? 0 : 1;
}
