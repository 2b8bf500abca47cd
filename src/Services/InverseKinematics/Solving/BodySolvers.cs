using System.Runtime.InteropServices;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Anatomy;
using static MMIServices.InverseKinematics.Solving.RotationMath;

namespace MMIServices.InverseKinematics.Solving;

/// <summary>A foot target the pelvis may give way to.</summary>
/// <param name="Limb">The leg.</param>
/// <param name="Target">Wanted ankle position (metres, world).</param>
/// <param name="Weight">Effective weight (1 for a must).</param>
[StructLayout(LayoutKind.Auto)]
internal readonly record struct FootTarget(Limb Limb, Vector3D Target, double Weight);

/// <summary>The joints that are placed directly rather than reached through a chain: root, pelvis, head.</summary>
internal static class BodySolvers
{
    /// <summary>Places a joint with translation and rotation channels (root or pelvis) at a world position and/or
    /// rotation by setting its own channels; the parent stays.</summary>
    public static void Place(SolveState state, int joint, Vector3D? position, QuaternionD? rotation)
    {
        var s = state.Model;
        var pose = state.Pose;
        var gp = state.Positions;
        var gr = state.Rotations;
        var parent = s.Parent[joint];
        var parentRotation = parent < 0 ? QuaternionD.Identity : gr[parent];
        var parentPosition = parent < 0 ? Vector3D.Zero : gp[parent];
        var frame = parentRotation * s.OffsetRotation[joint];
        if (rotation is { } r)
        {
            pose.SetRotation(joint, frame.Conjugate * r);
        }

        if (position is { } p && s.HasTranslationChannels[joint])
        {
            pose.SetTranslation(joint, frame.Conjugate * (p - parentPosition - (parentRotation * s.Offset[joint])));
        }

        s.ForwardSubtree(joint, pose, gp, gr);
    }

    /// <summary>Moves a soft pelvis target so the must (and heavier) foot targets come within the legs' reach: a damped
    /// least-squares fit of the pelvis offset to <c>w_pelvis·|offset|²</c> plus each foot's weighted reach deficit.</summary>
    /// <returns>The pelvis position to use (metres, world).</returns>
    public static Vector3D YieldPelvisToFeet(SolveState state, Vector3D pelvisTarget, double pelvisWeight, IReadOnlyList<FootTarget> feet)
    {
        var gp = state.Positions;
        var pelvis = gp[feet[0].Limb.RootParent];
        var hips = feet.Select(f => gp[f.Limb.Root] - pelvis).ToArray();
        var offset = Vector3D.Zero;
        for (var iteration = 0; iteration < 50; iteration++)
        {
            // Gradient of Σ wᵢ·deficitᵢ² + w·|offset|², with a Gauss–Newton step along each deficit's direction.
            var curvature = pelvisWeight * pelvisWeight;
            var gradient = offset * (pelvisWeight * pelvisWeight);
            for (var i = 0; i < feet.Count; i++)
            {
                var hip = pelvisTarget + offset + hips[i];
                var toFoot = feet[i].Target - hip;
                var deficit = toFoot.Length - (feet[i].Limb.MaxReach * (1 - 1e-6));
                if (deficit > 0)
                {
                    var w2 = feet[i].Weight * feet[i].Weight;
                    gradient -= toFoot.Normalized() * (w2 * deficit);
                    curvature += w2;
                }
            }

            var step = gradient * (-1 / curvature);
            offset += step;
            if (step.Length < 1e-9)
            {
                break;
            }
        }

        // Must feet are hard: project the offset onto each one's reach (alternating projections onto balls).
        for (var round = 0; round < 20; round++)
        {
            var moved = false;
            for (var i = 0; i < feet.Count; i++)
            {
                if (feet[i].Weight < 1)
                {
                    continue;
                }

                var fromFoot = pelvisTarget + offset + hips[i] - feet[i].Target;
                var reach = feet[i].Limb.MaxReach * (1 - 1e-9);
                if (fromFoot.Length > reach)
                {
                    offset -= fromFoot * (1 - (reach / fromFoot.Length));
                    moved = true;
                }
            }

            if (!moved)
            {
                break;
            }
        }

        return pelvisTarget + offset;
    }

    /// <summary>Turns the head to a global rotation within the head-on-torso range, half at the neck (C4C5) and half at
    /// the head joint.</summary>
    public static void TurnHead(SolveState state, Torso torso, QuaternionD rotation)
    {
        var s = state.Model;
        var pose = state.Pose;
        var gp = state.Positions;
        var gr = state.Rotations;
        var torsoBody = gr[torso.Top] * s.ZeroRotation[torso.Top].Conjugate;

        // The head's body rotation relative to the torso's, as a rotation vector in body axes, clamped per axis.
        var relative = torsoBody.Conjugate * rotation * s.ZeroRotation[torso.Head].Conjugate;
        var rv = ToRotationVector(relative);
        var nod = Math.Clamp(Vector3D.Dot(rv, Vector3D.UnitX), -HumanLimits.HeadExtension, HumanLimits.HeadFlexion);
        var yaw = Math.Clamp(Vector3D.Dot(rv, Vector3D.UnitY), -HumanLimits.HeadYaw, HumanLimits.HeadYaw);
        var tilt = Math.Clamp(Vector3D.Dot(rv, Vector3D.UnitZ), -HumanLimits.HeadTilt, HumanLimits.HeadTilt);
        var allowed = torsoBody * FromRotationVector(new Vector3D(nod, yaw, tilt)) * s.ZeroRotation[torso.Head];

        var delta = allowed * gr[torso.Head].Conjugate;
        var half = FromRotationVector(ToRotationVector(delta) * 0.5);
        pose.SetRotation(torso.Neck, s.Frame(torso.Neck, gr).Conjugate * (half * gr[torso.Neck]));
        s.ForwardJoint(torso.Neck, pose, gp, gr);
        pose.SetRotation(torso.Head, s.Frame(torso.Head, gr).Conjugate * allowed);
        s.ForwardSubtree(torso.Neck, pose, gp, gr);
    }
}
