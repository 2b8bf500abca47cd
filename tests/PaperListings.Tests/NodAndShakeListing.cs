// The NodAndShake listing of the paper, section 4.1.1 (Kłodowski et al., 2022), as printed, so that this project
// proves MOSIM-era MMU code compiles against MMICSharp unchanged. Only the typos are fixed: `MMISStandard` is
// `MMIStandard`, and the two fields the listing uses without declaring (it elides them with "...") are declared
// at the end, marked. The listing's bugs (e.g. the phi formula) are kept on purpose: this file is a
// compatibility fixture, not an MMU to use; src/MMUs/NodAndShake is the real one.
#pragma warning disable CS8618, CS8600, CS8602, CS8603, CS8604, CS8625, CS0649, IDE0005
#nullable disable

using System;
using System.Collections.Generic;
using MMICSharp.Common;
using MMICSharp.Common.Attributes;
using MMIStandard;

namespace NodAndShakeMMU {
    public class NodeAndShakeMMUImpl : MMUBase {
        public override MBoolResponse Initialize(MAvatarDescription
            avatarDescription, Dictionary<string, string> properties) {
            base.Initialize(avatarDescription, properties);
            //Setup the skeleton access
            this.SkeletonAccess = new IntermediateSkeleton();
            this.SkeletonAccess.InitializeAnthropometry(
                avatarDescription
            );

            //Get initial rotations
            this.initialHeadRotation =
                SkeletonAccess.GetLocalJointRotation(
                    AvatarDescription.AvatarID, MJointType.HeadJoint
            );
            this.initialNeckRotation =
                SkeletonAccess.GetLocalJointRotation(
                    AvatarDescription.AvatarID, MJointType.C4C5Joint
            );
            //return success response of the initialization
            return new MBoolResponse(true);
        }

        public override MBoolResponse AssignInstruction(MInstruction
            instruction, MSimulationState simulationState) {
            base.AssignInstruction(instruction, simulationState);
            //Here instruction processing logic needs to be inserted
            //return success response
            return new MBoolResponse(true);
        }

        public override MSimulationResult DoStep(double time,
            MSimulationState simulationState) {
            //Create a new simulation result
            MSimulationResult result = new MSimulationResult() {
                Events = simulationState.Events ?? new
                    List<MSimulationEvent>(),
                Constraints = simulationState.Constraints ?? new
                    List<MConstraint>(),
                SceneManipulations = simulationState.SceneManipulations??
                    new List<MSceneManipulation>(),
                Posture = simulationState.Current
            };
            //here logic for performing single animation step needs to be
            //inserted
            return result;
        }

        private static MQuaternion FromToRotation(MVector3 from, MVector3 to)
        {
            //Normalize both input vectors
            from = from.Normalize();
            to = to.Normalize();

            //Estimate the rotation axis
            MVector3 axis = MVector3Extensions.Cross(from,
                to).Normalize();

            //Compute the phi rotation angle
            double phi = Math.Acos(MVector3Extensions.Dot(from, to)) /
                (from.Magnitude() * to.Magnitude());

            //Create a new quaternion representing the rotation
            MQuaternion result = new MQuaternion() {
                X = Math.Sin(phi / 2) * axis.X,
                Y = Math.Sin(phi / 2) * axis.Y,
                Z = Math.Sin(phi / 2) * axis.Z,
                W = Math.Cos(phi / 2)
            };

            //Perform not a number check and return identity quaternion
            //if quaternion components are invalid
            if (double.IsNaN(result.W) || double.IsNaN(result.X) ||
                double.IsNaN(result.Y) || double.IsNaN(result.Z))
                result = new MQuaternion(0, 0, 0, 1);

            //Return the estimated rotation
            return result;
        }

        // Declared here because the listing uses them without showing their declaration.
        private MQuaternion initialHeadRotation;
        private MQuaternion initialNeckRotation;

        // Exposes the listing's private helper to the test below; not part of the listing.
        internal static MQuaternion FromToRotationForTest(MVector3 from, MVector3 to) => FromToRotation(from, to);

        internal MQuaternion InitialNeckRotationForTest => initialNeckRotation;
    }
}
