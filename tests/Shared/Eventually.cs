using System.Diagnostics;

namespace MMI.Tests;

/// <summary>
/// The one way tests wait for something that happens asynchronously: poll a condition until it holds or the timeout
/// passes. Tests never sleep a fixed time to prove that something happened, nor to prove that it did not.
/// </summary>
internal static class Eventually
{
    private static readonly TimeSpan PollInterval = TimeSpan.FromMilliseconds(20);

    /// <summary>Waits until <paramref name="condition"/> is true; fails the test with <paramref name="what"/> after <paramref name="timeout"/>.</summary>
    public static Task HoldsAsync(Func<bool> condition, TimeSpan timeout, string what) => HoldsAsync(condition, timeout, () => what);

    /// <summary>
    /// As <see cref="HoldsAsync(Func{bool}, TimeSpan, string)"/>, with the description built when the wait fails, so it
    /// can show the state of that moment (a count, a child process's output).
    /// </summary>
    public static async Task HoldsAsync(Func<bool> condition, TimeSpan timeout, Func<string> what)
    {
        var watch = Stopwatch.StartNew();
        while (!condition())
        {
            if (watch.Elapsed > timeout)
            {
                Assert.Fail($"Timed out after {timeout.TotalSeconds:0.#} s waiting until {what()}.");
            }

            await Task.Delay(PollInterval);
        }
    }

    /// <summary>Waits until the asynchronous <paramref name="condition"/> is true (exceptions count as false until the timeout).</summary>
    public static Task HoldsAsync(Func<Task<bool>> condition, TimeSpan timeout, string what) => HoldsAsync(condition, timeout, () => what);

    /// <summary>As <see cref="HoldsAsync(Func{Task{bool}}, TimeSpan, string)"/>, with the description built when the wait fails.</summary>
    public static async Task HoldsAsync(Func<Task<bool>> condition, TimeSpan timeout, Func<string> what)
    {
        var watch = Stopwatch.StartNew();
        Exception? last = null;
        while (true)
        {
            try
            {
                if (await condition())
                {
                    return;
                }
            }
            catch (Exception e) when (e is not OutOfMemoryException)
            {
                last = e;
            }

            if (watch.Elapsed > timeout)
            {
                Assert.Fail($"Timed out after {timeout.TotalSeconds:0.#} s waiting until {what()}.{(last is null ? "" : $" Last error: {last.GetType().Name}: {last.Message}")}");
            }

            await Task.Delay(PollInterval);
        }
    }

    /// <summary>Waits for <paramref name="value"/> to produce a non-null result and returns it.</summary>
    public static async Task<T> ValueAsync<T>(Func<Task<T?>> value, TimeSpan timeout, string what)
        where T : class
    {
        T? result = null;
        await HoldsAsync(async () => (result = await value()) is not null, timeout, what);
        return result!;
    }
}
