// MMI standard: cosim.thrift (wire-compatible with MOSIM; see docs/wire.md)

namespace netstd MMIStandard
namespace py MMIStandard.cosim
namespace cpp MMIStandard
namespace java de.mosim.mmi.cosim

include "core.thrift"
include "avatar.thrift"
include "mmu.thrift"
include "services.thrift"

// Events of one co-simulation frame with time and frame number.
struct MCoSimulationEvents {
  1: required list<mmu.MSimulationEvent> Events;
  2: required double SimulationTime;
  3: required i32 FrameNumber;
}

// Callback service hosted by a client that registered at MCoSimulationAccess.
service MCoSimulationEventCallback {
  void OnEvent(1: MCoSimulationEvents event),
  void OnFrameEnd(1: avatar.MAvatarPostureValues newPosture)
}

// Remote control of a running co-simulation (assign/abort instructions, event history, event subscriptions).
service MCoSimulationAccess extends services.MMIServiceBase {
  core.MBoolResponse RegisterAtEvent(1: core.MIPAddress clientAddress, 2: string eventType),
  core.MBoolResponse UnregisterAtEvent(1: core.MIPAddress clientAddress, 2: string eventType),
  core.MBoolResponse AssignInstruction(1: mmu.MInstruction instruction, 2: map<string, string> properties),
  core.MBoolResponse Abort(),
  core.MBoolResponse AbortInstruction(1: string instructionID),
  core.MBoolResponse AbortInstructions(1: list<string> instructionIDs),
  list<MCoSimulationEvents> GetHistoryFromTime(1: double startTime, 2: double endTime, 3: string eventType),
  list<MCoSimulationEvents> GetHistoryFromFrames(1: i32 fromFrame, 2: i32 toFrame, 3: string eventType),
  list<MCoSimulationEvents> GetHistory(1: string eventType),
  MCoSimulationEvents GetCurrentEvents()
}
