namespace MMIHosting.Loading;

/// <summary>Why a candidate in an MMU root is not served, in general terms.</summary>
public enum PackageProblemKind
{
    /// <summary>The package is broken: bad JSON, a missing dll, no or several MMU classes, a throwing constructor, a bundled contract assembly…</summary>
    Broken,

    /// <summary>The package is fine but not for this adapter (another <c>Language</c>).</summary>
    Skipped,
}

/// <summary>What exactly is wrong with a package that is not served; the message says it to a person, the code to a program.</summary>
public enum PackageProblemCode
{
    /// <summary>The folder or zip is not a valid MMU package (layout, manifest, zip-slip, a bundled contract assembly…).</summary>
    InvalidPackage,

    /// <summary>Another adapter serves this <c>Language</c>.</summary>
    LanguageNotServed,

    /// <summary>The MMU assembly has no class that carries [MMUDescription] or implements IMotionModelUnitDev.</summary>
    NoMmuClass,

    /// <summary>The MMU assembly has several candidate classes and none is picked by the manifest's Name.</summary>
    SeveralMmuClasses,

    /// <summary>The MMU class implements another copy of IMotionModelUnitDev, or none.</summary>
    NotAnMmu,

    /// <summary>The MMU class has no public parameterless constructor.</summary>
    NoConstructor,

    /// <summary>The MMU's constructor threw when the package was loaded.</summary>
    ConstructorFailed,

    /// <summary>The MMU's constructor did not return within the probe budget when the package was loaded.</summary>
    ConstructorTimedOut,

    /// <summary>The MMU assembly or one of its dependencies cannot be loaded (missing, not .NET, wrong version).</summary>
    DependencyMissing,

    /// <summary>Another package of the roots already serves this MMU ID.</summary>
    DuplicateId,

    /// <summary>Copying or loading failed for another reason (I/O, permissions).</summary>
    LoadFailed,
}

/// <summary>A package in an MMU root that is not served, and why, for the log and <c>GetStatus</c>.</summary>
/// <param name="PackagePath">The folder or zip.</param>
/// <param name="Kind">Broken or skipped.</param>
/// <param name="Code">What exactly is wrong.</param>
/// <param name="Reason">The same for a person.</param>
public sealed record PackageProblem(string PackagePath, PackageProblemKind Kind, PackageProblemCode Code, string Reason);
