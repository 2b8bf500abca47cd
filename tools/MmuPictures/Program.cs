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

return root.Parse(args).Invoke();
