using Microsoft.Extensions.Logging;
using MMICSharp.Common;
using MMIHosting.Instances;
using MMIHosting.Loading;
using MMIHosting.Sessions;
using MMIStandard;

namespace MMIHosting.Inspection;

/// <summary>
/// One MMU package run in this process exactly as the adapter runs it — loaded by <see cref="MmuCatalog"/> into its
/// own collectible context, created and set up by <see cref="MmuInstanceFactory"/>, called through
/// <see cref="MmuInstance"/> — for <c>mmi simulate</c> and the load test of <c>mmi validate</c>. Disposing it disposes
/// the instance, unloads the package and removes the private copies.
/// </summary>
public sealed class InProcessMmu : IAsyncDisposable
{
    private readonly string _work;
    private readonly MmuCatalog _catalog;

    private InProcessMmu(string work, MmuCatalog catalog, LoadedMmu mmu, MmuInstance instance, SceneSession scene)
    {
        _work = work;
        _catalog = catalog;
        Mmu = mmu;
        Instance = instance;
        Scene = scene;
    }

    /// <summary>The loaded package.</summary>
    public LoadedMmu Mmu { get; }

    /// <summary>The MMU instance, set up as the adapter sets it up (empty scene, no register).</summary>
    public MmuInstance Instance { get; }

    /// <summary>The (empty) scene the MMU reads.</summary>
    public SceneSession Scene { get; }

    /// <summary>
    /// The MMU root the catalog scans for <paramref name="package"/>: a folder is used as it is; a zip is copied alone
    /// into a root below <paramref name="work"/>; anything else gives <see langword="null"/>.
    /// </summary>
    /// <param name="package">A package folder or zip, or a folder of packages.</param>
    /// <param name="work">A private folder for the copy of a zip.</param>
    /// <returns>The root, or null.</returns>
    public static string? CatalogRoot(string package, string work)
    {
        ArgumentNullException.ThrowIfNull(package);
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

    /// <summary>Loads the packages under <paramref name="root"/> into a catalog of their own.</summary>
    /// <param name="root">An MMU root (see <see cref="CatalogRoot"/>).</param>
    /// <param name="work">A private folder for the copies; removed by <see cref="Cleanup"/>.</param>
    /// <param name="logger">Where loading problems are logged.</param>
    /// <param name="probeBudget">How long the constructor probe may take.</param>
    /// <returns>The catalog, scanned once.</returns>
    public static MmuCatalog LoadCatalog(string root, string work, ILogger logger, TimeSpan? probeBudget = null)
    {
        var catalog = new MmuCatalog([root], Path.Combine(work, "loaded"), logger, probeBudget);
        catalog.Rescan();
        return catalog;
    }

    /// <summary>Creates the instance of <paramref name="mmu"/> through the factory, for the avatar <paramref name="avatarId"/>.</summary>
    /// <param name="catalog">The catalog <paramref name="mmu"/> came from; disposed with the result.</param>
    /// <param name="mmu">The package to run.</param>
    /// <param name="work">The private folder of the copies; removed with the result.</param>
    /// <param name="options">Budgets; infinite budgets run the MMU on the caller's thread.</param>
    /// <param name="avatarId">The avatar of the session.</param>
    /// <param name="cancellation">Stops waiting for the constructor.</param>
    /// <returns>The running MMU, or why it could not be created.</returns>
    public static async Task<(InProcessMmu? Mmu, MmuCreation Creation)> CreateAsync(MmuCatalog catalog, LoadedMmu mmu, string work, MmuInstanceOptions options, string avatarId, CancellationToken cancellation = default)
    {
        ArgumentNullException.ThrowIfNull(catalog);
        ArgumentNullException.ThrowIfNull(mmu);
        var session = new SessionId("in-process", avatarId);
        var scene = new SceneSession(session.Scene);
        var creation = await new MmuInstanceFactory(options).CreateAsync(mmu, scene, session, cancellation).ConfigureAwait(false);
        return creation.Instance is { } instance ? (new InProcessMmu(work, catalog, mmu, instance, scene), creation) : (null, creation);
    }

    /// <summary>The avatar's zero posture as the co-simulator computes it, from its own skeleton.</summary>
    /// <param name="avatar">The avatar.</param>
    /// <returns>Its zero posture.</returns>
    public static MAvatarPostureValues ZeroPosture(MAvatarDescription avatar)
    {
        ArgumentNullException.ThrowIfNull(avatar);
        var own = new IntermediateSkeleton();
        own.InitializeAnthropometry(avatar);
        return own.GetCurrentPostureValues(avatar.AvatarID);
    }

    /// <summary>As the co-simulator sends it over Thrift: a fresh copy of the posture as both initial and current.</summary>
    /// <param name="posture">The posture.</param>
    /// <returns>The simulation state.</returns>
    public static MSimulationState State(MAvatarPostureValues posture) => new(Copy(posture), Copy(posture));

    /// <summary>A deep copy, since over Thrift every side gets its own objects.</summary>
    /// <param name="posture">The posture.</param>
    /// <returns>The copy.</returns>
    public static MAvatarPostureValues Copy(MAvatarPostureValues posture)
    {
        ArgumentNullException.ThrowIfNull(posture);
        var copy = new MAvatarPostureValues(posture.AvatarID, [.. posture.PostureData ?? []]);
        if (posture.__isset.PartialJointList && posture.PartialJointList != null)
        {
            copy.PartialJointList = [.. posture.PartialJointList];
        }

        return copy;
    }

    /// <summary>Removes <paramref name="work"/> (the private copies), as far as the file system allows.</summary>
    /// <param name="work">The folder.</param>
    public static void Cleanup(string work) => LoadedMmu.TryDelete(work);

    /// <summary>Disposes the instance, unloads the package and removes the private copies.</summary>
    /// <returns>When done.</returns>
    public async ValueTask DisposeAsync()
    {
        await Instance.CloseAsync().ConfigureAwait(false);
        Mmu.Retire();
        _catalog.Dispose();
        Cleanup(_work);
    }
}
