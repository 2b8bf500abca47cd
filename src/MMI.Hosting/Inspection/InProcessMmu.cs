using MMICSharp.Common;
using MMIStandard;

namespace MMIHosting.Inspection;

/// <summary>
/// What <c>mmi simulate</c> and the load test of <c>mmi validate</c> share to run an MMU in this process exactly as
/// the C# adapter runs it: the catalog root for a package, the adapter's set-up of a new instance, the postures a
/// co-simulator sends.
/// </summary>
internal static class InProcessMmu
{
    /// <summary>
    /// The MMU root the adapter's catalog scans for <paramref name="package"/>: a folder is used as it is; a zip is
    /// copied alone into a root below <paramref name="work"/>; anything else gives <see langword="null"/>.
    /// </summary>
    public static string? CatalogRoot(string package, string work)
    {
        if (Directory.Exists(package))
        {
            return package;
        }

        if (!File.Exists(package) || !package.EndsWith(".zip", StringComparison.OrdinalIgnoreCase))
        {
            return null;
        }

        var root = Path.Combine(work, "root");
        Directory.CreateDirectory(root);
        // The catalog looks for *.zip, which is case-sensitive on Linux.
        File.Copy(package, Path.Combine(root, Path.ChangeExtension(Path.GetFileName(package), ".zip")));
        return root;
    }

    /// <summary>
    /// As the adapter's LoadMMUs and Initialize set up an instance before calling its <c>Initialize</c>: identity from
    /// the manifest, an empty scene, no register, and an intermediate skeleton built from the avatar.
    /// </summary>
    public static void SetUpAsTheAdapterDoes(IMotionModelUnitDev unit, MMUDescription description, MAvatarDescription avatar)
    {
        unit.ID = description.ID;
        unit.Name = description.Name;
        unit.SceneAccess = new MMIScene();
        unit.ServiceAccess = ServiceAccessUnavailable.Instance;
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        unit.SkeletonAccess = skeleton;
    }

    /// <summary>The avatar's zero posture as the co-simulator computes it, from its own skeleton.</summary>
    public static MAvatarPostureValues ZeroPosture(MAvatarDescription avatar)
    {
        var own = new IntermediateSkeleton();
        own.InitializeAnthropometry(avatar);
        return own.GetCurrentPostureValues(avatar.AvatarID);
    }

    /// <summary>As the co-simulator sends it over Thrift: a fresh copy of the posture as both initial and current.</summary>
    public static MSimulationState State(MAvatarPostureValues posture) => new(Copy(posture), Copy(posture));

    /// <summary>A deep copy, since over Thrift every side gets its own objects.</summary>
    public static MAvatarPostureValues Copy(MAvatarPostureValues posture)
    {
        var copy = new MAvatarPostureValues(posture.AvatarID, [.. posture.PostureData ?? []]);
        if (posture.__isset.PartialJointList && posture.PartialJointList != null)
        {
            copy.PartialJointList = [.. posture.PartialJointList];
        }

        return copy;
    }
}
