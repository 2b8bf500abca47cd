namespace MMICoSimulation.Output;

/// <summary>The files written for one run.</summary>
/// <param name="Bvh">The BVH of the (first) avatar's motion.</param>
/// <param name="Csv">Joint channels per frame.</param>
/// <param name="Events">Events as JSON lines.</param>
/// <param name="Html">The self-contained viewer page.</param>
/// <param name="All">Every file written (more than four with several avatars).</param>
public sealed record RunOutputFiles(string Bvh, string Csv, string Events, string Html, IReadOnlyList<string> All);
