// MMI standard: register.thrift (wire-compatible with MOSIM; see docs/wire.md)

namespace netstd MMIStandard
namespace py MMIStandard.register
namespace cpp MMIStandard
namespace java de.mosim.mmi.register

include "core.thrift"
include "avatar.thrift"
include "scene.thrift"
include "mmu.thrift"
include "constraints.thrift"

// Service exposed by every adapter: MMU calls addressed by (mmuID, sessionID) plus session, scene-sync, loading and checkpoint management.
service MMIAdapter {
  core.MBoolResponse Initialize(1: avatar.MAvatarDescription avatarDescription, 2: map<string, string> properties, 3: string mmuID, 4: string sessionID),
  core.MBoolResponse AssignInstruction(1: mmu.MInstruction instruction, 2: mmu.MSimulationState simulationState, 3: string mmuID, 4: string sessionID),
  mmu.MSimulationResult DoStep(1: double time, 2: mmu.MSimulationState simulationState, 3: string mmuID, 4: string sessionID),
  list<constraints.MConstraint> GetBoundaryConstraints(1: mmu.MInstruction instruction, 2: string mmuID, 3: string sessionID),
  core.MBoolResponse CheckPrerequisites(1: mmu.MInstruction instruction, 2: string mmuID, 3: string sessionID),
  core.MBoolResponse Abort(1: string instructionID, 2: string mmuID, 3: string sessionID),
  core.MBoolResponse Dispose(1: string mmuID, 2: string sessionID),
  map<string, string> ExecuteFunction(1: string name, 2: map<string, string> parameters, 3: string mmuID, 4: string sessionID),
  map<string, string> GetStatus(),
  MAdapterDescription GetAdapterDescription(),
  core.MBoolResponse CreateSession(1: string sessionID),
  core.MBoolResponse CloseSession(1: string sessionID),
  core.MBoolResponse PushScene(1: scene.MSceneUpdate sceneUpdates, 2: string sessionID),
  list<mmu.MMUDescription> GetLoadableMMUs(),
  list<mmu.MMUDescription> GetMMus(1: string sessionID),
  mmu.MMUDescription GetDescription(1: string mmuID, 2: string sessionID),
  list<scene.MSceneObject> GetScene(1: string sessionID),
  scene.MSceneUpdate GetSceneChanges(1: string sessionID),
  map<string, string> LoadMMUs(1: list<string> mmus, 2: string sessionID),
  binary CreateCheckpoint(1: string mmuID, 2: string sessionID),
  core.MBoolResponse RestoreCheckpoint(1: string mmuID, 2: string sessionID, 3: binary checkpointData)
}

// Registration record of an adapter (Addresses[0] is the adapter's Thrift endpoint).
struct MAdapterDescription {
  1: required string Name;
  2: required string ID;
  3: required string Language;
  4: required list<core.MIPAddress> Addresses;
  5: optional map<string, string> Properties;
  6: optional list<core.MParameter> Parameters;
}

// Central register hosted by the launcher: adapter/service registration and discovery, session ID creation.
service MMIRegisterService {
  list<MAdapterDescription> GetRegisteredAdapters(1: string sessionID),
  list<core.MServiceDescription> GetRegisteredServices(1: string sessionID),
  map<mmu.MMUDescription, list<core.MIPAddress>> GetAvailableMMUs(1: string sessionID),
  core.MBoolResponse RegisterAdapter(1: MAdapterDescription adapterDescription),
  core.MBoolResponse UnregisterAdapter(1: MAdapterDescription adapterDescription),
  core.MBoolResponse RegisterService(1: core.MServiceDescription serviceDescription),
  core.MBoolResponse UnregisterService(1: core.MServiceDescription serviceDescription),
  string CreateSessionID(1: map<string, string> properties)
}
