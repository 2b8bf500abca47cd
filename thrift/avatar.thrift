// MMI standard: avatar.thrift (wire-compatible with MOSIM; see docs/wire.md)

namespace netstd MMIStandard
namespace py MMIStandard.avatar
namespace cpp MMIStandard
namespace java de.mosim.mmi.avatar

include "math.thrift"

// Semantic joint identifiers of the intermediate skeleton.
enum MJointType {
  Undefined = 0,
  LeftBallTip = 1,
  LeftBall = 2,
  LeftAnkle = 3,
  LeftKnee = 4,
  LeftHip = 5,
  RightBallTip = 6,
  RightBall = 7,
  RightAnkle = 8,
  RightKnee = 9,
  RightHip = 10,
  PelvisCentre = 11,
  S1L5Joint = 12,
  T12L1Joint = 13,
  T1T2Joint = 14,
  C4C5Joint = 15,
  HeadJoint = 16,
  HeadTip = 17,
  MidEye = 18,
  LeftShoulder = 19,
  LeftElbow = 20,
  LeftWrist = 21,
  RightShoulder = 22,
  RightElbow = 23,
  RightWrist = 24,
  LeftThumbMid = 25,
  LeftThumbMeta = 26,
  LeftThumbCarpal = 27,
  LeftThumbTip = 28,
  LeftIndexMeta = 29,
  LeftIndexProximal = 30,
  LeftIndexDistal = 31,
  LeftIndexTip = 32,
  LeftMiddleMeta = 33,
  LeftMiddleProximal = 34,
  LeftMiddleDistal = 35,
  LeftMiddleTip = 36,
  LeftRingMeta = 37,
  LeftRingProximal = 38,
  LeftRingDistal = 39,
  LeftRingTip = 40,
  LeftLittleMeta = 41,
  LeftLittleProximal = 42,
  LeftLittleDistal = 43,
  LeftLittleTip = 44,
  RightThumbMid = 45,
  RightThumbMeta = 46,
  RightThumbCarpal = 47,
  RightThumbTip = 48,
  RightIndexMeta = 49,
  RightIndexProximal = 50,
  RightIndexDistal = 51,
  RightIndexTip = 52,
  RightMiddleMeta = 53,
  RightMiddleProximal = 54,
  RightMiddleDistal = 55,
  RightMiddleTip = 56,
  RightRingMeta = 57,
  RightRingProximal = 58,
  RightRingDistal = 59,
  RightRingTip = 60,
  RightLittleMeta = 61,
  RightLittleProximal = 62,
  RightLittleDistal = 63,
  RightLittleTip = 64,
  Root = 65
}

// End effectors addressed by the legacy IK interface (MIKProperty).
enum MEndeffectorType {
  LeftHand = 0,
  LeftFoot = 1,
  RightHand = 2,
  RightFoot = 3,
  Root = 4
}

// Degrees of freedom of a joint; the order of a joint's channel list defines the order of its values in PostureData.
enum MChannel {
  XOffset = 0,
  YOffset = 1,
  ZOffset = 2,
  XRotation = 3,
  YRotation = 4,
  ZRotation = 5,
  WRotation = 6
}

// Posture as a flat list of channel values (layout defined by the avatar's zero posture, see "Intermediate skeleton"); optional list of the joints contained when partial.
struct MAvatarPostureValues {
  1: required string AvatarID;
  2: required list<double> PostureData;
  3: optional list<MJointType> PartialJointList;
}

// One joint of a skeleton: ID, semantic type, offset position/rotation relative to the parent, animated channels, parent ID.
struct MJoint {
  1: required string ID;
  2: required MJointType Type;
  3: required math.MVector3 Position;
  4: required math.MQuaternion Rotation;
  5: optional list<MChannel> Channels;
  6: optional string Parent;
}

// Explicit joint list of one avatar (hierarchy or global pose, depending on use).
struct MAvatarPosture {
  1: required string AvatarID;
  2: required list<MJoint> Joints;
}

// A set of hand joints (finger pose) with free properties.
struct MHandPose {
  1: required list<MJoint> Joints;
  2: optional map<string, string> Properties;
}

// Skeleton definition of an avatar: its zero posture (joint hierarchy with offsets and channels) plus anthropometric properties.
struct MAvatarDescription {
  1: required string AvatarID;
  2: required MAvatarPosture ZeroPosture;
  3: optional map<string, string> Properties;
}

// Avatar instance in the scene: identity, skeleton description, current posture values, associated scene objects.
struct MAvatar {
  1: required string ID;
  2: required string Name;
  3: required MAvatarDescription Description;
  4: required MAvatarPostureValues PostureValues;
  5: optional list<string> SceneObjects;
  6: optional map<string, string> Properties;
}
