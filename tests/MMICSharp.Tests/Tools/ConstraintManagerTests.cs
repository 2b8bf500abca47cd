using MMICSharp.Common.Tools;
using MMIStandard;

namespace MMICSharp.Tests.Tools;

public class ConstraintManagerTests
{
    private static MConstraint Geometry(string id) => new(id) { GeometryConstraint = new MGeometryConstraint("parent") };

    private static MConstraint Joint(string id, MJointType type) => new(id) { JointConstraint = new MJointConstraint(type) };

    [Fact]
    public void SetEndeffectorConstraint_builds_a_joint_geometry_constraint()
    {
        var manager = new ConstraintManager(null);
        var position = new MVector3(1, 2, 3);
        var rotation = new MQuaternion(0, 0, 0, 1);

        manager.SetEndeffectorConstraint(MJointType.LeftWrist, position, rotation, "left", "cup");

        var constraint = Assert.Single(manager.GetJointConstraints());
        Assert.Equal("left", constraint.ID);
        var joint = constraint.JointConstraint!;
        Assert.Equal(MJointType.LeftWrist, joint.JointType);
        Assert.Equal("cup", joint.GeometryConstraint!.ParentObjectID);
        Assert.Same(position, joint.GeometryConstraint.ParentToConstraint!.Position);
        Assert.Same(rotation, joint.GeometryConstraint.ParentToConstraint.Rotation);
        Assert.True(Guid.TryParse(joint.GeometryConstraint.ParentToConstraint.ID, out _));
    }

    [Fact]
    public void SetEndeffectorConstraint_defaults_to_guid_id_and_world_parent()
    {
        var manager = new ConstraintManager(null);
        manager.SetEndeffectorConstraint(MJointType.RightWrist, new MVector3(0, 0, 0), new MQuaternion(0, 0, 0, 1));
        manager.SetEndeffectorConstraint(MJointType.LeftWrist, new MVector3(0, 0, 0), new MQuaternion(0, 0, 0, 1), parentID: null);

        var constraints = manager.GetJointConstraints();
        Assert.True(Guid.TryParse(constraints[0].ID, out _));
        Assert.Equal("", constraints[0].JointConstraint!.GeometryConstraint!.ParentObjectID);
        Assert.Equal("", constraints[1].JointConstraint!.GeometryConstraint!.ParentObjectID);
    }

    [Fact]
    public void SetEndeffectorConstraint_replaces_every_constraint_of_the_same_joint_only()
    {
        var list = new List<MConstraint> { Joint("old-1", MJointType.RightWrist), Joint("old-2", MJointType.RightWrist), Joint("left", MJointType.LeftWrist), Geometry("g") };
        var manager = new ConstraintManager(null);
        manager.SetConstraints(ref list);

        manager.SetEndeffectorConstraint(MJointType.RightWrist, new MVector3(1, 1, 1), new MQuaternion(0, 0, 0, 1), "new");

        Assert.Equal(["left", "g", "new"], list.Select(c => c.ID), StringComparer.Ordinal);
    }

    [Fact]
    public void SetEndeffectorConstraint_with_a_joint_constraint_keeps_the_object()
    {
        var manager = new ConstraintManager(null);
        manager.SetEndeffectorConstraint(new MJointConstraint(MJointType.HeadJoint), "head-1");
        var replacement = new MJointConstraint(MJointType.HeadJoint);

        manager.SetEndeffectorConstraint(replacement);

        var constraint = Assert.Single(manager.GetJointConstraints());
        Assert.Same(replacement, constraint.JointConstraint);
        Assert.NotEqual("head-1", constraint.ID, StringComparer.Ordinal);
    }

    [Fact]
    public void SetConstraints_aliases_the_callers_list()
    {
        var manager = new ConstraintManager(null);
        var first = new List<MConstraint>();
        manager.SetConstraints(ref first);
        manager.SetEndeffectorConstraint(MJointType.LeftWrist, new MVector3(0, 0, 0), new MQuaternion(0, 0, 0, 1), "a");

        var second = new List<MConstraint> { Geometry("g") };
        manager.SetConstraints(ref second);
        manager.SetEndeffectorConstraint(MJointType.LeftWrist, new MVector3(0, 0, 0), new MQuaternion(0, 0, 0, 1), "b");
        first.Add(Joint("later", MJointType.RightWrist));

        Assert.Equal(["a", "later"], first.Select(c => c.ID), StringComparer.Ordinal);
        Assert.Equal(["g", "b"], second.Select(c => c.ID), StringComparer.Ordinal);
        Assert.False(manager.HasConstraint("later"));
    }

    [Fact]
    public void SetConstraints_sees_changes_the_caller_makes()
    {
        var list = new List<MConstraint>();
        var manager = new ConstraintManager(null);
        manager.SetConstraints(ref list);

        list.Add(Joint("external", MJointType.PelvisCentre));

        Assert.True(manager.HasEndeffectorConstraint(MJointType.PelvisCentre));
    }

    [Fact]
    public void SetConstraints_initialises_a_null_list_through_the_reference()
    {
        var state = new MSimulationState();
        Assert.Null(state.Constraints);
        var manager = new ConstraintManager(null);

        var list = state.Constraints!;
        manager.SetConstraints(ref list);
        state.Constraints = list;
        manager.SetEndeffectorConstraint(MJointType.LeftWrist, new MVector3(0, 0, 0), new MQuaternion(0, 0, 0, 1), "x");

        Assert.NotNull(state.Constraints);
        Assert.Equal("x", Assert.Single(state.Constraints).ID);
    }

    [Fact]
    public void Combine_routes_joint_constraints_and_adds_others_to_the_managed_list()
    {
        var managed = new List<MConstraint> { Joint("old-right", MJointType.RightWrist), Geometry("g1") };
        var manager = new ConstraintManager(null);
        manager.SetConstraints(ref managed);
        var incoming = new List<MConstraint> { Joint("new-right", MJointType.RightWrist), Geometry("g2"), Joint("left", MJointType.LeftWrist) };

        manager.Combine(incoming);

        Assert.Equal(["g1", "new-right", "g2", "left"], managed.Select(c => c.ID), StringComparer.Ordinal);
        // The fix of MOSIM's bug: the argument list is left unchanged.
        Assert.Equal(["new-right", "g2", "left"], incoming.Select(c => c.ID), StringComparer.Ordinal);
        Assert.Same(incoming[0].JointConstraint, manager.GetEndeffectorConstraint(MJointType.RightWrist));
    }

    [Fact]
    public void Combine_replaces_non_joint_constraints_with_the_same_id()
    {
        var managed = new List<MConstraint> { Geometry("g") };
        var manager = new ConstraintManager(null);
        manager.SetConstraints(ref managed);
        var newer = Geometry("g");

        manager.Combine([newer]);
        manager.Combine([newer]);

        Assert.Same(newer, Assert.Single(managed));
    }

    [Fact]
    public void Combine_with_the_managed_list_itself_is_safe()
    {
        var managed = new List<MConstraint> { Joint("r", MJointType.RightWrist), Geometry("g") };
        var manager = new ConstraintManager(null);
        manager.SetConstraints(ref managed);

        manager.Combine(managed);

        Assert.Equal(2, managed.Count);
        Assert.True(manager.HasConstraint("r"));
        Assert.True(manager.HasConstraint("g"));
    }

    [Fact]
    public void Get_has_remove_and_clear()
    {
        var managed = new List<MConstraint> { Joint("l1", MJointType.LeftWrist), Joint("l2", MJointType.LeftWrist), Joint("r", MJointType.RightWrist), Geometry("g") };
        var manager = new ConstraintManager(null);
        manager.SetConstraints(ref managed);

        Assert.Same(managed[0].JointConstraint, manager.GetEndeffectorConstraint(MJointType.LeftWrist));
        Assert.Same(managed[2].JointConstraint, manager.GetEndeffectorConstraint("r"));
        Assert.Null(manager.GetEndeffectorConstraint("g"));
        Assert.Null(manager.GetEndeffectorConstraint("missing"));
        Assert.Null(manager.GetEndeffectorConstraint(MJointType.HeadJoint));
        Assert.True(manager.HasEndeffectorConstraint(MJointType.RightWrist));
        Assert.False(manager.HasEndeffectorConstraint(MJointType.HeadJoint));
        Assert.True(manager.HasConstraint("g"));
        Assert.False(manager.HasConstraint("missing"));
        Assert.Equal(["l1", "l2", "r"], manager.GetJointConstraints().Select(c => c.ID), StringComparer.Ordinal);

        manager.RemoveEndeffectorConstraints(MJointType.LeftWrist);
        Assert.Equal(["r", "g"], managed.Select(c => c.ID), StringComparer.Ordinal);

        manager.Clear();
        Assert.Empty(managed);
        Assert.False(manager.HasConstraint("r"));
    }

    [Fact]
    public void GetJointConstraints_returns_a_new_list()
    {
        var manager = new ConstraintManager(null);
        manager.SetEndeffectorConstraint(MJointType.LeftWrist, new MVector3(0, 0, 0), new MQuaternion(0, 0, 0, 1), "a");

        manager.GetJointConstraints().Clear();

        Assert.True(manager.HasConstraint("a"));
    }

    [Fact]
    public void Members_are_virtual_so_mmus_can_override_them()
    {
        var manager = new CountingManager();
        manager.Combine([Joint("r", MJointType.RightWrist)]);

        Assert.Equal(1, manager.JointSets);
        foreach (var method in typeof(ConstraintManager).GetMethods(System.Reflection.BindingFlags.Public | System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.DeclaredOnly))
        {
            Assert.True(method.IsVirtual, method.Name);
        }
    }

    private sealed class CountingManager() : ConstraintManager(null)
    {
        public int JointSets { get; private set; }

        public override void SetEndeffectorConstraint(MJointConstraint newConstraint, string? id = null)
        {
            JointSets++;
            base.SetEndeffectorConstraint(newConstraint, id);
        }
    }
}
