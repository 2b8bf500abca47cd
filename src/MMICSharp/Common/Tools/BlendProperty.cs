namespace MMICSharp.Common.Tools;

/// <summary>Per-joint weights of a blending mask (see <see cref="BlendingMask"/>), each a factor in [0, 1] that multiplies
/// the overall blend weight: 0 keeps the source posture, 1 follows the blend fully.</summary>
public class BlendProperty
{
    /// <summary>Creates the weights of one joint.</summary>
    /// <param name="positionWeight">Factor for the joint's translation channels (metres).</param>
    /// <param name="rotationWeight">Factor for the joint's rotation channels.</param>
    public BlendProperty(float positionWeight, float rotationWeight)
    {
        PositionWeight = positionWeight;
        RotationWeight = rotationWeight;
    }

    /// <summary>Factor for the joint's translation channels.</summary>
#pragma warning disable CA1051 // MOSIM exposes these as public fields; MMU code may assign them directly.
    public float PositionWeight;

    /// <summary>Factor for the joint's rotation channels.</summary>
    public float RotationWeight;
#pragma warning restore CA1051
}
