using System.Diagnostics;
using System.Text.Json;
using System.Text.RegularExpressions;
using MMICoSimulation.Output;
using MMICoSimulation.Recording;
using MMICoSimulation.Viewer;
using Xunit.Abstractions;

namespace CoSimulation.Tests.Output;

public class ViewerPageTests(ITestOutputHelper output)
{
    // The first avatar's colour in viewer.html (#1d4ed8).
    private static readonly (int R, int G, int B) FirstAvatarColour = (0x1d, 0x4e, 0xd8);

    // The second avatar's colour (#e8590c).
    private static readonly (int R, int G, int B) SecondAvatarColour = (0xe8, 0x59, 0x0c);

    [Fact]
    public void The_page_is_self_contained_and_loads_nothing_from_the_network()
    {
        var recording = TestRecordings.ArmSwing("a", 10);
        recording.Events.Add(new RecordedEvent(3, 0.1, "a", "nod", "NodMMU", "end", "nodded </script><script>alert(1)</script>"));
        var html = ViewerPage.Render([recording, TestRecordings.ArmSwing("b", 10, rootX: 1)], "demo");

        Assert.DoesNotMatch(new Regex("https?://", RegexOptions.IgnoreCase), html);
        Assert.DoesNotContain("__MMI_", html, StringComparison.Ordinal);
        Assert.DoesNotContain("<script src", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("<link", html, StringComparison.OrdinalIgnoreCase);
        Assert.DoesNotContain("@import", html, StringComparison.OrdinalIgnoreCase);

        // The event name cannot end the script element (the JSON escapes '<'), so there is exactly one script.
        Assert.Single(Regex.Matches(html, "</script", RegexOptions.IgnoreCase));
        Assert.Contains("<canvas", html, StringComparison.Ordinal);
        Assert.Contains("type=\"range\"", html, StringComparison.Ordinal);

        // The inlined data: both avatars, every frame, positions of every joint, the event.
        var data = JsonDocument.Parse(ExtractData(html)).RootElement;
        Assert.Equal(10, data.GetProperty("frameCount").GetInt32());
        var avatars = data.GetProperty("avatars");
        Assert.Equal(2, avatars.GetArrayLength());
        var first = avatars[0];
        Assert.Equal("a", first.GetProperty("id").GetString());
        var jointCount = first.GetProperty("joints").GetArrayLength();
        Assert.Equal(recording.Avatar.ZeroPosture.Joints.Count, jointCount);
        Assert.Equal(-1, first.GetProperty("parents")[0].GetInt32());
        Assert.Equal(10, first.GetProperty("frames").GetArrayLength());
        Assert.Equal(3 * jointCount, first.GetProperty("frames")[0].GetArrayLength());
        Assert.Equal("nod", data.GetProperty("events")[0].GetProperty("instruction").GetString());
    }

    [Fact]
    public void The_page_has_no_http_reference_at_all()
    {
        var html = ViewerPage.Render([TestRecordings.ArmSwing("a", 5)], "offline");
        Assert.DoesNotMatch(new Regex("https?://", RegexOptions.IgnoreCase), html);
    }

    [Fact]
    public void Positions_are_the_intermediate_skeleton_global_joint_positions()
    {
        var recording = TestRecordings.ArmSwing("a", 5);
        var data = JsonDocument.Parse(ExtractData(ViewerPage.Render([recording], "p"))).RootElement;
        var skeleton = new MMICSharp.Common.IntermediateSkeleton();
        skeleton.InitializeAnthropometry(recording.Avatar);
        skeleton.SetChannelData(recording.Frames[4]);
        var joints = recording.Avatar.ZeroPosture.Joints;
        var frame = data.GetProperty("avatars")[0].GetProperty("frames")[4];
        for (var j = 0; j < joints.Count; j++)
        {
            var p = skeleton.GetGlobalJointPosition("a", joints[j].Type);
            Assert.Equal(p.X, frame[3 * j].GetDouble(), 1e-4);
            Assert.Equal(p.Y, frame[(3 * j) + 1].GetDouble(), 1e-4);
            Assert.Equal(p.Z, frame[(3 * j) + 2].GetDouble(), 1e-4);
        }
    }

    [Fact]
    public void A_run_without_frames_still_gets_every_file()
    {
        // A run that fails before its first step must still leave its (empty) outputs, not an exception.
        var recording = new MotionRecording(MMICSharp.Common.DefaultAvatar.Create("a"), 1 / 30.0);
        recording.Events.Add(new RecordedEvent(0, 0, "a", "reach", "BlendReach", "initError", "no target"));
        var files = RunOutputs.Write([recording], TempFolder.Create(), "empty");
        Assert.All(files.All, f => Assert.True(File.Exists(f), f));
        Assert.Contains("Frames: 0", File.ReadAllText(files.Bvh), StringComparison.Ordinal);
        Assert.Single(File.ReadAllLines(files.Csv));
        Assert.Single(File.ReadAllLines(files.Events));
        var data = JsonDocument.Parse(ExtractData(File.ReadAllText(files.Html))).RootElement;
        Assert.Equal(1, data.GetProperty("frameCount").GetInt32());
    }

    [SkippableFact]
    public void Headless_chromium_shows_the_skeleton_and_a_different_picture_at_another_frame()
    {
        var chromium = Chromium.Find();
        Skip.If(chromium == null, "install chromium (Debian: apt-get install chromium) to run the viewer screenshot test");

        var folder = TempFolder.Create();
        var files = RunOutputs.Write([TestRecordings.ArmSwing("a", 30)], folder, "arm");
        var first = Chromium.Screenshot(chromium!, files.Html, "#frame=0", Path.Combine(folder, "frame0.png"), output);
        var last = Chromium.Screenshot(chromium!, files.Html, "#frame=29", Path.Combine(folder, "frame29.png"), output);
        var byTime = Chromium.Screenshot(chromium!, files.Html, "?t=0.9666666666666667", Path.Combine(folder, "t.png"), output);

        Assert.Equal(800, first.Width);
        Assert.Equal(600, first.Height);

        // The figure stands in the middle of the picture: its colour fills many pixels of the centre region.
        var figure0 = CountFigurePixels(first);
        var figure29 = CountFigurePixels(last);
        output.WriteLine($"figure pixels: frame 0 {figure0}, frame 29 {figure29}");
        Assert.True(figure0 > 300, $"frame 0: only {figure0} figure pixels in the centre region");
        Assert.True(figure29 > 300, $"frame 29: only {figure29} figure pixels in the centre region");

        // The arm swings, so the pictures differ (and not by a pixel or two of noise).
        var differing = CountDifferentPixels(first, last);
        output.WriteLine($"pixels that differ between frame 0 and frame 29: {differing}");
        Assert.True(differing > 500, $"only {differing} pixels differ between frame 0 and frame 29");

        // ?t= selects the same frame as #frame= (29 × 1/30 s).
        Assert.True(CountDifferentPixels(last, byTime) < 50, "?t=0.967 should show frame 29");
    }

    [SkippableFact]
    public void Headless_chromium_draws_several_avatars_in_their_own_colours()
    {
        var chromium = Chromium.Find();
        Skip.If(chromium == null, "install chromium (Debian: apt-get install chromium) to run the viewer screenshot test");

        var a = TestRecordings.ArmSwing("scene:a", 30);
        var b = TestRecordings.ArmSwing("scene:b", 30, rootX: 1.2);
        a.Events.Add(new RecordedEvent(1, 1 / 30.0, "scene:a", "reach", "BlendReach", "start", "reach"));
        a.Events.Add(new RecordedEvent(20, 20 / 30.0, "scene:a", "reach", "BlendReach", "end", "reached"));
        b.Events.Add(new RecordedEvent(10, 10 / 30.0, "scene:b", "nod", "NodMMU", "end", "nodded"));
        var folder = TempFolder.Create();
        var files = RunOutputs.Write([a, b], folder, "two");
        var image = Chromium.Screenshot(chromium!, files.Html, "#frame=10", Path.Combine(folder, "two.png"), output);

        var first = CountPixels(image, FirstAvatarColour);
        var second = CountPixels(image, SecondAvatarColour);
        output.WriteLine($"first avatar {first} pixels, second avatar {second} pixels");
        Assert.True(first > 300, $"first avatar: {first} pixels");
        Assert.True(second > 300, $"second avatar: {second} pixels");
    }

    [SkippableFact]
    public void Url_parameters_select_the_frame_and_play_starts_playback()
    {
        var chromium = Chromium.Find();
        Skip.If(chromium == null, "install chromium (Debian: apt-get install chromium) to run the viewer tests");

        var folder = TempFolder.Create();
        var files = RunOutputs.Write([TestRecordings.ArmSwing("a", 30)], folder, "url");
        Assert.Equal(15, Chromium.ReadoutFrame(chromium!, files.Html, "#t=0.5", folder, "t", output));
        Assert.Equal(7, Chromium.ReadoutFrame(chromium!, files.Html, "?frame=7", folder, "q", output));
        Assert.Equal(29, Chromium.ReadoutFrame(chromium!, files.Html, "#frame=500", folder, "clamped", output));

        // Virtual time lets the page play for a while without the test waiting for it.
        // Under a busy machine a headless page may dump before its first animation frames; give it three tries.
        var advanced = Enumerable.Range(0, 3).Any(attempt =>
            Chromium.ReadoutFrame(chromium!, files.Html, "#play=1", folder, $"play-{attempt}", output, "--virtual-time-budget=3000") > 0);
        Assert.True(advanced, "play=1 did not advance");
    }

    private static int CountPixels(PngImage image, (int R, int G, int B) colour)
    {
        var count = 0;
        for (var y = 0; y < image.Height; y++)
        {
            for (var x = 0; x < image.Width; x++)
            {
                var (r, g, b) = image[x, y];
                if (Math.Abs(r - colour.R) < 40 && Math.Abs(g - colour.G) < 40 && Math.Abs(b - colour.B) < 40)
                {
                    count++;
                }
            }
        }

        return count;
    }

    private static string ExtractData(string html)
    {
        var match = Regex.Match(html, @"var data = (.*?);\n", RegexOptions.Singleline);
        Assert.True(match.Success, "the page's data line was not found");
        return match.Groups[1].Value;
    }

    private static int CountFigurePixels(PngImage image)
    {
        var count = 0;
        for (var y = image.Height / 8; y < image.Height * 7 / 8; y++)
        {
            for (var x = image.Width / 4; x < image.Width * 3 / 4; x++)
            {
                var (r, g, b) = image[x, y];
                if (Math.Abs(r - FirstAvatarColour.R) < 40 && Math.Abs(g - FirstAvatarColour.G) < 40 && Math.Abs(b - FirstAvatarColour.B) < 40)
                {
                    count++;
                }
            }
        }

        return count;
    }

    private static int CountDifferentPixels(PngImage a, PngImage b)
    {
        Assert.Equal(a.Width, b.Width);
        Assert.Equal(a.Height, b.Height);
        var count = 0;
        for (var i = 0; i < a.Rgba.Length; i += 4)
        {
            if (Math.Abs(a.Rgba[i] - b.Rgba[i]) + Math.Abs(a.Rgba[i + 1] - b.Rgba[i + 1]) + Math.Abs(a.Rgba[i + 2] - b.Rgba[i + 2]) > 30)
            {
                count++;
            }
        }

        return count;
    }

    private static class Chromium
    {
        public static string? Find()
        {
            foreach (var name in new[] { "chromium", "chromium-browser", "google-chrome", "google-chrome-stable" })
            {
                foreach (var dir in (Environment.GetEnvironmentVariable("PATH") ?? string.Empty).Split(Path.PathSeparator))
                {
                    var candidate = Path.Combine(dir, name);
                    if (dir.Length > 0 && File.Exists(candidate))
                    {
                        return candidate;
                    }
                }
            }

            return null;
        }

        /// <summary>Loads the page headless and returns the frame number its readout shows.</summary>
        public static int ReadoutFrame(string chromium, string page, string suffix, string folder, string name, ITestOutputHelper output, params string[] extra)
        {
            var profile = Path.Combine(folder, "profile-" + name);
            var start = new ProcessStartInfo(chromium) { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
            foreach (var arg in new[] { "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run", "--user-data-dir=" + profile }
                .Concat(extra).Concat(["--dump-dom", new Uri(page).AbsoluteUri + suffix]))
            {
                start.ArgumentList.Add(arg);
            }

            try
            {
                using var process = Process.Start(start)!;
                var stderr = process.StandardError.ReadToEndAsync();
                var dom = process.StandardOutput.ReadToEndAsync();
                if (!process.WaitForExit(TimeSpan.FromSeconds(90)))
                {
                    process.Kill(entireProcessTree: true);
                    throw new TimeoutException($"chromium did not load {page}{suffix} within 90 s.");
                }

                var match = Regex.Match(dom.Result, "<div id=\"readout\">frame (\\d+) / ");
                output.WriteLine($"{suffix}: {match.Value}");
                Assert.True(match.Success, $"no readout in the DOM of {suffix} (exit {process.ExitCode}): {stderr.Result}");
                return int.Parse(match.Groups[1].Value, System.Globalization.CultureInfo.InvariantCulture);
            }
            finally
            {
                try
                {
                    Directory.Delete(profile, recursive: true);
                }
                catch (IOException)
                {
                }
            }
        }

        public static PngImage Screenshot(string chromium, string page, string suffix, string png, ITestOutputHelper output)
        {
            var profile = Path.Combine(Path.GetDirectoryName(png)!, "profile-" + Path.GetFileNameWithoutExtension(png));
            var start = new ProcessStartInfo(chromium)
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                UseShellExecute = false,
            };

            // --no-sandbox: CI containers run as root, where the sandbox refuses to start. A profile per call keeps
            // parallel runs from sharing (and locking) one.
            foreach (var arg in new[]
            {
                "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--hide-scrollbars", "--no-first-run",
                "--user-data-dir=" + profile, "--force-device-scale-factor=1", "--window-size=800,600",
                "--screenshot=" + png, new Uri(page).AbsoluteUri + suffix,
            })
            {
                start.ArgumentList.Add(arg);
            }

            try
            {
                return Run(start, page + suffix, png, output);
            }
            finally
            {
                // The profile is tens of files per call; only the picture is worth keeping.
                try
                {
                    Directory.Delete(profile, recursive: true);
                }
                catch (IOException)
                {
                }
            }
        }

        private static PngImage Run(ProcessStartInfo start, string page, string png, ITestOutputHelper output)
        {
            using var process = Process.Start(start)!;
            var stderr = process.StandardError.ReadToEndAsync();
            var stdout = process.StandardOutput.ReadToEndAsync();
            if (!process.WaitForExit(TimeSpan.FromSeconds(90)))
            {
                process.Kill(entireProcessTree: true);
                throw new TimeoutException($"chromium did not finish the screenshot of {page} within 90 s.");
            }

            output.WriteLine($"chromium exit {process.ExitCode}: {stdout.Result.Trim()} {stderr.Result.Trim()}");
            Assert.True(File.Exists(png), $"chromium wrote no screenshot (exit {process.ExitCode}): {stderr.Result}");
            return PngImage.Load(png);
        }
    }
}
