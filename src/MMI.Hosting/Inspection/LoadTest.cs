using System.Globalization;
using System.Reflection;
using MMIHosting.Loading;
using MMICSharp.Common;
using MMICSharp.Manifests;
using MMIPackaging.Manifests;
using Microsoft.Extensions.Logging.Abstractions;
using MMIPackaging;
using MMIStandard;

namespace MMIHosting.Inspection;

/// <summary>
/// The load test of <c>mmi validate</c> and <c>mmi pack</c>: loads the package as the C# adapter does and runs the
/// MMU once, so a package that passes cannot fail on its first session for a reason the package itself causes.
/// </summary>
/// <remarks>
/// <para>Steps, each failure one error naming it: <c>load</c> (the adapter's <see cref="MmuCatalog"/> copies the
/// package, loads it into its own collectible context, finds exactly one MMU class and resolves its dependencies),
/// <c>constructor</c>, <c>Initialize</c> (the default avatar, set up as the adapter sets it up, no properties) and one
/// <c>DoStep</c> of 1/30 s from the default posture, which must return a result with a posture.</para>
/// <para><c>DoStep</c> runs without an instruction: instruction properties are MMU-specific, so an empty instruction
/// may rightly be refused by <c>AssignInstruction</c>, whereas an idle step must work for every MMU (the co-simulator
/// steps MMUs whose instruction has ended). MMUs in another language than C# are not load-tested (a warning).</para>
/// <para>Everything runs on a background thread; after the time limit the test reports the step that hung and stops
/// waiting. Afterwards the context is unloaded and the temporary copies removed (after a time-out, as far as the hung
/// thread allows).</para>
/// </remarks>
internal static class LoadTest
{
    public const string AvatarId = "avatar";

    private const double Dt = 1.0 / 30;

    public static IReadOnlyList<ValidationProblem> Run(string package, TimeSpan timeout) =>
        Run(package, timeout, Path.Combine(Path.GetTempPath(), "mmi-validate", Guid.NewGuid().ToString("N")));

    /// <param name="package">The package folder or zip.</param>
    /// <param name="timeout">How long the test may take.</param>
    /// <param name="work">A folder that does not exist yet, for the copies; removed afterwards.</param>
    internal static IReadOnlyList<ValidationProblem> Run(string package, TimeSpan timeout, string work)
    {
        var attempt = new Attempt(package, work);
        var thread = new Thread(attempt.Execute) { IsBackground = true, Name = "mmi load test" };
        thread.Start();
        if (thread.Join(timeout))
        {
            return attempt.Problems;
        }

        LoadedMmu.TryDelete(work);
        return [Error(package, attempt.Step, $"did not finish within {timeout.TotalSeconds.ToString("0.###", CultureInfo.InvariantCulture)} s; the MMU may hang (raise --timeout if it needs longer).")];
    }

    private static ValidationProblem Error(string package, string step, string message) =>
        new(ManifestSeverity.Error, package, null, null, null, $"load test, {step}: {message}");

    private static string Threw(Exception e) => $"threw {e.GetType().Name}: {e.Message}";

    private sealed class Attempt(string package, string work)
    {
        private volatile string _step = "load";

        public string Step => _step;

        public List<ValidationProblem> Problems { get; } = [];

        public void Execute()
        {
            try
            {
                var root = InProcessMmu.CatalogRoot(package, work) ?? throw new FileNotFoundException($"{package} is neither a package folder nor a .zip.");
                using var catalog = new MmuCatalog([root], Path.Combine(work, "loaded"), NullLogger.Instance);
                catalog.Rescan();
                foreach (var problem in catalog.Problems)
                {
                    if (problem.Kind == PackageProblemKind.Skipped)
                    {
                        Problems.Add(new ValidationProblem(ManifestSeverity.Warning, package, null, null, null, $"load test skipped: {problem.Reason}"));
                        return;
                    }

                    // The catalog probes the constructor while loading; its message says so.
                    var step = problem.Reason.StartsWith("the MMU's constructor", StringComparison.Ordinal) ? "constructor" : "load";
                    Problems.Add(Error(package, step, problem.Reason));
                }

                if (catalog.Loaded.Count != 1)
                {
                    if (Problems.Count == 0)
                    {
                        Problems.Add(Error(package, "load", $"{catalog.Loaded.Count} MMUs were loaded; a package holds exactly one."));
                    }

                    return;
                }

                var mmu = catalog.Loaded[0];
                try
                {
                    Exercise(mmu);
                }
                finally
                {
                    mmu.Retire();
                }
            }
            catch (Exception e) when (e is not OutOfMemoryException)
            {
                Problems.Add(Error(package, _step, Threw(e)));
            }
            finally
            {
                LoadedMmu.TryDelete(work);
            }
        }

        private void Exercise(LoadedMmu mmu)
        {
            var description = mmu.Description;
            _step = "constructor";
            IMotionModelUnitDev unit;
            try
            {
                unit = mmu.CreateInstance();
            }
            catch (TargetInvocationException e) when (e.InnerException is { } inner)
            {
                Problems.Add(Error(package, _step, Threw(inner)));
                return;
            }

            try
            {
                _step = "Initialize";
                var avatar = DefaultAvatar.Create(AvatarId);
                InProcessMmu.SetUpAsTheAdapterDoes(unit, description, avatar);
                var response = unit.Initialize(avatar, new Dictionary<string, string>(StringComparer.Ordinal));
                if (response is not { Successful: true })
                {
                    Problems.Add(Error(package, _step, $"returned {(response is null ? "null" : "failure")}{string.Concat((response?.LogData ?? []).Select(l => " " + l))}."));
                    return;
                }

                _step = "DoStep";
                var result = unit.DoStep(Dt, InProcessMmu.State(InProcessMmu.ZeroPosture(avatar)));
                if (result is null)
                {
                    Problems.Add(Error(package, _step, "returned null."));
                }
                else if (result.Posture is null)
                {
                    Problems.Add(Error(package, _step, "returned a result without a posture."));
                }
            }
            catch (Exception e) when (e is not OutOfMemoryException)
            {
                Problems.Add(Error(package, _step, Threw(e)));
            }
            finally
            {
                try
                {
                    unit.Dispose([]);
                }
                catch (Exception e) when (e is not OutOfMemoryException)
                {
                    // A failing clean-up does not make the MMU unusable; the adapter ignores it too.
                }

                mmu.Release();
            }
        }
    }
}
