namespace MMICSharp.Common.Attributes;

/// <summary>
/// Describes an MMU class; the build turns it into the MMU's <c>description.json</c>
/// (see <see cref="MMUDescriptionGenerator"/>).
/// </summary>
[AttributeUsage(AttributeTargets.Class, AllowMultiple = false, Inherited = false)]
public sealed class MMUDescriptionAttribute : Attribute
{
    /// <summary>Human-readable name of the MMU, e.g. <c>NodAndShake</c>.</summary>
    public string Name;

    /// <summary>Motion type used to route instructions, e.g. <c>Pose/Reach</c>.</summary>
    public string MotionType;

    /// <summary>Finer classification within the motion type (kept in the description's properties).</summary>
    public string SubMotionType;

    /// <summary>Author, ideally with an e-mail address.</summary>
    public string Author;

    /// <summary>Version of the MMU, e.g. <c>1.0</c>.</summary>
    public string Version;

    /// <summary>Long description for MMU libraries and shops.</summary>
    public string LongDescription;

    /// <summary>One-line description.</summary>
    public string ShortDescription;

    /// <summary>
    /// Internet domain (or e-mail) of the vendor, the first part of the MMU's ID <c>vendor-domain:Name/Version</c>
    /// (paper §3.5). Optional; see <see cref="MMUDescriptionGenerator.CreateID"/> for the fallback.
    /// </summary>
    public string? VendorDomain { get; set; }

    /// <summary>Vendor name. Optional.</summary>
    public string? Vendor { get; set; }

    /// <summary>An explicit MMU ID that overrides the generated <c>vendor-domain:Name/Version</c> one. Optional.</summary>
    public string? ID { get; set; }

    /// <summary>Describes an MMU; the argument order is MOSIM's.</summary>
    public MMUDescriptionAttribute(string author, string version, string name, string motionType, string subMotionType, string shortDescription, string longDescription)
    {
        Author = author;
        Version = version;
        Name = name;
        MotionType = motionType;
        SubMotionType = subMotionType;
        ShortDescription = shortDescription;
        LongDescription = longDescription;
    }
}
