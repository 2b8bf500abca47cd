// MMI standard: mmu.thrift (wire-compatible with MOSIM; see docs/wire.md)

namespace netstd MMIStandard
namespace py MMIStandard.mmu
namespace cpp MMIStandard
namespace java de.mosim.mmi.mmu

include "core.thrift"
include "avatar.thrift"
include "scene.thrift"
include "constraints.thrift"

// The MMU contract as seen by a local host (adapters expose it per MMU through MMIAdapter).
service MotionModelUnit {
  core.MBoolResponse Initialize(1: avatar.MAvatarDescription avatarDescription, 2: map<string, string> properties),
  core.MBoolResponse AssignInstruction(1: MInstruction motionInstruction, 2: MSimulationState simulationState),
  MSimulationResult DoStep(1: double time, 2: MSimulationState simulationState),
  list<constraints.MConstraint> GetBoundaryConstraints(1: MInstruction instruction),
  core.MBoolResponse CheckPrerequisites(1: MInstruction instruction),
  core.MBoolResponse Abort(1: string instructionId),
  core.MBoolResponse Dispose(1: map<string, string> parameters),
  binary CreateCheckpoint(),
  core.MBoolResponse RestoreCheckpoint(1: binary data),
  map<string, string> ExecuteFunction(1: string name, 2: map<string, string> parameters)
}

// Input of an MMU for a frame: Initial = posture at frame start (result of last frame), Current = posture after higher-priority MMUs of this frame, plus constraints, scene manipulations and events accumulated so far.
struct MSimulationState {
  1: required avatar.MAvatarPostureValues Initial;
  2: required avatar.MAvatarPostureValues Current;
  3: optional list<constraints.MConstraint> Constraints;
  4: optional list<scene.MSceneManipulation> SceneManipulations;
  5: optional list<MSimulationEvent> Events;
}

// Output of an MMU for a frame: resulting posture and optional constraints, events, scene manipulations, drawing calls, logs.
struct MSimulationResult {
  1: required avatar.MAvatarPostureValues Posture;
  2: optional list<constraints.MConstraint> Constraints;
  3: optional list<MSimulationEvent> Events;
  4: optional list<scene.MSceneManipulation> SceneManipulations;
  5: optional list<scene.MDrawingCall> DrawingCalls;
  6: optional list<string> LogData;
}

// Global vs. local coordinates (declared, unused by MOSIM_Core code).
enum MCoordinateSystemType {
  Global = 0,
  Local = 1
}

// Event raised by an MMU or the co-simulation; Type is one of the mmi.thrift constants or a custom string, Reference is normally the instruction ID.
struct MSimulationEvent {
  1: required string Name;
  2: required string Type;
  3: required string Reference;
  4: optional map<string, string> Properties;
}

// Kind of a dependency of an MMU.
enum MDependencyType {
  Service = 0,
  MMU = 1,
  ProgramLibrary = 2,
  MMIFramework = 3,
  Other = 4
}

// Version number (Major required, rest optional).
struct MVersion {
  1: required i16 Major;
  2: optional i16 Minor;
  3: optional i16 Sub;
  4: optional i16 Subsub;
}

// Dependency of an MMU (e.g. a Unity asset bundle for UnityC# MMUs, found via Name).
struct MDependency {
  1: required string ID;
  2: required MDependencyType Type;
  3: required MVersion MinVersion;
  4: required MVersion MaxVersion;
  5: optional list<MVersion> ExcludedVersions;
  6: optional string Name;
}

// Metadata of an MMU (content of its description.json): identity, AssemblyName (file to load), MotionType (used for instruction routing), Language (selects the adapter), parameters, events (field IDs 5 and 10 unused).
struct MMUDescription {
  1: required string Name;
  2: required string ID;
  3: required string AssemblyName;
  4: required string MotionType;
  6: required string Language;
  7: required string Author;
  8: required string Version;
  9: optional list<constraints.MConstraint> Prerequisites;
  11: optional map<string, string> Properties;
  12: optional list<MDependency> Dependencies;
  13: optional list<string> Events;
  14: optional string LongDescription;
  15: optional string ShortDescription;
  16: optional list<core.MParameter> Parameters;
  17: optional list<core.MParameter> SceneParameters;
  18: optional string Vendor;
  19: optional string VendorDomain;
  20: optional string MmuUrl;
  21: optional string UpdateUrl;
}

// Motion instruction: ID, name, motion type, parameters (string map), constraints, start/end condition expressions, action string, nested sub-instructions.
struct MInstruction {
  1: required string ID;
  2: required string Name;
  3: required string MotionType;
  4: optional map<string, string> Properties;
  5: optional list<constraints.MConstraint> Constraints;
  6: optional string StartCondition;
  7: optional string EndCondition;
  8: optional string Action;
  9: optional list<MInstruction> Instructions;
}
