"""The generic batched tree paths on real arms of ``example-robot-data``, against Pinocchio sample by sample.

The arms are the URDFs that ``example-robot-data`` ships (a pip package of robot descriptions only: the
Python loaders are another package, ``example-robot-data-loaders``, which is not needed here); each is
read by ``pin.buildModelFromUrdf``, offline (the meshes are not loaded). They cover every joint kind of
:class:`~rr4rr_pin.chain.batched.BatchedTree`:

* the Franka Panda: 7 revolute joints about z, and two prismatic fingers (one along -y, unaligned);
* the UR5: 6 revolute joints about z and y;
* the Unitree Z1: revolute joints about z, y and x, and a gripper;
* the Kinova Jaco 2 (j2s6s200): 6 revolute joints, 3 of them continuous (URDF ``continuous``, Pinocchio's
  unbounded revolute with ``q = (cos, sin)``: nq = 9, nv = 6).

On random states within the joint limits, with random armatures, the batched paths (joint placements,
the RNEA of :meth:`ClosedChain.tree_torques <rr4rr_pin.chain.closed_chain.ClosedChain.tree_torques>`
with and without body forces, the wrenches of springs attached by frame names) equal ``pin.rnea``,
``pin.forwardKinematics``, ``pin.updateFramePlacements`` and ``pin.computeGeneralizedGravity`` sample by
sample, and the springs' generalized forces equal ``J^T F`` from Pinocchio's joint Jacobians.

The viewer (:mod:`rr4rr_pin.app.viz`) draws the RR-4R-R only (its :class:`RobotViewer` takes a
:class:`~rr4rr_pin.robot.model.Robot` and its four actuated angles), so it is not exercised here.
"""

from importlib.metadata import files
from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest

from rr4rr_pin.chain.batched import BatchedTree, joint_placements
from rr4rr_pin.chain.closed_chain import BATCH_MIN, ClosedChain
from rr4rr_pin.chain.closure import force_vector, frame_id
from rr4rr_pin.chain.forces import PointToPointSpring, joint_spring, total_wrenches
from rr4rr_pin.errors import ParameterError

#: The batched paths run the same arithmetic as Pinocchio in another order: rounding only. Each sample's
#: error, relative to its largest torque (or 1 N m), was at most 6e-15 over 200 samples per arm.
REL = 1e-12
N = 200  # samples of the batched RNEA (rneaInParallel); the per-sample path takes BATCH_MIN - 1

#: arm -> (URDF in example-robot-data, joint kinds, springs: (frame_a, frame_b) pairs, a bounded joint).
ARMS = {
    "panda": (
        "panda_description/urdf/panda.urdf",
        ["RZ"] * 7 + ["PY", "PrismaticUnaligned"],
        [("panda_link0", "panda_hand"), ("panda_link2", "panda_link5")],
        "panda_joint2",
    ),
    "ur5": (
        "ur_description/urdf/ur5_robot.urdf",
        ["RZ", "RY", "RY", "RY", "RZ", "RY"],
        [("base", "tool0"), ("upper_arm_link", "wrist_1_link")],
        "shoulder_lift_joint",
    ),
    "z1": (
        "z1_description/urdf/z1.urdf",
        ["RZ", "RY", "RY", "RY", "RZ", "RX", "RY"],
        [("link00", "gripperStator"), ("link02", "link05")],
        "joint2",
    ),
    "kinova": (
        "kinova_description/robots/kinova.urdf",
        ["RUBZ", "RZ", "RZ", "RUBZ", "RZ", "RUBZ"],
        [("j2s6s200_link_base", "j2s6s200_end_effector"), ("j2s6s200_link_2", "j2s6s200_link_5")],
        "j2s6s200_joint_2",
    ),
}


def urdf_path(relative: str) -> str:
    """The file of ``example-robot-data`` (a pip package: no network) whose path ends with ``relative``."""
    matches = [f for f in files("example-robot-data") or [] if str(f).endswith(relative)]
    assert matches, f"example-robot-data ships {relative}"
    return str(matches[0].locate())


@pytest.fixture(scope="module", params=sorted(ARMS))
def arm(request):
    name = request.param
    path, kinds, springs, joint = ARMS[name]
    model = pin.buildModelFromUrdf(urdf_path(path))
    rng = np.random.default_rng(sum(map(ord, name)))
    model.armature = rng.uniform(0.0, 0.2, model.nv)  # RNEA adds armature * a: the batched path must too
    return SimpleNamespace(name=name, model=model, kinds=kinds, springs=springs, joint=joint, rng=rng)


def random_states(model, n, rng):
    """``n`` configurations within the joint limits (continuous joints: any angle), velocities, accelerations."""
    q = np.empty((n, model.nq))
    for j in range(1, model.njoints):
        iq, nq = model.idx_qs[j], model.nqs[j]
        if nq == 2:  # unbounded revolute: (cos, sin) of any angle
            angle = rng.uniform(-np.pi, np.pi, n)
            q[:, iq], q[:, iq + 1] = np.cos(angle), np.sin(angle)
        else:
            q[:, iq] = rng.uniform(model.lowerPositionLimit[iq], model.upperPositionLimit[iq], n)
    return q, rng.normal(scale=2.0, size=(n, model.nv)), rng.normal(scale=10.0, size=(n, model.nv))


def per_sample_error(got, ref):
    """The largest error of each sample relative to its largest entry (at least 1), at most over samples."""
    return float((np.abs(got - ref).max(axis=1) / np.maximum(np.abs(ref).max(axis=1), 1.0)).max())


def tree_torques(model, data, q, v, a, forces=None):
    """:meth:`ClosedChain.tree_torques` on an open tree (it reads only the model and its data)."""
    return ClosedChain.tree_torques(SimpleNamespace(model=model, data=data), q, v, a, forces)  # type: ignore[arg-type]


def test_the_arms_are_real_six_and_seven_dof_arms_that_the_batched_paths_take(arm):
    model = arm.model
    kinds = [model.joints[j].shortname().removeprefix("JointModel") for j in range(1, model.njoints)]
    assert kinds == arm.kinds
    assert sum(k.startswith("R") for k in kinds) in (6, 7)
    assert BatchedTree(model).supported  # else the paths below would be Pinocchio's own fallbacks
    if arm.name == "kinova":
        assert (model.nq, model.nv) == (9, 6)


def test_joint_and_frame_placements_equal_forward_kinematics(arm):
    model = arm.model
    data = model.createData()
    q, _, _ = random_states(model, 50, arm.rng)
    rot, pos = joint_placements(model, data, q)
    for i in range(len(q)):
        pin.framesForwardKinematics(model, data, q[i])
        for j in range(model.njoints):
            assert np.abs(rot[i, j] - data.oMi[j].rotation).max() < 1e-14  # entries <= 1
            assert np.abs(pos[i, j] - data.oMi[j].translation).max() < 1e-14  # arms of about 1 m
        for k, frame in enumerate(model.frames):  # a frame is its joint's placement times its own
            j = frame.parentJoint
            assert np.abs(rot[i, j] @ frame.placement.rotation - data.oMf[k].rotation).max() < 1e-14
            assert (
                np.abs(pos[i, j] + rot[i, j] @ frame.placement.translation - data.oMf[k].translation).max()
                < 1e-14
            )


@pytest.mark.parametrize("n", [BATCH_MIN - 1, N])
def test_inverse_dynamics_equals_pin_rnea_sample_by_sample(arm, n):
    model = arm.model
    data = model.createData()
    q, v, a = random_states(model, n, arm.rng)
    fext = arm.rng.normal(scale=20.0, size=(n, model.njoints, 6))
    fext[:, 0] = 0.0  # the ground takes no force
    plain = np.array([pin.rnea(model, data, q[i], v[i], a[i]) for i in range(n)])
    forced = np.array([pin.rnea(model, data, q[i], v[i], a[i], force_vector(fext[i])) for i in range(n)])
    assert per_sample_error(tree_torques(model, data, q, v, a), plain) < REL
    assert per_sample_error(tree_torques(model, data, q, v, a, fext), forced) < REL
    zero = np.zeros_like(v)
    gravity = np.array([pin.computeGeneralizedGravity(model, data, q[i]) for i in range(n)])
    assert per_sample_error(tree_torques(model, data, q, zero, zero), gravity) < REL


def point_jacobian(model, data, frame, offset):
    """World position (3,) and LOCAL_WORLD_ALIGNED Jacobian (3, nv) of a point fixed in a frame."""
    k = model.getFrameId(frame, pin.FrameType.BODY)  # the link (the Z1 has a joint of the same name)
    f = model.frames[k]
    point = data.oMf[k].act(np.asarray(offset, dtype=float))
    jac = pin.getJointJacobian(model, data, f.parentJoint, pin.LOCAL_WORLD_ALIGNED)
    lever = point - data.oMi[f.parentJoint].translation
    return point, jac[:3] - pin.skew(lever) @ jac[3:]


def test_springs_by_frame_names_equal_their_jacobian_forces(arm):
    """Two springs (ground to the hand, one moving body to another) and a joint spring, on the RNEA."""
    model = arm.model
    data = model.createData()
    n = N
    q, v, a = random_states(model, n, arm.rng)
    offsets = [((0.1, -0.2, 0.05), (0.03, 0.05, -0.02)), ((0.05, 0.02, 0.1), (-0.04, 0.06, 0.01))]
    springs = [
        PointToPointSpring(fa, fb, stiffness=800.0 * (s + 1), free_length=0.1, offset_a=oa, offset_b=ob)
        for s, ((fa, fb), (oa, ob)) in enumerate(zip(arm.springs, offsets))
    ]
    couple = joint_spring(arm.joint, stiffness=30.0, rest=0.4)
    forces = total_wrenches([*springs, couple], model, data, q)
    got = tree_torques(model, data, q, v, a, forces)
    jq = model.joints[model.getJointId(arm.joint)]
    for i in range(n):
        pin.computeJointJacobians(model, data, q[i])
        pin.updateFramePlacements(model, data)
        generalized = np.zeros(model.nv)
        for spring in springs:
            pa, ja = point_jacobian(model, data, spring.frame_a, spring.offset_a)
            pb, jb = point_jacobian(model, data, spring.frame_b, spring.offset_b)
            d = np.linalg.norm(pa - pb)
            force = spring.stiffness * (d - spring.free_length) * (pa - pb) / d  # on b, towards a in tension
            generalized += (jb - ja).T @ force
        generalized[jq.idx_v] -= 30.0 * (q[i, jq.idx_q] - 0.4)  # the joint spring resists its joint
        ref = pin.rnea(model, data, q[i], v[i], a[i]) - generalized
        assert per_sample_error(got[i : i + 1], ref[None]) < REL
        with_fext = pin.rnea(model, data, q[i], v[i], a[i], force_vector(forces[i]))
        assert per_sample_error(got[i : i + 1], with_fext[None]) < REL


def test_a_link_and_a_joint_of_one_name_resolve_to_the_link():
    """The Z1 names a link and its fixed joint ``gripperStator``: Pinocchio's getFrameId(name) refuses it."""
    model = pin.buildModelFromUrdf(urdf_path(ARMS["z1"][0]))
    with pytest.raises(ValueError, match="Several frames"):
        model.getFrameId("gripperStator")
    k = frame_id(model, "gripperStator")
    assert model.frames[k].type == pin.FrameType.BODY and model.frames[k].name == "gripperStator"
    for kind in (pin.FrameType.OP_FRAME, pin.FrameType.SENSOR):  # two frames of one name, neither a link
        model.addFrame(pin.Frame("tool", 6, 0, pin.SE3.Identity(), kind))
    with pytest.raises(ParameterError, match="names 2 frames .*OP_FRAME, SENSOR"):
        frame_id(model, "tool", "spring end frame_b")
