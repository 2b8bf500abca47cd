using MMICSharp.Common;
using MMUs.BlendReach;
using MMUs.BlendReach.Blending;

namespace BlendReach.Tests;

/// <summary>Shared set-up: the MMU's clips on the default avatar, loaded once, and where the build put them.</summary>
internal static class TestAvatars
{
    private static readonly Lazy<ClipLibrary> LazyLibrary = new(() => ClipLibrary.Load(ClipsFolder, DefaultAvatar.Create()));

    public static string ClipsFolder => Path.Combine(AppContext.BaseDirectory, "Clips");

    public static string ShippedTable => Path.Combine(AppContext.BaseDirectory, "Data", ReachTableBuilder.DefaultFileName);

    public static ClipLibrary Library => LazyLibrary.Value;
}
