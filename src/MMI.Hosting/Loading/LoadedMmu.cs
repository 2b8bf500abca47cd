using System.Reflection;
using MMICSharp.Common;
using MMIPackaging;
using MMIStandard;

namespace MMIHosting.Loading;

/// <summary>
/// One MMU package that loaded: its description, the MMU class inside its own collectible load context, and how many
/// instances sessions hold. A retired package (replaced or removed on disk) unloads its context once the last instance
/// is released.
/// </summary>
public sealed class LoadedMmu
{
    private readonly Lock _lock = new();
    private MmuLoadContext? _context;
    private Type? _unitType;
    private int _instances;
    private bool _retired;

    internal LoadedMmu(MMUDescription description, string packagePath, string loadedFrom, MmuLoadContext context, Type unitType)
    {
        Description = description;
        PackagePath = packagePath;
        LoadedFrom = loadedFrom;
        _context = context;
        _unitType = unitType;
        ContextReference = new WeakReference(context);
    }

    /// <summary>The manifest (description.json) of the package.</summary>
    public MMUDescription Description { get; }

    /// <summary>The folder or zip in an MMU root this was loaded from.</summary>
    public string PackagePath { get; }

    /// <summary>The private copy of the package the assemblies were loaded from.</summary>
    public string LoadedFrom { get; }

    /// <summary>Lets tests and diagnostics see when the collectible context has really been collected.</summary>
    public WeakReference ContextReference { get; }

    /// <summary>The MMU's ID.</summary>
    public string ID => Description.ID;

    /// <summary>How many instances sessions hold.</summary>
    public int InstanceCount
    {
        get
        {
            lock (_lock)
            {
                return _instances;
            }
        }
    }

    /// <summary>Whether the package was replaced or removed (no new instances).</summary>
    public bool IsRetired
    {
        get
        {
            lock (_lock)
            {
                return _retired;
            }
        }
    }

    /// <summary>Whether the package's load context was unloaded.</summary>
    public bool IsUnloaded
    {
        get
        {
            lock (_lock)
            {
                return _context is null;
            }
        }
    }

    /// <summary>Creates an instance of the MMU class; the caller must <see cref="Release"/> it when its session ends.</summary>
    /// <exception cref="InvalidOperationException">The package was unloaded.</exception>
    /// <exception cref="TargetInvocationException">The MMU's constructor threw.</exception>
    internal IMotionModelUnitDev CreateInstance()
    {
        Type type;
        lock (_lock)
        {
            type = _unitType ?? throw new InvalidOperationException($"The MMU package '{PackagePath}' has been unloaded.");
            _instances++;
        }

        try
        {
            return (IMotionModelUnitDev)Activator.CreateInstance(type)!;
        }
        catch
        {
            Release();
            throw;
        }
    }

    /// <summary>Gives back one instance; unloads the context if the package is retired and this was the last one.</summary>
    internal void Release()
    {
        lock (_lock)
        {
            _instances--;
            if (_retired && _instances == 0)
            {
                UnloadLocked();
            }
        }
    }

    /// <summary>Marks the package as replaced or removed: no new instances; unload as soon as none is in use.</summary>
    public void Retire()
    {
        lock (_lock)
        {
            _retired = true;
            if (_instances == 0)
            {
                UnloadLocked();
            }
        }
    }

    private void UnloadLocked()
    {
        if (_context is null)
        {
            return;
        }

        _unitType = null;
        _context.Unload();
        _context = null;
        TryDelete(LoadedFrom);
    }

    internal static void TryDelete(string folder)
    {
        try
        {
            if (Directory.Exists(folder))
            {
                Directory.Delete(folder, recursive: true);
            }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            // On Windows the files stay locked until the context is collected; the shadow root is cleared at exit.
        }
    }
}
