// MMI standard: core.thrift (wire-compatible with MOSIM; see docs/wire.md)

namespace netstd MMIStandard
namespace py MMIStandard.core
namespace cpp MMIStandard
namespace java de.mosim.mmi.core

// Network endpoint: host string plus TCP port.
struct MIPAddress {
  1: required string Address;
  2: required i32 Port;
}

// Generic success flag with optional human-readable log lines.
struct MBoolResponse {
  1: required bool Successful;
  2: optional list<string> LogData;
}

// Declaration of one parameter accepted by an MMU, service or adapter (type is a free-form string).
struct MParameter {
  1: required string Name;
  2: required string Type;
  3: required string Description;
  4: required bool Required;
}

// Content of the description.json of an adapter or service executable; read by the launcher to start it.
struct MExecutableDescription {
  1: required string Name;
  2: required string ID;
  3: required string Language;
  4: required string ExecutableName;
  5: required string Author;
  6: required string Version;
  7: optional list<string> Dependencies;
  8: optional string Vendor;
  9: optional string VendorDomain;
  10: optional string ServiceUrl;
  11: optional string UpdateUrl;
}

// Registration record of a service at the register (identity, language, endpoints, metadata).
struct MServiceDescription {
  1: required string Name;
  2: required string ID;
  3: required string Language;
  4: required list<MIPAddress> Addresses;
  5: optional map<string, string> Properties;
  6: optional list<MParameter> Parameters;
}
