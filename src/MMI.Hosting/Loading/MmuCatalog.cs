using System.Reflection;
using System.Security.Cryptography;
using System.Text;
using Microsoft.Extensions.Logging;
using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMICSharp.Manifests;
using MMIPackaging;
using MMIPackaging.Manifests;
using MMIStandard;

namespace MMIHosting.Loading;

/// <summary>
/// The MMUs this adapter can load: every package (a subfolder or <c>.zip</c> holding a <c>description.json</c>) in
/// the MMU roots, each in its own collectible load context. Broken packages are reported and skipped; the others
/// load regardless. <see cref="Rescan"/> picks up added, replaced and removed packages while the adapter runs.
/// </summary>
public sealed class MmuCatalog : IDisposable
{
    /// <summary>How long the constructor probe at load time waits by default.</summary>
    public static readonly TimeSpan DefaultProbeBudget = TimeSpan.FromSeconds(10);

    private readonly IReadOnlyList<string> _roots;
    private readonly TimeSpan _probeBudget;
    private readonly string _shadowRoot;
    private readonly ILogger _logger;
    private readonly Lock _scanLock = new();
    private readonly List<FileSystemWatcher> _watchers = [];
    private Dictionary<string, CandidateState> _candidates = new(StringComparer.Ordinal);
    private IReadOnlyList<LoadedMmu> _loaded = [];
    private IReadOnlyList<PackageProblem> _problems = [];
    private Timer? _debounce;
    private Timer? _poll;
    private int _shadowCounter;
    private bool _disposed;

    /// <summary>Creates the catalog; <see cref="Rescan"/> loads the packages.</summary>
    /// <param name="roots">Folders whose subfolders and zips are MMU packages (or that are a package themselves).</param>
    /// <param name="shadowRoot">A private folder the packages are copied to before they are loaded, so the originals can be replaced at any time.</param>
    /// <param name="logger">Where loading problems are logged.</param>
    /// <param name="probeBudget">How long the constructor may take when a package is loaded; <see cref="DefaultProbeBudget"/> when null.</param>
    public MmuCatalog(IEnumerable<string> roots, string shadowRoot, ILogger logger, TimeSpan? probeBudget = null)
    {
        ArgumentNullException.ThrowIfNull(roots);
        _probeBudget = probeBudget ?? DefaultProbeBudget;
        _roots = roots.Select(Path.GetFullPath).Distinct(StringComparer.Ordinal).ToArray();
        _shadowRoot = shadowRoot;
        _logger = logger;
    }

    /// <summary>The MMU roots, as full paths.</summary>
    public IReadOnlyList<string> Roots => _roots;

    /// <summary>The packages that loaded, in path order (a consistent snapshot).</summary>
    public IReadOnlyList<LoadedMmu> Loaded => Volatile.Read(ref _loaded);

    /// <summary>Packages that are broken or skipped, in path order.</summary>
    public IReadOnlyList<PackageProblem> Problems => Volatile.Read(ref _problems);

    /// <summary>The loaded MMU with this description ID, or null.</summary>
    /// <param name="id">The MMU ID.</param>
    /// <returns>The package, or null.</returns>
    public LoadedMmu? FindById(string id) => Loaded.FirstOrDefault(m => string.Equals(m.ID, id, StringComparison.Ordinal));

    /// <summary>Looks at every root and loads, replaces and retires packages to match the disk.</summary>
    /// <returns>Whether anything changed.</returns>
    public bool Rescan()
    {
        lock (_scanLock)
        {
            if (_disposed)
            {
                return false;
            }

            var seen = new Dictionary<string, CandidateState>(StringComparer.Ordinal);
            var changed = false;
            foreach (var (path, fingerprint) in FindCandidates())
            {
                if (_candidates.TryGetValue(path, out var previous) && string.Equals(previous.Fingerprint, fingerprint, StringComparison.Ordinal))
                {
                    seen[path] = previous;
                    continue;
                }

                if (previous?.Mmu is { } replaced)
                {
                    _logger.LogInformation("MMU package {Path} changed; the old version ({Id}) retires when no session uses it.", path, replaced.ID);
                    replaced.Retire();
                }

                seen[path] = Load(path, fingerprint);
                changed = true;
            }

            foreach (var (path, gone) in _candidates.Where(c => !seen.ContainsKey(c.Key)))
            {
                _logger.LogInformation("MMU package {Path} was removed.", path);
                gone.Mmu?.Retire();
                changed = true;
            }

            changed |= ResolveDuplicateIds(seen);
            _candidates = seen;
            Publish(seen);
            return changed;
        }
    }

    /// <summary>Rescans when a root changes (file system events, debounced) and every <paramref name="pollInterval"/> as a safety net.</summary>
    /// <param name="pollInterval">How often to rescan anyway; zero turns polling off.</param>
    /// <param name="debounce">How long to wait after the last file-system event.</param>
    public void StartWatching(TimeSpan pollInterval, TimeSpan debounce)
    {
        _debounce = new Timer(_ => SafeRescan(), null, Timeout.Infinite, Timeout.Infinite);
        foreach (var root in _roots.Where(Directory.Exists))
        {
            try
            {
                var watcher = new FileSystemWatcher(root) { IncludeSubdirectories = true, NotifyFilter = NotifyFilters.FileName | NotifyFilters.DirectoryName | NotifyFilters.LastWrite | NotifyFilters.Size };
                FileSystemEventHandler onChange = (_, _) => _debounce?.Change(debounce, Timeout.InfiniteTimeSpan);
                watcher.Created += onChange;
                watcher.Changed += onChange;
                watcher.Deleted += onChange;
                watcher.Renamed += (_, _) => _debounce?.Change(debounce, Timeout.InfiniteTimeSpan);
                watcher.EnableRaisingEvents = true;
                _watchers.Add(watcher);
            }
            catch (Exception e) when (e is IOException or ArgumentException or PlatformNotSupportedException)
            {
                _logger.LogWarning("Cannot watch {Root} for changes ({Message}); it is polled every {Interval}.", root, e.Message, pollInterval);
            }
        }

        if (pollInterval > TimeSpan.Zero)
        {
            _poll = new Timer(_ => SafeRescan(), null, pollInterval, pollInterval);
        }
    }

    private void SafeRescan()
    {
        try
        {
            Rescan();
        }
        catch (Exception e)
        {
            _logger.LogError(e, "Rescanning the MMU roots failed; the MMUs loaded before stay available.");
        }
    }

    private IEnumerable<(string Path, string Fingerprint)> FindCandidates()
    {
        var found = new SortedDictionary<string, string>(StringComparer.Ordinal);
        foreach (var root in _roots)
        {
            if (!Directory.Exists(root))
            {
                continue;
            }

            try
            {
                if (File.Exists(Path.Combine(root, Manifest.FileName)))
                {
                    found[root] = Fingerprint(root);
                    continue;
                }

                foreach (var folder in Directory.EnumerateDirectories(root))
                {
                    if (HoldsDescription(folder))
                    {
                        found[folder] = Fingerprint(folder);
                    }
                }

                foreach (var zip in Directory.EnumerateFiles(root, "*.zip"))
                {
                    var info = new FileInfo(zip);
                    found[zip] = $"{info.Length}:{info.LastWriteTimeUtc.Ticks}";
                }
            }
            catch (Exception e) when (e is IOException or UnauthorizedAccessException)
            {
                _logger.LogWarning("Cannot read the MMU root {Root}: {Message}", root, e.Message);
            }
        }

        return found.Select(pair => (pair.Key, pair.Value));
    }

    private static bool HoldsDescription(string folder) =>
        File.Exists(Path.Combine(folder, Manifest.FileName))
        || Directory.EnumerateDirectories(folder).Any(sub => File.Exists(Path.Combine(sub, Manifest.FileName)));

    private static string Fingerprint(string folder)
    {
        var text = new StringBuilder();
        foreach (var file in Directory.EnumerateFiles(folder, "*", SearchOption.AllDirectories).Order(StringComparer.Ordinal))
        {
            var info = new FileInfo(file);
            text.Append(file).Append('|').Append(info.Length).Append('|').Append(info.LastWriteTimeUtc.Ticks).Append('\n');
        }

        return Convert.ToHexString(SHA256.HashData(Encoding.UTF8.GetBytes(text.ToString())));
    }

    private CandidateState Load(string path, string fingerprint)
    {
        MmuPackage package;
        try
        {
            package = MmuPackage.Open(path);
        }
        catch (Exception e) when (e is MmuPackageException or ManifestException)
        {
            return Broken(path, fingerprint, PackageProblemCode.InvalidPackage, e.Message);
        }

        var description = package.Description;
        if (!string.Equals(MmuLanguages.Canonicalize(description.Language), MmuLanguages.CSharp, StringComparison.Ordinal))
        {
            var reason = $"Language '{description.Language}' is not served by the C# adapter.";
            _logger.LogInformation("Skipped MMU package {Path}: {Reason}", path, reason);
            return new CandidateState(fingerprint, null, new PackageProblem(path, PackageProblemKind.Skipped, PackageProblemCode.LanguageNotServed, reason));
        }

        foreach (var warning in package.Validation.Warnings)
        {
            _logger.LogWarning("MMU package {Path}: {Warning}", path, warning.ToString());
        }

        var shadow = Path.Combine(_shadowRoot, $"{SafeName(description.Name)}-{Interlocked.Increment(ref _shadowCounter)}");
        MmuLoadContext? context = null;
        try
        {
            var extracted = package.ExtractTo(shadow);
            var assemblyPath = Path.Combine(shadow, extracted.AssemblyFile.RelativePath);
            context = new MmuLoadContext($"MMU {description.ID} ({path})", assemblyPath);
            var assembly = context.LoadFromAssemblyPath(assemblyPath);
            var type = FindUnitType(assembly, description);
            ProbeConstructor(type, _probeBudget);
            var mmu = new LoadedMmu(description, path, shadow, context, type);
            _logger.LogInformation("Loaded MMU {Name} ({Id}, {MotionType}) from {Path}.", description.Name, description.ID, description.MotionType, path);
            return new CandidateState(fingerprint, mmu, null);
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            context?.Unload();
            LoadedMmu.TryDelete(shadow);
            var (code, reason) = Describe(e);
            return Broken(path, fingerprint, code, reason);
        }
    }

    private CandidateState Broken(string path, string fingerprint, PackageProblemCode code, string reason)
    {
        _logger.LogError("MMU package {Path} is broken and not served: {Reason}", path, reason);
        return new CandidateState(fingerprint, null, new PackageProblem(path, PackageProblemKind.Broken, code, reason));
    }

    private static (PackageProblemCode Code, string Reason) Describe(Exception e) => e switch
    {
        UnloadableMmuException unloadable => (unloadable.Code, unloadable.Message),
        TargetInvocationException { InnerException: { } inner } => (PackageProblemCode.ConstructorFailed, $"the MMU's constructor threw {inner.GetType().Name}: {inner.Message}"),
        ReflectionTypeLoadException types => (PackageProblemCode.DependencyMissing, "a dependency cannot be loaded: " + string.Join("; ", types.LoaderExceptions.Where(x => x != null).Select(x => x!.Message).Distinct(StringComparer.Ordinal))),
        FileNotFoundException missing => (PackageProblemCode.DependencyMissing, $"a file cannot be found: {missing.FileName ?? missing.Message}"),
        FileLoadException load => (PackageProblemCode.DependencyMissing, $"a file cannot be loaded: {load.FileName ?? load.Message} ({load.Message})"),
        BadImageFormatException bad => (PackageProblemCode.DependencyMissing, $"'{bad.FileName}' is not a .NET assembly ({bad.Message})"),
        _ => (PackageProblemCode.LoadFailed, e.Message),
    };

    private static Type FindUnitType(Assembly assembly, MMUDescription description)
    {
        var types = assembly.GetTypes().Where(t => t is { IsClass: true, IsAbstract: false }).ToArray();
        var attributed = types.Where(t => t.GetCustomAttribute<MMUDescriptionAttribute>() != null).ToArray();
        if (attributed.Length > 1)
        {
            var named = attributed.Where(t => string.Equals(t.GetCustomAttribute<MMUDescriptionAttribute>()!.Name, description.Name, StringComparison.Ordinal)).ToArray();
            attributed = named.Length == 1 ? named : throw new UnloadableMmuException(PackageProblemCode.SeveralMmuClasses,
                $"{assembly.GetName().Name} has several classes with [MMUDescription] ({string.Join(", ", attributed.Select(t => t.FullName))}) and not exactly one named '{description.Name}'.");
        }

        var candidates = attributed.Length == 1 ? attributed : types.Where(t => typeof(IMotionModelUnitDev).IsAssignableFrom(t)).ToArray();
        if (candidates.Length == 0)
        {
            throw new UnloadableMmuException(PackageProblemCode.NoMmuClass,
                $"{assembly.GetName().Name} has no MMU class: none carries [MMUDescription] and none implements IMotionModelUnitDev (usually by deriving from MMUBase).");
        }

        if (candidates.Length > 1)
        {
            throw new UnloadableMmuException(PackageProblemCode.SeveralMmuClasses,
                $"{assembly.GetName().Name} has several MMU classes ({string.Join(", ", candidates.Select(t => t.FullName))}); mark the one to serve with [MMUDescription].");
        }

        var type = candidates[0];
        if (!typeof(IMotionModelUnitDev).IsAssignableFrom(type))
        {
            var bundled = type.GetInterfaces().Any(i => string.Equals(i.FullName, typeof(IMotionModelUnitDev).FullName, StringComparison.Ordinal));
            throw new UnloadableMmuException(PackageProblemCode.NotAnMmu, bundled
                ? $"{type.FullName} implements a different copy of IMotionModelUnitDev than the adapter's; the package must not carry its own MMICSharp."
                : $"{type.FullName} carries [MMUDescription] but does not implement IMotionModelUnitDev (derive it from MMUBase).");
        }

        if (type.GetConstructor(Type.EmptyTypes) == null)
        {
            throw new UnloadableMmuException(PackageProblemCode.NoConstructor, $"{type.FullName} has no public parameterless constructor, so the adapter cannot create it.");
        }

        return type;
    }

    private static void ProbeConstructor(Type type, TimeSpan budget)
    {
        // A constructor that throws would fail every session later; finding out now reports the package as broken. It runs
        // under a budget like every other MMU call, so a constructor that hangs cannot hold up the scan.
        var probe = Task.Run(() => (Activator.CreateInstance(type) as IDisposable)?.Dispose());
        try
        {
            // The scan is synchronous (it runs at start and from timers); the probe only waits for a pool thread.
#pragma warning disable VSTHRD002
            if (!probe.Wait(budget))
#pragma warning restore VSTHRD002
            {
                throw new UnloadableMmuException(PackageProblemCode.ConstructorTimedOut,
                    $"the MMU's constructor did not return within {budget.TotalSeconds:0.###} s when the package was loaded.");
            }
        }
        catch (AggregateException e) when (e.InnerException is { } inner)
        {
            System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(inner).Throw();
        }
    }

    private bool ResolveDuplicateIds(Dictionary<string, CandidateState> states)
    {
        var changed = false;
        foreach (var group in states.Where(s => s.Value.Mmu != null).GroupBy(s => s.Value.Mmu!.ID, StringComparer.Ordinal).Where(g => g.Count() > 1))
        {
            var keep = group.First();
            foreach (var duplicate in group.Skip(1).ToArray())
            {
                duplicate.Value.Mmu!.Retire();
                var reason = $"its ID '{group.Key}' is already served by {keep.Key}.";
                _logger.LogError("MMU package {Path} is broken and not served: {Reason}", duplicate.Key, reason);
                states[duplicate.Key] = duplicate.Value with { Mmu = null, Problem = new PackageProblem(duplicate.Key, PackageProblemKind.Broken, PackageProblemCode.DuplicateId, reason) };
                changed = true;
            }
        }

        return changed;
    }

    private void Publish(Dictionary<string, CandidateState> states)
    {
        var ordered = states.OrderBy(s => s.Key, StringComparer.Ordinal).ToArray();
        Volatile.Write(ref _loaded, ordered.Where(s => s.Value.Mmu != null).Select(s => s.Value.Mmu!).ToArray());
        Volatile.Write(ref _problems, ordered.Where(s => s.Value.Problem != null).Select(s => s.Value.Problem!).ToArray());
    }

    private static string SafeName(string name)
    {
        var safe = new string((name ?? "mmu").Select(c => char.IsLetterOrDigit(c) || c is '-' or '_' or '.' ? c : '_').ToArray());
        return safe.Length == 0 ? "mmu" : safe;
    }

    /// <summary>Stops watching the roots; loaded packages stay loaded until retired.</summary>
    public void Dispose()
    {
        lock (_scanLock)
        {
            _disposed = true;
            foreach (var watcher in _watchers)
            {
                watcher.Dispose();
            }

            _debounce?.Dispose();
            _poll?.Dispose();
        }
    }

    private sealed record CandidateState(string Fingerprint, LoadedMmu? Mmu, PackageProblem? Problem);

    /// <summary>The MMU assembly is not one the adapter can serve; carries the code for the catalog's problem list.</summary>
    private sealed class UnloadableMmuException(PackageProblemCode code, string message) : Exception(message)
    {
        public PackageProblemCode Code { get; } = code;
    }
}
