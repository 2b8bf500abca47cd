using MMICSharp.Common;

namespace MmiFixture.ThrowingConstructor;

public sealed class ThrowingConstructorMMU : MMUBase
{
    public ThrowingConstructorMMU()
    {
        throw new InvalidOperationException("fixture constructor always throws");
    }
}
