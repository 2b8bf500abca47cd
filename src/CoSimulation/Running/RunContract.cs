using MMICoSimulation.Recording;

namespace MMICoSimulation.Running;

/// <summary>How far a run is, for progress bars.</summary>
/// <param name="Frame">Frames simulated so far.</param>
/// <param name="MaxFrames">Frames the scenario's maximum duration allows.</param>
/// <param name="Time">Simulated seconds so far.</param>
/// <param name="RunningInstructions">IDs of the instructions running in this frame.</param>
public sealed record RunProgress(int Frame, int MaxFrames, double Time, IReadOnlyList<string> RunningInstructions);

/// <summary>What a run produced, also when it failed part-way (the recordings then hold everything up to the failure).</summary>
/// <param name="ScenarioName">The scenario's name.</param>
/// <param name="Recordings">One recording per avatar.</param>
/// <param name="Succeeded">Whether every instruction ended as the scenario expects.</param>
/// <param name="Error">Why it failed, naming the instruction and MMU; null on success.</param>
/// <param name="Frames">Frames simulated.</param>
/// <param name="WallTime">Real time the run took.</param>
public sealed record RunResult(string ScenarioName, IReadOnlyList<MotionRecording> Recordings, bool Succeeded, string? Error, int Frames, TimeSpan WallTime);
