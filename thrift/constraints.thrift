// MMI standard: constraints.thrift (wire-compatible with MOSIM; see docs/wire.md)

namespace netstd MMIStandard
namespace py MMIStandard.constraints
namespace cpp MMIStandard
namespace java de.mosim.mmi.constraints

include "math.thrift"
include "avatar.thrift"

// Shape of a translation tolerance region.
enum MTranslationConstraintType {
  BOX = 0,
  ELLIPSOID = 1
}

// Closed interval [Min, Max].
struct MInterval {
  1: required double Min;
  2: required double Max;
}

// One interval per axis.
struct MInterval3 {
  1: required MInterval X;
  2: required MInterval Y;
  3: required MInterval Z;
}

// Allowed positional region around the constraint origin: box or ellipsoid, with negative/positive extent per axis (may be 0 or ±inf).
struct MTranslationConstraint {
  1: required MTranslationConstraintType Type;
  2: required MInterval3 Limits;
}

// Allowed rotation ranges per axis (radians); note the only field has ID 2.
struct MRotationConstraint {
  2: required MInterval3 Limits;
}

// Pose target relative to a parent scene object: offset transform (identity when absent), optional translation tolerance region, optional rotation limits (IDL says radians; when absent, unrestricted), weighting factor 0..1 (1 = must be reached exactly, 0 = hint).
struct MGeometryConstraint {
  1: required string ParentObjectID;
  2: optional math.MTransform ParentToConstraint;
  3: optional MTranslationConstraint TranslationConstraint;
  4: optional MRotationConstraint RotationConstraint;
  5: optional double WeightingFactor;
}

// Linear/angular velocity target relative to a parent object (m/s, rad/s).
struct MVelocityConstraint {
  1: required string ParentObjectID;
  2: optional math.MTransform ParentToConstraint;
  3: optional math.MVector3 TranslationalVelocity;
  4: optional math.MVector3 RotationalVelocity;
  5: optional double WeightingFactor;
}

// Linear/angular acceleration target relative to a parent object (m/s², rad/s²).
struct MAccelerationConstraint {
  1: required string ParentObjectID;
  2: optional math.MTransform ParentToConstraint;
  3: optional math.MVector3 TranslationalAcceleration;
  4: optional math.MVector3 RotationalAcceleration;
  5: optional double WeightingFactor;
}

// Ordered list of geometry constraints forming a path/trajectory.
struct MPathConstraint {
  1: required list<MGeometryConstraint> PolygonPoints;
  2: optional double WeightingFactor;
}

// Constraint on one joint (geometry, velocity or acceleration).
struct MJointConstraint {
  1: required avatar.MJointType JointType;
  2: optional MGeometryConstraint GeometryConstraint;
  3: optional MVelocityConstraint VelocityConstraint;
  4: optional MAccelerationConstraint AccelerationConstraint;
}

// Path to be followed by one joint.
struct MJointPathConstraint {
  1: required avatar.MJointType JointType;
  2: required MPathConstraint PathConstraint;
}

// Whole-body target posture plus optional per-joint constraints; the field name is lower-case "posture" (C# property "Posture").
struct MPostureConstraint {
  1: required avatar.MAvatarPostureValues posture;
  2: optional list<MJointConstraint> JointConstraints;
}

// Tagged union of all constraint kinds with an ID (referenced from MInstruction.Properties) and properties.
struct MConstraint {
  1: required string ID;
  2: optional MGeometryConstraint GeometryConstraint;
  3: optional MVelocityConstraint VelocityConstraint;
  4: optional MAccelerationConstraint AccelerationConstraint;
  5: optional MPathConstraint PathConstraint;
  6: optional MJointPathConstraint JointPathConstraint;
  7: optional MPostureConstraint PostureConstraint;
  8: optional MJointConstraint JointConstraint;
  9: optional map<string, string> Properties;
}
