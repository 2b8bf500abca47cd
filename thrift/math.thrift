// MMI standard: math.thrift (wire-compatible with MOSIM; see docs/wire.md)

namespace netstd MMIStandard
namespace py MMIStandard.math
namespace cpp MMIStandard
namespace java de.mosim.mmi.math

// 3-D vector or point, three doubles.
struct MVector3 {
  1: required double X;
  2: required double Y;
  3: required double Z;
}

// 2-D vector, two doubles.
struct MVector2 {
  1: required double X;
  2: required double Y;
}

// Rotation quaternion; note the struct field order is X, Y, Z, W (W last).
struct MQuaternion {
  1: required double X;
  2: required double Y;
  3: required double Z;
  4: required double W;
}

// Vector of arbitrary length (used e.g. for 2-D start/goal of path planning).
struct MVector {
  1: list<double> Values;
}

// Identified rigid transform: position + rotation, optional parent scene-object ID.
struct MTransform {
  1: required string ID;
  2: required MVector3 Position;
  3: required MQuaternion Rotation;
  4: optional string Parent;
}
