using System.Reflection;
using MMIStandard;

namespace MMICSharp.Tests.Math;

/// <summary>An <see cref="MSceneAccess.Iface"/> that only knows transforms by ID; every other call fails the test.</summary>
public class FakeScene : DispatchProxy
{
    private Dictionary<string, MTransform> _transforms = new(StringComparer.Ordinal);

    public static MSceneAccess.Iface With(params MTransform[] transforms)
    {
        var proxy = Create<MSceneAccess.Iface, FakeScene>();
        ((FakeScene)(object)proxy)._transforms = transforms.ToDictionary(t => t.ID, StringComparer.Ordinal);
        return proxy;
    }

    protected override object? Invoke(MethodInfo? targetMethod, object?[]? args)
    {
        if (string.Equals(targetMethod?.Name, nameof(MSceneAccess.Iface.GetTransformByID), StringComparison.Ordinal))
        {
            return _transforms.TryGetValue((string)args![0]!, out var t) ? t : null;
        }

        throw new InvalidOperationException($"The fake scene does not implement {targetMethod?.Name}.");
    }
}
