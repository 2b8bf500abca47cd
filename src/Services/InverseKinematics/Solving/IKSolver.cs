using System.Globalization;
using System.Runtime.InteropServices;
using MMICSharp.Common.Numerics;
using MMIServices.InverseKinematics.Anatomy;
using MMIServices.InverseKinematics.Constraints;
using MMIServices.InverseKinematics.Skeleton;
using MMIStandard;

namespace MMIServices.InverseKinematics.Solving;

/// <summary>
/// Whole-body inverse kinematics on one avatar's intermediate skeleton: given a posture and goals for wrists, ankles,
/// pelvis, head and root, it returns the posture that meets them as a person would, changing only the joints it needs.
/// Build one per avatar description (cheap) and keep it; it is immutable and thread-safe, so concurrent solves run in
/// parallel. README.md describes the algorithm, the joint limits and the errors.
/// </summary>
/// <remarks>
/// <para>Order of a solve: root, pelvis (which may give way to must foot targets when it is itself soft), legs
/// (analytic, knee over the foot), spine (damped least squares, only for hands beyond a comfortable reach and for the
/// head's position), head rotation (shared by neck and head joint), arms (analytic, elbow down and out). Every joint the
/// solve does not move keeps its PostureData values bit for bit.</para>
/// <para>Input is refused with an <see cref="IKException"/> (never a NaN posture): null or wrongly sized postures,
/// non-finite values, goals on joints the skeleton lacks or the solver does not drive, malformed regions or weights.</para>
/// </remarks>
public sealed class IKSolver
{
    private static readonly Lazy<IKSolver> MosimDefaultSolver = new(() => new IKSolver(MosimDefaultSkeleton.CreateDescription("default")));

    private static readonly string SupportedJoints =
        "LeftWrist, RightWrist, LeftAnkle, RightAnkle, LeftBall and RightBall (both meaning the ankle), PelvisCentre, HeadJoint and Root";

    private readonly SkeletonModel _model;
    private readonly Limb?[] _limbs = new Limb?[4];
    private readonly string[] _limbReasons = new string[4];
    private readonly Torso? _torso;
    private readonly int _root;
    private readonly int _pelvis;

    /// <summary>Builds the solver for an avatar description (its zero posture defines the skeleton's proportions and the
    /// PostureData layout, mmi-wire.md B.1). The zero posture must be the intermediate skeleton's T-pose facing +Z, as
    /// <c>DefaultAvatar</c>, MOSIM's default skeleton and MOSIM's retargeting produce it.</summary>
    /// <param name="description">The avatar description; copied, not kept.</param>
    /// <exception cref="IKException">The description is null or malformed (<see cref="IKErrorCode.InvalidAvatar"/>).</exception>
    public IKSolver(MAvatarDescription description)
    {
        _model = SkeletonModel.Create(description);
        for (var k = 0; k < 4; k++)
        {
            var kind = k < 2 ? LimbKind.Arm : LimbKind.Leg;
            _limbs[k] = Limb.TryCreate(_model, kind, k % 2 == 0, out _limbReasons[k]);
        }

        _torso = Torso.TryCreate(_model);
        _root = _model.IndexOf(MJointType.Root);
        _pelvis = _model.IndexOf(MJointType.PelvisCentre);

        // Only these joints' globals are ever read; fingers and toes need no forward kinematics.
        var read = new List<int>();
        foreach (var joint in new[] { _root, _pelvis })
        {
            if (joint >= 0)
            {
                read.Add(joint);
            }
        }

        foreach (var limb in _limbs.OfType<Limb>())
        {
            read.AddRange([limb.Root, limb.Mid, limb.End]);
        }

        if (_torso != null)
        {
            read.AddRange(_torso.Spine);
            if (_torso.Head >= 0)
            {
                read.AddRange([_torso.Neck, _torso.Head]);
            }
        }

        _model.RestrictForwardTo(read);
    }

    /// <summary>The solver for MOSIM's default skeleton (<see cref="MosimDefaultSkeleton"/>), which the service uses for
    /// avatars it was never set up for. Shared; its avatar ID is "default" (results carry the posture's own ID).</summary>
    public static IKSolver MosimDefault => MosimDefaultSolver.Value;

    /// <summary>The avatar ID of the description the solver was built from.</summary>
    public string AvatarId => _model.Description.AvatarID;

    /// <summary>Number of PostureData values a posture of this skeleton has.</summary>
    public int PostureValueCount => _model.ValueCount;

    internal SkeletonModel Model => _model;

    /// <summary>Solves a posture for goals in world coordinates.</summary>
    /// <param name="posture">The input posture (full PostureData of this skeleton); not changed.</param>
    /// <param name="goals">The goals; the result has one entry per goal in this order.</param>
    /// <param name="options">Tolerances and switches; null = <see cref="IKOptions.Default"/>.</param>
    /// <returns>The solved posture and how well each goal was met. Unreachable goals give the closest pose the limits
    /// allow, <see cref="IKResult.Success"/> = false and their errors in metres and radians.</returns>
    /// <exception cref="IKException">The input is invalid; the message says what and where.</exception>
    public IKResult Solve(MAvatarPostureValues posture, IReadOnlyList<IKGoal> goals, IKOptions? options = null)
    {
        options ??= IKOptions.Default;
        options.Validate();
        if (posture == null)
        {
            throw new IKException(IKErrorCode.MissingArgument, "The posture is null.");
        }

        if (goals == null)
        {
            throw new IKException(IKErrorCode.MissingArgument, "The list of goals (constraints) is null.");
        }

        var state = new SolveState(_model);
        _model.Read(posture, state.Pose);
        var effectors = new Effector[goals.Count];
        for (var i = 0; i < goals.Count; i++)
        {
            effectors[i] = Validate(goals[i], i, posture.AvatarID);
        }

        state.Forward();
        var plan = Plan(state, goals, effectors);
        Run(state, plan, options);

        var results = new IKGoalResult[goals.Count];
        var positionTolerance = options.PositionTolerance;
        var rotationTolerance = options.RotationToleranceDegrees * Math.PI / 180;
        for (var i = 0; i < goals.Count; i++)
        {
            var goal = goals[i];
            var joint = MeasuredJoint(effectors[i]);
            var positionError = goal.ConstrainsPosition ? Regions.PositionError(goal, state.Positions[joint]) : 0;
            var rotationError = goal.ConstrainsRotation ? Regions.RotationError(goal, state.Rotations[joint]) : 0;
            results[i] = new IKGoalResult(goal.Label, goal.Joint, goal.ConstrainsPosition, goal.ConstrainsRotation, positionError, rotationError,
                positionError <= positionTolerance && rotationError <= rotationTolerance);
        }

        var values = new MAvatarPostureValues(posture.AvatarID, _model.Write(posture.PostureData, state.Pose));
        if (posture.PartialJointList != null)
        {
            values.PartialJointList = [.. posture.PartialJointList];
        }

        return new IKResult(values, results);
    }

    /// <summary>Solves a posture for MMI constraints (<c>CalculateIKPosture</c>): every <see cref="MConstraint"/> must
    /// carry a <see cref="MJointConstraint"/> with a geometry constraint; one relative to a scene object
    /// (<c>ParentObjectID</c> set) is resolved through <paramref name="scene"/>.</summary>
    /// <param name="posture">The input posture; not changed.</param>
    /// <param name="constraints">The constraints; the result has one entry per constraint in this order.</param>
    /// <param name="scene">Resolves scene objects; may be null when no constraint names one.</param>
    /// <param name="options">Tolerances and switches; null = <see cref="IKOptions.Default"/>.</param>
    /// <returns>The solved posture and how well each constraint was met.</returns>
    /// <exception cref="IKException">The input is invalid or a scene object is unknown.</exception>
    public IKResult Solve(MAvatarPostureValues posture, IReadOnlyList<MConstraint> constraints, MSceneAccess.Iface? scene = null, IKOptions? options = null)
    {
        var goals = ConstraintTranslator.FromConstraints(constraints, scene);
        return Solve(posture, goals, options);
    }

    /// <summary>The legacy API (<c>ComputeIK</c>): each <see cref="MIKProperty"/> sets the position (X, Y, Z) or rotation
    /// (X, Y, Z, W) of an end effector — hands are the wrists, feet the ankles, Root the pelvis — with its weight.</summary>
    /// <param name="posture">The input posture; not changed.</param>
    /// <param name="properties">The end-effector targets.</param>
    /// <param name="options">Tolerances and switches; null = <see cref="IKOptions.Default"/>.</param>
    /// <returns>The solved posture.</returns>
    /// <exception cref="IKException">The input is invalid.</exception>
    public IKResult Solve(MAvatarPostureValues posture, IReadOnlyList<MIKProperty> properties, IKOptions? options = null)
    {
        var goals = ConstraintTranslator.FromIKProperties(properties);
        return Solve(posture, goals, options);
    }

    private Effector Validate(IKGoal goal, int index, string avatarId)
    {
        if (goal == null)
        {
            throw new IKException(IKErrorCode.MissingArgument, $"Goal {index} is null.");
        }

        var where = new Where(goal, index);
        var effector = goal.Joint switch
        {
            MJointType.LeftWrist => Effector.LeftHand,
            MJointType.RightWrist => Effector.RightHand,
            MJointType.LeftAnkle or MJointType.LeftBall => Effector.LeftFoot,
            MJointType.RightAnkle or MJointType.RightBall => Effector.RightFoot,
            MJointType.PelvisCentre => Effector.Pelvis,
            MJointType.HeadJoint => Effector.Head,
            MJointType.Root => Effector.Root,
            _ => Effector.None,
        };
        if (effector == Effector.None)
        {
            var has = _model.IndexOf(goal.Joint) >= 0;
            throw new IKException(
                has ? IKErrorCode.UnsupportedJoint : IKErrorCode.MissingJoint,
                has
                    ? $"{where} is on joint {goal.Joint}, which this IK does not drive; it solves {SupportedJoints}."
                    : $"{where} is on joint {goal.Joint}, which the skeleton of avatar '{avatarId}' does not have; this IK solves {SupportedJoints}.");
        }

        var measured = effector switch
        {
            Effector.LeftFoot => MJointType.LeftAnkle,
            Effector.RightFoot => MJointType.RightAnkle,
            _ => goal.Joint,
        };
        if (_model.IndexOf(measured) < 0)
        {
            throw new IKException(IKErrorCode.MissingJoint, $"{where} is on joint {goal.Joint}, but the skeleton of avatar '{avatarId}' has no {measured} joint.");
        }

        if ((effector is Effector.LeftHand or Effector.RightHand or Effector.LeftFoot or Effector.RightFoot) && LimbOf(effector) == null)
        {
            throw new IKException(IKErrorCode.MissingJoint, $"{where} is on joint {goal.Joint}, but {_limbReasons[(int)effector - (int)Effector.LeftHand]}.");
        }

        if (effector == Effector.Head && (_torso == null || _torso.Head < 0))
        {
            throw new IKException(IKErrorCode.MissingJoint, $"{where} is on the head, but the skeleton of avatar '{avatarId}' lacks the chain PelvisCentre–S1L5–T12L1–T1T2–C4C5–HeadJoint.");
        }

        if (!goal.ConstrainsPosition && !goal.ConstrainsRotation)
        {
            throw new IKException(IKErrorCode.InvalidConstraint, $"{where} on {goal.Joint} constrains neither position nor rotation.");
        }

        if (!double.IsFinite(goal.Weight) || goal.Weight < 0 || goal.Weight > 1)
        {
            throw new IKException(IKErrorCode.InvalidConstraint, string.Create(CultureInfo.InvariantCulture, $"{where} on {goal.Joint} has weighting factor {goal.Weight}; it must be in [0, 1]."));
        }

        var p = goal.FramePosition;
        var q = goal.FrameRotation;
        if (!(double.IsFinite(p.X) && double.IsFinite(p.Y) && double.IsFinite(p.Z)))
        {
            throw new IKException(IKErrorCode.InvalidNumber, $"{where} on {goal.Joint} has a target position that is not finite ({p.X}, {p.Y}, {p.Z}).");
        }

        if (!(double.IsFinite(q.X) && double.IsFinite(q.Y) && double.IsFinite(q.Z) && double.IsFinite(q.W)))
        {
            throw new IKException(IKErrorCode.InvalidNumber, $"{where} on {goal.Joint} has a target rotation that is not finite.");
        }

        if (QuaternionD.Dot(q, q) < 1e-12)
        {
            throw new IKException(IKErrorCode.InvalidNumber, $"{where} on {goal.Joint} has a zero quaternion as target rotation.");
        }

        if (goal.TranslationRegion is { } t)
        {
            CheckInterval(where, "translation", "X", t.MinX, t.MaxX);
            CheckInterval(where, "translation", "Y", t.MinY, t.MaxY);
            CheckInterval(where, "translation", "Z", t.MinZ, t.MaxZ);
        }

        if (goal.RotationRegion is { } r)
        {
            CheckInterval(where, "rotation", "X", r.MinX, r.MaxX);
            CheckInterval(where, "rotation", "Y", r.MinY, r.MaxY);
            CheckInterval(where, "rotation", "Z", r.MinZ, r.MaxZ);
        }

        return effector;
    }

    private static void CheckInterval(Where where, string kind, string axis, double min, double max)
    {
        if (double.IsNaN(min) || double.IsNaN(max) || min > max)
        {
            throw new IKException(
                IKErrorCode.InvalidConstraint,
                string.Create(CultureInfo.InvariantCulture, $"{where} has a {kind} interval on {axis} of [{min}, {max}]; Min and Max must be numbers with Min ≤ Max."));
        }
    }

    private Limb? LimbOf(Effector effector) => effector switch
    {
        Effector.LeftHand => _limbs[0],
        Effector.RightHand => _limbs[1],
        Effector.LeftFoot => _limbs[2],
        Effector.RightFoot => _limbs[3],
        _ => null,
    };

    private int MeasuredJoint(Effector effector) => effector switch
    {
        Effector.Root => _root,
        Effector.Pelvis => _pelvis,
        Effector.Head => _torso!.Head,
        _ => LimbOf(effector)!.End,
    };

    /// <summary>What each effector is asked for: the goals on one effector combined into one position and one rotation,
    /// each the closest point of its region to where the joint is now.</summary>
    private Target[] Plan(SolveState state, IReadOnlyList<IKGoal> goals, Effector[] effectors)
    {
        var targets = new Target[(int)Effector.Count];
        for (var e = 0; e < targets.Length; e++)
        {
            List<int>? indices = null;
            for (var i = 0; i < goals.Count; i++)
            {
                if ((int)effectors[i] == e)
                {
                    (indices ??= []).Add(i);
                }
            }

            if (indices == null)
            {
                continue;
            }

            var joint = MeasuredJoint((Effector)e);
            var position = state.Positions[joint];
            var rotation = state.Rotations[joint];
            var positionGoals = indices.Where(i => goals[i].ConstrainsPosition).ToList();
            targets[e] = new Target
            {
                Active = true,
                OnlyPositionGoal = positionGoals.Count == 1 ? goals[positionGoals[0]] : null,
                Position = Combine(indices.Where(i => goals[i].ConstrainsPosition).Select(i => (Regions.ClosestPosition(goals[i], position), goals[i].Weight)).ToList(), out var positionWeight),
                PositionWeight = positionWeight,
                Rotation = Combine(indices.Where(i => goals[i].ConstrainsRotation).Select(i => (Regions.ClosestRotation(goals[i], rotation), goals[i].Weight)).ToList()),
            };
        }

        return targets;
    }

    /// <summary>Several goals on one quantity: the musts alone if there are any, else all; weighted by their factors.</summary>
    private static Vector3D? Combine(List<(Vector3D Value, double Weight)> items, out double weight)
    {
        weight = 0;
        if (items.Count == 0)
        {
            return null;
        }

        var chosen = items.Any(x => x.Weight >= 1) ? items.Where(x => x.Weight >= 1).ToList() : items;
        var total = chosen.Sum(x => x.Weight);
        var sum = Vector3D.Zero;
        foreach (var (value, w) in chosen)
        {
            sum += value * (total > 0 ? w / total : 1.0 / chosen.Count);
        }

        weight = chosen.Max(x => x.Weight);
        return sum;
    }

    private static QuaternionD? Combine(List<(QuaternionD Value, double Weight)> items)
    {
        if (items.Count == 0)
        {
            return null;
        }

        var chosen = items.Any(x => x.Weight >= 1) ? items.Where(x => x.Weight >= 1).ToList() : items;
        var total = chosen.Sum(x => x.Weight);
        var first = chosen[0].Value.Normalized();
        double sx = 0, sy = 0, sz = 0, sw = 0;
        foreach (var (value, w) in chosen)
        {
            var q = value.Normalized();
            var share = (total > 0 ? w / total : 1.0 / chosen.Count) * (QuaternionD.Dot(q, first) < 0 ? -1 : 1);
            sx += q.X * share;
            sy += q.Y * share;
            sz += q.Z * share;
            sw += q.W * share;
        }

        var mean = new QuaternionD(sx, sy, sz, sw);
        return QuaternionD.Dot(mean, mean) > 1e-12 ? mean.Normalized() : first;
    }

    /// <summary>A goal's say when the spine or pelvis must choose between goals: musts dominate.</summary>
    private static double Priority(double weight) => weight >= 1 ? 1 : 0.1 * weight;

    private void Run(SolveState state, Target[] targets, IKOptions options)
    {
        var gp = state.Positions;
        var root = targets[(int)Effector.Root];
        if (root.Active)
        {
            BodySolvers.Place(state, _root, root.Position, root.Rotation);
        }

        var pelvis = targets[(int)Effector.Pelvis];
        var feet = new List<FootTarget>();
        foreach (var e in new[] { Effector.LeftFoot, Effector.RightFoot })
        {
            if (targets[(int)e].Active && targets[(int)e].Position is { } p)
            {
                feet.Add(new FootTarget(LimbOf(e)!, p, Priority(targets[(int)e].PositionWeight)));
            }
        }

        if (pelvis.Active)
        {
            var position = pelvis.Position;
            if (position is { } wanted && pelvis.PositionWeight < 1 && feet.Count > 0 && feet.All(f => f.Limb.RootParent == _pelvis))
            {
                // The rotation first, so the hips are where they will be; then the translation may give way to the feet.
                BodySolvers.Place(state, _pelvis, null, pelvis.Rotation);
                position = BodySolvers.YieldPelvisToFeet(state, wanted, Priority(pelvis.PositionWeight), feet);
            }

            BodySolvers.Place(state, _pelvis, position, pelvis.Rotation);
        }

        foreach (var e in new[] { Effector.LeftFoot, Effector.RightFoot })
        {
            var foot = targets[(int)e];
            if (foot.Active)
            {
                var leg = LimbOf(e)!;
                LimbSolver.Solve(state, leg, foot.Position ?? gp[leg.End], foot.Rotation);
            }
        }

        var head = targets[(int)Effector.Head];
        var hands = new List<SpineHandTarget>();
        foreach (var e in new[] { Effector.LeftHand, Effector.RightHand })
        {
            if (targets[(int)e].Active && targets[(int)e].Position is { } p)
            {
                hands.Add(new SpineHandTarget(LimbOf(e)!, p, Priority(targets[(int)e].PositionWeight)));
            }
        }

        Func<Vector3D, Vector3D>? headPosition = null;
        if (head.Active && head.Position is { } headPoint)
        {
            // One goal: the spine aims at its region itself; several: at their combined point.
            var only = head.OnlyPositionGoal;
            headPosition = only != null ? p => Regions.ClosestPosition(only, p) : _ => headPoint;
        }

        var rounds = headPosition != null && head.Rotation != null ? 3 : 1;
        for (var round = 0; round < rounds; round++)
        {
            if (options.UseSpine && _torso != null && (hands.Count > 0 || headPosition != null))
            {
                SpineSolver.Solve(state, _torso, hands, headPosition, Priority(head.PositionWeight));
            }

            if (head.Active && head.Rotation is { } headRotation && _torso != null)
            {
                BodySolvers.TurnHead(state, _torso, headRotation);
            }
        }

        foreach (var e in new[] { Effector.LeftHand, Effector.RightHand })
        {
            var hand = targets[(int)e];
            if (hand.Active)
            {
                var arm = LimbOf(e)!;
                LimbSolver.Solve(state, arm, hand.Position ?? gp[arm.End], hand.Rotation);
            }
        }
    }

    /// <summary>Names a goal in messages; formatted only when one is thrown.</summary>
    private readonly record struct Where(IKGoal Goal, int Index)
    {
        public override string ToString() => Goal.Label == null ? $"Goal {Index}" : $"Constraint {Index} ('{Goal.Label}')";
    }

    private enum Effector
    {
        None = -1,
        Root = 0,
        Pelvis = 1,
        Head = 2,
        LeftHand = 3,
        RightHand = 4,
        LeftFoot = 5,
        RightFoot = 6,
        Count = 7,
    }

    [StructLayout(LayoutKind.Auto)]
    private struct Target
    {
        public bool Active;
        public Vector3D? Position;
        public IKGoal? OnlyPositionGoal;
        public double PositionWeight;
        public QuaternionD? Rotation;
    }
}
