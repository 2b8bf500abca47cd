// MMI standard: scene.thrift (wire-compatible with MOSIM; see docs/wire.md)

namespace netstd MMIStandard
namespace py MMIStandard.scene
namespace cpp MMIStandard
namespace java de.mosim.mmi.scene

include "math.thrift"
include "core.thrift"
include "avatar.thrift"
include "constraints.thrift"

// Kinds of debug drawing requests sent to the target engine.
enum MDrawingCallType {
  DrawLine2D = 0,
  DrawLine3D = 1,
  DrawPoint2D = 2,
  DrawPoint3D = 3,
  DrawText = 4,
  Custom = 5
}

// Kinds of physics interactions an MMU can request.
enum MPhysicsInteractionType {
  AddForce = 0,
  AddTorque = 1,
  ChangeVelocity = 2,
  ChangeAngularVelocity = 3,
  ChangeMass = 4,
  ChangeCenterOfMass = 5,
  ChangeInertia = 6
}

// Collider shape kinds.
enum MColliderType {
  Box = 0,
  Sphere = 1,
  Capsule = 2,
  Cone = 3,
  Cylinder = 4,
  Mesh = 5,
  Custom = 6
}

// Parent/child attachment between scene objects.
struct MAttachment {
  1: required string Parent;
  2: required string Child;
  3: optional string Type;
}

// Request to add (true) or remove (false) an attachment.
struct MAttachmentManipulation {
  1: required string Parent;
  2: required string Child;
  3: required bool AddRemove;
  4: optional string Type;
}

// Request to add/remove a key/value property of a scene object.
struct MPropertyManipulation {
  1: required string Target;
  2: required string Key;
  3: required bool AddRemove;
  4: optional string Value;
}

// Delta of a transform as raw lists: Position = [x,y,z]; Rotation = [x,y,z,w] (X,Y,Z,W order, as produced by GetValues and read by ToMQuaternion in MMICSharp).
struct MTransformUpdate {
  1: optional list<double> Position;
  2: optional list<double> Rotation;
  3: optional string Parent;
}

// Changed (or, with Value unset, removed) property of a scene object or avatar.
struct MPropertyUpdate {
  1: required string Key;
  2: optional string Value;
}

// Rigid-body parameters and state of a scene object (vectors as raw double lists).
struct MPhysicsProperties {
  1: required double Mass;
  2: required list<double> CenterOfMass;
  3: optional list<double> Inertia;
  4: optional list<double> Velocity;
  5: optional list<double> AngularVelocity;
  6: optional list<double> NetForce;
  7: optional list<double> NetTorque;
  8: optional double Mu1;
  9: optional double Mu2;
  10: optional double Bounciness;
  11: optional double MuTorsion;
  12: optional double TorsionSurfaceRadius;
}

// Sphere collider parameters.
struct MSphereColliderProperties {
  1: required double Radius;
}

// Cone collider parameters.
struct MConeColliderProperties {
  1: required double Radius;
  2: required double Height;
}

// Cylinder collider parameters.
struct MCylinderColliderProperties {
  1: required double Radius;
  2: required double Height;
}

// Request by an MMU to move/rotate/re-parent a scene object (absolute values).
struct MTransformManipulation {
  1: required string Target;
  2: optional math.MVector3 Position;
  3: optional math.MQuaternion Rotation;
  4: optional string Parent;
}

// Box collider size.
struct MBoxColliderProperties {
  1: required math.MVector3 Size;
}

// Capsule collider parameters with optional main axis.
struct MCapsuleColliderProperties {
  1: required double Radius;
  2: required double Height;
  3: optional math.MVector3 MainAxis;
}

// Triangle-mesh collider.
struct MMeshColliderProperties {
  1: required list<math.MVector3> Vertices;
  2: required list<i32> Triangles;
}

// Triangle mesh of a scene object with optional UVs.
struct MMesh {
  1: required string ID;
  2: required list<math.MVector3> Vertices;
  3: required list<i32> Triangles;
  4: optional list<math.MVector2> UVCoordinates;
  5: optional map<string, string> Properties;
}

// Navigation mesh of the scene.
struct MNavigationMesh {
  1: required list<math.MVector3> Vertices;
  2: required list<i32> Triangles;
  3: optional map<string, string> Properties;
}

// Debug drawing instruction for the target engine (payload in Data/Properties, e.g. property "text" for DrawText).
struct MDrawingCall {
  1: required MDrawingCallType Type;
  2: optional list<double> Data;
  3: optional map<string, string> Properties;
}

// Physics request (force, torque, velocity, mass ...) against a target object.
struct MPhysicsInteraction {
  1: required string Target;
  2: required MPhysicsInteractionType Type;
  3: required list<double> Values;
  4: optional map<string, string> Properties;
}

// Bundle of manipulation requests an MMU returns for the target engine to apply.
struct MSceneManipulation {
  1: optional list<MTransformManipulation> Transforms;
  2: optional list<MPhysicsInteraction> PhysicsInteractions;
  3: optional list<MPropertyManipulation> Properties;
  4: optional list<MAttachmentManipulation> Attachments;
}

// Collider of a scene object; exactly one of the *Properties fields is expected for the given Type; may nest child colliders.
struct MCollider {
  1: required string ID;
  2: required MColliderType Type;
  3: optional MBoxColliderProperties BoxColliderProperties;
  4: optional MSphereColliderProperties SphereColliderProperties;
  5: optional MCapsuleColliderProperties CapsuleColliderProperties;
  6: optional MConeColliderProperties ConeColliderProperties;
  7: optional MCylinderColliderProperties CylinderColliderProperties;
  8: optional MMeshColliderProperties MeshColliderProperties;
  9: optional math.MVector3 PositionOffset;
  10: optional math.MQuaternion RotationOffset;
  11: optional list<MCollider> Colliders;
  12: optional map<string, string> Properties;
}

// Full scene object: identity, transform, collider, mesh, physics, properties, attachments, constraints (field ID 7 unused).
struct MSceneObject {
  1: required string ID;
  2: required string Name;
  3: required math.MTransform Transform;
  4: optional MCollider Collider;
  5: optional MMesh Mesh;
  6: optional MPhysicsProperties PhysicsProperties;
  8: optional map<string, string> Properties;
  9: optional list<MAttachment> Attachments;
  10: optional list<constraints.MConstraint> Constraints;
}

// Delta of one scene object (only set fields change).
struct MSceneObjectUpdate {
  1: required string ID;
  2: optional string Name;
  3: optional MTransformUpdate Transform;
  4: optional MCollider Collider;
  5: optional MMesh Mesh;
  6: optional MPhysicsProperties PhysicsProperties;
  7: optional list<avatar.MHandPose> HandPoses;
  8: optional list<MPropertyUpdate> Properties;
  9: optional list<MAttachment> Attachments;
  10: optional list<constraints.MConstraint> Constraints;
}

// Per-frame scene delta: added/changed/removed scene objects and avatars (field ID 4 unused).
struct MSceneUpdate {
  1: optional list<MSceneObject> AddedSceneObjects;
  2: optional list<MSceneObjectUpdate> ChangedSceneObjects;
  3: optional list<string> RemovedSceneObjects;
  5: optional list<avatar.MAvatar> AddedAvatars;
  6: optional list<MAvatarUpdate> ChangedAvatars;
  7: optional list<string> RemovedAvatars;
}

// Delta of one avatar.
struct MAvatarUpdate {
  1: required string ID;
  2: optional avatar.MAvatarPostureValues PostureValues;
  3: optional list<string> SceneObjects;
  4: optional avatar.MAvatarDescription Description;
  5: optional list<MPropertyUpdate> Properties;
}
