namespace MMICSharp.Skeleton.Bvh;

/// <summary>A BVH text is malformed; the message names the line.</summary>
public sealed class BvhFormatException : FormatException
{
    /// <summary>Creates the exception.</summary>
    /// <param name="message">What is wrong, with the line number.</param>
    public BvhFormatException(string message)
        : base(message)
    {
    }

    /// <summary>Creates the exception with no message.</summary>
    public BvhFormatException()
    {
    }

    /// <summary>Creates the exception with an inner exception.</summary>
    /// <param name="message">What is wrong.</param>
    /// <param name="innerException">The cause.</param>
    public BvhFormatException(string message, Exception innerException)
        : base(message, innerException)
    {
    }
}
