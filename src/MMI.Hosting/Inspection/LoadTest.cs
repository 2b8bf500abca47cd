using System.Diagnostics;
using System.Globalization;
using Microsoft.Extensions.Logging.Abstractions;
using MMICSharp.Common;
using MMIHosting.Instances;
using MMIHosting.Loading;
using MMIPackaging;
using MMIPackaging.Manifests;

namespace MMIHosting.Inspection;

/// <summary>
/// The load test of <c>mmi validate</c> and <c>mmi pack</c>: loads the package and runs the MMU once exactly as the
/// adapter does (<see cref="InProcessMmu"/>), so a package that passes cannot fail on its first session for a reason the
/// package itself causes.
/// </summary>
/// <remarks>
/// <para>Steps, each failure one error naming it: <c>load</c> (the adapter's <see cref="MmuCatalog"/> copies the
/// package, loads it into its own collectible context, finds exactly one MMU class and resolves its dependencies),
/// <c>constructor</c> (the catalog's probe and the instance factory), <c>Initialize</c> (the default avatar, no
/// properties) and one <c>DoStep</c> of 1/30 s from the default posture, which must return a result with a
/// posture.</para>
/// <para><c>DoStep</c> runs without an instruction: instruction properties are MMU-specific, so an empty instruction
/// may rightly be refused by <c>AssignInstruction</c>, whereas an idle step must work for every MMU (the co-simulator
/// steps MMUs whose instruction has ended). MMUs in another language than C# are not load-tested (a warning).</para>
/// <para>Every step runs under the budget left of the time limit; a step that overruns is reported as hanging and the
/// test stops waiting for it. Afterwards the instance is disposed, the context unloaded and the copies removed.</para>
/// </remarks>
public static class LoadTest
{
    /// <summary>The avatar the MMU is initialised with.</summary>
    public const string AvatarId = "avatar";

    private const double Dt = 1.0 / 30;

    /// <summary>Runs the load test of a package folder or zip.</summary>
    /// <param name="package">The package folder or zip.</param>
    /// <param name="timeout">How long the whole test may take.</param>
    /// <returns>The findings; none when the MMU loads and runs.</returns>
    public static Task<IReadOnlyList<ValidationProblem>> RunAsync(string package, TimeSpan timeout) =>
        RunAsync(package, timeout, Path.Combine(Path.GetTempPath(), "mmi-validate", Guid.NewGuid().ToString("N")));

    /// <summary>Runs the load test with the copies in <paramref name="work"/>.</summary>
    /// <param name="package">The package folder or zip.</param>
    /// <param name="timeout">How long the whole test may take.</param>
    /// <param name="work">A folder that does not exist yet, for the copies; removed afterwards.</param>
    /// <returns>The findings; none when the MMU loads and runs.</returns>
    public static async Task<IReadOnlyList<ValidationProblem>> RunAsync(string package, TimeSpan timeout, string work)
    {
        ArgumentNullException.ThrowIfNull(package);
        var clock = Stopwatch.StartNew();
        TimeSpan Left() => timeout - clock.Elapsed > TimeSpan.Zero ? timeout - clock.Elapsed : TimeSpan.Zero;
        var step = "load";
        try
        {
            var root = InProcessMmu.CatalogRoot(package, work) ?? throw new FileNotFoundException($"{package} is neither a package folder nor a .zip.");
            var loading = Task.Run(() => InProcessMmu.LoadCatalog(root, work, NullLogger.Instance, timeout));
            MmuCatalog catalog;
            try
            {
                catalog = await loading.WaitAsync(Left()).ConfigureAwait(false);
            }
            catch (TimeoutException)
            {
                return [Hung(package, step, timeout)];
            }

            var problems = new List<ValidationProblem>();
            foreach (var problem in catalog.Problems)
            {
                if (problem.Kind == PackageProblemKind.Skipped)
                {
                    catalog.Dispose();
                    return [new ValidationProblem(ManifestSeverity.Warning, package, null, null, null, $"load test skipped: {problem.Reason}")];
                }

                var failedStep = problem.Code is PackageProblemCode.ConstructorFailed or PackageProblemCode.ConstructorTimedOut ? "constructor" : "load";
                problems.Add(Error(package, failedStep, problem.Reason));
            }

            if (catalog.Loaded.Count != 1)
            {
                if (problems.Count == 0)
                {
                    problems.Add(Error(package, step, $"{catalog.Loaded.Count} MMUs were loaded; a package holds exactly one."));
                }

                catalog.Dispose();
                return problems;
            }

            step = "constructor";
            var options = new MmuInstanceOptions { CallBudget = Left(), StepBudget = Left() };
            var (running, creation) = await InProcessMmu.CreateAsync(catalog, catalog.Loaded[0], work, options, AvatarId).ConfigureAwait(false);
            if (running is null)
            {
                catalog.Loaded[0].Retire();
                catalog.Dispose();
                return [creation.Status == CallStatus.TimedOut ? Hung(package, step, timeout) : Error(package, step, creation.Error ?? "failed.")];
            }

            await using (running.ConfigureAwait(false))
            {
                step = "Initialize";
                var avatar = DefaultAvatar.Create(AvatarId);
                var initialized = await running.Instance.InitializeAsync(avatar, new Dictionary<string, string>(StringComparer.Ordinal), budget: Left()).ConfigureAwait(false);
                if (Failed(package, step, initialized, timeout) is { } initError)
                {
                    return [initError];
                }

                if (initialized.Value is not { Successful: true })
                {
                    return [Error(package, step, $"returned {(initialized.Value is null ? "null" : "failure")}{string.Concat((initialized.Value?.LogData ?? []).Select(l => " " + l))}.")];
                }

                step = "DoStep";
                var state = InProcessMmu.State(InProcessMmu.ZeroPosture(avatar));
                var stepped = await running.Instance.InvokeAsync("DoStep", unit => unit.DoStep(Dt, state), Left()).ConfigureAwait(false);
                if (Failed(package, step, stepped, timeout) is { } stepError)
                {
                    return [stepError];
                }

                return stepped.Value is null ? [Error(package, step, "returned null.")]
                    : stepped.Value.Posture is null ? [Error(package, step, "returned a result without a posture.")]
                    : [];
            }
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            return [Error(package, step, Threw(e))];
        }
        finally
        {
            InProcessMmu.Cleanup(work);
        }
    }

    private static ValidationProblem? Failed<T>(string package, string step, CallOutcome<T> outcome, TimeSpan timeout) => outcome.Status switch
    {
        CallStatus.Completed => null,
        CallStatus.Threw => Error(package, step, Threw(outcome.Error!)),
        _ => Hung(package, step, timeout),
    };

    private static ValidationProblem Hung(string package, string step, TimeSpan timeout) =>
        Error(package, step, $"did not finish within {timeout.TotalSeconds.ToString("0.###", CultureInfo.InvariantCulture)} s; the MMU may hang (raise --timeout if it needs longer).");

    private static ValidationProblem Error(string package, string step, string message) =>
        new(ManifestSeverity.Error, package, null, null, null, $"load test, {step}: {message}");

    private static string Threw(Exception e) => $"threw {e.GetType().Name}: {e.Message}";
}
