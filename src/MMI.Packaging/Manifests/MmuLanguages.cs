namespace MMIPackaging.Manifests;

/// <summary>
/// The <c>Language</c> values a manifest may carry. The value selects the adapter that loads the MMU, so spelling
/// matters; MOSIM's own files use several spellings for the same adapter.
/// </summary>
/// <remarks>
/// Known values, matched case-insensitively after trimming, and the canonical name each maps to:
/// <list type="table">
/// <item><term><c>C#</c></term><description><c>C#</c>, <c>CS</c>, <c>CSharp</c>, <c>C-Sharp</c>, <c>.NET</c>, <c>dotnet</c></description></item>
/// <item><term><c>UnityC#</c></term><description><c>UnityC#</c>, <c>Unity</c>, <c>UnityCS</c>, <c>UnityCSharp</c>, <c>Unity C#</c></description></item>
/// <item><term><c>Python</c></term><description><c>Python</c>, <c>py</c>, <c>Python3</c></description></item>
/// <item><term><c>C++</c></term><description><c>C++</c>, <c>CPP</c>, <c>CXX</c></description></item>
/// <item><term><c>Java</c></term><description><c>Java</c></description></item>
/// </list>
/// Anything else is reported as an error by <see cref="ManifestValidator"/>: no adapter would load the MMU, so a
/// misspelt Language is found when the package is built rather than when nothing serves it.
/// </remarks>
public static class MmuLanguages
{
    /// <summary>Canonical name of the C# (.NET) adapter language; the one MMI.NET's adapter loads.</summary>
    public const string CSharp = "C#";

    /// <summary>Canonical name for MMUs that run inside a Unity adapter.</summary>
    public const string UnityCSharp = "UnityC#";

    /// <summary>Canonical name for MMUs run by the Python adapter.</summary>
    public const string Python = "Python";

    /// <summary>Canonical name for MMUs run by the C++ adapter.</summary>
    public const string Cpp = "C++";

    /// <summary>Canonical name for MMUs run by the Java adapter.</summary>
    public const string Java = "Java";

    private static readonly Dictionary<string, string> Aliases = new(StringComparer.OrdinalIgnoreCase)
    {
        ["C#"] = CSharp,
        ["CS"] = CSharp,
        ["CSharp"] = CSharp,
        ["C-Sharp"] = CSharp,
        [".NET"] = CSharp,
        ["dotnet"] = CSharp,
        ["UnityC#"] = UnityCSharp,
        ["Unity"] = UnityCSharp,
        ["UnityCS"] = UnityCSharp,
        ["UnityCSharp"] = UnityCSharp,
        ["Unity C#"] = UnityCSharp,
        ["Python"] = Python,
        ["py"] = Python,
        ["Python3"] = Python,
        ["C++"] = Cpp,
        ["CPP"] = Cpp,
        ["CXX"] = Cpp,
        ["Java"] = Java,
    };

    /// <summary>Every accepted spelling (aliases included), for help texts.</summary>
    public static IReadOnlyCollection<string> KnownSpellings => Aliases.Keys;

    /// <summary>Maps a manifest's <c>Language</c> to its canonical name.</summary>
    /// <param name="language">The value from the manifest; may be <see langword="null"/>.</param>
    /// <returns>One of the constants of this class, or <see langword="null"/> when the spelling is unknown.</returns>
    public static string? Canonicalize(string? language) =>
        language is not null && Aliases.TryGetValue(language.Trim(), out var canonical) ? canonical : null;

    /// <summary>Whether the value names the plain C# adapter (what MMI.NET's adapter loads).</summary>
    /// <param name="language">The value from the manifest.</param>
    /// <returns><see langword="true"/> for <c>C#</c> and its aliases, not for <c>UnityC#</c>.</returns>
    public static bool IsCSharp(string? language) => string.Equals(Canonicalize(language), CSharp, StringComparison.Ordinal);
}
