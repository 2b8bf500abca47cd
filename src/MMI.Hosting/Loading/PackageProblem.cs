namespace MMIHosting.Loading;

/// <summary>Why a candidate in an MMU root is not served.</summary>
internal enum PackageProblemKind
{
    /// <summary>The package is broken: bad JSON, a missing dll, no or several MMU classes, a throwing constructor, a bundled contract assembly…</summary>
    Broken,

    /// <summary>The package is fine but not for this adapter (another <c>Language</c>).</summary>
    Skipped,
}

/// <summary>A package in an MMU root that is not served, and why, for the log and <c>GetStatus</c>.</summary>
internal sealed record PackageProblem(string PackagePath, PackageProblemKind Kind, string Reason);
