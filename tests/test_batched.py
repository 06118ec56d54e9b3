"""The batched tree paths equal Pinocchio's per-sample RNEA (rneaInParallel, body forces by J^T f)."""

from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest
from conftest import random_states

from rr4rr_pin import LinearSpring, TorsionalSpring
from rr4rr_pin.chain.batched import BatchedTree, joint_placements
from rr4rr_pin.chain.closed_chain import BATCH_MIN, ClosedChain
from rr4rr_pin.chain.closure import force_vector
from rr4rr_pin.robot.params import RobotParams

# The batched paths run the same arithmetic in another order: rounding only, a few ulps of the largest
# term (torques up to ~1e2 N m): 1e-12 relative leaves three orders of margin.
REL = 1e-12


def mixed_model() -> pin.Model:
    """A tree with every supported joint kind: RZ, unaligned revolute, PY, unaligned prismatic, a branch,
    continuous (unbounded revolute, nq = 2, nv = 1) about y and x."""
    model = pin.Model()
    rng = np.random.default_rng(5)
    joints = [
        (0, pin.JointModelRZ()),
        (1, pin.JointModelRevoluteUnaligned(*(np.array([1.0, 2.0, -0.5]) / np.sqrt(5.25)))),
        (2, pin.JointModelPY()),
        (
            3,
            pin.JointModelPrismaticUnaligned(
                *(np.array([0.3, -0.4, 0.866]) / np.linalg.norm([0.3, -0.4, 0.866]))
            ),
        ),
        (2, pin.JointModelRX()),
        (5, pin.JointModelRUBY()),
        (6, pin.JointModelRUBX()),
    ]
    for k, (parent, joint) in enumerate(joints):
        placement = pin.SE3(pin.exp3(rng.normal(size=3)), rng.normal(size=3))
        j = model.addJoint(parent, joint, placement, f"j{k}")
        model.appendBodyToJoint(j, pin.Inertia.Random(), pin.SE3.Identity())
    return model


def relative(a, b):
    return np.abs(a - b).max() / np.abs(b).max()


def test_placements_and_generalized_forces_equal_pinocchio():
    model = mixed_model()
    data = model.createData()
    tree = BatchedTree(model)
    assert tree.supported
    rng = np.random.default_rng(1)
    n = 20
    q = rng.uniform(-2, 2, (n, model.nq))
    for j in range(1, model.njoints):
        if model.nqs[j] == 2:  # a continuous joint: (cos, sin) of an angle
            q[:, model.idx_qs[j] : model.idx_qs[j] + 2] = np.column_stack(
                (np.cos(q[:, model.idx_qs[j]]), np.sin(q[:, model.idx_qs[j]]))
            )
    v, a = rng.normal(size=(n, model.nv)), rng.normal(size=(n, model.nv))
    f = rng.normal(size=(n, model.njoints, 6))
    rot, pos = tree.placements(q)
    generalized = tree.generalized_forces(q, f)
    for i in range(n):
        pin.forwardKinematics(model, data, q[i])
        for j in range(model.njoints):
            assert np.abs(rot[i, j] - data.oMi[j].rotation).max() < 1e-14  # rotations: entries <= 1
            assert relative(pos[i, j], data.oMi[j].translation) < REL if j else np.all(pos[i, j] == 0)
        with_f = pin.rnea(model, data, q[i], v[i], a[i], force_vector(f[i]))
        without = pin.rnea(model, data, q[i], v[i], a[i])
        assert relative(without - generalized[i], with_f) < REL


def test_unsupported_models_are_detected_and_fall_back():
    model = pin.buildSampleModelHumanoidRandom()  # a free-flyer root
    assert not BatchedTree(model).supported
    data = model.createData()
    rng = np.random.default_rng(2)
    n = BATCH_MIN + 2
    q = np.array([pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq)) for _ in range(n)])
    v, a = rng.normal(size=(n, model.nv)), rng.normal(size=(n, model.nv))
    f = rng.normal(size=(n, model.njoints, 6))
    chain = SimpleNamespace(model=model, data=data)
    got = ClosedChain.tree_torques(chain, q, v, a, f)  # type: ignore[arg-type]
    ref = np.array([pin.rnea(model, data, q[i], v[i], a[i], force_vector(f[i])) for i in range(n)])
    assert relative(got, ref) < REL
    rot, pos = joint_placements(model, data, q)
    pin.forwardKinematics(model, data, q[-1])
    assert np.abs(pos[-1, 3] - data.oMi[3].translation).max() == 0.0


def reference_inverse_dynamics(robot, theta, theta_d, theta_dd, forces):
    """The reference: one pin.rnea per sample (pin.Force objects), projected by S."""
    q, v, a = robot.tree_state(theta, theta_d, theta_dd)
    tau = np.array(
        [
            pin.rnea(robot.model, robot.data, q[i], v[i], a[i])
            if forces is None
            else pin.rnea(robot.model, robot.data, q[i], v[i], a[i], force_vector(forces[i]))
            for i in range(len(q))
        ]
    )
    return tau @ robot.selection_matrix()


@pytest.mark.parametrize("n", [1, BATCH_MIN - 1, BATCH_MIN, 200])
def test_robot_inverse_dynamics_equals_the_per_sample_rnea_loop(robot, n):
    theta, theta_d, theta_dd = random_states(robot.params, n, seed=50 + n)
    rng = np.random.default_rng(n)
    fext = rng.normal(scale=20.0, size=(n, robot.model.njoints, 6))
    fext[:, 0] = 0.0
    assert (
        relative(
            robot.inverse_dynamics(theta, theta_d, theta_dd),
            reference_inverse_dynamics(robot, theta, theta_d, theta_dd, None),
        )
        < REL
    )
    assert (
        relative(
            robot.inverse_dynamics(theta, theta_d, theta_dd, fext=fext),
            reference_inverse_dynamics(robot, theta, theta_d, theta_dd, fext),
        )
        < REL
    )
    p = RobotParams()
    for device in (LinearSpring.tuned(p, 0.8), TorsionalSpring.tuned(p, 0.8)):
        forces = robot.balancing_forces(device, theta) + fext
        got = robot.inverse_dynamics(theta, theta_d, theta_dd, fext=fext, balancing=device)
        assert relative(got, reference_inverse_dynamics(robot, theta, theta_d, theta_dd, forces)) < REL


def test_spring_endpoints_equal_pinocchio_forward_kinematics(robot):
    spring = LinearSpring.tuned(RobotParams(), 0.8).elements(RobotParams())[0]
    theta = random_states(robot.params, 10, seed=60)[0]
    q = robot.tree_state(theta)[0]
    pa, pb = spring.endpoints(robot.model, robot.data, q)
    (ja, la), (jb, lb) = spring._anchors(robot.model)
    for i in range(len(q)):
        pin.forwardKinematics(robot.model, robot.data, q[i])
        assert relative(pa[i], robot.data.oMi[ja].act(la)) < REL
        assert relative(pb[i], robot.data.oMi[jb].act(lb)) < REL
