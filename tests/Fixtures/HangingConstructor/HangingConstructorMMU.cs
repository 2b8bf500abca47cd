using MMICSharp.Common;

namespace MmiFixture.HangingConstructor;

/// <summary>
/// An MMU whose constructor returns the first time (the adapter's probe when it scans the package) and afterwards waits
/// until the file named by the environment variable <c>MMI_FIXTURE_CONSTRUCTOR_GATE</c> exists (at most a minute): a
/// constructor that hangs in LoadMMUs.
/// </summary>
public sealed class HangingConstructorMMU : MMUBase
{
    private static int _constructed;

    public HangingConstructorMMU()
    {
        if (Interlocked.Increment(ref _constructed) == 1 || Environment.GetEnvironmentVariable("MMI_FIXTURE_CONSTRUCTOR_GATE") is not { Length: > 0 } gate)
        {
            return;
        }

        var deadline = DateTime.UtcNow.AddMinutes(1);
        while (!File.Exists(gate) && DateTime.UtcNow < deadline)
        {
            Thread.Sleep(10);
        }
    }
}
