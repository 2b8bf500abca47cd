using System.CommandLine;
using MmuPictures;

var root = new RootCommand("Renders the pictures in docs/images by stepping the real MMUs.");

var nodShakeOut = new Option<FileInfo>("--out")
{
    Description = "PNG file to write.",
    DefaultValueFactory = _ => new FileInfo(Path.Combine("docs", "images", "nod-shake.png")),
};
var fpsOption = new Option<int>("--fps")
{
    Description = "Frames per second the MMU is stepped with.",
    DefaultValueFactory = _ => 120,
};
var widthOption = new Option<int>("--width")
{
    Description = "Width of the picture in pixels.",
    DefaultValueFactory = _ => 1100,
};
var heightOption = new Option<int>("--height")
{
    Description = "Height of the picture in pixels.",
    DefaultValueFactory = _ => 1300,
};

var nodShake = new Command("nod-shake", "Neck angles over time of the NodAndShake MMU: nod, shake, inverse logic, and the transition from a bent neck.");
nodShake.Options.Add(nodShakeOut);
nodShake.Options.Add(fpsOption);
nodShake.Options.Add(widthOption);
nodShake.Options.Add(heightOption);
nodShake.SetAction(parse => NodShakePicture.Render(
    parse.GetValue(nodShakeOut)!, parse.GetValue(fpsOption), parse.GetValue(widthOption), parse.GetValue(heightOption)));
root.Subcommands.Add(nodShake);

var graspsOut = new Option<FileInfo>("--out")
{
    Description = "PNG file to write.",
    DefaultValueFactory = _ => new FileInfo(Path.Combine("docs", "images", "grasps.png")),
};
var graspsWidth = new Option<int>("--width")
{
    Description = "Width of the picture in pixels.",
    DefaultValueFactory = _ => 1500,
};
var graspsHeight = new Option<int>("--height")
{
    Description = "Height of the picture in pixels.",
    DefaultValueFactory = _ => 2400,
};
var grasps = new Command("grasps", "Hands of the grasp pose service's best candidates on a box, a tilted box, a bottle, a crate (both hands) and a ball.");
grasps.Options.Add(graspsOut);
grasps.Options.Add(graspsWidth);
grasps.Options.Add(graspsHeight);
grasps.SetAction(parse => GraspPicture.Render(parse.GetValue(graspsOut)!, parse.GetValue(graspsWidth), parse.GetValue(graspsHeight)));
root.Subcommands.Add(grasps);

return root.Parse(args).Invoke();
